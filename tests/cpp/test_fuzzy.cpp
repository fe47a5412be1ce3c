// Fuzzy engine: memberships at breakpoints and midpoints, the docs/models/p000.md
// correction unit at hand-computed inputs, the exact centroid against a
// dense numerical centroid, rule-text and FLL errors, the FLL round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <new>
#include <random>
#include <string>

#include "motionlab/fuzzy.hpp"
#include "alloc_counter.hpp"
#include "support.hpp"

using namespace motionlab;
using motionlab_test::contains;
using motionlab_test::error_of;
using motionlab_test::starts_with;

namespace {


FuzzyTerm term(TermKind k, std::initializer_list<double> p) {
  FuzzySystem f;
  f.add_input("x", -10, 10);
  f.add_term("x", "t", k, std::vector<double>(p));
  return f.inputs()[0].terms[0];
}

double cos_unit(double side, double apf, double error) {
  FuzzySystem f = correction_unit();
  const double in[3] = {side, apf, error};
  double out = 123.0;
  f.evaluate(in, &out, Defuzzifier::centre_of_sets);
  return out;
}

// Midpoint-rule centroid of output 0 with n samples, from the strengths of
// the last evaluation (an independent, sampled computation).
double sampled_centroid(const FuzzySystem& f, int n) {
  const FuzzyVariable& v = f.outputs()[0];
  const double h = (v.hi - v.lo) / n;
  double num = 0.0, den = 0.0;
  for (int i = 0; i < n; ++i) {
    const double y = v.lo + (i + 0.5) * h;
    double mu = 0.0;
    for (size_t t = 0; t < v.terms.size(); ++t)
      mu = std::max(mu, std::min(f.strength(0, static_cast<int>(t)), v.terms[t].membership(y)));
    num += y * mu;
    den += mu;
  }
  return num / den;
}

}  // namespace

TEST(Fuzzy, TriangleMembership) {
  FuzzyTerm t = term(TermKind::triangle, {0.2, 0.45, 0.7});
  EXPECT_DOUBLE_EQ(t.membership(0.2), 0.0);
  EXPECT_DOUBLE_EQ(t.membership(0.45), 1.0);
  EXPECT_DOUBLE_EQ(t.membership(0.7), 0.0);
  EXPECT_NEAR(t.membership(0.325), 0.5, 1e-15);  // midpoint of the left side
  EXPECT_NEAR(t.membership(0.575), 0.5, 1e-15);
  EXPECT_DOUBLE_EQ(t.membership(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(t.membership(0.9), 0.0);
  EXPECT_DOUBLE_EQ(t.centre(), 0.45);
  // Vertical left side (l == c): 0 before c, 1 at c, falling after.
  FuzzyTerm v = term(TermKind::triangle, {0.0, 0.0, 0.5});
  EXPECT_DOUBLE_EQ(v.membership(-0.01), 0.0);
  EXPECT_DOUBLE_EQ(v.membership(0.0), 1.0);
  EXPECT_DOUBLE_EQ(v.membership(0.25), 0.5);
  // Vertical right side (c == r).
  FuzzyTerm w = term(TermKind::triangle, {-1.0, 1.0, 1.0});
  EXPECT_DOUBLE_EQ(w.membership(1.0), 1.0);
  EXPECT_DOUBLE_EQ(w.membership(0.0), 0.5);
  EXPECT_DOUBLE_EQ(w.membership(1.0000001), 0.0);
  // A singleton (l == c == r).
  FuzzyTerm s = term(TermKind::triangle, {2.0, 2.0, 2.0});
  EXPECT_DOUBLE_EQ(s.membership(2.0), 1.0);
  EXPECT_DOUBLE_EQ(s.membership(2.1), 0.0);
}

TEST(Fuzzy, TrapezoidAndShoulderMembership) {
  FuzzyTerm t = term(TermKind::trapezoid, {0.0, 1.0, 2.0, 4.0});
  EXPECT_DOUBLE_EQ(t.membership(0.0), 0.0);
  EXPECT_DOUBLE_EQ(t.membership(0.5), 0.5);
  EXPECT_DOUBLE_EQ(t.membership(1.0), 1.0);
  EXPECT_DOUBLE_EQ(t.membership(1.5), 1.0);
  EXPECT_DOUBLE_EQ(t.membership(2.0), 1.0);
  EXPECT_DOUBLE_EQ(t.membership(3.0), 0.5);
  EXPECT_DOUBLE_EQ(t.membership(4.0), 0.0);
  EXPECT_DOUBLE_EQ(t.membership(5.0), 0.0);
  EXPECT_DOUBLE_EQ(t.centre(), 1.5);
  FuzzyTerm l = term(TermKind::left_shoulder, {-1.0, 0.0});
  EXPECT_DOUBLE_EQ(l.membership(-5.0), 1.0);
  EXPECT_DOUBLE_EQ(l.membership(-1.0), 1.0);
  EXPECT_DOUBLE_EQ(l.membership(-0.5), 0.5);
  EXPECT_DOUBLE_EQ(l.membership(0.0), 0.0);
  EXPECT_DOUBLE_EQ(l.membership(3.0), 0.0);
  EXPECT_DOUBLE_EQ(l.centre(), -1.0);
  FuzzyTerm r = term(TermKind::right_shoulder, {0.7, 1.0});
  EXPECT_DOUBLE_EQ(r.membership(0.7), 0.0);
  EXPECT_NEAR(r.membership(0.85), 0.5, 1e-15);
  EXPECT_DOUBLE_EQ(r.membership(1.0), 1.0);
  EXPECT_DOUBLE_EQ(r.membership(7.0), 1.0);
  EXPECT_DOUBLE_EQ(r.membership(0.0), 0.0);
  EXPECT_DOUBLE_EQ(r.centre(), 1.0);
  // The three-number form of shoulders: zero (0, 0, 0.05), big (0.7, 1, 1).
  FuzzyTerm z = term(TermKind::left_shoulder, {0.0, 0.0, 0.05});
  EXPECT_DOUBLE_EQ(z.p[0], 0.0);
  EXPECT_DOUBLE_EQ(z.p[1], 0.05);
  FuzzyTerm b = term(TermKind::right_shoulder, {0.7, 1.0, 1.0});
  EXPECT_DOUBLE_EQ(b.p[0], 0.7);
  EXPECT_DOUBLE_EQ(b.p[1], 1.0);
}

TEST(Fuzzy, CorrectionUnitStructure) {
  FuzzySystem f = correction_unit();
  ASSERT_EQ(f.num_inputs(), 3);
  ASSERT_EQ(f.num_outputs(), 1);
  ASSERT_EQ(f.num_rules(), 10);
  EXPECT_EQ(f.inputs()[0].name, "side");
  EXPECT_EQ(f.inputs()[1].name, "apf");
  EXPECT_EQ(f.inputs()[2].name, "error");
  const FuzzyVariable& c = f.outputs()[0];
  ASSERT_EQ(c.terms.size(), 9u);
  const char* names[] = {"BN", "MBN", "MN", "SN", "Z", "SP", "MP", "MBP", "BP"};
  for (int k = 0; k < 9; ++k) {
    EXPECT_EQ(c.terms[k].name, names[k]);
    EXPECT_DOUBLE_EQ(c.terms[k].centre(), -1.0 + 0.25 * k);
    // half-width 0.25: zero 0.25 away from the centre, 0.5 at 0.125 (inside the universe)
    const double x = -1.0 + 0.25 * k;
    if (x - 0.25 >= -1.0) EXPECT_DOUBLE_EQ(c.terms[k].membership(x - 0.25), 0.0);
    if (x + 0.25 <= 1.0) EXPECT_DOUBLE_EQ(c.terms[k].membership(x + 0.25), 0.0);
    if (x + 0.125 <= 1.0) EXPECT_DOUBLE_EQ(c.terms[k].membership(x + 0.125), k == 8 ? 1.0 : 0.5);
  }
}

// Centre of sets at hand-computed inputs (side, apf, error):
TEST(Fuzzy, CorrectionUnitCentreOfSetsHandComputed) {
  // (-1, 0.3, 0.5): left = 1; small = (0.4-0.3)/0.2 = 0.5, med = (0.3-0.2)/0.25 = 0.4,
  // apf zero = 0, error zero = 0 -> SN 0.5, MN 0.4:
  // (0.5*(-0.25) + 0.4*(-0.5)) / 0.9 = -0.325/0.9.
  EXPECT_NEAR(cos_unit(-1, 0.3, 0.5), -0.325 / 0.9, 1e-15);
  // (1, 0.8, 0.5): right = 1; medbig = (0.9-0.8)/0.2 = 0.5, big = (0.8-0.7)/0.3 = 1/3
  // -> MBP 0.5, BP 1/3: (0.375 + 1/3) / (5/6) = 17/20.
  EXPECT_NEAR(cos_unit(1, 0.8, 0.5), 0.85, 1e-15);
  // (-0.5, 0.45, 0.01): left = 0.5; med = 1; error zero = (0.02-0.01)/0.02 = 0.5
  // -> MN min(0.5, 1) = 0.5, Z 0.5: (0.5*(-0.5) + 0.5*0) / 1 = -0.25.
  EXPECT_NEAR(cos_unit(-0.5, 0.45, 0.01), -0.25, 1e-15);
  // (0.25, 0.02, 1): right = 0.25; apf zero = (0.05-0.02)/0.05 = 0.6, small = 0.02/0.2 = 0.1
  // -> SP min(0.25, 0.1) = 0.1, Z 0.6: 0.1*0.25/0.7.
  EXPECT_NEAR(cos_unit(0.25, 0.02, 1.0), 0.025 / 0.7, 1e-15);
  // (-1, 0.95, 0.5): big = 0.25/0.3 only -> BN alone: -1.
  EXPECT_NEAR(cos_unit(-1, 0.95, 0.5), -1.0, 1e-15);
}

TEST(Fuzzy, NoRuleFiresGivesDefault) {
  FuzzySystem f = correction_unit();
  // side = 0: neither left nor right; apf 0.5 is not zero; error 0.5 is not zero.
  const double in[3] = {0.0, 0.5, 0.5};
  double out = 99.0;
  EXPECT_FALSE(f.evaluate(in, &out, Defuzzifier::centre_of_sets));
  EXPECT_EQ(out, 0.0);
  EXPECT_FALSE(f.fired(0));
  EXPECT_FALSE(f.evaluate(in, &out, Defuzzifier::centroid));
  EXPECT_EQ(out, 0.0);
  // A custom default value.
  FuzzySystem g;
  g.add_input("x", 0, 1);
  g.add_term("x", "hi", TermKind::right_shoulder, {0.5, 1.0});
  g.add_output("y", 0, 10, 7.5);
  g.add_term("y", "big", TermKind::triangle, {5, 10, 10});
  g.add_rules("if x is hi then y is big");
  double x = 0.2, y = 0.0;
  EXPECT_FALSE(g.evaluate(&x, &y));
  EXPECT_EQ(y, 7.5);
  x = 1.0;
  EXPECT_TRUE(g.evaluate(&x, &y));
  EXPECT_TRUE(g.fired(0));
  EXPECT_DOUBLE_EQ(y, 10.0);
}

TEST(Fuzzy, ActivationsAndDegreesOfLastEvaluation) {
  FuzzySystem f = correction_unit();
  const double in[3] = {-1.0, 0.3, 0.5};
  double out;
  f.evaluate(in, &out, Defuzzifier::centre_of_sets);
  const auto& a = f.activations();
  ASSERT_EQ(a.size(), 10u);
  const double want[10] = {0.5, 0.4, 0, 0, 0, 0, 0, 0, 0, 0};
  for (int r = 0; r < 10; ++r) EXPECT_NEAR(a[r], want[r], 1e-15) << "rule " << r;
  EXPECT_DOUBLE_EQ(f.degree(0, 0), 1.0);   // side left
  EXPECT_NEAR(f.degree(1, 1), 0.5, 1e-15);  // apf small
  EXPECT_NEAR(f.strength(0, 3), 0.5, 1e-15);  // SN
}

TEST(Fuzzy, CentroidHandComputed) {
  // (1, 0.8, 0.5): MBP clipped at 1/2, BP clipped at 1/3. The envelope on
  // [0.5, 1]: 4(y-0.5) up to 0.625, 0.5 up to 0.875, 4(1-y) down to 11/12,
  // then 1/3. Integrating the four linear pieces gives area 29/144 and
  // moment 799/5184, centroid 799/1044.
  FuzzySystem f = correction_unit();
  const double in[3] = {1.0, 0.8, 0.5};
  double out;
  f.evaluate(in, &out, Defuzzifier::centroid);
  EXPECT_NEAR(out, 799.0 / 1044.0, 1e-14);
}

TEST(Fuzzy, CentroidMatchesDenseSamplingOnTheCorrectionUnit) {
  FuzzySystem f = correction_unit();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> side(-1, 1), u(0, 1);
  int fired = 0;
  for (int k = 0; k < 200; ++k) {
    const double in[3] = {side(rng), u(rng), k % 4 == 0 ? 0.03 * u(rng) : u(rng)};
    double out;
    if (!f.evaluate(in, &out, Defuzzifier::centroid)) continue;
    ++fired;
    EXPECT_NEAR(out, sampled_centroid(f, 100000), 1e-6) << k;
  }
  EXPECT_GT(fired, 150);
}

TEST(Fuzzy, CentroidMatchesDenseSamplingOnRandomRuleBases) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  int compared = 0;
  for (int base = 0; base < 30; ++base) {
    FuzzySystem f;
    f.add_input("a", 0, 1);
    f.add_input("b", 0, 1);
    const int nt = 3;
    for (int t = 0; t < nt; ++t) {
      const double c = (t + 0.5) / nt;
      f.add_term("a", "t" + std::to_string(t), TermKind::triangle, {c - 0.4, c, c + 0.4});
      f.add_term("b", "t" + std::to_string(t), TermKind::triangle, {c - 0.5, c, c + 0.3});
    }
    // Output terms of every kind, random sloped sides (no vertical sides:
    // a dense sampling converges slowly across a jump).
    f.add_output("y", -2, 3);
    const int no = 2 + static_cast<int>(rng() % 5);
    for (int t = 0; t < no; ++t) {
      const double x0 = -3 + 5.5 * u(rng);
      const double w1 = 0.05 + u(rng), w2 = 0.05 + u(rng), w3 = 0.05 + u(rng);
      const std::string n = "o" + std::to_string(t);
      switch (t % 4) {
        case 0: f.add_term("y", n, TermKind::triangle, {x0, x0 + w1, x0 + w1 + w2}); break;
        case 1: f.add_term("y", n, TermKind::trapezoid, {x0, x0 + w1, x0 + w1 + w2, x0 + w1 + w2 + w3}); break;
        case 2: f.add_term("y", n, TermKind::left_shoulder, {x0, x0 + w1}); break;
        case 3: f.add_term("y", n, TermKind::right_shoulder, {x0, x0 + w1}); break;
      }
    }
    std::string rules;
    const char* ops[] = {" and ", " or "};
    for (int r = 0; r < 6; ++r) {
      rules += "if a is t" + std::to_string(rng() % nt) + ops[rng() % 2] + (rng() % 3 == 0 ? "not " : "") +
               "b is t" + std::to_string(rng() % nt) + " then y is o" + std::to_string(rng() % no) + "\n";
    }
    f.add_rules(rules);
    for (int k = 0; k < 10; ++k) {
      const double in[2] = {u(rng), u(rng)};
      double out;
      if (!f.evaluate(in, &out, Defuzzifier::centroid)) continue;
      const double ref = sampled_centroid(f, 100000);
      if (!std::isfinite(ref)) continue;  // all active terms outside the universe
      EXPECT_NEAR(out, ref, 1e-6) << "base " << base << " input " << k << "\n" << f.to_fll();
      ++compared;
    }
  }
  EXPECT_GT(compared, 150);
}

TEST(Fuzzy, CentroidWithVerticalSides) {
  // A rectangle [0.2, 0.6] (trapezoid with vertical sides) clipped at s has
  // its centroid at 0.4 whatever s; together with a disjoint rectangle
  // [0.8, 1.0] at the same level the centroid is the area-weighted mean:
  // (0.4*0.4 + 0.2*0.9) / 0.6 = 0.34/0.6.
  FuzzySystem f;
  f.add_input("x", 0, 1);
  f.add_term("x", "any", TermKind::trapezoid, {0, 0, 1, 1});
  f.add_output("y", 0, 1);
  f.add_term("y", "r1", TermKind::trapezoid, {0.2, 0.2, 0.6, 0.6});
  f.add_term("y", "r2", TermKind::trapezoid, {0.8, 0.8, 1.0, 1.0});
  f.add_rules("if x is any then y is r1 and y is r2 with 0.3");
  double x = 0.5, y;
  f.evaluate(&x, &y, Defuzzifier::centroid);
  EXPECT_NEAR(y, 0.34 / 0.6, 1e-14);
  EXPECT_NEAR(f.activations()[0], 0.3, 1e-15);
}

TEST(Fuzzy, OperatorsNotOrParenthesesWeights) {
  FuzzySystem f;
  f.add_input("a", 0, 1);
  f.add_term("a", "hi", TermKind::right_shoulder, {0, 1});  // degree = a
  f.add_input("b", 0, 1);
  f.add_term("b", "hi", TermKind::right_shoulder, {0, 1});  // degree = b
  f.add_output("y", 0, 1);
  f.add_term("y", "t", TermKind::triangle, {0, 0.5, 1});
  f.add_rules(
      "if a is hi and b is hi then y is t\n"
      "\n"
      "# a comment line\n"
      "if a is hi or b is hi then y is t   # trailing comment\n"
      "if not a is hi then y is t\n"
      "if a is not hi then y is t\n"
      "if not (a is hi and b is hi) then y is t\n"
      "if a is hi or b is hi and not b is hi then y is t\n"
      "if (a is hi or b is hi) and not b is hi then y is t\n"
      "rule: if a is hi then y is t with 0.5\n");
  ASSERT_EQ(f.num_rules(), 8);
  const double in[2] = {0.3, 0.8};
  double y;
  f.evaluate(in, &y);
  const auto& a = f.activations();
  EXPECT_NEAR(a[0], 0.3, 1e-15);
  EXPECT_NEAR(a[1], 0.8, 1e-15);
  EXPECT_NEAR(a[2], 0.7, 1e-15);
  EXPECT_NEAR(a[3], 0.7, 1e-15);
  EXPECT_NEAR(a[4], 0.7, 1e-15);                  // 1 - min(0.3, 0.8)
  EXPECT_NEAR(a[5], 0.3, 1e-15);                  // 0.3 or (0.8 and 0.2): and binds tighter
  EXPECT_NEAR(a[6], 0.2, 1e-15);                  // (0.3 or 0.8) and 0.2
  EXPECT_NEAR(a[7], 0.15, 1e-15);                 // weight 0.5 times 0.3
  EXPECT_EQ(f.rules()[1].text, "if a is hi or b is hi then y is t");
}

TEST(Fuzzy, InputsAreClampedToTheirUniverse) {
  FuzzySystem f;
  f.add_input("x", 0, 1);
  f.add_term("x", "top", TermKind::triangle, {0.5, 1.0, 1.5});
  f.add_output("y", 0, 1);
  f.add_term("y", "t", TermKind::triangle, {0, 0.5, 1});
  f.add_rules("if x is top then y is t");
  double x = 2.0, y;
  f.evaluate(&x, &y);
  EXPECT_DOUBLE_EQ(f.degree(0, 0), 1.0);  // clamped to 1; unclamped it would be 0
  x = -3.0;
  f.evaluate(&x, &y);
  EXPECT_DOUBLE_EQ(f.degree(0, 0), 0.0);
}

TEST(Fuzzy, RuleTextErrorsNameRules) {
  FuzzySystem f = correction_unit();
  const int before = f.num_rules();
  std::string e = error_of([&] { f.add_rules("if side is left then correction is SN\nif speed is big then correction is Z"); });
  EXPECT_TRUE(starts_with(e, "rules: line 2:")) << e;
  EXPECT_TRUE(contains(e, "'speed'")) << e;
  EXPECT_EQ(f.num_rules(), before);  // nothing appended on error
  e = error_of([&] { f.add_rules("if apf is huge then correction is Z"); });
  EXPECT_TRUE(starts_with(e, "rules: line 1:")) << e;
  EXPECT_TRUE(contains(e, "'huge'")) << e;
  e = error_of([&] { f.add_rules("if apf is big then correction is XL"); });
  EXPECT_TRUE(starts_with(e, "rules:") && contains(e, "'XL'")) << e;
  e = error_of([&] { f.add_rules("if apf is big correction is Z"); });
  EXPECT_TRUE(starts_with(e, "rules: line 1:") && contains(e, "'then'")) << e;
  e = error_of([&] { f.add_rules("if apf is big & side is left then correction is Z"); });
  EXPECT_TRUE(starts_with(e, "rules:") && contains(e, "'&'")) << e;
  e = error_of([&] { f.add_rules("if apf big then correction is Z"); });
  EXPECT_TRUE(starts_with(e, "rules:") && contains(e, "'big'")) << e;
  e = error_of([&] { f.add_rules("apf is big then correction is Z"); });
  EXPECT_TRUE(starts_with(e, "rules:") && contains(e, "'if'")) << e;
  {
    // An output in the condition reads its term's activation so far
    // (fuzzylite's chained engines): accepted, and off the fast path.
    FuzzySystem g = correction_unit();
    g.add_rules("if correction is Z then correction is SP");
    EXPECT_EQ(g.num_rules(), before + 1);
    EXPECT_FALSE(g.fast_path());
  }
  e = error_of([&] { f.add_rules("if apf is big then side is left"); });
  EXPECT_TRUE(starts_with(e, "rules:") && contains(e, "input")) << e;
  e = error_of([&] { f.add_rules("if (apf is big then correction is Z"); });
  EXPECT_TRUE(starts_with(e, "rules:") && contains(e, "')'")) << e;
  e = error_of([&] { f.add_rules("if apf is big then correction is Z with 2"); });
  EXPECT_TRUE(starts_with(e, "rules:") && contains(e, "weight")) << e;
  e = error_of([&] { f.add_rules("if apf is big then correction is Z extra"); });
  EXPECT_TRUE(starts_with(e, "rules:") && contains(e, "'extra'")) << e;
  EXPECT_EQ(f.num_rules(), before);
}

TEST(Fuzzy, BuildingErrors) {
  FuzzySystem f;
  EXPECT_TRUE(starts_with(error_of([&] { f.add_input("x", 1, 1); }), "hi"));
  EXPECT_TRUE(starts_with(error_of([&] { f.add_input("x", NAN, 1); }), "lo"));
  EXPECT_TRUE(starts_with(error_of([&] { f.add_input("2x", 0, 1); }), "name"));
  EXPECT_TRUE(starts_with(error_of([&] { f.add_input("and", 0, 1); }), "name"));
  f.add_input("x", 0, 1);
  EXPECT_TRUE(starts_with(error_of([&] { f.add_output("x", 0, 1); }), "name"));
  EXPECT_TRUE(starts_with(error_of([&] { f.add_output("y", 0, 1, INFINITY); }), "default"));
  EXPECT_TRUE(starts_with(error_of([&] { f.add_term("z", "a", TermKind::triangle, {0, 1, 2}); }), "variable"));
  EXPECT_TRUE(starts_with(error_of([&] { f.add_term("x", "a", TermKind::triangle, {0, 1}); }), "params"));
  EXPECT_TRUE(starts_with(error_of([&] { f.add_term("x", "a", TermKind::triangle, {0, 2, 1}); }), "params"));
  EXPECT_TRUE(starts_with(error_of([&] { f.add_term("x", "a", TermKind::trapezoid, {0, 1, NAN, 2}); }), "params"));
  EXPECT_TRUE(starts_with(error_of([&] { f.add_term("x", "a", TermKind::left_shoulder, {1, 1}); }), "params"));
  f.add_term("x", "a", TermKind::triangle, {0, 0.5, 1});
  EXPECT_TRUE(starts_with(error_of([&] { f.add_term("x", "a", TermKind::triangle, {0, 0.5, 1}); }), "name"));
  EXPECT_TRUE(starts_with(error_of([&] { f.membership("x", "b", 0.5); }), "term"));
  EXPECT_TRUE(starts_with(error_of([&] { f.membership("q", "a", 0.5); }), "variable"));
  EXPECT_TRUE(starts_with(error_of([] { FuzzySystem("two\nlines"); }), "name"));
  EXPECT_TRUE(starts_with(error_of([] { FuzzySystem("a # b"); }), "name"));
  EXPECT_TRUE(starts_with(error_of([] { term_kind_from_string("circle"); }), "kind"));
  EXPECT_TRUE(starts_with(error_of([] { defuzzifier_from_string("mom"); }), "defuzzifier"));
}

TEST(Fuzzy, NanInputNamesTheVariable) {
  FuzzySystem f = correction_unit();
  const double in[3] = {0.5, NAN, 0.1};
  double out;
  EXPECT_TRUE(starts_with(error_of([&] { f.evaluate(in, &out); }), "apf")) << error_of([&] { f.evaluate(in, &out); });
  MatX X(2, 3);
  X << 0, 0.5, 0.5, 1, 0.5, INFINITY;
  EXPECT_TRUE(starts_with(error_of([&] { f.evaluate_batch(X, Defuzzifier::centroid); }), "error"));
  EXPECT_TRUE(starts_with(error_of([&] { f.evaluate_batch(MatX(2, 2), Defuzzifier::centroid); }), "X"));
  EXPECT_TRUE(starts_with(error_of([&] { f.evaluate(VecX(2), Defuzzifier::centroid); }), "inputs"));
}

TEST(Fuzzy, BatchEqualsSingleEvaluations) {
  FuzzySystem f = correction_unit();
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.2, 1.2);
  MatX X(50, 3);
  for (int i = 0; i < X.size(); ++i) X.data()[i] = u(rng);
  for (Defuzzifier d : {Defuzzifier::centre_of_sets, Defuzzifier::centroid}) {
    MatX Y = f.evaluate_batch(X, d);
    ASSERT_EQ(Y.rows(), 50);
    ASSERT_EQ(Y.cols(), 1);
    for (int i = 0; i < 50; ++i) EXPECT_EQ(Y(i, 0), f.evaluate(VecX(X.row(i).transpose()), d)[0]);
  }
}

// ---- FLL ------------------------------------------------------------------------

namespace {

FuzzySystem mixed_system() {
  FuzzySystem f("mixed");
  f.add_input("a", -1, 2);
  f.add_term("a", "lo", TermKind::left_shoulder, {-0.5, 0.3});
  f.add_term("a", "mid", TermKind::trapezoid, {0.1, 0.4, 0.6, 1.1});
  f.add_term("a", "hi", TermKind::right_shoulder, {0.7, 1.9});
  f.add_input("b", 0, 1);
  f.add_term("b", "x", TermKind::triangle, {0, 0.1, 0.7});
  f.add_term("b", "y", TermKind::triangle, {0.3, 0.3, 1.0 / 3.0 + 0.6});
  f.add_output("u", -2, 2, 0.25);
  f.add_term("u", "n", TermKind::left_shoulder, {-1.7, -0.1});
  f.add_term("u", "z", TermKind::triangle, {-0.6, 0.05, 0.7});
  f.add_term("u", "p", TermKind::trapezoid, {0.2, 0.9, 1.2, 1.9});
  f.add_output("v", 0, 10);
  f.add_term("v", "small", TermKind::triangle, {0, 2, 6});
  f.add_term("v", "large", TermKind::right_shoulder, {4, 9});
  f.add_rules(
      "if a is lo and b is x then u is n\n"
      "if a is mid or b is y then u is z and v is small\n"
      "if not (a is hi and b is x) then v is large with 0.25\n"
      "if (a is lo or a is hi) and b is not y then u is p\n"
      "if a is hi then u is p and v is large\n");
  return f;
}

}  // namespace

TEST(FuzzyFll, RoundTripIsExact) {
  for (FuzzySystem f : {correction_unit(), mixed_system()}) {
    for (Defuzzifier dd : {Defuzzifier::centre_of_sets, Defuzzifier::centroid}) {
      f.set_defuzzifier(dd);
      const std::string text = f.to_fll();
      FuzzySystem g = FuzzySystem::from_fll(text);
      EXPECT_EQ(g.to_fll(), text);
      EXPECT_EQ(g.name(), f.name());
      EXPECT_EQ(g.defuzzifier(), dd);
      ASSERT_EQ(g.num_inputs(), f.num_inputs());
      ASSERT_EQ(g.num_outputs(), f.num_outputs());
      ASSERT_EQ(g.num_rules(), f.num_rules());
      std::mt19937_64 rng(5);
      std::uniform_real_distribution<double> u(-1.2, 2.2);
      std::vector<double> in(f.num_inputs()), o1(f.num_outputs()), o2(f.num_outputs());
      for (int k = 0; k < 500; ++k) {
        for (auto& x : in) x = u(rng);
        for (Defuzzifier d : {Defuzzifier::centre_of_sets, Defuzzifier::centroid}) {
          f.evaluate(in.data(), o1.data(), d);
          g.evaluate(in.data(), o2.data(), d);
          for (int j = 0; j < f.num_outputs(); ++j) EXPECT_EQ(o1[j], o2[j]);
          for (int r = 0; r < f.num_rules(); ++r) EXPECT_EQ(f.activations()[r], g.activations()[r]);
        }
      }
    }
  }
}

TEST(FuzzyFll, ExportUsesFuzzyliteSpelling) {
  const std::string t = mixed_system().to_fll();
  EXPECT_TRUE(starts_with(t, "Engine: mixed\n"));
  EXPECT_TRUE(contains(t, "InputVariable: a\n  enabled: true\n  range: -1 2\n"));
  EXPECT_TRUE(contains(t, "  term: lo Ramp 0.3 -0.5\n"));  // 1 at -0.5, 0 at 0.3
  EXPECT_TRUE(contains(t, "  term: hi Ramp 0.7 1.9\n"));
  EXPECT_TRUE(contains(t, "  term: mid Trapezoid 0.1 0.4 0.6 1.1\n"));
  // shortest text that reads back to the same double (Python repr: 0.9333333333333333)
  EXPECT_TRUE(contains(t, "  defuzzifier: WeightedAverage\n  default: 0.25\n"));
  EXPECT_TRUE(contains(t, "  term: y Triangle 0.3 0.3 0.9333333333333333\n"));
  // The centre of sets: Constant terms at the centres, shapes in a comment.
  EXPECT_TRUE(contains(t, "  term: p Constant 1.05  # motionlab: Trapezoid 0.2 0.9 1.2 1.9\n")) << t;
  EXPECT_TRUE(contains(t, "  conjunction: Minimum\n  disjunction: Maximum\n  implication: Minimum\n"));
  // "not" before a group is pushed to the propositions (De Morgan); mixed groups get parentheses.
  EXPECT_TRUE(contains(t, "  rule: if a is not hi or b is not x then v is large with 0.25\n")) << t;
  EXPECT_TRUE(contains(t, "  rule: if (a is lo or a is hi) and b is not y then u is p\n")) << t;
  EXPECT_TRUE(contains(t, "  rule: if a is hi then u is p and v is large\n")) << t;
}

TEST(FuzzyFll, ImportsFuzzyliteStyleText) {
  // The way fuzzylite itself writes a file: descriptions, fixed decimals,
  // a Centroid resolution, lock-range false, comments.
  const std::string text =
      "# a hand-written engine\n"
      "Engine: tipper\n"
      "description: tip by service\n"
      "InputVariable: service\n"
      "  description: 0..10\n"
      "  enabled: true\n"
      "  range: 0.000 10.000\n"
      "  lock-range: false\n"
      "  term: poor Ramp 5.000 0.000\n"
      "  term: good Ramp 5.000 10.000\n"
      "OutputVariable: tip\n"
      "  enabled: true\n"
      "  range: 0.000 30.000\n"
      "  lock-range: false\n"
      "  aggregation: Maximum\n"
      "  defuzzifier: Centroid 200\n"
      "  default: 5.000\n"
      "  lock-previous: false\n"
      "  term: low Triangle 0.000 5.000 10.000\n"
      "  term: high Triangle 20.000 25.000 30.000\n"
      "RuleBlock: mamdani\n"
      "  enabled: true\n"
      "  conjunction: none\n"
      "  disjunction: none\n"
      "  implication: Minimum\n"
      "  activation: General\n"
      "  rule: if service is poor then tip is low\n"
      "  rule: if service is good then tip is high\n";
  FuzzySystem f = FuzzySystem::from_fll(text);
  EXPECT_EQ(f.name(), "tipper");
  EXPECT_EQ(f.defuzzifier(), Defuzzifier::centroid);
  ASSERT_EQ(f.num_rules(), 2);
  EXPECT_EQ(f.outputs()[0].default_value, 5.0);
  EXPECT_EQ(f.inputs()[0].terms[0].kind, TermKind::left_shoulder);
  EXPECT_EQ(f.inputs()[0].terms[1].kind, TermKind::right_shoulder);
  // service 0: poor = 1 -> low alone, a whole symmetric triangle: centroid 5.
  double x = 0.0, y;
  f.evaluate(&x, &y);
  EXPECT_NEAR(y, 5.0, 1e-12);
  // service 5: neither term -> default.
  x = 5.0;
  EXPECT_FALSE(f.evaluate(&x, &y));
  EXPECT_EQ(y, 5.0);
  // service 7.5: good = 0.5 -> high clipped at 0.5, symmetric about 25.
  x = 7.5;
  f.evaluate(&x, &y);
  EXPECT_NEAR(y, 25.0, 1e-12);
}

TEST(FuzzyFll, MalformedTextNamesFllAndTheLine) {
  const std::string good = correction_unit().to_fll();
  auto with_line = [&](int line, const std::string& replacement) {
    std::string out;
    size_t pos = 0;
    for (int k = 1; pos <= good.size(); ++k) {
      size_t end = good.find('\n', pos);
      if (end == std::string::npos) end = good.size();
      out += (k == line ? replacement : good.substr(pos, end - pos)) + "\n";
      pos = end + 1;
    }
    return out;
  };
  // Line 3 is the range of 'side', line 6 its first term.
  struct Case {
    int line;
    std::string text, expect;
  } cases[] = {
      {3, "  range: -1 one", "range"},
      {3, "  range: 1 -1", "range"},
      {6, "  term: left Linear 0 1", "Linear"},
      {6, "  term: left Gaussian 0 1 1 1", "Gaussian"},
      {6, "  term: left Triangle 0 1", "Triangle"},
      {6, "  term: left Ramp 0 0", "Ramp"},
      {6, "  colour: blue", "colour"},
      {6, "this line has no colon", "key: value"},
      {2, "InputVariable: 9lives", "9lives"},
  };
  for (const auto& c : cases) {
    const std::string e = error_of([&] { FuzzySystem::from_fll(with_line(c.line, c.text)); });
    EXPECT_TRUE(starts_with(e, "fll: line " + std::to_string(c.line) + ":")) << e;
    EXPECT_TRUE(contains(e, c.expect)) << e;
  }
  std::string e = error_of([&] { FuzzySystem::from_fll("Engine: x\nInputVariable: a\n  enabled: true\nOutputVariable: b\n  range: 0 1\n"); });
  EXPECT_TRUE(starts_with(e, "fll: line 2:") && contains(e, "range")) << e;
  e = error_of([&] { FuzzySystem::from_fll(good + "  rule: if side is sideways then correction is Z\n"); });
  EXPECT_TRUE(starts_with(e, "fll: line ") && contains(e, "rules") && contains(e, "'sideways'")) << e;
  e = error_of([&] { FuzzySystem::from_fll("Engine: x\nOutputVariable: b\n  range: 0 1\n  default: none\n"); });
  EXPECT_TRUE(starts_with(e, "fll: line 4:") && contains(e, "default")) << e;
  e = error_of([&] { FuzzySystem::from_fll("Engine: x\nOutputVariable: b\n  range: 0 1\n  aggregation: Minimum\n"); });
  EXPECT_TRUE(starts_with(e, "fll: line 4:") && contains(e, "aggregation 'Minimum'")) << e;
  e = error_of([&] { FuzzySystem::from_fll("Engine: x\nRuleBlock: r\n  implication: Maximum\n"); });
  EXPECT_TRUE(starts_with(e, "fll: line 3:") && contains(e, "implication 'Maximum'")) << e;
  e = error_of([&] { FuzzySystem::from_fll("Engine: x\nRuleBlock: r\n  activation: Highest two\n"); });
  EXPECT_TRUE(starts_with(e, "fll: line 3:") && contains(e, "Highest") && contains(e, "two")) << e;
  e = error_of([&] { FuzzySystem::from_fll("Engine: x\nRuleBlock: r\n  activation: Widest\n"); });
  EXPECT_TRUE(starts_with(e, "fll: line 3:") && contains(e, "activation 'Widest'")) << e;
  e = error_of([&] {
    FuzzySystem::from_fll("Engine: x\nOutputVariable: b\n  range: 0 1\n  defuzzifier: WeightedAverage Tsukamoto\n");
  });
  EXPECT_TRUE(starts_with(e, "fll: line 4:") && contains(e, "Tsukamoto")) << e;
  // WeightedAverage over shapes: fuzzylite takes their membership at the
  // degree, not the centre; refused at the defuzzifier line.
  e = error_of([&] {
    FuzzySystem::from_fll("Engine: x\nOutputVariable: b\n  range: 0 1\n  defuzzifier: WeightedAverage\n"
                          "  term: t Triangle 0 0.5 1\n");
  });
  EXPECT_TRUE(starts_with(e, "fll: line 4:") && contains(e, "WeightedAverage") && contains(e, "'t'")) << e;
  e = error_of([&] {
    FuzzySystem::from_fll("Engine: x\nInputVariable: a\n  range: 0 1\n  term: t Triangle 0 0.5 1\n"
                          "OutputVariable: b\n  range: 0 1\n  defuzzifier: Centroid\n  term: u Triangle 0 0.5 1\n"
                          "RuleBlock: r\n  conjunction: none\n  rule: if a is t and a is t then b is u\n");
  });
  EXPECT_TRUE(starts_with(e, "fll: line 11:") && contains(e, "conjunction is none")) << e;
  e = error_of([&] { FuzzySystem::from_fll("Engine: x\nInputVariable: a\n  enabled: false\n"); });
  EXPECT_TRUE(starts_with(e, "fll: line 3:")) << e;
}

// ---- fuzzylite semantics (FLL as fuzzylite writes it) ----------------------------------

namespace {

// One input x in [0, 2] with a triangle t(0, 1, 2) and a Gaussian g(1, 0.3);
// one output; the rule block and the output's lines are given.
FuzzySystem one_rule(const std::string& output_lines, const std::string& rule,
                     const std::string& block_lines = "") {
  return FuzzySystem::from_fll(
      "Engine: t\nInputVariable: x\n  range: 0 2\n  lock-range: true\n  term: t Triangle 0 1 2\n"
      "  term: g Gaussian 1 0.3\n  term: r Ramp 1 2\nOutputVariable: y\n  range: 0 2\n" +
      output_lines + "RuleBlock: b\n" + block_lines + "  rule: " + rule + "\n");
}

}  // namespace

TEST(FuzzyFuzzylite, NormsAndHedgesByHand) {
  // WeightedSum over one Constant 1 term gives the rule's activation w
  // itself, and WeightedAverage gives 1 for any w > 0.
  const std::string sum = "  defuzzifier: WeightedSum\n  aggregation: Maximum\n  term: one Constant 1\n";
  auto act = [&](const std::string& rule, const std::string& block) {
    FuzzySystem f = one_rule(sum, rule, block);
    double x = 1.25, y;  // t(1.25) = 0.75, r(1.25) = 0.25, both exact in binary
    f.evaluate(&x, &y, f.defuzzifier());
    return y;
  };
  const double a = 0.75, b = 0.25, ab = a * b;
  EXPECT_EQ(act("if x is t then y is one", ""), a);
  EXPECT_EQ(act("if x is very t then y is one", ""), a * a);
  EXPECT_NEAR(act("if x is somewhat t then y is one", ""), std::sqrt(a), 1e-15);
  EXPECT_NEAR(act("if x is extremely t then y is one", ""), 1 - 2 * b * b, 1e-15);
  EXPECT_NEAR(act("if x is seldom r then y is one", ""), std::sqrt(0.5 * b), 1e-15);
  EXPECT_NEAR(act("if x is not very t then y is one", ""), 1 - a * a, 1e-15);
  EXPECT_NEAR(act("if x is very not t then y is one", ""), b * b, 1e-15);
  EXPECT_EQ(act("if x is any then y is one", ""), 1.0);
  EXPECT_EQ(act("if x is not any then y is one", ""), 0.0);
  EXPECT_EQ(act("if x is t then y is very one", ""), a * a);  // a hedge on the consequent
  EXPECT_EQ(act("if x is t then y is one with 0.5", ""), 0.5 * a);
  struct C {
    const char* norm;
    bool conj;
    double want;
  } cases[] = {{"Minimum", true, b},
               {"AlgebraicProduct", true, ab},
               {"BoundedDifference", true, 0.0},
               {"DrasticProduct", true, 0.0},
               {"EinsteinProduct", true, ab / (2 - (a + b - ab))},
               {"HamacherProduct", true, ab / (a + b - ab)},
               {"NilpotentMinimum", true, 0.0},  // a + b = 1 is not > 1
               {"Maximum", false, a},
               {"AlgebraicSum", false, a + b - ab},
               {"BoundedSum", false, 1.0},
               {"DrasticSum", false, 1.0},
               {"EinsteinSum", false, (a + b) / (1 + ab)},
               {"HamacherSum", false, (a + b - 2 * ab) / (1 - ab)},
               {"NilpotentMaximum", false, 1.0},
               {"NormalizedSum", false, 1.0},
               {"UnboundedSum", false, 1.0}};
  for (const auto& c : cases) {
    const std::string block = std::string(c.conj ? "  conjunction: " : "  disjunction: ") + c.norm + "\n";
    const std::string rule = std::string("if x is t ") + (c.conj ? "and" : "or") + " x is r then y is one";
    EXPECT_NEAR(act(rule, block), c.want, 1e-15) << c.norm;
  }
  FuzzySystem f = one_rule("  defuzzifier: WeightedAverage\n  term: one Constant 1\n", "if x is t then y is one");
  double x = 1.25, y = 0;
  f.evaluate(&x, &y, f.defuzzifier());
  EXPECT_EQ(y, 1.0);
  // The canonical text keeps hedges and reads back to the same rule.
  FuzzySystem g = one_rule(sum, "if x is not very t or x is any then y is somewhat one");
  EXPECT_EQ(g.to_fll(), FuzzySystem::from_fll(g.to_fll()).to_fll());
  EXPECT_TRUE(contains(g.to_fll(), "rule: if x is not very t or x is any then y is somewhat one\n")) << g.to_fll();
}

TEST(FuzzyFuzzylite, ActivationMethodsByHand) {
  // Rules of degree t = 0.75, r = 0.25 and g = exp(-0.0625 / 0.18) at x =
  // 1.25, each naming a Constant 1, 10, 100: WeightedSum = sum of degree x
  // constant over the rules the method triggers.
  const double a = 0.75, b = 0.25, c = std::exp(-0.0625 / 0.18);
  auto run = [&](const std::string& activation) {
    FuzzySystem f = FuzzySystem::from_fll(
        "Engine: t\nInputVariable: x\n  range: 0 2\n  term: t Triangle 0 1 2\n  term: g Gaussian 1 0.3\n"
        "  term: r Ramp 1 2\nOutputVariable: y\n  range: 0 2\n  aggregation: none\n  defuzzifier: WeightedSum\n"
        "  term: p Constant 1\n  term: q Constant 10\n  term: s Constant 100\nRuleBlock: b\n  activation: " +
        activation + "\n  rule: if x is t then y is p\n  rule: if x is r then y is q\n  rule: if x is g then y is s\n");
    double x = 1.25, y = 0;
    f.evaluate(&x, &y, f.defuzzifier());
    EXPECT_EQ(FuzzySystem::from_fll(f.to_fll()).to_fll(), f.to_fll()) << activation;
    return y;
  };
  EXPECT_NEAR(run("General"), a + 10 * b + 100 * c, 1e-12);
  EXPECT_NEAR(run("First"), a, 1e-12);
  EXPECT_NEAR(run("First 2 0.5"), a + 100 * c, 1e-12);
  EXPECT_NEAR(run("Last 1 0"), 100 * c, 1e-12);
  EXPECT_NEAR(run("Highest 2"), a + 100 * c, 1e-12);
  EXPECT_NEAR(run("Lowest"), 10 * b, 1e-12);
  EXPECT_NEAR(run("Proportional"), (a + 10 * b + 100 * c) / (a + b + c), 1e-12);
  EXPECT_NEAR(run("Threshold < 0.5"), 10 * b, 1e-12);
  EXPECT_NEAR(run("Threshold >= 0.25"), a + 10 * b + 100 * c, 1e-12);
}

TEST(FuzzyFuzzylite, SampledDefuzzifiersOfAClippedTriangle) {
  // t clipped at 0.5 (x = 0.5 or 1.5) on [0, 2]: a plateau on [0.5, 1.5].
  // Smallest/largest/mean of maximum: 0.5, 1.5, 1 (within one cell); the
  // bisector and the centroid: 1 by symmetry.
  const double dx = 2.0 / 1000;
  struct C { const char* name; double want, tol; } cases[] = {
      {"SmallestOfMaximum", 0.5, dx}, {"LargestOfMaximum", 1.5, dx}, {"MeanOfMaximum", 1.0, dx},
      {"Bisector", 1.0, dx}, {"Centroid", 1.0, 1e-12}};
  for (const auto& c : cases) {
    FuzzySystem f = one_rule(std::string("  defuzzifier: ") + c.name + "\n  aggregation: Maximum\n"
                                 "  term: u Triangle 0 1 2\n  term: v Gaussian 1 0.4\n",
                             "if x is t then y is u", "  implication: AlgebraicProduct\n");
    // AlgebraicProduct scales instead of clipping: the plateau is then a
    // peak; use Minimum for the plateau cases.
    FuzzySystem g = one_rule(std::string("  defuzzifier: ") + c.name + "\n  aggregation: AlgebraicSum\n"
                                 "  term: u Triangle 0 1 2\n  term: v Gaussian 1 0.4\n",
                             "if x is t then y is u");
    double x = 0.5, y = 0;
    g.evaluate(&x, &y, g.defuzzifier());
    EXPECT_NEAR(y, c.want, c.tol) << c.name;
    f.evaluate(&x, &y, f.defuzzifier());
    EXPECT_NEAR(y, 1.0, c.tol) << c.name << " (scaled peak at 1)";
  }
}

TEST(FuzzyFuzzylite, SampledCentroidMatchesADenseIntegral) {
  // A Gaussian output with AlgebraicSum aggregation: our midpoint rule at
  // resolution 200 against an independent 2e5-point trapezoid integral.
  FuzzySystem f = one_rule("  defuzzifier: Centroid 200\n  aggregation: AlgebraicSum\n  term: u Gaussian 0.6 0.3\n"
                           "  term: w Bell 1.5 0.2 2\n",
                           "if x is t then y is u and y is w", "  implication: AlgebraicProduct\n");
  const double x = 0.8, d = 0.8;  // t(0.8) = 0.8
  double y = 0;
  f.evaluate(&x, &y, f.defuzzifier());
  auto mu = [&](double v) {
    const double a = d * std::exp(-(v - 0.6) * (v - 0.6) / (2 * 0.09));
    const double b = d / (1 + std::pow(std::fabs((v - 1.5) / 0.2), 4.0));
    return a + b - a * b;
  };
  double num = 0, den = 0;
  const int n = 200000;
  for (int i = 0; i <= n; ++i) {
    const double v = 2.0 * i / n, wgt = (i == 0 || i == n) ? 0.5 : 1.0;
    num += wgt * v * mu(v);
    den += wgt * mu(v);
  }
  EXPECT_NEAR(y, num / den, 2e-4);  // midpoint rule error at 200 cells of a smooth set
}

TEST(FuzzyFuzzylite, DefaultNanLockPreviousAndLockRange) {
  FuzzySystem f = one_rule("  defuzzifier: Centroid\n  default: nan\n  lock-previous: true\n  term: u Triangle 0 1 2\n",
                           "if x is r then y is u");
  double x = 0.5, y = 0;
  EXPECT_FALSE(f.evaluate(&x, &y, f.defuzzifier()));  // r(0.5) = 0: nothing fires, no previous
  EXPECT_TRUE(std::isnan(y));
  x = 1.5;
  EXPECT_TRUE(f.evaluate(&x, &y, f.defuzzifier()));
  EXPECT_NEAR(y, 1.0, 1e-12);
  x = 0.2;
  f.evaluate(&x, &y, f.defuzzifier());
  EXPECT_NEAR(y, 1.0, 1e-12);  // locked to the previous value
  // lock-range clamps a weighted result outside the range.
  FuzzySystem g = one_rule("  defuzzifier: WeightedAverage\n  lock-range: true\n  term: far Constant 5\n",
                           "if x is t then y is far");
  x = 1.0;
  g.evaluate(&x, &y, g.defuzzifier());
  EXPECT_EQ(y, 2.0);
  FuzzySystem h = one_rule("  defuzzifier: WeightedAverage\n  term: far Constant 5\n", "if x is t then y is far");
  h.evaluate(&x, &y, h.defuzzifier());
  EXPECT_EQ(y, 5.0);
}

TEST(FuzzyFuzzylite, ChainedOutputPropositionsAndTermKinds) {
  // "if y is u then z is ..." reads u's activation so far.
  FuzzySystem f = FuzzySystem::from_fll(
      "Engine: c\nInputVariable: x\n  range: 0 1\n  term: a Ramp 0 1\n"
      "OutputVariable: y\n  range: 0 1\n  defuzzifier: WeightedSum\n  term: u Constant 1\n"
      "OutputVariable: z\n  range: 0 1\n  defuzzifier: WeightedSum\n  term: v Constant 1\n"
      "RuleBlock:\n  rule: if x is a then y is u\n  rule: if y is very u then z is v\n");
  double x = 0.4, yz[2];
  f.evaluate(&x, yz, f.defuzzifier());
  EXPECT_NEAR(yz[0], 0.4, 1e-15);
  EXPECT_NEAR(yz[1], 0.16, 1e-15);
  EXPECT_FALSE(f.fast_path());
  EXPECT_TRUE(correction_unit().fast_path());
  EXPECT_TRUE(FuzzySystem::from_fll(correction_unit().to_fll()).fast_path());
  // Term kinds against their formulas at a few points.
  FuzzySystem k = FuzzySystem::from_fll(
      "Engine: k\nInputVariable: x\n  range: -10 10\n"
      "  term: a Bell 1 2 3\n  term: b Sigmoid 1 2\n  term: c ZShape 0 2\n  term: d SShape 0 2\n"
      "  term: e Cosine 1 4\n  term: f Spike 1 2\n  term: g Concave 1 2\n  term: h Discrete 0 0 1 1 2 0.5\n"
      "  term: i GaussianProduct 0 1 2 1\n  term: j PiShape 0 1 2 3\n  term: l Rectangle 0 1 0.5\n"
      "  term: m SigmoidDifference 0 2 2 2\n  term: n SigmoidProduct 0 2 -2 2\n  term: o Binary 1 5\n"
      "  term: p Triangle 0 1 2 0.5\n  term: q SemiEllipse 0 2\n  term: s Arc 1 2\n  term: u Arc 2 1\n"
      "  term: w Binary 1 -inf\n");
  const double v = 1.5;
  auto m = [&](const char* t) { return k.membership("x", t, v); };
  auto sg = [](double z) { return 1 / (1 + std::exp(-z)); };
  EXPECT_NEAR(m("a"), 1 / (1 + std::pow(0.25, 6)), 1e-15);
  EXPECT_NEAR(m("b"), sg(2 * 0.5), 1e-15);
  EXPECT_NEAR(m("c"), 2 * 0.25 * 0.25, 1e-15);
  EXPECT_NEAR(m("d"), 1 - 2 * 0.25 * 0.25, 1e-15);
  EXPECT_NEAR(m("e"), 0.5 * (1 + std::cos(0.5 * std::acos(-1.0) * 0.5)), 1e-15);
  EXPECT_NEAR(m("f"), std::exp(-2.5), 1e-15);
  EXPECT_NEAR(m("g"), 1.0 / (4 - 1 - 1.5), 1e-15);
  EXPECT_NEAR(m("h"), 0.75, 1e-15);
  EXPECT_NEAR(m("i"), 1.0, 1e-15);
  EXPECT_NEAR(m("j"), 1.0 * 1.0, 1e-15);
  EXPECT_NEAR(m("l"), 0.0, 0);  // height 0.5 of a rectangle ending at 1
  EXPECT_NEAR(k.membership("x", "l", 0.5), 0.5, 0);
  EXPECT_NEAR(m("m"), std::fabs(sg(3) - sg(-1)), 1e-15);
  EXPECT_NEAR(m("n"), sg(3) * sg(1), 1e-15);
  EXPECT_NEAR(m("o"), 1.0, 0);
  EXPECT_NEAR(m("p"), 0.25, 1e-15);
  EXPECT_NEAR(m("q"), std::sqrt(0.75), 1e-15);
  EXPECT_NEAR(m("s"), std::sqrt(0.75), 1e-15);
  EXPECT_NEAR(m("u"), std::sqrt(0.75), 1e-15);
  EXPECT_NEAR(k.membership("x", "s", 2.5), 1.0, 0);  // an Arc is 1 beyond its end
  EXPECT_NEAR(k.membership("x", "u", 0.5), 1.0, 0);
  EXPECT_NEAR(m("w"), 0.0, 0);                        // Binary 1 -inf: 1 for x <= 1
  EXPECT_NEAR(k.membership("x", "w", 1.0), 1.0, 0);
  // Every kind (and the height) survives to_fll -> from_fll.
  EXPECT_EQ(FuzzySystem::from_fll(k.to_fll()).to_fll(), k.to_fll());
}

TEST(FuzzyFll, CentreOfSetsExportsAsConstantsWithTheirShapes) {
  const std::string t = correction_unit().to_fll();
  EXPECT_TRUE(contains(t, "  defuzzifier: WeightedAverage\n")) << t;
  EXPECT_TRUE(contains(t, "  term: BN Constant -1  # motionlab: Ramp -0.75 -1\n")) << t;
  FuzzySystem g = FuzzySystem::from_fll(t);
  EXPECT_TRUE(g.fast_path());
  EXPECT_EQ(g.outputs()[0].terms[0].kind, TermKind::left_shoulder);
  // A Constant that is not its shape's centre is refused.
  std::string bad = t;
  bad.replace(bad.find("BN Constant -1 "), 15, "BN Constant -0.9 ");
  const std::string e = error_of([&] { FuzzySystem::from_fll(bad); });
  EXPECT_TRUE(starts_with(e, "fll: line ") && contains(e, "centre")) << e;
}

// ---- allocation-free evaluation ------------------------------------------------------

#if MOTIONLAB_COUNTS_ALLOCATIONS
TEST(Fuzzy, EvaluationAllocatesNothing) {
  FuzzySystem general = FuzzySystem::from_fll(
      "Engine: g\nInputVariable: x\n  range: -1 1\n  term: a Gaussian 0 0.5\n  term: b Ramp -1 1\n"
      "InputVariable: x2\n  range: 0 1\n  term: c Bell 0.5 0.2 2\n"
      "InputVariable: x3\n  range: 0 1\n  term: d Triangle 0 0.5 1\n"
      "OutputVariable: y\n  range: 0 1\n  aggregation: AlgebraicSum\n  defuzzifier: Bisector 300\n"
      "  default: nan\n  lock-previous: true\n  term: u Gaussian 0.3 0.1\n  term: v Sigmoid 0.6 10\n"
      "RuleBlock:\n  conjunction: AlgebraicProduct\n  implication: AlgebraicProduct\n"
      "  rule: if x is very a and x2 is c then y is u\n  rule: if x is b or x3 is not d then y is v\n");
  for (FuzzySystem f : {correction_unit(), mixed_system(), general}) {
    std::vector<double> in(f.num_inputs(), 0.3), out(f.num_outputs());
    MatX X = MatX::Constant(20, f.num_inputs(), 0.4);
    MatX Y(20, f.num_outputs());
    const long n = motionlab_test::allocations_in([&] {
      for (int k = 0; k < 100; ++k) {
        in[0] = -1.0 + 0.02 * k;
        f.evaluate(in.data(), out.data(), Defuzzifier::centre_of_sets);
        f.evaluate(in.data(), out.data(), Defuzzifier::centroid);
      }
      f.evaluate_batch(X.data(), 20, 1, 20, Y.data(), 1, 20, Defuzzifier::centroid);
    });
    EXPECT_EQ(n, 0);
  }
}
#endif

// ---- data files: the FLL of the unit and the golden table ------------------------------

namespace {

std::string repo_file(const std::string& rel) {
  std::string here = __FILE__;  // <repo>/tests/cpp/test_fuzzy.cpp
  const std::string root = here.substr(0, here.rfind("/tests/cpp/"));
  std::ifstream in(root + "/" + rel);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(FuzzyData, FllFileIsTheCorrectionUnit) {
  const std::string text = repo_file("data/p000/correction_unit.fll");
  ASSERT_FALSE(text.empty());
  FuzzySystem f = FuzzySystem::from_fll(text);
  EXPECT_EQ(f.to_fll(), correction_unit().to_fll());
}

TEST(FuzzyData, GoldenTableFromAnIndependentReference) {
  // tests/data/fuzzy/correction_unit_golden.csv: computed by a pure-numpy
  // Mamdani (centroid by dense sampling), not by this engine.
  std::istringstream in(repo_file("tests/data/fuzzy/correction_unit_golden.csv"));
  FuzzySystem f = correction_unit();
  std::string line;
  int rows = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 's') continue;
    double v[6];
    char comma;
    std::istringstream ls(line);
    ls >> v[0] >> comma >> v[1] >> comma >> v[2] >> comma >> v[3] >> comma >> v[4] >> comma >> v[5];
    ASSERT_FALSE(ls.fail()) << line;
    double out;
    EXPECT_EQ(f.evaluate(v, &out, Defuzzifier::centre_of_sets), v[5] != 0.0) << line;
    EXPECT_NEAR(out, v[3], 1e-11) << line;
    f.evaluate(v, &out, Defuzzifier::centroid);
    EXPECT_NEAR(out, v[4], 1e-8) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 135);
}

TEST(FuzzyFll, GarbageNeverCrashes) {
  // Random edits of a valid FLL text and of rule lines: each either parses
  // or throws std::invalid_argument (nothing else, no crash).
  const std::string good = mixed_system().to_fll();
  const std::string alphabet = "abcxyz019.-+:()# \n\tisnotandorthenifwith";
  std::mt19937_64 rng(13);
  int parsed = 0, rejected = 0;
  for (int k = 0; k < 3000; ++k) {
    std::string t = good;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      const size_t at = rng() % t.size();
      switch (rng() % 3) {
        case 0: t.erase(at, 1 + rng() % 8); break;
        case 1: t.insert(at, 1, alphabet[rng() % alphabet.size()]); break;
        case 2: t[at] = alphabet[rng() % alphabet.size()]; break;
      }
    }
    try {
      FuzzySystem f = FuzzySystem::from_fll(t);
      std::vector<double> in(f.num_inputs(), 0.5), out(f.num_outputs());
      f.evaluate(in.data(), out.data(), Defuzzifier::centroid);
      ++parsed;
    } catch (const std::invalid_argument& e) {
      const std::string m = e.what();
      EXPECT_TRUE(starts_with(m, "fll: line ")) << m;
      ++rejected;
    }
  }
  EXPECT_GT(parsed, 20);  // most random edits break the text, some survive
  EXPECT_GT(rejected, 1000);
  FuzzySystem f = mixed_system();
  EXPECT_TRUE(starts_with(error_of([&] { f.add_rules("if " + std::string(100000, '(') + "a is lo then u is n"); }),
                          "rules: line 1: too deeply nested"));
  EXPECT_TRUE(starts_with(error_of([&] { f.add_rules("if " + std::string(1000, 'n') + " then u is n"); }), "rules"));
}
