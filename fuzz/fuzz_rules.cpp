// libFuzzer harness for the fuzzy rules parser (FuzzySystem::add_rules)
// against a fixed system: inputs dist [0, 10] (near, mid, far) and angle
// [-1, 1] (neg, zero, pos), outputs speed [0, 1] (slow, medium, fast) and
// steer [-1, 1] (left, straight, right), one rule already present. Any text
// either appends its rules or throws std::invalid_argument starting with
// "rules: line " and leaves the system unchanged; a system with new rules
// is evaluated and sent through to_fll -> from_fll (fuzz_fuzzy.hpp).
#include <cstdint>
#include <stdexcept>
#include <string>

#include "fuzz_fuzzy.hpp"

using namespace motionlab;

namespace {

FuzzySystem base_system() {
  FuzzySystem f("rules_fuzz");
  f.add_input("dist", 0, 10);
  f.add_term("dist", "near", TermKind::left_shoulder, {0, 3});
  f.add_term("dist", "mid", TermKind::triangle, {2, 5, 8});
  f.add_term("dist", "far", TermKind::right_shoulder, {7, 10});
  f.add_input("angle", -1, 1);
  f.add_term("angle", "neg", TermKind::trapezoid, {-1, -1, -0.5, 0});
  f.add_term("angle", "zero", TermKind::triangle, {-0.5, 0, 0.5});
  f.add_term("angle", "pos", TermKind::trapezoid, {0, 0.5, 1, 1});
  f.add_output("speed", 0, 1, 0.25);
  f.add_term("speed", "slow", TermKind::triangle, {0, 0, 0.4});
  f.add_term("speed", "medium", TermKind::triangle, {0.2, 0.5, 0.8});
  f.add_term("speed", "fast", TermKind::triangle, {0.6, 1, 1});
  f.add_output("steer", -1, 1);
  f.add_term("steer", "left", TermKind::left_shoulder, {-1, 0});
  f.add_term("steer", "straight", TermKind::triangle, {-0.3, 0, 0.3});
  f.add_term("steer", "right", TermKind::right_shoulder, {0, 1});
  f.add_rules("if dist is near then speed is slow");
  return f;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  static const FuzzySystem base = base_system();
  static const std::string base_fll = base.to_fll();
  const std::string text(reinterpret_cast<const char*>(data), size);
  FuzzySystem f = base;
  try {
    f.add_rules(text);
  } catch (const std::invalid_argument& e) {
    FUZZ_CHECK(std::string(e.what()).rfind("rules: line ", 0) == 0);
    FUZZ_CHECK(f.num_rules() == base.num_rules() && f.to_fll() == base_fll);  // nothing appended
    return 0;
  }
  FUZZ_CHECK(f.num_rules() >= base.num_rules());
  motionlab_fuzz::exercise(f);
  return 0;
}
