// FLL (fuzzylite) import and export of a FuzzySystem, for the subset of the
// format this engine supports (see fuzzy.hpp).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "fuzzy_internal.hpp"

namespace motionlab {

using namespace fuzzy_detail;


std::string FuzzySystem::to_fll() const {
  std::ostringstream s;
  auto terms = [&](const FuzzyVariable& v) {
    for (const auto& t : v.terms) {
      s << "  term: " << t.name << ' ';
      switch (t.kind) {
        case TermKind::triangle:
          s << "Triangle " << number_text(t.p[0]) << ' ' << number_text(t.p[1]) << ' ' << number_text(t.p[2]);
          break;
        case TermKind::trapezoid:
          s << "Trapezoid " << number_text(t.p[0]) << ' ' << number_text(t.p[1]) << ' ' << number_text(t.p[2])
            << ' ' << number_text(t.p[3]);
          break;
        // A Ramp is 0 at its first number and 1 at its second.
        case TermKind::left_shoulder:
          s << "Ramp " << number_text(t.p[1]) << ' ' << number_text(t.p[0]);
          break;
        case TermKind::right_shoulder:
          s << "Ramp " << number_text(t.p[0]) << ' ' << number_text(t.p[1]);
          break;
      }
      s << '\n';
    }
  };
  s << "Engine: " << name_ << '\n';
  for (const auto& v : inputs_) {
    s << "InputVariable: " << v.name << '\n'
      << "  enabled: true\n"
      << "  range: " << number_text(v.lo) << ' ' << number_text(v.hi) << '\n'
      << "  lock-range: true\n";
    terms(v);
  }
  for (const auto& v : outputs_) {
    s << "OutputVariable: " << v.name << '\n'
      << "  enabled: true\n"
      << "  range: " << number_text(v.lo) << ' ' << number_text(v.hi) << '\n'
      << "  lock-range: false\n"
      << "  aggregation: Maximum\n"
      << "  defuzzifier: " << (defuzzifier_ == Defuzzifier::centroid ? "Centroid" : "WeightedAverage") << '\n'
      << "  default: " << number_text(v.default_value) << '\n'
      << "  lock-previous: false\n";
    terms(v);
  }
  s << "RuleBlock: rules\n"
    << "  enabled: true\n"
    << "  conjunction: Minimum\n"
    << "  disjunction: Maximum\n"
    << "  implication: Minimum\n"
    << "  activation: General\n";
  for (const auto& r : rules_) s << "  rule: " << canonical_rule(*this, r) << '\n';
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
  bool defuzz_seen = false;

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
    const std::string line = strip_comment_and_trim(text.substr(pos, end - pos));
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
        if (in)
          f.add_input(value, 0.0, 1.0);
        else
          f.add_output(value, 0.0, 1.0, 0.0);
        var = in ? &f.inputs_.back() : &f.outputs_.back();
        range_seen = false;
        var_line = line_no;
      } else if (key == "RuleBlock") {
        close_variable();
        sec = ruleblock;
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
          boolean(value, key);  // inputs are always clamped to their range
        } else if (key == "term") {
          if (w.size() < 2) fail("term takes a name, a kind and numbers (got '" + value + "')");
          std::vector<double> p;
          for (size_t i = 2; i < w.size(); ++i) p.push_back(number(w[i], "term parameter"));
          const std::string& kind = w[1];
          const size_t want = kind == "Triangle" ? 3 : kind == "Trapezoid" ? 4 : kind == "Ramp" ? 2 : 0;
          if (want == 0) fail("term kind '" + kind + "' is not supported (Triangle, Trapezoid, Ramp)");
          if (p.size() != want) fail(kind + " takes " + fmt(want) + " numbers (got " + fmt(p.size()) + ")");
          const std::string vname = var->name;
          if (kind == "Triangle") {
            f.add_term(vname, w[0], TermKind::triangle, p);
          } else if (kind == "Trapezoid") {
            f.add_term(vname, w[0], TermKind::trapezoid, p);
          } else if (p[0] > p[1]) {  // Ramp falling from 1 at p[1] to 0 at p[0]
            f.add_term(vname, w[0], TermKind::left_shoulder, {p[1], p[0]});
          } else if (p[0] < p[1]) {
            f.add_term(vname, w[0], TermKind::right_shoulder, {p[0], p[1]});
          } else {
            fail("a Ramp needs two different numbers");
          }
          // add_term re-sized the buffers; the variable itself stays in place.
          var = sec == input ? &f.inputs_.back() : &f.outputs_.back();
        } else if (sec == output && key == "aggregation") {
          if (value != "Maximum") fail("aggregation '" + value + "' is not supported (Maximum)");
        } else if (sec == output && key == "defuzzifier") {
          Defuzzifier d;
          if (!w.empty() && w[0] == "Centroid" && w.size() <= 2) {
            d = Defuzzifier::centroid;  // a resolution, if given, is not needed: ours is exact
            if (w.size() == 2) number(w[1], "Centroid resolution");
          } else if (!w.empty() && w[0] == "WeightedAverage" && w.size() <= 2) {
            d = Defuzzifier::centre_of_sets;
          } else {
            fail("defuzzifier '" + value + "' is not supported (Centroid, WeightedAverage)");
          }
          if (defuzz_seen && d != f.defuzzifier_) fail("all outputs must use the same defuzzifier");
          f.defuzzifier_ = d;
          defuzz_seen = true;
        } else if (sec == output && key == "default") {
          var->default_value = number(value, "default");
        } else if (sec == output && (key == "lock-previous" || key == "lock-previousValue")) {
          if (boolean(value, key)) fail(key + ": true is not supported");
        } else {
          fail("unknown key '" + key + "' in " + (sec == input ? "an InputVariable" : "an OutputVariable"));
        }
      } else if (sec == ruleblock) {
        if (key == "conjunction") {
          if (value != "Minimum" && value != "none") fail("conjunction '" + value + "' is not supported (Minimum)");
        } else if (key == "disjunction") {
          if (value != "Maximum" && value != "none") fail("disjunction '" + value + "' is not supported (Maximum)");
        } else if (key == "implication") {
          if (value != "Minimum") fail("implication '" + value + "' is not supported (Minimum)");
        } else if (key == "activation") {
          if (value != "General") fail("activation '" + value + "' is not supported (General)");
        } else if (key == "rule") {
          try {
            f.rules_.push_back(f.parse_rule(value));
          } catch (const RuleError& e) {
            fail(std::string("rules: ") + e.what());
          }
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
  return f;
}

}  // namespace motionlab
