// A small generic Mamdani fuzzy inference engine (docs/models/p000.md, section 4):
// input/output variables with universes, triangle / trapezoid / shoulder
// terms, rules parsed from text, min/max inference, clip implication, max
// aggregation, and two defuzzifiers (centre of sets, exact centroid).
// Import and export in fuzzylite's FLL text format (see to_fll / from_fll).
//
// Terms (x is the crisp value, all kinds piecewise linear):
//   triangle(l, c, r)        max(min((x-l)/(c-l), (r-x)/(r-c)), 0)  (docs/models/p000.md);
//                            l == c gives a vertical left side (1 from c on),
//                            c == r a vertical right side.
//   trapezoid(a, b, c, d)    0 up to a, rising to 1 at b, 1 up to c, 0 at d.
//   left_shoulder(p, z)      1 for x <= p, falling linearly to 0 at z (p < z).
//   right_shoulder(z, p)     0 for x <= z, rising linearly to 1 at p (z < p),
//                            1 beyond.
//   A shoulder needs p != z (use a trapezoid for a step).
//   Shoulders also accept the three-number form of docs/models/p000.md (l, c, r):
//   left_shoulder(l, c, r) = left_shoulder(c, r), right_shoulder(l, c, r) =
//   right_shoulder(l, c); they are stored with two numbers.
//   The centre of a term (used by the centre-of-sets defuzzifier) is c for a
//   triangle, (b + c) / 2 for a trapezoid and the peak p for a shoulder.
//
// Rules, one per line ('#' starts a comment, blank lines are skipped, an
// optional leading "rule:" is accepted):
//   if <antecedent> then <var> is <term> [and <var> is <term> ...] [with <weight>]
//   antecedent: propositions "<input> is <term>" or "<input> is not <term>",
//   joined with "and" / "or" ("and" binds tighter), "not" before a
//   proposition or a parenthesised group, parentheses.
//   AND = min, OR = max, NOT = 1 - x; a rule's activation is weight times the
//   antecedent's degree (weight in [0, 1], default 1).
//
// Inference: each output term's strength is the largest activation of the
// rules that name it (max aggregation); the aggregated output set is
//   mu(y) = max_t min(strength_t, mu_t(y))   on the output's universe.
// Defuzzifiers:
//   centre_of_sets   sum_t strength_t * centre_t / sum_t strength_t (the paper's).
//   centroid         integral(y mu) / integral(mu) over the universe, computed
//                    exactly: mu is piecewise linear, so it is split at every
//                    term breakpoint, every clip point and every crossing of
//                    two clipped terms, and each linear piece is integrated in
//                    closed form (no sampling).
//   When no rule fires (all strengths 0) the output is the variable's
//   default_value (0 unless set) and fired() is false. If rules fire but the
//   aggregated set has zero area (only zero-width terms active, or all of
//   them outside the universe), centroid falls back to the centre of sets.
//
// Inputs outside a universe are clamped to it (fuzzylite's "lock-range";
// an input read from FLL with lock-range false is not clamped);
// NaN or inf inputs are an error naming the variable.
//
// fuzzylite semantics (systems read from FLL that use more than the above,
// see fast_path()): a rule's activation is weight times its antecedent,
// with its block's conjunction / disjunction and hedges; a proposition on
// an output variable ("if Power is LOW", chained engines) takes that term's
// activation so far (aggregated). Every consequent adds (term, degree) to
// its output; the output set is mu(y) = S_k I(degree_k, mu_term_k(y)) with
// the block's implication I and the output's aggregation S. Centroid is
// exact when every term of the output is piecewise linear, I = Minimum and
// S = Maximum; otherwise it and Bisector, Mean/Smallest/LargestOfMaximum
// sample mu at the midpoints of `resolution` equal cells (fuzzylite's
// rule). Weighted defuzzifiers group the activations per term with S (sum
// when S is none) and use a constant's value or a shape's centre (an
// output with a Constant term is always weighted, whatever evaluate's d). When
// nothing fired (or the set is empty) the result is NaN, then replaced by
// the previous value (lock-previous), then by the default unless it is
// NaN; lock-range then clamps it to the output's range.
//
// Evaluation allocates nothing: its working memory (term degrees, rule
// activations, centroid buffers) lives in a FuzzyScratch sized once for the
// system. The two-argument evaluate() uses the system's own scratch, which
// is what activations(), degree(), strength() and fired() then report; it is
// therefore not const and not for concurrent use. The const overloads that
// take a FuzzyScratch are: several threads may evaluate one FuzzySystem at
// once, each with its own scratch (a scratch is resized on first use with a
// system, then reused without allocating).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "motionlab/common.hpp"

namespace motionlab {

// The first four kinds are the engine's own (piecewise linear, exact
// centroid, fast path). The others are read from fuzzylite's FLL (see
// "fuzzylite semantics" below); their parameters are fuzzylite's, in its order:
//   rectangle(s, e) discrete(x1 y1 x2 y2 ...) gaussian(mean, sd)
//   gaussian_product(m1, sd1, m2, sd2) bell(centre, width, slope)
//   sigmoid(inflection, slope) sigmoid_difference(left, rising, falling, right)
//   sigmoid_product(left, rising, falling, right) zshape(s, e) sshape(s, e)
//   pishape(bl, tl, tr, br) cosine(centre, width) spike(centre, width)
//   concave(inflection, end) binary(start, direction) constant(value)
//   semi_ellipse(start, end) arc(start, end) (a quarter circle from 0 at
//   start to 1 at end, 1 beyond). A constant is not a fuzzy set: only for
//   weighted defuzzifiers.
enum class TermKind {
  triangle, trapezoid, left_shoulder, right_shoulder, rectangle, discrete, gaussian, gaussian_product,
  bell, sigmoid, sigmoid_difference, sigmoid_product, zshape, sshape, pishape, cosine, spike, concave,
  binary, constant, semi_ellipse, arc
};
// centre_of_sets is fuzzylite's WeightedAverage over term centres; the
// integral ones after centroid sample the output set (fuzzylite's midpoint
// rule, at the output's resolution); weighted_sum is fuzzylite's WeightedSum.
enum class Defuzzifier {
  centre_of_sets, centroid, bisector, mean_of_maximum, smallest_of_maximum, largest_of_maximum, weighted_sum
};
// fuzzylite's t-norms (conjunction, implication) and s-norms (disjunction,
// aggregation); none: not set (an operator that is then needed is refused).
enum class FuzzyNorm {
  none, minimum, algebraic_product, bounded_difference, drastic_product, einstein_product, hamacher_product,
  nilpotent_minimum, maximum, algebraic_sum, bounded_sum, drastic_sum, einstein_sum, hamacher_sum,
  nilpotent_maximum, normalized_sum, unbounded_sum
};
// Hedges of fuzzylite ("x is very small"), applied nearest-the-term first.
enum class FuzzyHedge { not_, very, somewhat, extremely, seldom, any };

const char* to_string(TermKind k);
const char* to_string(Defuzzifier d);
// Parses "triangle" | "trapezoid" | "left_shoulder" | "right_shoulder";
// errors name `arg`.
TermKind term_kind_from_string(const std::string& s, const std::string& arg = "kind");
// Parses "centre_of_sets" | "centroid"; errors name `arg`.
Defuzzifier defuzzifier_from_string(const std::string& s, const std::string& arg = "defuzzifier");

struct FuzzyTerm {
  std::string name;
  TermKind kind = TermKind::triangle;
  double p[4] = {0, 0, 0, 0};  // triangle l c r; trapezoid a b c d; shoulders two numbers
  double height = 1.0;         // fuzzylite's optional last parameter: membership is scaled by it
  std::vector<double> xy;      // discrete: x1 y1 x2 y2 ... (x non-decreasing)
  int num_params() const;      // discrete: -1 (any even count)
  bool piecewise_linear() const { return kind <= TermKind::right_shoulder && height == 1.0; }
  double membership(double x) const;
  double centre() const;
};

struct FuzzyVariable {
  std::string name;
  double lo = 0.0, hi = 1.0;
  double default_value = 0.0;  // outputs only: value when no rule fires (may be NaN, as in fuzzylite)
  bool lock_range = true;      // inputs: clamp to [lo, hi]; outputs: clamp the result (FLL default false)
  bool lock_previous = false;  // outputs: when no rule fires, keep the last evaluation's value
  Defuzzifier defuzzifier = Defuzzifier::centre_of_sets;  // outputs (set_defuzzifier sets all)
  int resolution = 0;          // outputs, sampled defuzzifiers: samples (0: fuzzylite's 1000)
  FuzzyNorm aggregation = FuzzyNorm::maximum;  // outputs
  std::vector<FuzzyTerm> terms;
  int term_index(const std::string& term) const;  // -1 when absent
};

// One parsed rule. The antecedent is a postfix program over the input term
// degrees (evaluated with a fixed-size stack).
struct FuzzyRule {
  enum class Op { degree, not_, and_, or_, hedge, any, out_degree };
  struct Instr {
    Op op;
    int input, term;  // Op::degree: "input is term"; out_degree: (output, term); hedge: (FuzzyHedge, -)
  };
  std::string text;  // the line as given (trimmed)
  std::vector<Instr> program;
  std::vector<std::pair<int, int>> consequents;  // (output index, term index)
  std::vector<std::vector<FuzzyHedge>> consequent_hedges;  // per consequent, as written (usually empty)
  double weight = 1.0;
  int block = 0;  // index of its rule block (operators)
};

// A rule block's operators (FLL "RuleBlock:"); rules added by add_rules go
// to the last block.
// Activation (fuzzylite's): general triggers every rule in order; first /
// last the first / last `count` rules (in order / reverse) with degree > 0
// and >= threshold; highest / lowest the `count` rules of largest /
// smallest positive degree; proportional every positive rule with its
// degree divided by their sum; threshold every rule whose degree compares
// true with `threshold` (comparison: 0 <, 1 <=, 2 ==, 3 !=, 4 >=, 5 >).
enum class FuzzyActivation { general, first, last, highest, lowest, proportional, threshold };
struct FuzzyRuleBlock {
  std::string name;
  FuzzyNorm conjunction = FuzzyNorm::minimum, disjunction = FuzzyNorm::maximum, implication = FuzzyNorm::minimum;
  FuzzyActivation activation = FuzzyActivation::general;
  int count = 1, comparison = 5;
  double threshold = 0.0;
  bool activation_params = false;  // parameters were written (kept for the FLL text)
};

class FuzzySystem;

// Working memory of one evaluation (see the note at the top). Fill it by
// passing it to FuzzySystem::evaluate; after the call its vectors hold that
// evaluation's state, laid out as the accessors of FuzzySystem describe
// (degree[term_offset(i) + t], strength[output_offset(o) + t]).
struct FuzzyScratch {
  std::vector<double> degree, activation, strength, stack;
  std::vector<char> fired;
  std::vector<double> pts, sub, seg_a, seg_b;  // centroid
  std::vector<int> active;
  // fuzzylite semantics: each output's activations (term, degree) in rule
  // order, their count, and each output's previous value (lock-previous).
  std::vector<int> act_term, act_count, act_impl;
  std::vector<double> act_degree, previous;
  std::vector<char> chosen;  // highest / lowest activation: rules already triggered

 private:
  friend class FuzzySystem;
  std::uint64_t layout = 0;  // the layout id of the system it was sized for (0: none)
};

class FuzzySystem {
 public:
  FuzzySystem() = default;
  // name: one line of text without '#' (it becomes the FLL "Engine:" line).
  explicit FuzzySystem(const std::string& name) { set_name(name); }

  // ---- building (each call re-sizes the evaluation buffers) ----
  // Names: letters, digits and '_', not starting with a digit, not a rule
  // keyword (if then is not and or with), unique among all variables.
  // Universe bounds and term parameters must lie in [-1e150, 1e150].
  void add_input(const std::string& name, double lo, double hi);
  void add_output(const std::string& name, double lo, double hi, double default_value = 0.0);
  // params: triangle 3, trapezoid 4, shoulders 2 (or 3, see above); must be
  // finite and non-decreasing. Term names are unique within a variable.
  void add_term(const std::string& variable, const std::string& name, TermKind kind,
                const std::vector<double>& params);
  // Parses and appends rules (one per line). Any error (unknown variable or
  // term, missing "then", bad token, ...) throws std::invalid_argument whose
  // message starts with "rules: line <k>:" and quotes the offending token;
  // nothing is appended then.
  void add_rules(const std::string& text);

  // ---- inspection ----
  const std::string& name() const { return name_; }
  void set_name(const std::string& n);
  int num_inputs() const { return static_cast<int>(inputs_.size()); }
  int num_outputs() const { return static_cast<int>(outputs_.size()); }
  int num_rules() const { return static_cast<int>(rules_.size()); }
  const std::vector<FuzzyVariable>& inputs() const { return inputs_; }
  const std::vector<FuzzyVariable>& outputs() const { return outputs_; }
  const std::vector<FuzzyRule>& rules() const { return rules_; }
  int input_index(const std::string& name) const;   // -1 when absent
  int output_index(const std::string& name) const;  // -1 when absent
  // Looks a variable (input or output) up by name; errors name `variable`.
  const FuzzyVariable& variable(const std::string& name) const;
  // Membership of term `term` of variable `variable` at x (no clamping).
  double membership(const std::string& variable, const std::string& term, double x) const;

  // Defuzzifier written to / read from FLL (evaluate's argument wins); it
  // is every output's (an FLL file may give outputs different ones: then
  // this is the first output's and evaluate() uses each output's own).
  Defuzzifier defuzzifier() const { return defuzzifier_; }
  void set_defuzzifier(Defuzzifier d);
  const std::vector<FuzzyRuleBlock>& rule_blocks() const { return blocks_; }
  // True when the system uses only the engine's own features (min/max,
  // clip, max aggregation, the four piecewise-linear kinds, no hedges but
  // "not", one defuzzifier, centroid or centre of sets): evaluation then
  // takes the fast path. Otherwise fuzzylite's semantics (below) apply.
  bool fast_path() const { return fast_; }

  // ---- evaluation (allocation-free) ----
  // inputs: num_inputs() values in the order of add_input; outputs:
  // num_outputs() values written by the call. Returns true when at least
  // one rule fired (for every output see fired()).
  bool evaluate(const double* inputs, double* outputs, Defuzzifier d);
  bool evaluate(const double* inputs, double* outputs) { return evaluate(inputs, outputs, defuzzifier_); }
  // With fuzzylite semantics and outputs of different defuzzifiers, d is
  // used for every output only when it differs from defuzzifier(); the
  // system's own d means "each output's own".
  // Thread-safe forms: the same computation in a caller's scratch; the
  // system itself is only read.
  bool evaluate(const double* inputs, double* outputs, Defuzzifier d, FuzzyScratch& scratch) const;
  void evaluate_batch(const double* X, Eigen::Index m, Eigen::Index xr, Eigen::Index xc, double* Y,
                      Eigen::Index yr, Eigen::Index yc, Defuzzifier d, FuzzyScratch& scratch) const;
  // Convenience forms (these allocate the result).
  VecX evaluate(const Eigen::Ref<const VecX>& inputs, Defuzzifier d);
  // X: m x num_inputs rows -> m x num_outputs.
  MatX evaluate_batch(const Eigen::Ref<const MatX>& X, Defuzzifier d);
  // Raw batch: element (i, j) of X is X[i * xr + j * xc], of Y is Y[i * yr + j * yc].
  void evaluate_batch(const double* X, Eigen::Index m, Eigen::Index xr, Eigen::Index xc, double* Y,
                      Eigen::Index yr, Eigen::Index yc, Defuzzifier d);

  // State of the last evaluation:
  // activation of every rule (weight * antecedent degree), in rule order;
  const std::vector<double>& activations() const { return last_.activation; }
  // degree of term t of input i (after clamping the input to its universe);
  double degree(int input, int term) const { return last_.degree[term_offset_[input] + term]; }
  // strength of term t of output o (max of the activations naming it);
  double strength(int output, int term) const { return last_.strength[out_offset_[output] + term]; }
  // whether any rule with output o in its consequent had a positive activation.
  bool fired(int output) const { return last_.fired[output] != 0; }
  // Where input i's degrees and output o's strengths start in a scratch.
  int term_offset(int input) const { return term_offset_[input]; }
  int output_offset(int output) const { return out_offset_[output]; }

  // ---- FLL (fuzzylite) text ----
  // Export: Engine / InputVariable / OutputVariable / RuleBlock; triangles
  // -> Triangle, trapezoids -> Trapezoid, shoulders -> Ramp (a left shoulder
  // (p, z) is "Ramp z p", a right shoulder (z, p) is "Ramp z p"); numbers in
  // the shortest form that reads back to the same double; rules regenerated
  // in fuzzylite's grammar ("x is not t", De Morgan pushes a "not" in front
  // of a group down to the propositions; groups are parenthesised).
  // Centroid is written as "Centroid <resolution>" (1000 unless set; the
  // exact centroid ignores it, fuzzylite samples at it: they differ by the
  // sampling error, under 1e-5 for the correction unit). The centre of sets is written so that fuzzylite
  // computes the same numbers: "WeightedAverage" over Constant terms at the
  // term centres (fuzzylite groups a term's activations with the Maximum
  // aggregation, as we do), each followed by "# motionlab: <its shape>",
  // a comment fuzzylite skips and from_fll reads back, so the round trip
  // keeps the shapes. (fuzzylite's WeightedAverage over shapes evaluates
  // their membership at the activation degree instead: from_fll refuses it.)
  // fuzzylite 6 does not group a term's activations: where two rules name
  // one output term and both fire it sums their degrees, so it differs
  // from the centre of sets there (fuzzylite 8 / pyfuzzylite agree).
  std::string to_fll() const;
  // Import of FLL as fuzzylite writes it (see "fuzzylite semantics" above).
  // Not read: Linear and Function terms, the Tsukamoto weighted type,
  // disabled variables or blocks. Every error (unknown section or key,
  // unsupported term, operator or defuzzifier, bad number, bad rule, ...)
  // starts with "fll: line <k>:" and names it (a bad rule continues
  // "rules: ...").
  static FuzzySystem from_fll(const std::string& text);

 private:
  void resize_buffers();
  FuzzyVariable& mutable_variable(const std::string& name, const std::string& arg);
  void check_new_name(const std::string& name, const std::string& arg) const;
  FuzzyRule parse_rule(const std::string& line) const;  // throws RuleError
  void prepare(FuzzyScratch& s) const;  // sizes s for this system
  double centroid(int output, FuzzyScratch& s) const;
  double centre_of_sets(int output, const FuzzyScratch& s) const;

  bool evaluate_general(const double* in, double* out, const Defuzzifier* d, FuzzyScratch& s) const;
  double sampled(int output, Defuzzifier d, const FuzzyScratch& s) const;
  double aggregated(int output, double y, const FuzzyScratch& s) const;

  std::string name_ = "fuzzy";
  Defuzzifier defuzzifier_ = Defuzzifier::centre_of_sets;
  std::vector<FuzzyRuleBlock> blocks_ = {FuzzyRuleBlock()};
  bool fast_ = true;
  std::vector<int> act_offset_;  // per output: where its activations start in a scratch
  std::vector<char> exact_;  // per output: centroid may use the exact (piecewise-linear) integral
  std::vector<FuzzyVariable> inputs_, outputs_;
  std::vector<FuzzyRule> rules_;
  // Evaluation layout and the system's own scratch (the last evaluation).
  std::vector<int> term_offset_, out_offset_;
  std::size_t max_stack_ = 1, max_terms_ = 0;
  std::uint64_t layout_ = 0;  // new value on every resize_buffers (process-unique)
  FuzzyScratch last_;
};

// The docs/models/p000.md correction unit (one per joint in the fuzzy-GA
// planner), built from the rules text of docs/models/p000.md:
//   inputs  side  [-1, 1]: left = left_shoulder(-1, 0), right = right_shoulder(0, 1)
//           apf   [0, 1]:  zero = left_shoulder(0, 0.05), small = triangle(0, 0.2, 0.4),
//                          med = triangle(0.2, 0.45, 0.7), medbig = triangle(0.45, 0.7, 0.9),
//                          big = right_shoulder(0.7, 1)
//           error [0, 1]:  zero = left_shoulder(0, 0.02), nonzero = right_shoulder(0, 0.02)
//   output  correction [-1, 1] in units of dq_max: BN = left_shoulder(-1, -0.75),
//           MBN MN SN Z SP MP MBP = triangles of half-width 0.25 centred at
//           -0.75 ... 0.75, BP = right_shoulder(0.75, 1); default 0.
//   rules   the ten rules of docs/models/p000.md (fuzzy_correction_rules()).
// Defuzzifier: centre_of_sets (the paper's).
FuzzySystem correction_unit();
// The rules text of the correction unit, one rule per line.
const std::string& fuzzy_correction_rules();

}  // namespace motionlab
