# 08 - fuzzy inference: a three-rule Mamdani system built from terms and rule
# text, evaluated at a few inputs with the two defuzzifiers (centre of sets,
# the paper's; the exact centroid), then the correction unit of the two-arm
# planner, and a rule naming an unknown term, which is an error naming `rules`.
# The same program in C++ and Octave (08_fuzzy.cpp, .m) prints the same lines.
# Lesson: lessons/03_fuzzy_ga_planner.ipynb; model: docs/models/p000.md
# ("The pieces").
import motionlab as ml

fs = ml.FuzzySystem("tipper")
fs.add_input("service", 0.0, 10.0)
fs.add_term("service", "poor", "left_shoulder", [0.0, 4.0])   # 1 at 0, falling to 0 at 4
fs.add_term("service", "fair", "triangle", [2.0, 5.0, 8.0])
fs.add_term("service", "good", "right_shoulder", [6.0, 10.0])
fs.add_output("tip", 0.0, 30.0)
fs.add_term("tip", "low", "triangle", [0.0, 5.0, 10.0])
fs.add_term("tip", "medium", "triangle", [10.0, 15.0, 20.0])
fs.add_term("tip", "high", "triangle", [20.0, 25.0, 30.0])
fs.add_rules("if service is poor then tip is low\n"
             "if service is fair then tip is medium\n"
             "if service is good then tip is high")

for service in (1.0, 3.0, 5.0, 7.0, 9.5):
    cos = fs.evaluate([service])[0]                       # centre of sets
    cen = fs.evaluate([service], defuzzifier="centroid")[0]
    print(f"service {service:.1f}: tip {cos:.4f} (centre of sets), {cen:.4f} (centroid)")

unit = ml.fuzzy_correction_unit()  # inputs side, apf, error; output correction
for x in ([-1.0, 0.3, 0.5], [1.0, 0.8, 0.5], [0.5, 0.6, 0.0]):
    print(f"correction unit ({x[0]:.1f}, {x[1]:.1f}, {x[2]:.1f}): {unit.evaluate(x)[0]:.4f}")

try:
    fs.add_rules("if service is great then tip is high")
except ValueError as e:
    print(f"bad input: {e}")
