// An algorithm's options as one table: each option's name, member, kind,
// range and one-line doc, with the default read from the options struct's
// own initialiser, plus the cross-option rules. The Python and Octave front
// ends parse keyword arguments and name/value pairs generically through it,
// so a contract is written once, here in the core, and both front ends give
// the same errors for the same mistakes. The docs, the stubs and the Octave
// help are checked against the tables by tests/python/test_option_tables.py.
//
//   static const OptionTable<MyOptions> t = OptionTable<MyOptions>("Mine")
//       .add("population", &MyOptions::population, "initial habitats", at_least(2))
//       .choice("immigration", &MyOptions::immigration, {"eq3", "direct"}, "step 6's form");
//   MyOptions o;
//   t.set(o, "population", OptionValue{std::int64_t{30}});   // checked, named errors
//
// std::optional members have no sentinel: unset means the documented
// `unset_means` ("2 * population"), resolved by the algorithm.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace motionlab {

// A value as a front end hands it over (a Python int, float, bool or str;
// an Octave numeric scalar, logical or char row); the table converts it.
using OptionValue = std::variant<bool, std::int64_t, std::uint64_t, double, std::string>;

enum class OptionKind { boolean, integer, real, seed, choice };
const char* to_string(OptionKind k);

// Allowed values of a number: [lo, hi] with either end open; reals must be
// finite unless allow_inf.
struct OptionRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  bool allow_inf = false;
};
inline OptionRange any_value() { return {}; }
inline OptionRange at_least(double lo) { return {lo}; }
inline OptionRange positive() { return {0.0, std::numeric_limits<double>::infinity(), true}; }
inline OptionRange non_negative() { return at_least(0.0); }
inline OptionRange within(double lo, double hi) { return {lo, hi}; }
inline OptionRange within_open_closed(double lo, double hi) { return {lo, hi, true, false}; }
inline OptionRange extended(OptionRange r) { r.allow_inf = true; return r; }

// The type-independent part of one option.
struct OptionSpec {
  std::string name;
  OptionKind kind = OptionKind::real;
  std::string doc;                   // one line
  OptionRange range;                 // integer and real kinds
  std::vector<std::string> choices;  // choice kind: names in enum order
  std::string default_text;          // "14", "0.09", "'direct'", "-inf", or unset_means
  bool optional = false;             // a std::optional member
  std::string refused;               // non-empty: a sibling's option; this is why not here
};

// Conversions of a front end's value for one option, range-checked; each
// throws std::invalid_argument naming spec.name.
bool option_bool(const OptionSpec& spec, const OptionValue& v);
std::int64_t option_integer(const OptionSpec& spec, const OptionValue& v);
double option_real(const OptionSpec& spec, const OptionValue& v);
std::uint64_t option_seed(const OptionSpec& spec, const OptionValue& v);
int option_choice(const OptionSpec& spec, const OptionValue& v);
// A value as the docs write it: 14, 0.09, 'direct', true, -inf.
std::string option_text(const OptionValue& v);
// "name: expected <kind>, got <what>" for a value a front end cannot convert.
[[noreturn]] void option_type_error(const OptionSpec& spec, const std::string& what);
[[noreturn]] void option_unknown(const std::string& owner, const std::string& name,
                                 const std::vector<std::string>& known);

template <class O>
class OptionTable {
 public:
  struct Field {
    OptionSpec spec;
    std::function<void(O&, const OptionValue&)> set;
    std::function<std::optional<OptionValue>(const O&)> get;  // nullopt: an unset optional
  };

  explicit OptionTable(std::string owner) : owner_(std::move(owner)) {}

  // A number, bool, seed (std::uint64_t) member, or a std::optional of one;
  // unset_means says what an unset optional stands for.
  template <class M>
  OptionTable& add(std::string name, M O::*member, std::string doc, OptionRange range = {},
                   std::string unset_means = {}) {
    Field f;
    f.spec.name = std::move(name);
    f.spec.doc = std::move(doc);
    f.spec.range = range;
    using T = typename unwrap<M>::type;
    static_assert(!std::is_enum_v<T>, "use choice() for an enum member");
    f.spec.kind = std::is_same_v<T, bool>            ? OptionKind::boolean
                  : std::is_same_v<T, std::uint64_t> ? OptionKind::seed
                  : std::is_integral_v<T>            ? OptionKind::integer
                                                     : OptionKind::real;
    f.spec.optional = unwrap<M>::optional;
    f.set = [member, spec = f.spec](O& o, const OptionValue& v) { o.*member = convert<T>(spec, v); };
    f.get = [member](const O& o) -> std::optional<OptionValue> {
      if constexpr (unwrap<M>::optional) {
        if (!(o.*member)) return std::nullopt;
        return value_of(*(o.*member));
      } else {
        return value_of(o.*member);
      }
    };
    return push(std::move(f), std::move(unset_means));
  }

  // An enum member (or std::optional of one) named by `names` in enum order.
  template <class M>
  OptionTable& choice(std::string name, M O::*member, std::vector<std::string> names, std::string doc,
                      std::string unset_means = {}) {
    Field f;
    f.spec.name = std::move(name);
    f.spec.doc = std::move(doc);
    f.spec.kind = OptionKind::choice;
    f.spec.choices = std::move(names);
    f.spec.optional = unwrap<M>::optional;
    using E = typename unwrap<M>::type;
    static_assert(std::is_enum_v<E>, "choice() needs an enum member");
    f.set = [member, spec = f.spec](O& o, const OptionValue& v) {
      o.*member = static_cast<E>(option_choice(spec, v));
    };
    f.get = [member, names = f.spec.choices](const O& o) -> std::optional<OptionValue> {
      if constexpr (unwrap<M>::optional) {
        if (!(o.*member)) return std::nullopt;
        return OptionValue{names.at(static_cast<std::size_t>(*(o.*member)))};
      } else {
        return OptionValue{names.at(static_cast<std::size_t>(o.*member))};
      }
    };
    return push(std::move(f), std::move(unset_means));
  }

  // Options `names` of a member struct's own table (the time stepping's h
  // and eps inside a planner's options): that table's docs and ranges are
  // written once, there; the defaults are read from O's initialiser.
  template <class S>
  OptionTable& include(S O::*member, const OptionTable<S>& sub, const std::vector<std::string>& names) {
    for (const std::string& n : names) {
      const auto* g = sub.find(n);
      if (g == nullptr || !g->spec.refused.empty()) throw std::logic_error(n + ": not an option of " + sub.owner());
      nest(member, *g);
    }
    return *this;
  }

  // A name a sibling table accepts but this one does not; `reason` says why.
  OptionTable& refuse(std::string name, std::string reason) {
    Field f;
    f.spec.name = std::move(name);
    f.spec.refused = std::move(reason);
    fields_.push_back(std::move(f));
    return *this;
  }

  // Every option and rule of a nested options struct's table, under the same
  // names (e.g. the field planner's options inside a pipeline's); defaults
  // are read from O's initialiser of the member.
  template <class S>
  OptionTable& include(S O::*member, const OptionTable<S>& sub) {
    for (const auto& sf : sub.fields()) nest(member, sf);
    for (const auto& r : sub.rules_) rules_.push_back([member, r](const O& o) { r(o.*member); });
    return *this;
  }

  // A rule between options, checked after the ranges (throws invalid_argument).
  OptionTable& rule(std::function<void(const O&)> check) {
    rules_.push_back(std::move(check));
    return *this;
  }

  const std::string& owner() const { return owner_; }
  const std::vector<Field>& fields() const { return fields_; }
  const Field* find(const std::string& name) const {
    for (const Field& f : fields_)
      if (f.spec.name == name) return &f;
    return nullptr;
  }
  // The accepted names, in table order.
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const Field& f : fields_)
      if (f.spec.refused.empty()) out.push_back(f.spec.name);
    return out;
  }

  // The spec of an accepted option; unknown and refused names are errors
  // naming the option (so a front end can look at the kind before converting).
  const OptionSpec& spec(const std::string& name) const {
    const Field* f = find(name);
    if (f == nullptr) option_unknown(owner_, name, names());
    if (!f->spec.refused.empty()) throw std::invalid_argument(name + ": " + f->spec.refused);
    return f->spec;
  }

  // Field `name` of o from a front end's value: unknown and refused names,
  // wrong kinds and out-of-range values are errors naming the option.
  void set(O& o, const std::string& name, const OptionValue& v) const {
    spec(name);
    find(name)->set(o, v);
  }

  // Every range and rule, for options set in C++ directly.
  void validate(const O& o) const {
    for (const Field& f : fields_) {
      if (!f.spec.refused.empty()) continue;
      if (auto v = f.get(o)) f.set(scratch(), *v);
    }
    for (const auto& r : rules_) r(o);
  }

 private:
  template <class>
  friend class OptionTable;  // include() reads a nested table's rules

  template <class M>
  struct unwrap {
    using type = M;
    static constexpr bool optional = false;
  };
  template <class M>
  struct unwrap<std::optional<M>> {
    using type = M;
    static constexpr bool optional = true;
  };

  template <class T>
  static T convert(const OptionSpec& spec, const OptionValue& v) {
    if constexpr (std::is_same_v<T, bool>) return option_bool(spec, v);
    else if constexpr (std::is_same_v<T, std::uint64_t>) return option_seed(spec, v);
    else if constexpr (std::is_integral_v<T>) return static_cast<T>(option_integer(spec, v));
    else return static_cast<T>(option_real(spec, v));
  }
  template <class T>
  static OptionValue value_of(const T& x) {
    if constexpr (std::is_same_v<T, bool>) return OptionValue{x};
    else if constexpr (std::is_same_v<T, std::uint64_t>) return OptionValue{x};
    else if constexpr (std::is_integral_v<T>) return OptionValue{static_cast<std::int64_t>(x)};
    else return OptionValue{static_cast<double>(x)};
  }
  static O& scratch() {
    thread_local O o{};
    return o;
  }

  // Field g of a member struct's table, reached through `member`.
  template <class S, class G>
  void nest(S O::*member, const G& g) {
    Field f;
    f.spec = g.spec;
    if (g.spec.refused.empty()) {
      f.set = [member, set = g.set](O& o, const OptionValue& v) { set(o.*member, v); };
      f.get = [member, get = g.get](const O& o) { return get(o.*member); };
      if (!f.spec.optional) f.spec.default_text = option_text(*f.get(O{}));
    }
    fields_.push_back(std::move(f));
  }

  OptionTable& push(Field f, std::string unset_means) {
    if (f.spec.optional) {
      if (unset_means.empty()) throw std::logic_error(f.spec.name + ": an optional needs unset_means");
      f.spec.default_text = std::move(unset_means);
    } else {
      f.spec.default_text = option_text(*f.get(O{}));
    }
    fields_.push_back(std::move(f));
    return *this;
  }

  std::string owner_;
  std::vector<Field> fields_;
  std::vector<std::function<void(const O&)>> rules_;
};

}  // namespace motionlab
