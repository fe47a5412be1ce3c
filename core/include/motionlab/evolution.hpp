// A generic genetic algorithm (docs/models/p000.md; also used for the via-point
// paths of docs/models/p003.md). The cost is MINIMISED; it is evaluated in batches, one
// candidate per column, so a native cost can vectorise and a Python cost is
// called once per generation.
//
// Two codings:
//   binary  n variables, each a substring of `bits` bits. The first bit of a
//           substring is the sign (1 = negative), the remaining bits-1 bits
//           are an unsigned magnitude u, most significant bit first, and
//           value_i = (+/-) u * scale_i, so |value_i| <= (2^(bits-1)-1)*scale_i.
//   real    one double per variable inside [lower, upper]; blend (BLX-alpha)
//           crossover and Gaussian mutation, both clipped to the box.
//
// One generation: the `elites` best individuals of the previous generation
// survive unchanged (so with elites >= 1 the best cost never increases);
// the other population - elites places are filled by children: parents are
// selected (tournament or roulette), recombined in pairs with probability
// crossover_prob, mutated, and the children are evaluated in one batch.
//
// Roulette on a minimisation: individual i gets the weight
//   w_i = (c_max - c_i) + (c_max - c_min) / population
// over the finite costs (an infinite cost gets weight 0; all equal or all
// infinite -> uniform choice), so the worst still has a small chance.
//
// Evaluation count (exact): the initial population costs `population`
// evaluations and every generation evaluates its population - elites new
// children (elites are copied with their known cost, never re-evaluated):
//   evaluations = population + generations_run * (population - elites).
// An early stop at target_cost reduces generations_run.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <random>
#include <vector>

#include "motionlab/common.hpp"
#include "motionlab/objective.hpp"
#include "motionlab/random.hpp"  // rnd:: portable draws

namespace motionlab {

enum class Selection { tournament, roulette };
// single_point / uniform recombine bits (binary) or genes (real); blend is
// BLX-alpha and only meaningful for real coding.
enum class Crossover { single_point, uniform, blend };
enum class Coding { binary, real };

struct GAOptions {
  int population = 30;
  int generations = 25;
  Selection selection = Selection::tournament;
  int tournament_size = 2;
  Crossover crossover = Crossover::single_point;
  double crossover_prob = 0.9;
  // Binary single-point crossover cuts only between substrings (variables)
  // when true, anywhere between two bits when false (or with one variable).
  bool cut_at_substring = true;
  // Binary: probability per bit, < 0 means 1/(total bits).
  // Real: probability per gene, < 0 means 1/dim.
  double mutation_prob = -1.0;
  // Real: Gaussian sigma as a fraction of (upper - lower).
  double mutation_sigma = 0.1;
  double blend_alpha = 0.5;
  int elites = 1;
  // Stop early once the best cost is <= target_cost.
  double target_cost = -std::numeric_limits<double>::infinity();
  std::uint64_t seed = 0;
};

// Throws std::invalid_argument naming the offending field ("population", ...).
void validate(const GAOptions& opt, Coding coding);

// Why a run stopped: completed = all generations ran (the normal end: a GA
// has no convergence test), target_reached = the best cost fell to
// target_cost.
enum class GAStatus { completed, target_reached };
const char* to_string(GAStatus s);

struct GAResult {
  GAStatus status = GAStatus::completed;
  // Best individual ever evaluated (decoded for binary) and its cost.
  VecX best;
  double best_cost = std::numeric_limits<double>::infinity();
  // Best cost of each generation's population; entry 0 belongs to the
  // initial population, so history.size() == generations + 1. With
  // elites >= 1 it never increases.
  std::vector<double> history;
  std::int64_t evaluations = 0;
  int generations = 0;  // generations actually run (fewer on an early stop)
};

class GeneticAlgorithm {
 public:
  // Binary: n variables of `bits` bits each (see the file comment).
  static GeneticAlgorithm binary(int n_vars, int bits, const VecX& scale,
                                 const GAOptions& opt = {});
  // Real-coded inside [lower, upper] (clipped). opt.crossover is used as
  // given: set Crossover::blend for BLX-alpha (the Python and Octave front
  // ends default to blend for real coding; GAOptions' default single_point
  // suits the binary coding of docs/models/p000.md).
  static GeneticAlgorithm real(const VecX& lower, const VecX& upper, const GAOptions& opt = {});

  // Runs with options().seed unless a seed is given. Reuses internal buffers:
  // a second run with the same sizes allocates nothing in the generation loop.
  // The returned reference stays valid until the next run. One object must
  // not run in two threads at once (use one GA per thread).
  const GAResult& run(const Objective& cost);
  const GAResult& run(const Objective& cost, std::uint64_t seed);

  GAOptions& options() { return opt_; }
  const GAOptions& options() const { return opt_; }
  Eigen::Index dim() const { return n_; }
  Coding coding() const { return coding_; }
  int bits() const { return bits_; }
  const VecX& scale() const { return scale_; }
  const VecX& lower() const { return lower_; }
  const VecX& upper() const { return upper_; }
  // Largest |value_i| a binary chromosome can encode: (2^(bits-1)-1)*scale_i.
  VecX max_abs() const;

  // Decoding helper for binary chromosomes: n_vars*bits entries, each 0 or 1.
  VecX decode(const std::vector<std::uint8_t>& bits) const;
  // Allocation-free form: one chromosome of n*bits bytes into out (size n).
  void decode_into(const std::uint8_t* chrom, Eigen::Ref<VecX> out) const;

 private:
  GeneticAlgorithm() = default;
  void prepare();
  void evaluate_population(const Objective& cost, Eigen::Index first, Eigen::Index count,
                           MatX& X, VecX& c);

  Coding coding_ = Coding::real;
  Eigen::Index n_ = 0;
  int bits_ = 0;
  VecX scale_, lower_, upper_;
  GAOptions opt_;
  GAResult result_;

  // Work buffers, sized once per (population, dim).
  // Binary chromosomes of at most 64 bits are packed into one word each, bit
  // i of the chromosome at word bit 63 - i, so a substring is one shift and
  // mask away; longer chromosomes use one byte per bit (chrom_).
  bool packed_ = false;
  std::vector<std::uint64_t> word_, child_word_;   // binary, packed: one per individual
  std::vector<std::uint8_t> chrom_, child_chrom_;  // binary, unpacked: pop x (n*bits)
  // Packed with bits <= 8: value of every substring of every variable
  // (n x 2^bits), so decoding is one table load per variable.
  std::vector<double> substring_value_;
  MatX X_, childX_;                                // dim x pop, decoded / real genes
  VecX cost_, child_cost_;
  std::vector<int> parents_, order_;
  VecX weights_;
  std::mt19937_64 rng_;
  int prepared_pop_ = -1, prepared_generations_ = -1;
  // Cumulative Binomial(genes, p) table (as 32-bit thresholds) for the
  // number of mutated genes per child (used when genes <= 64), cached for
  // the last (genes, p).
  std::uint64_t flip_cdf_[65] = {};
  Eigen::Index flip_genes_ = -1;
  double flip_p_ = -1.0;
};

}  // namespace motionlab
