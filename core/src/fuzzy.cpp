// Mamdani fuzzy engine: terms, variables, evaluation and both defuzzifiers,
// and the spec 02 correction unit. Rule parsing is in fuzzy_rules.cpp, the
// FLL reader and writer in fuzzy_fll.cpp.
#include "motionlab/fuzzy.hpp"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>

#include "fuzzy_internal.hpp"

namespace motionlab {

const char* to_string(TermKind k) {
  switch (k) {
    case TermKind::triangle: return "triangle";
    case TermKind::trapezoid: return "trapezoid";
    case TermKind::left_shoulder: return "left_shoulder";
    case TermKind::right_shoulder: return "right_shoulder";
  }
  return "?";
}

const char* to_string(Defuzzifier d) {
  return d == Defuzzifier::centroid ? "centroid" : "centre_of_sets";
}

TermKind term_kind_from_string(const std::string& s, const std::string& arg) {
  if (s == "triangle") return TermKind::triangle;
  if (s == "trapezoid") return TermKind::trapezoid;
  if (s == "left_shoulder") return TermKind::left_shoulder;
  if (s == "right_shoulder") return TermKind::right_shoulder;
  invalid(arg, "must be 'triangle', 'trapezoid', 'left_shoulder' or 'right_shoulder' (got '" + s + "')");
}

Defuzzifier defuzzifier_from_string(const std::string& s, const std::string& arg) {
  if (s == "centre_of_sets") return Defuzzifier::centre_of_sets;
  if (s == "centroid") return Defuzzifier::centroid;
  invalid(arg, "must be 'centre_of_sets' or 'centroid' (got '" + s + "')");
}

// ---- terms -----------------------------------------------------------------

int FuzzyTerm::num_params() const {
  switch (kind) {
    case TermKind::triangle: return 3;
    case TermKind::trapezoid: return 4;
    default: return 2;
  }
}

double FuzzyTerm::membership(double x) const {
  // Branches are ordered so that a vertical side (two equal parameters) never
  // divides by zero: x strictly between two parameters implies they differ.
  switch (kind) {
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
  }
  return 0.0;
}

double FuzzyTerm::centre() const {
  switch (kind) {
    case TermKind::triangle: return p[1];
    case TermKind::trapezoid: return 0.5 * (p[1] + p[2]);
    case TermKind::left_shoulder: return p[0];
    case TermKind::right_shoulder: return p[1];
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
      depth += ins.op == FuzzyRule::Op::degree ? 1 : (ins.op == FuzzyRule::Op::not_ ? 0 : -1);
      max_stack_ = std::max(max_stack_, depth);
    }
  }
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

bool FuzzySystem::evaluate(const double* in, double* out, Defuzzifier d, FuzzyScratch& sc) const {
  if (sc.layout != layout_) prepare(sc);  // first use with this system (allocates once)
  // Validate every input before any work.
  for (size_t i = 0; i < inputs_.size(); ++i)
    if (!std::isfinite(in[i])) invalid(inputs_[i].name, "must be finite (got " + fmt(in[i]) + ")");
  for (size_t i = 0; i < inputs_.size(); ++i) {
    const FuzzyVariable& v = inputs_[i];
    const double x = std::min(std::max(in[i], v.lo), v.hi);
    double* deg = sc.degree.data() + term_offset_[i];
    for (size_t t = 0; t < v.terms.size(); ++t) deg[t] = v.terms[t].membership(x);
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
      const double g1 = std::min(s[t], v.terms[t].membership(p1));
      const double g2 = std::min(s[t], v.terms[t].membership(p2));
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

// ---- the spec 02 correction unit ----------------------------------------------------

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
