// Helpers shared by the fuzzy engine's source files (not installed).
#pragma once

#include <stdexcept>
#include <string>

#include "motionlab/fuzzy.hpp"

namespace motionlab {
namespace fuzzy_detail {

// A rule-text error without its location; the caller adds "rules: line k:"
// (add_rules) or "fll: line k: rules:" (from_fll).
struct RuleError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Bound on universes and term parameters: with |values| <= 1e150 the
// centroid's integrals (width times position) and the centre-of-sets sums
// cannot overflow, so finite inputs always give finite outputs (an FLL file
// with ranges near 1e308 gave NaN).
constexpr double kMaxMagnitude = 1e150;

bool is_keyword(const std::string& s);
bool is_identifier(const std::string& s);

inline std::string trim(const std::string& s) {
  const char* ws = " \t\r\f\v";
  const size_t b = s.find_first_not_of(ws);
  if (b == std::string::npos) return "";
  const size_t e = s.find_last_not_of(ws);
  return s.substr(b, e - b + 1);
}

inline std::string strip_comment_and_trim(const std::string& s) {
  const size_t h = s.find('#');
  return trim(h == std::string::npos ? s : s.substr(0, h));
}

// fuzzylite's norms and hedges (fuzzy.cpp).
double norm(FuzzyNorm n, double a, double b);
double hedge(FuzzyHedge h, double x);
const char* hedge_name(FuzzyHedge h);
// Parses a hedge word; false when `w` is none.
bool hedge_from_word(const std::string& w, FuzzyHedge& h);

// The rule regenerated in fuzzylite's grammar (see FuzzySystem::to_fll).
std::string canonical_rule(const FuzzySystem& f, const FuzzyRule& r);

// number_text (shortest round-trip decimal) is in common.hpp, shared with the map writer.

}  // namespace fuzzy_detail
}  // namespace motionlab
