// FLL (fuzzylite) import and export of a FuzzySystem, for the subset of the
// format this engine supports (see fuzzy.hpp).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <sstream>

#include "fuzzy_internal.hpp"

namespace motionlab {

using namespace fuzzy_detail;

namespace {

// fuzzylite's names of the term kinds, in TermKind order (the shoulders are
// both "Ramp").
const char* const kFllKind[] = {"Triangle", "Trapezoid", "Ramp", "Ramp", "Rectangle", "Discrete", "Gaussian",
                                "GaussianProduct", "Bell", "Sigmoid", "SigmoidDifference", "SigmoidProduct",
                                "ZShape", "SShape", "PiShape", "Cosine", "Spike", "Concave", "Binary", "Constant",
                                "SemiEllipse", "Arc"};
const char* const kFllNorm[] = {"none", "Minimum", "AlgebraicProduct", "BoundedDifference", "DrasticProduct",
                                "EinsteinProduct", "HamacherProduct", "NilpotentMinimum", "Maximum",
                                "AlgebraicSum", "BoundedSum", "DrasticSum", "EinsteinSum", "HamacherSum",
                                "NilpotentMaximum", "NormalizedSum", "UnboundedSum"};
const char* const kFllDefuzz[] = {"WeightedAverage", "Centroid", "Bisector", "MeanOfMaximum",
                                  "SmallestOfMaximum", "LargestOfMaximum", "WeightedSum"};

const char* const kFllActivation[] = {"General", "First", "Last", "Highest", "Lowest", "Proportional", "Threshold"};
const char* const kComparison[] = {"<", "<=", "==", "!=", ">=", ">"};

std::string activation_text(const FuzzyRuleBlock& b) {
  std::string s = kFllActivation[static_cast<int>(b.activation)];
  if (!b.activation_params) return s;
  switch (b.activation) {
    case FuzzyActivation::first:
    case FuzzyActivation::last: return s + " " + std::to_string(b.count) + " " + number_text(b.threshold);
    case FuzzyActivation::highest:
    case FuzzyActivation::lowest: return s + " " + std::to_string(b.count);
    case FuzzyActivation::threshold: return s + " " + kComparison[b.comparison] + " " + number_text(b.threshold);
    default: return s;
  }
}

std::string number_or_nan(double x) { return std::isnan(x) ? "nan" : number_text(x); }

// "Kind p1 p2 ..." of a term in fuzzylite's form (a height other than 1 is
// its last number).
std::string term_shape(const FuzzyTerm& t) {
  std::string s = kFllKind[static_cast<int>(t.kind)];
  auto add = [&](double x) { s += " " + number_text(x); };
  switch (t.kind) {
    case TermKind::left_shoulder: add(t.p[1]); add(t.p[0]); break;  // a Ramp is 0 at its first number
    case TermKind::discrete: for (double x : t.xy) add(x); break;
    default: for (int i = 0; i < t.num_params(); ++i) add(t.p[i]);
  }
  if (t.height != 1.0) add(t.height);
  return s;
}

}  // namespace


std::string FuzzySystem::to_fll() const {
  std::ostringstream s;
  // Centre of sets is fuzzylite's WeightedAverage over Constant terms at the
  // centres (fuzzylite groups a term's activations with the aggregation,
  // Maximum here, as we do). The shape follows as a "# motionlab:" comment,
  // which fuzzylite skips and from_fll reads back, so nothing is lost.
  auto terms = [&](const FuzzyVariable& v, bool weighted) {
    for (const auto& t : v.terms) {
      s << "  term: " << t.name << ' ';
      if (weighted && t.kind != TermKind::constant)
        s << "Constant " << number_text(t.centre()) << "  # motionlab: " << term_shape(t);
      else
        s << term_shape(t);
      s << '\n';
    }
  };
  s << "Engine: " << name_ << '\n';
  for (const auto& v : inputs_) {
    s << "InputVariable: " << v.name << '\n'
      << "  enabled: true\n"
      << "  range: " << number_text(v.lo) << ' ' << number_text(v.hi) << '\n'
      << "  lock-range: " << (v.lock_range ? "true" : "false") << '\n';
    terms(v, false);
  }
  for (const auto& v : outputs_) {
    bool constant = false;  // an output with a Constant is always weighted (see fuzzy.hpp)
    for (const auto& t : v.terms) constant = constant || t.kind == TermKind::constant;
    const Defuzzifier dz = constant && v.defuzzifier != Defuzzifier::weighted_sum ? Defuzzifier::centre_of_sets : v.defuzzifier;
    const bool weighted = dz == Defuzzifier::centre_of_sets || dz == Defuzzifier::weighted_sum;
    s << "OutputVariable: " << v.name << '\n'
      << "  enabled: true\n"
      << "  range: " << number_text(v.lo) << ' ' << number_text(v.hi) << '\n'
      << "  lock-range: " << (v.lock_range ? "true" : "false") << '\n'
      << "  aggregation: " << kFllNorm[static_cast<int>(v.aggregation)] << '\n'
      << "  defuzzifier: " << kFllDefuzz[static_cast<int>(dz)]
      // The resolution is always written: fuzzylite 6 and 8 default to 100
      // and 1000 samples, so a stated one makes both sample alike.
      << (!weighted ? " " + fmt(v.resolution > 0 ? v.resolution : 1000) : std::string()) << '\n'
      << "  default: " << number_or_nan(v.default_value) << '\n'
      << "  lock-previous: " << (v.lock_previous ? "true" : "false") << '\n';
    terms(v, weighted);
  }
  for (size_t b = 0; b < blocks_.size(); ++b) {
    const FuzzyRuleBlock& k = blocks_[b];
    s << "RuleBlock: " << (k.name.empty() && blocks_.size() == 1 ? std::string("rules") : k.name) << '\n'
      << "  enabled: true\n"
      << "  conjunction: " << kFllNorm[static_cast<int>(k.conjunction)] << '\n'
      << "  disjunction: " << kFllNorm[static_cast<int>(k.disjunction)] << '\n'
      << "  implication: " << kFllNorm[static_cast<int>(k.implication)] << '\n'
      << "  activation: " << activation_text(k) << '\n';
    for (const auto& r : rules_)
      if (r.block == static_cast<int>(b)) s << "  rule: " << canonical_rule(*this, r) << '\n';
  }
  return s.str();
}

namespace {

std::vector<std::string> split_words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> w;
  std::string x;
  while (in >> x) w.push_back(x);
  return w;
}

}  // namespace

FuzzySystem FuzzySystem::from_fll(const std::string& text) {
  FuzzySystem f;
  enum Section { none, engine, input, output, ruleblock } sec = none;
  int line_no = 0;
  // The variable being read and whether its range was given.
  FuzzyVariable* var = nullptr;
  bool range_seen = true;
  int var_line = 0;
  bool block_seen = false;
  std::vector<int> defuzz_line;  // per output: the line of its defuzzifier (for late checks)
  std::vector<std::string> plain_shape;  // per output: a shape term without our annotation (first one)
  auto norm_of = [&](const std::string& v, bool t_norm, const std::string& key) {
    for (int i = 0; i < static_cast<int>(std::size(kFllNorm)); ++i)
      if (v == kFllNorm[i] && (i == 0 || (i < 8) == t_norm)) return static_cast<FuzzyNorm>(i);
    std::string all;
    for (int i = t_norm ? 1 : 8; i < (t_norm ? 8 : 17); ++i) all += std::string(all.empty() ? "" : ", ") + kFllNorm[i];
    invalid("fll", "line " + fmt(line_no) + ": " + key + " '" + v + "' is not supported (" + all + ", none)");
  };

  auto fail = [&](const std::string& what) -> void { invalid("fll", "line " + fmt(line_no) + ": " + what); };
  auto number = [&](const std::string& w, const std::string& what) {
    char* end = nullptr;
    const double v = std::strtod(w.c_str(), &end);
    if (w.empty() || *end != '\0' || !std::isfinite(v)) fail(what + " must be a finite number (got '" + w + "')");
    return v;
  };
  auto close_variable = [&]() {
    if (var != nullptr && !range_seen) {
      line_no = var_line;
      fail("variable '" + var->name + "' has no 'range:'");
    }
    var = nullptr;
    range_seen = true;
  };
  auto boolean = [&](const std::string& v, const std::string& key) {
    if (v != "true" && v != "false") fail(key + " must be 'true' or 'false' (got '" + v + "')");
    return v == "true";
  };

  size_t pos = 0;
  while (pos <= text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    ++line_no;
    const std::string raw = text.substr(pos, end - pos);
    const std::string line = strip_comment_and_trim(raw);
    const size_t hash = raw.find('#');
    const std::string comment = hash == std::string::npos ? "" : trim(raw.substr(hash + 1));
    pos = end + 1;
    if (line.empty()) continue;
    const size_t colon = line.find(':');
    if (colon == std::string::npos) fail("expected 'key: value', got '" + line + "'");
    const std::string key = trim(line.substr(0, colon));
    const std::string value = trim(line.substr(colon + 1));
    try {
      if (key == "Engine") {
        close_variable();
        sec = engine;
        if (!value.empty()) f.name_ = value;
      } else if (key == "description") {
        // free text, ignored
      } else if (key == "InputVariable" || key == "OutputVariable") {
        close_variable();
        const bool in = key == "InputVariable";
        sec = in ? input : output;
        // The range follows in its own line; start with a placeholder.
        if (in) {
          f.add_input(value, 0.0, 1.0);
        } else {
          f.add_output(value, 0.0, 1.0, 0.0);
          f.outputs_.back().defuzzifier = Defuzzifier::centroid;  // until a defuzzifier line says
          defuzz_line.push_back(0);
          plain_shape.emplace_back();
        }
        var = in ? &f.inputs_.back() : &f.outputs_.back();
        range_seen = false;
        var_line = line_no;
      } else if (key == "RuleBlock") {
        close_variable();
        sec = ruleblock;
        if (block_seen) f.blocks_.emplace_back();
        block_seen = true;
        f.blocks_.back() = FuzzyRuleBlock();
        f.blocks_.back().name = value;
      } else if (key == "enabled") {
        if (sec == none || sec == engine) fail("'enabled' outside a variable or rule block");
        if (!boolean(value, "enabled")) fail("disabled variables and rule blocks are not supported");
      } else if (sec == input || sec == output) {
        const std::vector<std::string> w = split_words(value);
        if (key == "range") {
          if (w.size() != 2) fail("range takes two numbers (got '" + value + "')");
          const double lo = number(w[0], "range"), hi = number(w[1], "range");
          if (!(lo < hi)) fail("range must have lo < hi (got '" + value + "')");
          if (!(std::fabs(lo) <= kMaxMagnitude && std::fabs(hi) <= kMaxMagnitude))
            fail("range must lie in [-1e150, 1e150] (got '" + value + "')");
          var->lo = lo;
          var->hi = hi;
          range_seen = true;
        } else if (key == "lock-range" || key == "lock-valueInRange") {
          var->lock_range = boolean(value, key);
        } else if (key == "term") {
          std::vector<std::string> tw = w;
          // Our centre-of-sets export: "Constant c  # motionlab: <shape>".
          const bool annotated = tw.size() >= 2 && tw[1] == "Constant" && comment.rfind("motionlab:", 0) == 0;
          double constant = 0.0;
          if (annotated) {
            if (tw.size() != 3) fail("Constant takes 1 number (got " + fmt(tw.size() - 2) + ")");
            constant = number(tw[2], "term parameter");
            tw.resize(1);
            for (const auto& x : split_words(comment.substr(10))) tw.push_back(x);
          }
          if (tw.size() < 2) fail("term takes a name, a kind and numbers (got '" + value + "')");
          const std::string& kind = tw[1];
          int k = -1;
          for (int i = 0; i < static_cast<int>(std::size(kFllKind)); ++i)
            if (kind == kFllKind[i]) {
              k = i;
              break;
            }
          if (k < 0)
            fail("term kind '" + kind + "' is not supported (Triangle, Trapezoid, Ramp, Rectangle, Discrete, "
                 "Gaussian, GaussianProduct, Bell, Sigmoid, SigmoidDifference, SigmoidProduct, ZShape, SShape, "
                 "PiShape, Cosine, Spike, Concave, Binary, Constant, SemiEllipse, Arc)");
          // A Binary's direction only says which side: +-inf (fuzzylite's
          // usual spelling) is read as start +- 1.
          if (kind == "Binary" && tw.size() >= 4 && (tw[3] == "inf" || tw[3] == "-inf"))
            tw[3] = number_text(number(tw[2], "Binary parameter") + (tw[3] == "inf" ? 1.0 : -1.0));
          std::vector<double> p;
          for (size_t i = 2; i < tw.size(); ++i) p.push_back(number(tw[i], kind + " parameter"));
          TermKind tk = static_cast<TermKind>(k);
          FuzzyTerm probe;
          probe.kind = tk;
          const int want = probe.num_params();
          double height = 1.0;
          // A last number beyond the kind's own is fuzzylite's height.
          if (want < 0 ? p.size() % 2 == 1 : static_cast<int>(p.size()) == want + 1) {
            height = p.back();
            p.pop_back();
          }
          if (want >= 0 && static_cast<int>(p.size()) != want)
            fail(kind + " takes " + fmt(want) + " numbers (or " + fmt(want + 1) + " with a height), got " +
                 fmt(p.size()));
          const std::string vname = var->name;
          if (tk == TermKind::left_shoulder) {  // a Ramp is 0 at its first number, 1 at its second
            if (p[0] > p[1]) {
              p = {p[1], p[0]};
            } else if (p[0] < p[1]) {
              tk = TermKind::right_shoulder;
            } else {
              fail("a Ramp needs two different numbers");
            }
          }
          f.add_term(vname, tw[0], tk, p);
          // add_term re-sized the buffers; the variable itself stays in place.
          var = sec == input ? &f.inputs_.back() : &f.outputs_.back();
          var->terms.back().height = height;
          if (sec == output && !annotated && tk != TermKind::constant && plain_shape.back().empty())
            plain_shape.back() = tw[0] + "' (" + kind;
          if (annotated && !(var->terms.back().centre() == constant))
            fail("the Constant " + number_text(constant) + " is not the centre of its motionlab shape (" +
                 number_text(var->terms.back().centre()) + ")");
        } else if (sec == output && key == "aggregation") {
          var->aggregation = norm_of(value, false, "aggregation");
        } else if (sec == output && key == "defuzzifier") {
          int d = -1;
          for (int i = 0; i < static_cast<int>(std::size(kFllDefuzz)); ++i)
            if (!w.empty() && w[0] == kFllDefuzz[i]) d = i;
          if (d < 0 || w.size() > 2)
            fail("defuzzifier '" + value + "' is not supported (Centroid, Bisector, MeanOfMaximum, "
                 "SmallestOfMaximum, LargestOfMaximum [resolution]; WeightedAverage, WeightedSum [TakagiSugeno])");
          const Defuzzifier dz = static_cast<Defuzzifier>(d);
          const bool weighted = dz == Defuzzifier::centre_of_sets || dz == Defuzzifier::weighted_sum;
          var->resolution = 0;
          if (w.size() == 2 && weighted) {
            if (w[1] == "Tsukamoto") fail("the Tsukamoto weighted defuzzifier is not supported");
            if (w[1] != "TakagiSugeno" && w[1] != "Automatic")
              fail("weighted defuzzifier type '" + w[1] + "' is not supported (TakagiSugeno, Automatic)");
          } else if (w.size() == 2) {
            const double r = number(w[1], w[0] + " resolution");
            if (!(r >= 1 && r <= 1e7 && r == std::floor(r))) fail(w[0] + " resolution must be a whole number in [1, 1e7]");
            var->resolution = static_cast<int>(r);
          }
          var->defuzzifier = dz;
          defuzz_line[f.outputs_.size() - 1] = line_no;
        } else if (sec == output && key == "default") {
          var->default_value = value == "nan" || value == "NaN" ? std::nan("") : number(value, "default");
        } else if (sec == output && (key == "lock-previous" || key == "lock-previousValue")) {
          var->lock_previous = boolean(value, key);
        } else {
          fail("unknown key '" + key + "' in " + (sec == input ? "an InputVariable" : "an OutputVariable"));
        }
      } else if (sec == ruleblock) {
        FuzzyRuleBlock& blk = f.blocks_.back();
        if (key == "conjunction") {
          blk.conjunction = norm_of(value, true, "conjunction");
        } else if (key == "disjunction") {
          blk.disjunction = norm_of(value, false, "disjunction");
        } else if (key == "implication") {
          blk.implication = norm_of(value, true, "implication");
        } else if (key == "activation") {
          const std::vector<std::string> w = split_words(value);
          int a = -1;
          for (int i = 0; i < static_cast<int>(std::size(kFllActivation)); ++i)
            if (!w.empty() && w[0] == kFllActivation[i]) a = i;
          if (a < 0)
            fail("activation '" + value + "' is not supported (General, First, Last, Highest, Lowest, Proportional, "
                 "Threshold)");
          blk.activation = static_cast<FuzzyActivation>(a);
          blk.activation_params = w.size() > 1;
          auto count = [&](const std::string& x) {
            const double n = number(x, w[0] + " rules");
            if (!(n >= 0 && n <= 1e9 && n == std::floor(n))) fail(w[0] + " takes a whole number of rules (got '" + x + "')");
            return static_cast<int>(n);
          };
          using A = FuzzyActivation;
          const A act = blk.activation;
          if (act == A::general || act == A::proportional) {
            if (w.size() > 1) fail("activation " + w[0] + " takes no parameters (got '" + value + "')");
          } else if (act == A::first || act == A::last) {
            if (w.size() != 1 && w.size() != 3) fail(w[0] + " takes a number of rules and a threshold (got '" + value + "')");
            if (w.size() == 3) {
              blk.count = count(w[1]);
              blk.threshold = number(w[2], w[0] + " threshold");
            }
          } else if (act == A::highest || act == A::lowest) {
            if (w.size() > 2) fail(w[0] + " takes a number of rules (got '" + value + "')");
            if (w.size() == 2) blk.count = count(w[1]);
          } else {
            if (w.size() != 1 && w.size() != 3) fail("Threshold takes a comparison and a value (got '" + value + "')");
            if (w.size() == 3) {
              int c = -1;
              for (int i = 0; i < 6; ++i)
                if (w[1] == kComparison[i]) c = i;
              if (c < 0) fail("Threshold comparison '" + w[1] + "' is not one of < <= == != >= >");
              blk.comparison = c;
              blk.threshold = number(w[2], "Threshold value");
            }
          }
        } else if (key == "rule") {
          FuzzyRule r;
          try {
            r = f.parse_rule(value);
          } catch (const RuleError& e) {
            fail(std::string("rules: ") + e.what());
          }
          r.block = static_cast<int>(f.blocks_.size()) - 1;
          for (const auto& ins : r.program) {
            if (ins.op == FuzzyRule::Op::and_ && blk.conjunction == FuzzyNorm::none)
              fail("rules: the rule uses 'and' but the block's conjunction is none");
            if (ins.op == FuzzyRule::Op::or_ && blk.disjunction == FuzzyNorm::none)
              fail("rules: the rule uses 'or' but the block's disjunction is none");
          }
          for (const auto& c : r.consequents) {
            const Defuzzifier d = f.outputs_[c.first].defuzzifier;
            if (blk.implication == FuzzyNorm::none && d != Defuzzifier::centre_of_sets && d != Defuzzifier::weighted_sum)
              fail("rules: the block's implication is none but output '" + f.outputs_[c.first].name +
                   "' is defuzzified by integration");
          }
          f.rules_.push_back(r);
          f.resize_buffers();
        } else {
          fail("unknown key '" + key + "' in a RuleBlock");
        }
      } else {
        fail("unknown key '" + key + "'" + (sec == none ? " (expected 'Engine:' first)" : ""));
      }
    } catch (const std::invalid_argument& e) {
      const std::string msg = e.what();
      if (msg.rfind("fll:", 0) == 0) throw;
      fail(msg);  // an error of the engine (bad name, bad term parameters, ...)
    }
  }
  close_variable();
  // Checks that need a whole output: weighted defuzzifiers over Constant
  // terms (or our annotated shapes), integral ones over fuzzy sets.
  for (size_t o = 0; o < f.outputs_.size(); ++o) {
    FuzzyVariable& v = f.outputs_[o];
    line_no = defuzz_line[o];
    const bool weighted = v.defuzzifier == Defuzzifier::centre_of_sets || v.defuzzifier == Defuzzifier::weighted_sum;
    if (line_no == 0) {
      line_no = 1;
      fail("output '" + v.name + "' has no 'defuzzifier:'");
    }
    if (weighted && !plain_shape[o].empty())
      fail(std::string(kFllDefuzz[static_cast<int>(v.defuzzifier)]) + " over the term '" + plain_shape[o] +
           ") is not supported: fuzzylite evaluates such a term's membership at the activation degree, not "
           "its centre; use Constant terms at the centres (as to_fll writes the centre of sets) or Centroid");
    for (const auto& t : v.terms) {
      if (!weighted && t.kind == TermKind::constant)
        fail("a Constant term ('" + t.name + "') is not a fuzzy set: integral defuzzifiers need shapes");
    }
    if (!weighted && v.aggregation == FuzzyNorm::none)
      fail("output '" + v.name + "' has aggregation none, which its integral defuzzifier needs");
  }
  f.defuzzifier_ = f.outputs_.empty() ? Defuzzifier::centre_of_sets : f.outputs_[0].defuzzifier;
  f.resize_buffers();
  return f;
}

}  // namespace motionlab
