// 08 - fuzzy inference: a three-rule Mamdani system built from terms and rule
// text, evaluated at a few inputs with the two defuzzifiers (centre of sets,
// the paper's; the exact centroid), then the correction unit of the two-arm
// planner, and a rule naming an unknown term, which is an error naming `rules`.
// The same program in Python and Octave (08_fuzzy.py, .m) prints the same lines.
// Lesson: lessons/03_fuzzy_ga_planner.ipynb; model: docs/models/p000.md
// ("The pieces").
#include <cstdio>
#include <stdexcept>

#include "motionlab/fuzzy.hpp"

using namespace motionlab;

int main() {
  FuzzySystem fs("tipper");
  fs.add_input("service", 0.0, 10.0);
  fs.add_term("service", "poor", TermKind::left_shoulder, {0.0, 4.0});  // 1 at 0, falling to 0 at 4
  fs.add_term("service", "fair", TermKind::triangle, {2.0, 5.0, 8.0});
  fs.add_term("service", "good", TermKind::right_shoulder, {6.0, 10.0});
  fs.add_output("tip", 0.0, 30.0);
  fs.add_term("tip", "low", TermKind::triangle, {0.0, 5.0, 10.0});
  fs.add_term("tip", "medium", TermKind::triangle, {10.0, 15.0, 20.0});
  fs.add_term("tip", "high", TermKind::triangle, {20.0, 25.0, 30.0});
  fs.add_rules(
      "if service is poor then tip is low\n"
      "if service is fair then tip is medium\n"
      "if service is good then tip is high");

  for (double service : {1.0, 3.0, 5.0, 7.0, 9.5}) {
    double tip_cos = 0.0, tip_cen = 0.0;
    fs.evaluate(&service, &tip_cos, Defuzzifier::centre_of_sets);
    fs.evaluate(&service, &tip_cen, Defuzzifier::centroid);
    std::printf("service %.1f: tip %.4f (centre of sets), %.4f (centroid)\n", service, tip_cos, tip_cen);
  }

  FuzzySystem unit = correction_unit();  // inputs side, apf, error; output correction
  const double X[3][3] = {{-1.0, 0.3, 0.5}, {1.0, 0.8, 0.5}, {0.5, 0.6, 0.0}};
  for (const auto& x : X) {
    double correction = 0.0;
    unit.evaluate(x, &correction);
    std::printf("correction unit (%.1f, %.1f, %.1f): %.4f\n", x[0], x[1], x[2], correction);
  }

  try {
    fs.add_rules("if service is great then tip is high");
  } catch (const std::invalid_argument& e) {
    std::printf("bad input: %s\n", e.what());
  }
  return 0;
}
