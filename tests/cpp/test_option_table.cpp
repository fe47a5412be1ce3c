// The option tables (option_table.hpp): conversion, ranges, refusals and
// rules, with the exact messages both front ends pass on.
#include <gtest/gtest.h>

#include <optional>

#include "motionlab/cuckoo.hpp"
#include "motionlab/option_table.hpp"

using namespace motionlab;

namespace {

enum class Form { eq3, direct };
struct Opts {
  int n = 14;
  double rate = 0.5;
  bool flag = true;
  std::uint64_t seed = 0;
  std::optional<int> cap;
  Form form = Form::direct;
};

const OptionTable<Opts>& table() {
  static const OptionTable<Opts> t = OptionTable<Opts>("Toy")
                                         .add("n", &Opts::n, "count", within(2, 100))
                                         .add("rate", &Opts::rate, "a rate", within_open_closed(0, 1))
                                         .add("flag", &Opts::flag, "a switch")
                                         .add("seed", &Opts::seed, "seed")
                                         .add("cap", &Opts::cap, "a cap", at_least(1), "2 * n")
                                         .choice("form", &Opts::form, {"eq3", "direct"}, "the form")
                                         .refuse("sigma", "Toy has no mutation")
                                         .rule([](const Opts& o) {
                                           if (o.cap && *o.cap < o.n) invalid("cap", "must be at least n");
                                         });
  return t;
}

std::string message(const std::string& name, const OptionValue& v) {
  Opts o;
  try {
    table().set(o, name, v);
    table().validate(o);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(OptionTable, SetsEachKind) {
  Opts o;
  table().set(o, "n", OptionValue{std::int64_t{7}});
  table().set(o, "rate", OptionValue{std::int64_t{1}});  // an integer is a number
  table().set(o, "flag", OptionValue{0.0});               // Octave's false
  table().set(o, "seed", OptionValue{std::uint64_t{18446744073709551615ULL}});
  table().set(o, "cap", OptionValue{9.0});                // an integral double is an integer
  table().set(o, "form", OptionValue{std::string("eq3")});
  EXPECT_EQ(o.n, 7);
  EXPECT_EQ(o.rate, 1.0);
  EXPECT_FALSE(o.flag);
  EXPECT_EQ(o.seed, 18446744073709551615ULL);
  EXPECT_EQ(o.cap, 9);
  EXPECT_EQ(o.form, Form::eq3);
}

TEST(OptionTable, DefaultsAreReadFromTheStruct) {
  std::vector<std::string> d;
  for (const auto& f : table().fields()) d.push_back(f.spec.default_text);
  EXPECT_EQ(d, (std::vector<std::string>{"14", "0.5", "true", "0", "2 * n", "'direct'", ""}));
  EXPECT_EQ(table().names(), (std::vector<std::string>{"n", "rate", "flag", "seed", "cap", "form"}));
}

TEST(OptionTable, MessagesNameTheOption) {
  EXPECT_EQ(message("n", OptionValue{std::int64_t{1}}), "n: must lie in [2, 100] (got 1)");
  EXPECT_EQ(message("n", OptionValue{2.5}), "n: expected an integer, got 2.5");
  EXPECT_EQ(message("n", OptionValue{std::string("x")}), "n: expected an integer, got a string ('x')");
  EXPECT_EQ(message("rate", OptionValue{0.0}), "rate: must lie in (0, 1] (got 0)");
  EXPECT_EQ(message("rate", OptionValue{std::nan("")}), "rate: must not be NaN");
  EXPECT_EQ(message("rate", OptionValue{HUGE_VAL}), "rate: must be finite (got inf)");
  EXPECT_EQ(message("flag", OptionValue{2.0}), "flag: expected true or false, got 2");
  EXPECT_EQ(message("seed", OptionValue{std::int64_t{-1}}), "seed: must be a non-negative integer (got -1)");
  EXPECT_EQ(message("seed", OptionValue{0.5}), "seed: must be a non-negative integer (got 0.5)");
  EXPECT_EQ(message("cap", OptionValue{std::int64_t{0}}), "cap: must be at least 1 (got 0)");
  EXPECT_EQ(message("cap", OptionValue{std::int64_t{5}}), "cap: must be at least n");  // the rule
  EXPECT_EQ(message("form", OptionValue{std::string("x")}), "form: expected 'eq3' or 'direct', got 'x'");
  EXPECT_EQ(message("sigma", OptionValue{1.0}), "sigma: Toy has no mutation");
  EXPECT_EQ(message("typo", OptionValue{1.0}), "typo: unknown Toy option (known: n, rate, flag, seed, cap, form)");
}

TEST(OptionTable, ValidateChecksMembersSetInCpp) {
  Opts o;
  o.n = 200;
  EXPECT_THROW(table().validate(o), std::invalid_argument);
  o.n = 10;
  o.cap = 3;
  EXPECT_THROW(table().validate(o), std::invalid_argument);
  o.cap.reset();
  EXPECT_NO_THROW(table().validate(o));
}

TEST(OptionTable, CuckooVariantsDifferOnlyWhereTheAlgorithmDoes) {
  auto names = [](CuckooVariant v) { return cuckoo_option_table(v).names(); };
  auto has = [&](CuckooVariant v, const std::string& n) {
    for (const auto& x : names(v)) if (x == n) return true;
    return false;
  };
  EXPECT_FALSE(has(CuckooVariant::coa, "sigma"));
  EXPECT_TRUE(has(CuckooVariant::mcoa, "sigma"));
  EXPECT_TRUE(has(CuckooVariant::emcoa, "b"));
  EXPECT_FALSE(has(CuckooVariant::emcoa, "motion_coefficient"));
  // Unset optionals resolve per variant, with no sentinel.
  EXPECT_EQ(*resolved(CuckooOptions{}, CuckooVariant::coa).motion_coefficient, 2.0);
  EXPECT_EQ(*resolved(CuckooOptions{}, CuckooVariant::mcoa).motion_coefficient, 0.8);
  EXPECT_EQ(*resolved(CuckooOptions{}, CuckooVariant::mcoa).max_population, 28);
}
