// Conversions and messages of the option tables (option_table.hpp): the one
// place where an option's wrong kind or range is worded, for every front end.
#include "motionlab/option_table.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "motionlab/common.hpp"

namespace motionlab {

const char* to_string(OptionKind k) {
  switch (k) {
    case OptionKind::boolean: return "boolean";
    case OptionKind::integer: return "integer";
    case OptionKind::real: return "real";
    case OptionKind::seed: return "seed";
    case OptionKind::choice: return "choice";
  }
  return "unknown";
}

namespace {

std::string got(const OptionValue& v) {
  if (std::holds_alternative<bool>(v)) return "a bool";
  if (std::holds_alternative<std::string>(v)) return "a string ('" + std::get<std::string>(v) + "')";
  return option_text(v);
}

std::string num_text(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  if (x == std::floor(x) && std::fabs(x) < 1e15) return std::to_string(static_cast<long long>(x));
  // 6 digits where they hold the value (0.09, 1e-09); else the shortest
  // that reads back exactly (1/12, 240 degrees in radians), so a default
  // quoted from the table is the default.
  for (int p = 6; p < 17; ++p) {
    std::ostringstream s;
    s.precision(p);
    s << x;
    if (std::strtod(s.str().c_str(), nullptr) == x) return s.str();
  }
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

[[noreturn]] void fail(const OptionSpec& s, const std::string& what) { invalid(s.name, what); }

// A number from an integer or real value (bools and strings are errors).
double as_number(const OptionSpec& s, const OptionValue& v, const char* expected) {
  if (const auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  if (const auto* u = std::get_if<std::uint64_t>(&v)) return static_cast<double>(*u);
  if (const auto* d = std::get_if<double>(&v)) return *d;
  fail(s, std::string("expected ") + expected + ", got " + got(v));
}

void check_range(const OptionSpec& s, double x) {
  const OptionRange& r = s.range;
  if (std::isnan(x)) fail(s, "must not be NaN");
  if (std::isinf(x) && !r.allow_inf && s.kind == OptionKind::real) fail(s, "must be finite (got " + num_text(x) + ")");
  const bool lo_ok = std::isinf(r.lo) || (r.lo_open ? x > r.lo : x >= r.lo);
  const bool hi_ok = std::isinf(r.hi) || (r.hi_open ? x < r.hi : x <= r.hi);
  if (lo_ok && hi_ok) return;
  const std::string g = " (got " + num_text(x) + ")";
  if (std::isinf(r.hi)) {
    if (r.lo == 0.0) fail(s, std::string(r.lo_open ? "must be positive" : "must be non-negative") + g);
    fail(s, std::string(r.lo_open ? "must be greater than " : "must be at least ") + num_text(r.lo) + g);
  }
  if (std::isinf(r.lo)) fail(s, std::string(r.hi_open ? "must be less than " : "must be at most ") + num_text(r.hi) + g);
  fail(s, std::string("must lie in ") + (r.lo_open ? "(" : "[") + num_text(r.lo) + ", " + num_text(r.hi) +
              (r.hi_open ? ")" : "]") + g);
}

}  // namespace

std::string option_text(const OptionValue& v) {
  if (const auto* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (const auto* i = std::get_if<std::int64_t>(&v)) return std::to_string(*i);
  if (const auto* u = std::get_if<std::uint64_t>(&v)) return std::to_string(*u);
  if (const auto* s = std::get_if<std::string>(&v)) return "'" + *s + "'";
  return num_text(std::get<double>(v));
}

void option_type_error(const OptionSpec& s, const std::string& what) {
  static const char* expected[] = {"true or false", "an integer", "a number", "a non-negative integer",
                                   "a string"};
  fail(s, std::string("expected ") + expected[static_cast<int>(s.kind)] + ", got " + what);
}

void option_unknown(const std::string& owner, const std::string& name, const std::vector<std::string>& known) {
  std::ostringstream m;
  m << "unknown " << owner << " option (known: ";
  for (std::size_t i = 0; i < known.size(); ++i) m << (i ? ", " : "") << known[i];
  m << ")";
  invalid(name, m.str());
}

bool option_bool(const OptionSpec& s, const OptionValue& v) {
  if (const auto* b = std::get_if<bool>(&v)) return *b;
  // Octave's 0 and 1 are its spelling of false and true.
  if (const auto* d = std::get_if<double>(&v); d && (*d == 0.0 || *d == 1.0)) return *d != 0.0;
  if (const auto* i = std::get_if<std::int64_t>(&v); i && (*i == 0 || *i == 1)) return *i != 0;
  option_type_error(s, got(v));
}

std::int64_t option_integer(const OptionSpec& s, const OptionValue& v) {
  const double x = as_number(s, v, "an integer");
  if (std::isnan(x)) fail(s, "must not be NaN");
  if (x != std::floor(x) || std::fabs(x) > 9007199254740992.0) fail(s, "expected an integer, got " + got(v));
  check_range(s, x);
  return std::holds_alternative<std::int64_t>(v) ? std::get<std::int64_t>(v) : static_cast<std::int64_t>(x);
}

double option_real(const OptionSpec& s, const OptionValue& v) {
  const double x = as_number(s, v, "a number");
  check_range(s, x);
  return x;
}

std::uint64_t option_seed(const OptionSpec& s, const OptionValue& v) {
  if (const auto* u = std::get_if<std::uint64_t>(&v)) return *u;
  if (const auto* i = std::get_if<std::int64_t>(&v)) {
    if (*i < 0) fail(s, "must be a non-negative integer (got " + std::to_string(*i) + ")");
    return static_cast<std::uint64_t>(*i);
  }
  if (const auto* d = std::get_if<double>(&v)) {
    // 2^53: above it a double no longer holds every integer.
    if (!(*d >= 0.0) || *d != std::floor(*d) || *d > 9007199254740992.0)
      fail(s, "must be a non-negative integer (got " + num_text(*d) + ")");
    return static_cast<std::uint64_t>(*d);
  }
  option_type_error(s, got(v));
}

int option_choice(const OptionSpec& s, const OptionValue& v) {
  const auto* name = std::get_if<std::string>(&v);
  std::ostringstream m;
  m << "expected ";
  for (std::size_t i = 0; i < s.choices.size(); ++i)
    m << (i == 0 ? "" : i + 1 == s.choices.size() ? " or " : ", ") << "'" << s.choices[i] << "'";
  if (name == nullptr) fail(s, m.str() + ", got " + got(v));
  for (std::size_t i = 0; i < s.choices.size(); ++i)
    if (s.choices[i] == *name) return static_cast<int>(i);
  fail(s, m.str() + ", got '" + *name + "'");
}

}  // namespace motionlab
