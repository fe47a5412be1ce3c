// Mamdani fuzzy engine: terms, variables, evaluation and both defuzzifiers,
// and the docs/models/p000.md correction unit. Rule parsing is in fuzzy_rules.cpp, the
// FLL reader and writer in fuzzy_fll.cpp.
#include "motionlab/fuzzy.hpp"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <iterator>

#include "fuzzy_internal.hpp"

namespace motionlab {

namespace {
const char* const kKindNames[] = {"triangle", "trapezoid", "left_shoulder", "right_shoulder", "rectangle",
                                  "discrete", "gaussian", "gaussian_product", "bell", "sigmoid",
                                  "sigmoid_difference", "sigmoid_product", "zshape", "sshape", "pishape",
                                  "cosine", "spike", "concave", "binary", "constant", "semi_ellipse", "arc"};
const char* const kDefuzzNames[] = {"centre_of_sets", "centroid", "bisector", "mean_of_maximum",
                                    "smallest_of_maximum", "largest_of_maximum", "weighted_sum"};
}  // namespace

const char* to_string(TermKind k) { return kKindNames[static_cast<int>(k)]; }

const char* to_string(Defuzzifier d) { return kDefuzzNames[static_cast<int>(d)]; }

TermKind term_kind_from_string(const std::string& s, const std::string& arg) {
  std::string all;
  for (int i = 0; i < static_cast<int>(std::size(kKindNames)); ++i) {
    if (s == kKindNames[i]) return static_cast<TermKind>(i);
    all += std::string(i ? ", " : "") + "'" + kKindNames[i] + "'";
  }
  invalid(arg, "must be one of " + all + " (got '" + s + "')");
}

Defuzzifier defuzzifier_from_string(const std::string& s, const std::string& arg) {
  std::string all;
  for (int i = 0; i < static_cast<int>(std::size(kDefuzzNames)); ++i) {
    if (s == kDefuzzNames[i]) return static_cast<Defuzzifier>(i);
    all += std::string(i ? ", " : "") + "'" + kDefuzzNames[i] + "'";
  }
  invalid(arg, "must be one of " + all + " (got '" + s + "')");
}

// ---- terms -----------------------------------------------------------------

int FuzzyTerm::num_params() const {
  switch (kind) {
    case TermKind::triangle:
    case TermKind::bell: return 3;
    case TermKind::trapezoid:
    case TermKind::gaussian_product:
    case TermKind::sigmoid_difference:
    case TermKind::sigmoid_product:
    case TermKind::pishape: return 4;
    case TermKind::discrete: return -1;
    case TermKind::constant: return 1;
    default: return 2;
  }
}

namespace {

double sigmoid_of(double x, double inflection, double slope) { return 1.0 / (1.0 + std::exp(-slope * (x - inflection))); }

double sshape_of(double x, double s, double e) {
  if (x <= s) return 0.0;
  if (x <= 0.5 * (s + e)) { const double u = (x - s) / (e - s); return 2.0 * u * u; }
  if (x < e) { const double u = (x - e) / (e - s); return 1.0 - 2.0 * u * u; }
  return 1.0;
}

double zshape_of(double x, double s, double e) {
  if (x <= s) return 1.0;
  if (x < 0.5 * (s + e)) { const double u = (x - s) / (e - s); return 1.0 - 2.0 * u * u; }
  if (x < e) { const double u = (x - e) / (e - s); return 2.0 * u * u; }
  return 0.0;
}

double gaussian_of(double x, double m, double sd) { return std::exp(-(x - m) * (x - m) / (2.0 * sd * sd)); }

}  // namespace

// The smooth kinds (fuzzylite's definitions, written from their formulas).
static double smooth_membership(const FuzzyTerm& t, double x) {
  const double* p = t.p;
  switch (t.kind) {
    case TermKind::rectangle: return (x >= p[0] && x <= p[1]) ? 1.0 : 0.0;
    case TermKind::discrete: {
      const auto& v = t.xy;
      const size_t n = v.size() / 2;
      if (x <= v[0]) return v[1];
      if (x >= v[2 * (n - 1)]) return v[2 * n - 1];
      size_t k = 1;
      while (v[2 * k] < x) ++k;  // v[2(k-1)] < x <= v[2k]
      const double x0 = v[2 * k - 2], y0 = v[2 * k - 1], x1 = v[2 * k], y1 = v[2 * k + 1];
      return x1 == x0 ? y1 : y0 + (y1 - y0) * (x - x0) / (x1 - x0);
    }
    case TermKind::gaussian: return gaussian_of(x, p[0], p[1]);
    case TermKind::gaussian_product:
      return (x < p[0] ? gaussian_of(x, p[0], p[1]) : 1.0) * (x > p[2] ? gaussian_of(x, p[2], p[3]) : 1.0);
    case TermKind::bell: return 1.0 / (1.0 + std::pow(std::fabs((x - p[0]) / p[1]), 2.0 * p[2]));
    case TermKind::sigmoid: return sigmoid_of(x, p[0], p[1]);
    case TermKind::sigmoid_difference: return std::fabs(sigmoid_of(x, p[0], p[1]) - sigmoid_of(x, p[3], p[2]));
    case TermKind::sigmoid_product: return sigmoid_of(x, p[0], p[1]) * sigmoid_of(x, p[3], p[2]);
    case TermKind::zshape: return zshape_of(x, p[0], p[1]);
    case TermKind::sshape: return sshape_of(x, p[0], p[1]);
    case TermKind::pishape: return sshape_of(x, p[0], p[1]) * zshape_of(x, p[2], p[3]);
    case TermKind::cosine:
      if (x < p[0] - 0.5 * p[1] || x > p[0] + 0.5 * p[1]) return 0.0;
      return 0.5 * (1.0 + std::cos(2.0 / p[1] * 3.14159265358979323846 * (x - p[0])));
    case TermKind::spike: return std::exp(-std::fabs(10.0 / p[1] * (x - p[0])));
    case TermKind::concave:
      if (p[0] <= p[1] && x < p[1]) return (p[1] - p[0]) / (2.0 * p[1] - p[0] - x);
      if (p[0] >= p[1] && x > p[1]) return (p[0] - p[1]) / (p[0] - 2.0 * p[1] + x);
      return 1.0;
    case TermKind::binary:
      return ((p[1] > p[0] && x >= p[0]) || (p[1] < p[0] && x <= p[0])) ? 1.0 : 0.0;
    case TermKind::constant: return p[0];
    case TermKind::semi_ellipse: {
      const double r = 0.5 * (p[1] - p[0]), c = p[0] + r;
      return (x >= p[0] && x <= p[1]) ? std::sqrt(std::max(0.0, r * r - (x - c) * (x - c))) / r : 0.0;
    }
    case TermKind::arc: {
      // Centre at the end; rising (start < end) or falling (start > end).
      const double s = p[0], e = p[1], r = e - s;
      const bool rising = s < e;
      if ((rising && x >= s && x <= e) || (!rising && x >= e && x <= s))
        return std::sqrt(std::max(0.0, r * r - (x - e) * (x - e))) / std::fabs(r);
      return ((rising && x > e) || (!rising && x < e)) ? 1.0 : 0.0;
    }
    default: return 0.0;
  }
}

// The engine's own four kinds at height 1: the fast path calls this
// directly (no kind or height test in the hot loop).
static inline double pl_membership(const FuzzyTerm& term, double x) {
  const double* p = term.p;
  // Branches are ordered so that a vertical side (two equal parameters) never
  // divides by zero: x strictly between two parameters implies they differ.
  switch (term.kind) {
    case TermKind::triangle: {
      const double l = p[0], c = p[1], r = p[2];
      if (x < l || x > r) return 0.0;
      if (x < c) return (x - l) / (c - l);
      if (x > c) return (r - x) / (r - c);
      return 1.0;
    }
    case TermKind::trapezoid: {
      const double a = p[0], b = p[1], c = p[2], d = p[3];
      if (x < a || x > d) return 0.0;
      if (x < b) return (x - a) / (b - a);
      if (x <= c) return 1.0;
      return (d - x) / (d - c);
    }
    case TermKind::left_shoulder: {
      const double pk = p[0], z = p[1];
      if (x <= pk) return 1.0;
      if (x >= z) return 0.0;
      return (z - x) / (z - pk);
    }
    case TermKind::right_shoulder: {
      const double z = p[0], pk = p[1];
      if (x >= pk) return 1.0;
      if (x <= z) return 0.0;
      return (x - z) / (pk - z);
    }
    default: break;
  }
  return 0.0;
}

double FuzzyTerm::membership(double x) const {
  if (kind > TermKind::right_shoulder) return kind == TermKind::constant ? p[0] : height * smooth_membership(*this, x);
  return height == 1.0 ? pl_membership(*this, x) : height * pl_membership(*this, x);
}

static double t_centre_first(const double* p) { return p[0]; }

double FuzzyTerm::centre() const {
  switch (kind) {
    case TermKind::triangle: return p[1];
    case TermKind::trapezoid: return 0.5 * (p[1] + p[2]);
    case TermKind::left_shoulder: return p[0];
    case TermKind::right_shoulder: return p[1];
    // The other kinds: the middle of their core (where they reach 1), or
    // the value of a constant.
    case TermKind::rectangle:
    case TermKind::semi_ellipse: return 0.5 * (p[0] + p[1]);
    case TermKind::arc: return p[1];
    case TermKind::cosine:
    case TermKind::spike:
    case TermKind::gaussian:
    case TermKind::bell: return t_centre_first(p);
    case TermKind::gaussian_product: return 0.5 * (p[0] + p[2]);
    case TermKind::pishape:
    case TermKind::sigmoid_difference:
    case TermKind::sigmoid_product: return 0.5 * (p[1] + p[2]);
    case TermKind::constant: return p[0];
    case TermKind::discrete: {
      size_t best = 0;
      for (size_t k = 1; 2 * k < xy.size(); ++k)
        if (xy[2 * k + 1] > xy[2 * best + 1]) best = k;
      return xy[2 * best];
    }
    default: return p[0];  // monotonic kinds: their inflection or start
  }
  return 0.0;
}

int FuzzyVariable::term_index(const std::string& term) const {
  for (size_t i = 0; i < terms.size(); ++i)
    if (terms[i].name == term) return static_cast<int>(i);
  return -1;
}

// ---- building ----------------------------------------------------------------

namespace fuzzy_detail {

bool is_keyword(const std::string& s) {
  return s == "if" || s == "then" || s == "is" || s == "not" || s == "and" || s == "or" || s == "with";
}

bool is_identifier(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (char ch : s)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_')) return false;
  return true;
}

}  // namespace fuzzy_detail

using namespace fuzzy_detail;

void FuzzySystem::check_new_name(const std::string& name, const std::string& arg) const {
  if (!is_identifier(name))
    invalid(arg, "'" + name + "' is not a valid name (letters, digits and '_', not starting with a digit)");
  if (is_keyword(name)) invalid(arg, "'" + name + "' is a rule keyword and cannot name a variable");
  if (input_index(name) >= 0 || output_index(name) >= 0)
    invalid(arg, "a variable named '" + name + "' already exists");
}

static void check_magnitude(double x, const char* arg) {
  if (!(std::fabs(x) <= kMaxMagnitude)) invalid(arg, "must lie in [-1e150, 1e150] (got " + fmt(x) + ")");
}

static void check_universe(double lo, double hi) {
  require_finite(lo, "lo");
  require_finite(hi, "hi");
  check_magnitude(lo, "lo");
  check_magnitude(hi, "hi");
  if (!(lo < hi)) invalid("hi", "must be greater than lo (got lo = " + fmt(lo) + ", hi = " + fmt(hi) + ")");
}

void FuzzySystem::set_name(const std::string& n) {
  if (n.find_first_of("\n\r#") != std::string::npos) invalid("name", "must be one line without '#'");
  name_ = fuzzy_detail::trim(n);
}

void FuzzySystem::add_input(const std::string& name, double lo, double hi) {
  check_new_name(name, "name");
  check_universe(lo, hi);
  FuzzyVariable v;
  v.name = name;
  v.lo = lo;
  v.hi = hi;
  inputs_.push_back(v);
  resize_buffers();
}

void FuzzySystem::add_output(const std::string& name, double lo, double hi, double default_value) {
  check_new_name(name, "name");
  check_universe(lo, hi);
  require_finite(default_value, "default");
  FuzzyVariable v;
  v.name = name;
  v.lo = lo;
  v.hi = hi;
  v.default_value = default_value;
  v.lock_range = false;  // the engine's results stay inside the universe by construction
  v.defuzzifier = defuzzifier_;
  outputs_.push_back(v);
  resize_buffers();
}

FuzzyVariable& FuzzySystem::mutable_variable(const std::string& name, const std::string& arg) {
  const int i = input_index(name);
  if (i >= 0) return inputs_[i];
  const int o = output_index(name);
  if (o >= 0) return outputs_[o];
  invalid(arg, "unknown variable '" + name + "'");
}

void FuzzySystem::add_term(const std::string& variable, const std::string& name, TermKind kind,
                           const std::vector<double>& params) {
  FuzzyVariable& v = mutable_variable(variable, "variable");
  if (!is_identifier(name) || is_keyword(name))
    invalid("name", "'" + name + "' is not a valid term name (letters, digits and '_', not a rule keyword)");
  if (v.term_index(name) >= 0) invalid("name", "variable '" + variable + "' already has a term '" + name + "'");
  for (double x : params) require_finite(x, "params");
  for (double x : params) check_magnitude(x, "params");
  FuzzyTerm t;
  t.name = name;
  t.kind = kind;
  const size_t n = params.size();
  auto want = [&](size_t k, const char* form) {
    if (n != k) invalid("params", std::string(to_string(kind)) + " takes " + form + ", got " + fmt(n) + " values");
  };
  switch (kind) {
    case TermKind::triangle:
      want(3, "3 values (l, c, r)");
      std::copy(params.begin(), params.end(), t.p);
      break;
    case TermKind::trapezoid:
      want(4, "4 values (a, b, c, d)");
      std::copy(params.begin(), params.end(), t.p);
      break;
    case TermKind::left_shoulder:
    case TermKind::right_shoulder: {
      if (n != 2 && n != 3) want(2, "2 values (or the 3-value form l, c, r)");
      if (n == 3 && !(params[0] <= params[1] && params[1] <= params[2]))
        invalid("params", "must be non-decreasing (got " + fmt(params[0]) + ", " + fmt(params[1]) + ", " +
                              fmt(params[2]) + ")");
      // 3-value form: a left shoulder keeps (c, r), a right shoulder (l, c).
      const bool left = kind == TermKind::left_shoulder;
      t.p[0] = n == 2 ? params[0] : (left ? params[1] : params[0]);
      t.p[1] = n == 2 ? params[1] : (left ? params[2] : params[1]);
      if (!(t.p[0] < t.p[1]))
        invalid("params", std::string(to_string(kind)) + " needs its two values increasing (got " + fmt(t.p[0]) +
                              ", " + fmt(t.p[1]) + "); use a trapezoid for a step");
      break;
    }
    case TermKind::discrete: {
      if (n < 2 || n % 2 != 0) invalid("params", "discrete takes pairs x1 y1 x2 y2 ..., got " + fmt(n) + " values");
      for (size_t k = 2; k < n; k += 2)
        if (!(params[k - 2] <= params[k])) invalid("params", "discrete needs its x values non-decreasing");
      t.xy = params;
      break;
    }
    default: {
      const int k = t.num_params();
      if (n != static_cast<size_t>(k)) {
        static const char* forms[] = {"", "", "", "", "2 values (start, end)", "", "2 values (mean, sd)",
                                      "4 values (mean1, sd1, mean2, sd2)", "3 values (centre, width, slope)",
                                      "2 values (inflection, slope)", "4 values (left, rising, falling, right)",
                                      "4 values (left, rising, falling, right)", "2 values (start, end)",
                                      "2 values (start, end)", "4 values (bottom-left, top-left, top-right, bottom-right)",
                                      "2 values (centre, width)", "2 values (centre, width)", "2 values (inflection, end)",
                                      "2 values (start, direction)", "1 value", "2 values (start, end)",
                                      "2 values (start, end)"};
        want(static_cast<size_t>(k), forms[static_cast<int>(kind)]);
      }
      std::copy(params.begin(), params.end(), t.p);
      auto nonzero = [&](double x, const char* what) {
        if (x == 0.0) invalid("params", std::string(to_string(kind)) + ": " + what + " must not be 0");
      };
      switch (kind) {
        case TermKind::rectangle:
        case TermKind::semi_ellipse:
          if (t.p[0] > t.p[1]) std::swap(t.p[0], t.p[1]);
          if (kind == TermKind::semi_ellipse && !(t.p[0] < t.p[1]))
            invalid("params", "semi_ellipse needs start != end");
          break;
        case TermKind::arc:
          if (t.p[0] == t.p[1]) invalid("params", "arc needs start != end");
          break;
        case TermKind::gaussian: nonzero(t.p[1], "the standard deviation"); break;
        case TermKind::gaussian_product:
          nonzero(t.p[1], "the standard deviations");
          nonzero(t.p[3], "the standard deviations");
          break;
        case TermKind::bell: nonzero(t.p[1], "the width"); break;
        case TermKind::cosine:
        case TermKind::spike: nonzero(t.p[1], "the width"); break;
        case TermKind::zshape:
        case TermKind::sshape:
          if (!(t.p[0] < t.p[1])) invalid("params", std::string(to_string(kind)) + " needs start < end");
          break;
        case TermKind::pishape:
          if (!(t.p[0] < t.p[1] && t.p[2] < t.p[3]))
            invalid("params", "pishape needs bottom-left < top-left and top-right < bottom-right");
          break;
        default: break;
      }
      v.terms.push_back(t);
      resize_buffers();
      return;
    }
  }
  for (int i = 1; i < t.num_params(); ++i)
    if (!(t.p[i - 1] <= t.p[i])) invalid("params", "must be non-decreasing");
  v.terms.push_back(t);
  resize_buffers();
}

void FuzzySystem::add_rules(const std::string& text) {
  std::vector<FuzzyRule> parsed;
  size_t pos = 0;
  int line_no = 0;
  while (pos <= text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    ++line_no;
    std::string line = strip_comment_and_trim(text.substr(pos, end - pos));
    if (line.rfind("rule:", 0) == 0) line = trim(line.substr(5));
    if (!line.empty()) {
      try {
        parsed.push_back(parse_rule(line));
      } catch (const RuleError& e) {
        invalid("rules", "line " + fmt(line_no) + ": " + e.what());
      }
    }
    pos = end + 1;
  }
  rules_.insert(rules_.end(), parsed.begin(), parsed.end());
  resize_buffers();
}

void FuzzySystem::resize_buffers() {
  term_offset_.assign(inputs_.size(), 0);
  int n = 0;
  for (size_t i = 0; i < inputs_.size(); ++i) {
    term_offset_[i] = n;
    n += static_cast<int>(inputs_[i].terms.size());
  }
  out_offset_.assign(outputs_.size(), 0);
  int m = 0;
  size_t max_terms = 0;
  for (size_t o = 0; o < outputs_.size(); ++o) {
    out_offset_[o] = m;
    m += static_cast<int>(outputs_[o].terms.size());
    max_terms = std::max(max_terms, outputs_[o].terms.size());
  }
  max_terms_ = max_terms;
  max_stack_ = 1;
  for (const auto& r : rules_) {
    size_t depth = 0;
    for (const auto& ins : r.program) {
      using Op = FuzzyRule::Op;
      depth += (ins.op == Op::degree || ins.op == Op::any || ins.op == Op::out_degree) ? 1
               : (ins.op == Op::and_ || ins.op == Op::or_)                             ? -1
                                                                                       : 0;
      max_stack_ = std::max(max_stack_, depth);
    }
  }
  // Which evaluation applies (see fast_path()).
  using N = FuzzyNorm;
  bool fast = true;
  bool ops_exact = true;  // every block: Minimum implication
  for (const auto& b : blocks_) {
    if (b.activation != FuzzyActivation::general) fast = false;
    if (b.implication != N::minimum) fast = ops_exact = false;
    if ((b.conjunction != N::minimum && b.conjunction != N::none) ||
        (b.disjunction != N::maximum && b.disjunction != N::none))
      fast = false;
  }
  for (const auto& v : inputs_) {
    if (!v.lock_range) fast = false;
    for (const auto& t : v.terms) fast = fast && t.piecewise_linear();
  }
  exact_.assign(outputs_.size(), 0);
  act_offset_.assign(outputs_.size(), 0);
  for (size_t o = 0; o < outputs_.size(); ++o) {
    const FuzzyVariable& v = outputs_[o];
    bool pl = true;
    for (const auto& t : v.terms) pl = pl && t.piecewise_linear();
    bool constant = false;
    for (const auto& t : v.terms) constant = constant || t.kind == TermKind::constant;
    exact_[o] = static_cast<char>((pl && ops_exact && v.aggregation == N::maximum ? 1 : 0) | (constant ? 2 : 0));
    if (!pl || v.lock_range || v.lock_previous || v.aggregation != N::maximum || v.defuzzifier != defuzzifier_ ||
        (v.defuzzifier != Defuzzifier::centroid && v.defuzzifier != Defuzzifier::centre_of_sets))
      fast = false;
  }
  int na = 0;
  for (size_t o = 0; o < outputs_.size(); ++o) {
    act_offset_[o] = na;
    for (const auto& r : rules_)
      for (const auto& c : r.consequents) na += c.first == static_cast<int>(o);
  }
  for (const auto& r : rules_) {
    for (const auto& ins : r.program)
      if (ins.op == FuzzyRule::Op::hedge || ins.op == FuzzyRule::Op::any || ins.op == FuzzyRule::Op::out_degree)
        fast = false;
    for (const auto& h : r.consequent_hedges) fast = fast && h.empty();
  }
  fast_ = fast;
  // A process-wide counter, so that a scratch sized for one system is never
  // taken as sized for another (copies share the id, and the layout).
  static std::atomic<std::uint64_t> next_layout{1};
  layout_ = next_layout.fetch_add(1, std::memory_order_relaxed);
  prepare(last_);
}

void FuzzySystem::prepare(FuzzyScratch& s) const {
  const std::size_t n_deg = inputs_.empty() ? 0 : term_offset_.back() + inputs_.back().terms.size();
  const std::size_t n_str = outputs_.empty() ? 0 : out_offset_.back() + outputs_.back().terms.size();
  s.degree.assign(n_deg, 0.0);
  s.strength.assign(n_str, 0.0);
  s.activation.assign(rules_.size(), 0.0);
  s.fired.assign(outputs_.size(), 0);
  s.stack.assign(max_stack_, 0.0);
  // Centroid scratch: universe ends + at most 6 breakpoints per term (4
  // parameters, 2 clip points); crossings of every pair within one piece.
  const std::size_t mt = max_terms_;
  s.pts.assign(2 + 6 * mt, 0.0);
  s.sub.assign(2 + mt * (mt + 1) / 2, 0.0);
  s.seg_a.assign(mt, 0.0);
  s.seg_b.assign(mt, 0.0);
  s.active.assign(2 * mt, 0);
  std::size_t na = 0;
  for (const auto& r : rules_) na += r.consequents.size();
  s.act_term.assign(na, 0);
  s.act_impl.assign(na, 0);
  s.act_degree.assign(na, 0.0);
  s.act_count.assign(outputs_.size(), 0);
  s.previous.assign(outputs_.size(), std::nan(""));
  s.chosen.assign(rules_.size(), 0);
  s.layout = layout_;
}

// ---- inspection ----------------------------------------------------------------

int FuzzySystem::input_index(const std::string& name) const {
  for (size_t i = 0; i < inputs_.size(); ++i)
    if (inputs_[i].name == name) return static_cast<int>(i);
  return -1;
}

int FuzzySystem::output_index(const std::string& name) const {
  for (size_t i = 0; i < outputs_.size(); ++i)
    if (outputs_[i].name == name) return static_cast<int>(i);
  return -1;
}

const FuzzyVariable& FuzzySystem::variable(const std::string& name) const {
  const int i = input_index(name);
  if (i >= 0) return inputs_[i];
  const int o = output_index(name);
  if (o >= 0) return outputs_[o];
  invalid("variable", "unknown variable '" + name + "'");
}

double FuzzySystem::membership(const std::string& variable_name, const std::string& term, double x) const {
  const FuzzyVariable& v = variable(variable_name);
  const int t = v.term_index(term);
  if (t < 0) invalid("term", "variable '" + variable_name + "' has no term '" + term + "'");
  require_finite(x, "x");
  return v.terms[t].membership(x);
}

// ---- evaluation ------------------------------------------------------------------

bool FuzzySystem::evaluate(const double* in, double* out, Defuzzifier d) { return evaluate(in, out, d, last_); }

void FuzzySystem::set_defuzzifier(Defuzzifier d) {
  defuzzifier_ = d;
  for (auto& v : outputs_) v.defuzzifier = d;
  resize_buffers();
}

bool FuzzySystem::evaluate(const double* in, double* out, Defuzzifier d, FuzzyScratch& sc) const {
  if (sc.layout != layout_) prepare(sc);  // first use with this system (allocates once)
  // Validate every input before any work.
  for (size_t i = 0; i < inputs_.size(); ++i)
    if (!std::isfinite(in[i])) invalid(inputs_[i].name, "must be finite (got " + fmt(in[i]) + ")");
  if (!fast_ || (d != Defuzzifier::centroid && d != Defuzzifier::centre_of_sets))
    return evaluate_general(in, out, d == defuzzifier_ ? nullptr : &d, sc);
  for (size_t i = 0; i < inputs_.size(); ++i) {
    const FuzzyVariable& v = inputs_[i];
    const double x = std::min(std::max(in[i], v.lo), v.hi);
    double* deg = sc.degree.data() + term_offset_[i];
    for (size_t t = 0; t < v.terms.size(); ++t) deg[t] = pl_membership(v.terms[t], x);
  }
  std::fill(sc.strength.begin(), sc.strength.end(), 0.0);
  const double* degree = sc.degree.data();
  double* strength = sc.strength.data();
  double* st = sc.stack.data();
  for (size_t r = 0; r < rules_.size(); ++r) {
    const FuzzyRule& rule = rules_[r];
    int top = -1;
    for (const auto& ins : rule.program) {
      switch (ins.op) {
        case FuzzyRule::Op::degree: st[++top] = degree[term_offset_[ins.input] + ins.term]; break;
        case FuzzyRule::Op::not_: st[top] = 1.0 - st[top]; break;
        case FuzzyRule::Op::and_: st[top - 1] = std::min(st[top - 1], st[top]); --top; break;
        case FuzzyRule::Op::or_: st[top - 1] = std::max(st[top - 1], st[top]); --top; break;
        default: break;  // hedge, any, out_degree: only on the general path (fast_path() is false)
      }
    }
    const double a = rule.weight * st[0];
    sc.activation[r] = a;
    for (const auto& [o, t] : rule.consequents) {
      double& s = strength[out_offset_[o] + t];
      s = std::max(s, a);
    }
  }
  bool any = false;
  for (size_t o = 0; o < outputs_.size(); ++o) {
    const int n = static_cast<int>(outputs_[o].terms.size());
    bool f = false;
    for (int t = 0; t < n; ++t) f = f || strength[out_offset_[o] + t] > 0.0;
    sc.fired[o] = f;
    any = any || f;
    if (!f)
      out[o] = outputs_[o].default_value;
    else
      out[o] = d == Defuzzifier::centroid ? centroid(static_cast<int>(o), sc) : centre_of_sets(static_cast<int>(o), sc);
  }
  return any;
}

double FuzzySystem::centre_of_sets(int o, const FuzzyScratch& sc) const {
  const FuzzyVariable& v = outputs_[o];
  const double* s = sc.strength.data() + out_offset_[o];
  double num = 0.0, den = 0.0;
  for (size_t t = 0; t < v.terms.size(); ++t) {
    num += s[t] * v.terms[t].centre();
    den += s[t];
  }
  return num / den;  // den > 0: only called when a rule fired
}

namespace {

// Points where the clipped term min(s, mu(y)) may bend: its parameters and
// the two points where mu crosses the clip level s.
int breakpoints(const FuzzyTerm& t, double s, double* out) {
  int k = 0;
  for (int i = 0; i < t.num_params(); ++i) out[k++] = t.p[i];
  switch (t.kind) {
    case TermKind::triangle:
      out[k++] = t.p[0] + s * (t.p[1] - t.p[0]);
      out[k++] = t.p[2] - s * (t.p[2] - t.p[1]);
      break;
    case TermKind::trapezoid:
      out[k++] = t.p[0] + s * (t.p[1] - t.p[0]);
      out[k++] = t.p[3] - s * (t.p[3] - t.p[2]);
      break;
    case TermKind::left_shoulder: out[k++] = t.p[1] - s * (t.p[1] - t.p[0]); break;
    case TermKind::right_shoulder: out[k++] = t.p[0] + s * (t.p[1] - t.p[0]); break;
    default: break;  // only piecewise-linear terms reach the exact centroid
  }
  return k;
}

}  // namespace

// Exact centroid of mu(y) = max_t min(s_t, mu_t(y)) on [lo, hi].
// Between consecutive breakpoints every clipped term is linear (possibly
// with jumps AT the breakpoints, for vertical sides), so each term is
// represented on a piece [a, b] by its one-sided end values, recovered
// from two interior samples. Pairwise crossings then split the piece into
// sub-pieces on which the envelope is one linear function, integrated in
// closed form.
double FuzzySystem::centroid(int o, FuzzyScratch& sc) const {
  const FuzzyVariable& v = outputs_[o];
  const double* s = sc.strength.data() + out_offset_[o];
  int* active = sc.active.data();
  const double lo = v.lo, hi = v.hi;
  int na = 0;
  for (size_t t = 0; t < v.terms.size(); ++t)
    if (s[t] > 0.0) active[na++] = static_cast<int>(t);
  double* pts = sc.pts.data();
  int np = 0;
  pts[np++] = lo;
  pts[np++] = hi;
  double tmp[6];
  for (int k = 0; k < na; ++k) {
    const int t = active[k];
    const int nb = breakpoints(v.terms[t], std::min(s[t], 1.0), tmp);
    for (int i = 0; i < nb; ++i)
      if (tmp[i] > lo && tmp[i] < hi) pts[np++] = tmp[i];
  }
  std::sort(pts, pts + np);
  np = static_cast<int>(std::unique(pts, pts + np) - pts);

  double area = 0.0, moment = 0.0;
  double* ga = sc.seg_a.data();
  double* gb = sc.seg_b.data();
  double* sub = sc.sub.data();
  int* rel = active + na;  // second half of the buffer: terms relevant on a piece
  for (int k = 0; k + 1 < np; ++k) {
    const double a = pts[k], b = pts[k + 1], w = b - a;
    if (!(w > 0.0)) continue;
    // Only terms whose support meets the piece can be non-zero on it; the
    // others are 0 there and never raise the (non-negative) envelope.
    int nr = 0;
    for (int j = 0; j < na; ++j) {
      const FuzzyTerm& term = v.terms[active[j]];
      const double slo = term.kind == TermKind::left_shoulder ? -HUGE_VAL : term.p[0];
      const double shi = term.kind == TermKind::right_shoulder ? HUGE_VAL : term.p[term.num_params() - 1];
      if (slo < b && shi > a) rel[nr++] = active[j];
    }
    if (nr == 0) continue;
    const double p1 = a + w / 3.0, p2 = a + 2.0 * w / 3.0;
    for (int j = 0; j < nr; ++j) {
      const int t = rel[j];
      const double g1 = std::min(s[t], pl_membership(v.terms[t], p1));  // exact only for these kinds
      const double g2 = std::min(s[t], pl_membership(v.terms[t], p2));
      ga[j] = 2.0 * g1 - g2;  // linear extrapolation to the piece's ends
      gb[j] = 2.0 * g2 - g1;
    }
    int ns = 0;
    sub[ns++] = a;
    for (int i = 0; i < nr; ++i)
      for (int j = i + 1; j < nr; ++j) {
        const double da = ga[i] - ga[j], db = gb[i] - gb[j];
        if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0)) {
          const double x = a + w * (da / (da - db));
          if (x > a && x < b) sub[ns++] = x;
        }
      }
    sub[ns++] = b;
    if (ns > 3) std::sort(sub + 1, sub + ns - 1);
    for (int q = 0; q + 1 < ns; ++q) {
      const double u = sub[q], x1 = sub[q + 1], h = x1 - u;
      if (!(h > 0.0)) continue;
      double fu = 0.0, fv = 0.0;
      const double tu = (u - a) / w, tv = (x1 - a) / w;
      for (int j = 0; j < nr; ++j) {
        fu = std::max(fu, ga[j] + (gb[j] - ga[j]) * tu);
        fv = std::max(fv, ga[j] + (gb[j] - ga[j]) * tv);
      }
      area += 0.5 * h * (fu + fv);
      moment += h / 6.0 * (u * (2.0 * fu + fv) + x1 * (fu + 2.0 * fv));
    }
  }
  if (!(area > 0.0)) return centre_of_sets(o, sc);
  return moment / area;
}

// ---- fuzzylite semantics (see fuzzy.hpp) ---------------------------------------------

namespace fuzzy_detail {

double norm(FuzzyNorm n, double a, double b) {
  using N = FuzzyNorm;
  switch (n) {
    case N::none:
    case N::minimum: return std::min(a, b);
    case N::algebraic_product: return a * b;
    case N::bounded_difference: return std::max(0.0, a + b - 1.0);
    case N::drastic_product: return std::max(a, b) == 1.0 ? std::min(a, b) : 0.0;
    case N::einstein_product: return a * b / (2.0 - (a + b - a * b));
    case N::hamacher_product: return a + b != 0.0 ? a * b / (a + b - a * b) : 0.0;
    case N::nilpotent_minimum: return a + b > 1.0 ? std::min(a, b) : 0.0;
    case N::maximum: return std::max(a, b);
    case N::algebraic_sum: return a + b - a * b;
    case N::bounded_sum: return std::min(1.0, a + b);
    case N::drastic_sum: return std::min(a, b) == 0.0 ? std::max(a, b) : 1.0;
    case N::einstein_sum: return (a + b) / (1.0 + a * b);
    case N::hamacher_sum: return a * b != 1.0 ? (a + b - 2.0 * a * b) / (1.0 - a * b) : 1.0;
    case N::nilpotent_maximum: return a + b < 1.0 ? std::max(a, b) : 1.0;
    case N::normalized_sum: return (a + b) / std::max(1.0, a + b);
    case N::unbounded_sum: return a + b;
  }
  return 0.0;
}

double hedge(FuzzyHedge h, double x) {
  switch (h) {
    case FuzzyHedge::not_: return 1.0 - x;
    case FuzzyHedge::very: return x * x;
    case FuzzyHedge::somewhat: return std::sqrt(x);
    case FuzzyHedge::extremely: return x <= 0.5 ? 2.0 * x * x : 1.0 - 2.0 * (1.0 - x) * (1.0 - x);
    case FuzzyHedge::seldom: return x <= 0.5 ? std::sqrt(0.5 * x) : 1.0 - std::sqrt(0.5 * (1.0 - x));
    case FuzzyHedge::any: return 1.0;
  }
  return x;
}

}  // namespace fuzzy_detail

// mu(y) of output o's set: S_k I(degree_k, mu_k(y)).
double FuzzySystem::aggregated(int o, double y, const FuzzyScratch& sc) const {
  const FuzzyVariable& v = outputs_[o];
  const int base = act_offset_[o], n = sc.act_count[o];
  const FuzzyNorm agg = v.aggregation == FuzzyNorm::none ? FuzzyNorm::maximum : v.aggregation;
  double mu = 0.0;
  for (int k = 0; k < n; ++k) {
    const double m = v.terms[sc.act_term[base + k]].membership(y);
    mu = norm(agg, mu, norm(static_cast<FuzzyNorm>(sc.act_impl[base + k]), sc.act_degree[base + k], m));
  }
  return mu;
}

// The integral defuzzifiers on the midpoints of `resolution` equal cells
// (fuzzylite's rectangle rule); NaN when the set is empty.
double FuzzySystem::sampled(int o, Defuzzifier d, const FuzzyScratch& sc) const {
  const FuzzyVariable& v = outputs_[o];
  const int n = v.resolution > 0 ? v.resolution : 1000;
  const double dx = (v.hi - v.lo) / n;
  const double nan = std::nan("");
  double sum = 0.0, moment = 0.0, ymax = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = v.lo + (i + 0.5) * dx, y = aggregated(o, x, sc);
    sum += y;
    moment += x * y;
    ymax = std::max(ymax, y);
  }
  if (!(sum > 0.0)) return nan;
  if (d == Defuzzifier::centroid) return moment / sum;
  double cum = 0.0, best = HUGE_VAL, acc = 0.0, lo = HUGE_VAL, hi = -HUGE_VAL;
  int count = 0;
  for (int i = 0; i < n; ++i) {
    const double x = v.lo + (i + 0.5) * dx, y = aggregated(o, x, sc);
    if (d == Defuzzifier::bisector) {
      cum += y;
      const double gap = std::fabs(cum / sum - 0.5);
      if (gap < best) {
        best = gap;
        acc = x;
        count = 1;
      } else if (gap == best) {
        acc += x;
        ++count;
      }
    } else if (y == ymax) {
      acc += x;
      ++count;
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  }
  if (d == Defuzzifier::smallest_of_maximum) return lo;
  if (d == Defuzzifier::largest_of_maximum) return hi;
  return acc / count;  // bisector, mean_of_maximum
}

bool FuzzySystem::evaluate_general(const double* in, double* out, const Defuzzifier* dz, FuzzyScratch& sc) const {
  for (size_t i = 0; i < inputs_.size(); ++i) {
    const FuzzyVariable& v = inputs_[i];
    const double x = v.lock_range ? std::min(std::max(in[i], v.lo), v.hi) : in[i];
    double* deg = sc.degree.data() + term_offset_[i];
    for (size_t t = 0; t < v.terms.size(); ++t) deg[t] = v.terms[t].membership(x);
  }
  std::fill(sc.act_count.begin(), sc.act_count.end(), 0);
  const double* degree = sc.degree.data();
  double* st = sc.stack.data();
  using Op = FuzzyRule::Op;
  // A rule's activation degree (weight times its antecedent).
  auto activate = [&](size_t r) {
    const FuzzyRule& rule = rules_[r];
    const FuzzyRuleBlock& b = blocks_[rule.block];
    int top = -1;
    for (const auto& ins : rule.program) {
      switch (ins.op) {
        case Op::degree: st[++top] = degree[term_offset_[ins.input] + ins.term]; break;
        case Op::any: st[++top] = 1.0; break;
        case Op::out_degree: {
          // The term's activation so far, grouped with the output's aggregation.
          const FuzzyVariable& ov = outputs_[ins.input];
          const FuzzyNorm agg = ov.aggregation == FuzzyNorm::none ? FuzzyNorm::unbounded_sum : ov.aggregation;
          const int base = act_offset_[ins.input];
          double w = 0.0;
          for (int k = 0; k < sc.act_count[ins.input]; ++k)
            if (sc.act_term[base + k] == ins.term) w = norm(agg, w, sc.act_degree[base + k]);
          st[++top] = w;
          break;
        }
        case Op::hedge: st[top] = hedge(static_cast<FuzzyHedge>(ins.input), st[top]); break;
        case Op::not_: st[top] = 1.0 - st[top]; break;
        case Op::and_: st[top - 1] = norm(b.conjunction, st[top - 1], st[top]); --top; break;
        case Op::or_: st[top - 1] = norm(b.disjunction, st[top - 1], st[top]); --top; break;
      }
    }
    sc.activation[r] = rule.weight * st[0];
    return sc.activation[r];
  };
  // Adds the rule's consequents, with degree a, to their outputs.
  auto trigger = [&](size_t r, double a) {
    const FuzzyRule& rule = rules_[r];
    const FuzzyRuleBlock& b = blocks_[rule.block];
    for (size_t c = 0; c < rule.consequents.size(); ++c) {
      const auto [o, t] = rule.consequents[c];
      double dg = a;
      if (c < rule.consequent_hedges.size()) {
        const auto& hs = rule.consequent_hedges[c];
        for (auto h = hs.rbegin(); h != hs.rend(); ++h) dg = hedge(*h, dg);
      }
      const int k = act_offset_[o] + sc.act_count[o]++;
      sc.act_term[k] = t;
      sc.act_degree[k] = dg;
      sc.act_impl[k] = static_cast<int>(b.implication);
    }
  };
  // Blocks in order; a block's rules are contiguous.
  for (size_t r0 = 0; r0 < rules_.size();) {
    size_t r1 = r0;
    while (r1 < rules_.size() && rules_[r1].block == rules_[r0].block) ++r1;
    const FuzzyRuleBlock& b = blocks_[rules_[r0].block];
    using A = FuzzyActivation;
    switch (b.activation) {
      case A::general:
        for (size_t r = r0; r < r1; ++r) trigger(r, activate(r));
        break;
      case A::first:
      case A::last: {
        int n = 0;
        for (size_t i = 0; i < r1 - r0; ++i) {
          const size_t r = b.activation == A::first ? r0 + i : r1 - 1 - i;
          const double a = activate(r);
          if (n < b.count && a > 0.0 && a >= b.threshold) {
            trigger(r, a);
            ++n;
          }
        }
        break;
      }
      case A::highest:
      case A::lowest: {
        for (size_t r = r0; r < r1; ++r) {
          activate(r);
          sc.chosen[r] = 0;
        }
        for (int n = 0; n < b.count; ++n) {
          size_t best = r1;
          for (size_t r = r0; r < r1; ++r) {
            const double a = sc.activation[r];
            if (sc.chosen[r] || !(a > 0.0)) continue;
            if (best == r1 || (b.activation == A::highest ? a > sc.activation[best] : a < sc.activation[best])) best = r;
          }
          if (best == r1) break;
          sc.chosen[best] = 1;
          trigger(best, sc.activation[best]);
        }
        break;
      }
      case A::proportional: {
        double sum = 0.0;
        for (size_t r = r0; r < r1; ++r) {
          const double a = activate(r);
          if (a > 0.0) sum += a;
        }
        for (size_t r = r0; r < r1; ++r)
          if (sc.activation[r] > 0.0) {
            sc.activation[r] /= sum;
            trigger(r, sc.activation[r]);
          }
        break;
      }
      case A::threshold:
        for (size_t r = r0; r < r1; ++r) {
          const double a = activate(r), t = b.threshold;
          const bool ok = b.comparison == 0 ? a < t : b.comparison == 1 ? a <= t : b.comparison == 2 ? a == t
                        : b.comparison == 3 ? a != t : b.comparison == 4 ? a >= t : a > t;
          if (ok) trigger(r, a);
        }
        break;
    }
    r0 = r1;
  }
  bool any = false;
  for (size_t o = 0; o < outputs_.size(); ++o) {
    const FuzzyVariable& v = outputs_[o];
    Defuzzifier d = dz ? *dz : v.defuzzifier;
    // A Constant is no fuzzy set: an output with one is always weighted.
    if ((exact_[o] & 2) && d != Defuzzifier::weighted_sum) d = Defuzzifier::centre_of_sets;
    const int base = act_offset_[o], n = sc.act_count[o];
    bool f = false;
    for (int k = 0; k < n; ++k) f = f || sc.act_degree[base + k] > 0.0;
    sc.fired[o] = f;
    any = any || f;
    // Per-term strengths: the activations grouped with the aggregation
    // (unbounded sum when none), as fuzzylite's weighted defuzzifiers do.
    double* strength = sc.strength.data() + out_offset_[o];
    std::fill(strength, strength + v.terms.size(), 0.0);
    const FuzzyNorm grp = v.aggregation == FuzzyNorm::none ? FuzzyNorm::unbounded_sum : v.aggregation;
    for (int k = 0; k < n; ++k) {
      double& s = strength[sc.act_term[base + k]];
      s = norm(grp, s, sc.act_degree[base + k]);
    }
    double value = std::nan("");
    if (f) {
      if (d == Defuzzifier::centre_of_sets || d == Defuzzifier::weighted_sum) {
        double num = 0.0, den = 0.0;
        for (size_t t = 0; t < v.terms.size(); ++t) {
          if (strength[t] == 0.0) continue;
          num += strength[t] * v.terms[t].centre();
          den += strength[t];
        }
        value = d == Defuzzifier::weighted_sum ? num : num / den;
      } else if (d == Defuzzifier::centroid && (exact_[o] & 1)) {
        value = centroid(static_cast<int>(o), sc);
      } else {
        value = sampled(static_cast<int>(o), d, sc);
      }
    }
    if (!std::isfinite(value) && v.lock_previous && std::isfinite(sc.previous[o])) value = sc.previous[o];
    if (!std::isfinite(value) && !std::isnan(v.default_value)) value = v.default_value;
    if (v.lock_range && !std::isnan(value)) value = std::min(std::max(value, v.lo), v.hi);
    sc.previous[o] = value;
    out[o] = value;
  }
  return any;
}

VecX FuzzySystem::evaluate(const Eigen::Ref<const VecX>& inputs, Defuzzifier d) {
  require_size(inputs, num_inputs(), "inputs");
  VecX in = inputs;  // contiguous copy (a Ref may be strided)
  VecX out(num_outputs());
  evaluate(in.data(), out.data(), d);
  return out;
}

void FuzzySystem::evaluate_batch(const double* X, Eigen::Index m, Eigen::Index xr, Eigen::Index xc, double* Y,
                                 Eigen::Index yr, Eigen::Index yc, Defuzzifier d) {
  evaluate_batch(X, m, xr, xc, Y, yr, yc, d, last_);
}

void FuzzySystem::evaluate_batch(const double* X, Eigen::Index m, Eigen::Index xr, Eigen::Index xc, double* Y,
                                 Eigen::Index yr, Eigen::Index yc, Defuzzifier d, FuzzyScratch& scratch) const {
  const int ni = num_inputs(), no = num_outputs();
  // Gather each row into a small fixed buffer when it is strided.
  constexpr int kMax = 64;
  double in[kMax], out[kMax];
  if (ni > kMax || no > kMax) invalid("X", "batch evaluation supports at most 64 inputs and outputs");
  // Validate the whole batch first so no partial result is written.
  for (Eigen::Index i = 0; i < m; ++i)
    for (int j = 0; j < ni; ++j)
      if (!std::isfinite(X[i * xr + j * xc]))
        invalid(inputs_[j].name, "must be finite (row " + fmt(i) + " is " + fmt(X[i * xr + j * xc]) + ")");
  for (Eigen::Index i = 0; i < m; ++i) {
    for (int j = 0; j < ni; ++j) in[j] = X[i * xr + j * xc];
    evaluate(in, out, d, scratch);
    for (int j = 0; j < no; ++j) Y[i * yr + j * yc] = out[j];
  }
}

MatX FuzzySystem::evaluate_batch(const Eigen::Ref<const MatX>& X, Defuzzifier d) {
  require_shape(X, -1, num_inputs(), "X");
  MatX Y(X.rows(), num_outputs());
  evaluate_batch(X.data(), X.rows(), 1, X.outerStride(), Y.data(), 1, Y.rows(), d);
  return Y;
}

// ---- the docs/models/p000.md correction unit ----------------------------------------------------

const std::string& fuzzy_correction_rules() {
  static const std::string text =
      "if side is left and apf is small then correction is SN\n"
      "if side is left and apf is med then correction is MN\n"
      "if side is left and apf is medbig then correction is MBN\n"
      "if side is left and apf is big then correction is BN\n"
      "if side is right and apf is small then correction is SP\n"
      "if side is right and apf is med then correction is MP\n"
      "if side is right and apf is medbig then correction is MBP\n"
      "if side is right and apf is big then correction is BP\n"
      "if apf is zero then correction is Z\n"
      "if error is zero then correction is Z\n";
  return text;
}

FuzzySystem correction_unit() {
  using K = TermKind;
  FuzzySystem f("correction_unit");
  f.add_input("side", -1.0, 1.0);
  f.add_term("side", "left", K::left_shoulder, {-1.0, 0.0});
  f.add_term("side", "right", K::right_shoulder, {0.0, 1.0});
  f.add_input("apf", 0.0, 1.0);
  f.add_term("apf", "zero", K::left_shoulder, {0.0, 0.05});
  f.add_term("apf", "small", K::triangle, {0.0, 0.2, 0.4});
  f.add_term("apf", "med", K::triangle, {0.2, 0.45, 0.7});
  f.add_term("apf", "medbig", K::triangle, {0.45, 0.7, 0.9});
  f.add_term("apf", "big", K::right_shoulder, {0.7, 1.0});
  f.add_input("error", 0.0, 1.0);
  f.add_term("error", "zero", K::left_shoulder, {0.0, 0.02});
  f.add_term("error", "nonzero", K::right_shoulder, {0.0, 0.02});
  f.add_output("correction", -1.0, 1.0, 0.0);
  f.add_term("correction", "BN", K::left_shoulder, {-1.0, -0.75});
  const char* names[] = {"MBN", "MN", "SN", "Z", "SP", "MP", "MBP"};
  for (int k = 0; k < 7; ++k) {
    const double c = -0.75 + 0.25 * k;
    f.add_term("correction", names[k], K::triangle, {c - 0.25, c, c + 0.25});
  }
  f.add_term("correction", "BP", K::right_shoulder, {0.75, 1.0});
  f.add_rules(fuzzy_correction_rules());
  return f;
}

}  // namespace motionlab
