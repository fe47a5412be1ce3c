// Cuckoo optimisation: COA, MCOA and EMCOA (docs/models/p003.md, steps 1-8,
// defaults of the paper's table 2). Minimises an Objective inside a box.
//
// One iteration on the current habitats (cuckoos) with known costs:
//  2. eggs per cuckoo from a Boltzmann share of the costs, normalised to
//     [0, 1] over the population first (c' = (c - c_min)/(c_max - c_min)):
//        n_i = round((max_eggs - min_eggs) exp(-c'_i) / sum_j exp(-c'_j) + min_eggs)
//  3. egg-laying radius per coordinate ELR_i = alpha (n_i / n_total) (upper - lower);
//     each egg is uniform inside the ellipsoid of those radii around its
//     mother (uniform in the unit ball, then scaled), clipped to the box.
//  4. mothers and eggs compete: the max_population best survive.
//  5. k-means (k = clusters, seeded from the run's generator, a fixed number
//     of Lloyd iterations, in box-normalised coordinates) groups the
//     survivors; the best group has the lowest mean cost. x_best is the best
//     survivor overall.
//  6. immigration of every survivor except x_best, per coordinate, in one
//     of two forms (CuckooOptions::immigration):
//       eq3     x <- x + MC * U(0,1) * min(|x - upper|, |x - lower|) * (x_best - x)
//               (the paper's eq. 3: the factor shrinks the step near the
//               box's faces; in the variables' units, so it also scales it)
//       direct  x <- x + MC * U(0,1) * (x_best - x)
//               (Rajabioun's form, without the factor)
//     then clipped, with MC by variant (below); the U(0,1) is a fresh draw
//     per coordinate. docs/models/p003.md gives the measured effect of each.
//  7. mutation x <- x + sigma N(0,1) per coordinate, clipped (MCOA, EMCOA).
//  8. evaluate the moved habitats; stop after max_iterations, when the
//     population variance is below variance_tol, or at target_cost.
// x_best itself is neither moved nor mutated (as in Rajabioun's original
// code, where the goal habitat is re-inserted), so the best cost never rises.
//
// Variants (our reading of docs/models/p003.md and the papers it cites):
//  coa    Rajabioun's original COA: no mutation step; each cuckoo flies a
//         random fraction lambda = MC * U(0,1) of the way to the goal with
//         MC = 2 by default (lambda in (0, 2), i.e. it may overshoot the goal,
//         the original's exploration; the deviation angle of the 2-D
//         description is not used in n dimensions).
//  mcoa   mutated COA: fixed MC = 0.8 (the paper's baseline) plus step 7.
//  emcoa  MCOA with the non-uniform MC of eq. 5-6: for each coordinate, with
//         Q1, Q3 the quartiles (linear interpolation) of that coordinate over
//         the best group and IQR = Q3 - Q1, a coordinate inside the fences
//         [Q1 - 1.5 IQR, Q3 + 1.5 IQR] uses the small coefficient
//         |1 - U/b|^b, outside the large one |1 - U/b|^(-b-1), capped at
//         mc_cap; U is a fresh U(0,1) per coordinate.
//
// Evaluation count (exact): population for the initial habitats, then per
// iteration n_total eggs + (survivors - 1) moved habitats.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "motionlab/objective.hpp"
#include "motionlab/option_table.hpp"
#include "motionlab/random.hpp"

namespace motionlab {

enum class CuckooVariant { coa, mcoa, emcoa };
// Why a run stopped: completed = it used its iteration budget, the normal end
// of an optimiser that has no stopping test of its own; converged = the
// habitats' variance fell below variance_tol; target_reached = the best cost
// fell to target_cost.
enum class CuckooStatus { completed, converged, target_reached };
const char* to_string(CuckooStatus s);
// Form of the immigration step 6 (see above).
enum class CuckooImmigration { eq3, direct };

// "eq3" / "direct"; anything else is std::invalid_argument naming `immigration`.
CuckooImmigration parse_cuckoo_immigration(const std::string& name);
const char* to_string(CuckooImmigration m);

struct CuckooOptions {
  int population = 14;     // N_pop, initial habitats
  int max_eggs = 6;        // n_max
  int min_eggs = 3;        // n_min
  double alpha = 5.0;      // egg-laying radius factor
  double sigma = 0.09;     // mutation step (absolute, in the variables' units)
  double b = 1.0;          // EMCOA non-uniformity, in (0.5, 2]
  std::optional<double> motion_coefficient;  // COA/MCOA MC; unset: 2 (coa) or 0.8 (mcoa)
  double mc_cap = 10.0;    // EMCOA cap on the large coefficient
  std::optional<int> max_population;  // N_max survivors; unset: 2 * population
  int clusters = 3;        // k of k-means
  int kmeans_iterations = 10;
  int max_iterations = 100;
  // Stop when the mean over coordinates of var(x_i) / (upper_i - lower_i)^2
  // over the habitats falls below this (0 disables the test).
  double variance_tol = 1e-12;
  double target_cost = -std::numeric_limits<double>::infinity();
  std::uint64_t seed = 0;
  // direct by default: eq3 measured worse on the paper-003 maps (docs/models/p003.md).
  CuckooImmigration immigration = CuckooImmigration::direct;
};

// The options each variant accepts, with ranges, defaults and docs (the one
// contract of the Python keywords and the Octave name/value pairs). COA
// refuses sigma, b and mc_cap; EMCOA refuses motion_coefficient.
const OptionTable<CuckooOptions>& cuckoo_option_table(CuckooVariant variant);
// "COA", "MCOA", "EMCOA".
const char* to_string(CuckooVariant v);

// Throws std::invalid_argument naming the offending field (the variant's table).
void validate(const CuckooOptions& opt, CuckooVariant variant = CuckooVariant::emcoa);

// The options with every unset optional replaced by what it means for this
// variant (max_population = 2 * population, motion_coefficient 2 or 0.8).
CuckooOptions resolved(const CuckooOptions& opt, CuckooVariant variant);

struct CuckooResult {
  CuckooStatus status = CuckooStatus::completed;
  VecX best;
  double best_cost = std::numeric_limits<double>::infinity();
  std::int64_t evaluations = 0;
  int iterations = 0;
  // Best cost so far after each iteration; entry 0 = initial habitats, so
  // history.size() == iterations + 1. Never increases.
  std::vector<double> history;
  // Mean motion coefficient used in each iteration's immigration
  // (size iterations; for COA/MCOA the constant MC).
  std::vector<double> mc_history;
};

// EMCOA motion coefficient (eq. 5-6): |1 - U/b|^b inside the fences,
// min(|1 - U/b|^(-b-1), cap) outside. U in [0, 1], b > 0, cap > 0.
// b = 1, U = 0.5: 0.5 inside, 4 outside.
double emcoa_motion_coefficient(double U, double b, bool inside_fences, double cap = 10.0);

// One coordinate's immigration (step 6) before clipping, with the motion
// coefficient mc and the uniform draw u given: eq3
// x + mc u min(|x - upper|, |x - lower|) (best - x), direct x + mc u (best - x).
// Box [0, 10], mc = 0.8, u = 0.5: x = 4, best = 1 gives eq3 -0.8 (factor
// 4: in metres the step can overshoot, then the clip acts), direct 2.8.
double cuckoo_immigrate(double x, double best, double lower, double upper, double mc, double u,
                        CuckooImmigration form);

// The buffers of one run. A workspace reused for runs of the same sizes
// makes the iteration loop allocation-free; CuckooOptimizer::run without one
// uses a workspace of the calling thread.
struct CuckooWorkspace {
  std::mt19937_64 rng;
  MatX H;           // dim x max_population habitats
  VecX hc;          // their costs
  MatX pool;        // dim x (max_population + eggs): mothers then eggs
  VecX pool_c;
  MatX eggs;        // dim x max eggs
  VecX egg_c;
  std::vector<int> n_eggs, order, label, count;
  MatX centres;     // dim x clusters (normalised coordinates)
  VecX group_cost;
  VecX q_buf, lo_fence, hi_fence, w;
  Eigen::Index eggs_cap = 0;
  bool busy = false;  // a run is using it (a cost that itself runs an optimiser)
};

// An optimiser's configuration: bounds, variant and options. run() is const
// and returns its result by value, so one optimiser can run in several
// threads at once, each with its own workspace.
class CuckooOptimizer {
 public:
  CuckooOptimizer(const VecX& lower, const VecX& upper, CuckooVariant variant,
                  const CuckooOptions& opt = {});

  CuckooResult run(const Objective& cost) const;
  CuckooResult run(const Objective& cost, std::uint64_t seed) const;
  CuckooResult run(const Objective& cost, std::uint64_t seed, CuckooWorkspace& ws) const;

  CuckooOptions& options() { return opt_; }
  const CuckooOptions& options() const { return opt_; }
  CuckooVariant variant() const { return variant_; }
  Eigen::Index dim() const { return lower_.size(); }
  const VecX& lower() const { return lower_; }
  const VecX& upper() const { return upper_; }
  // The MC used by COA/MCOA with these options.
  double fixed_motion_coefficient() const;

 private:
  void prepare(CuckooWorkspace& ws, const CuckooOptions& o) const;
  void kmeans(CuckooWorkspace& ws, Eigen::Index m) const;

  VecX lower_, upper_, range_;
  CuckooVariant variant_;
  CuckooOptions opt_;
};

// One-shot convenience form.
CuckooResult cuckoo_optimize(const Objective& cost, const VecX& lower, const VecX& upper,
                             CuckooVariant variant, const CuckooOptions& opt = {});

}  // namespace motionlab
