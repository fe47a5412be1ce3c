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
#include <optional>
#include <random>
#include <vector>

#include "motionlab/common.hpp"
#include "motionlab/objective.hpp"
#include "motionlab/option_table.hpp"
#include "motionlab/random.hpp"  // rnd:: portable draws

namespace motionlab {

enum class Selection { tournament, roulette };
// single_point / uniform recombine bits (binary) or genes (real); blend is
// BLX-alpha and only meaningful for real coding.
enum class Crossover { single_point, uniform, blend };
enum class Coding { binary, real };
// "tournament", "single_point", "binary" ... (the option tables' names).
const char* to_string(Selection s);
const char* to_string(Crossover c);
const char* to_string(Coding c);

struct GAOptions {
  int population = 30;
  int generations = 25;
  Selection selection = Selection::tournament;
  int tournament_size = 2;
  // Unset: what the coding is built for, blend (BLX-alpha) for real coding
  // and single_point for binary coding (docs/models/p000.md, p003.md).
  std::optional<Crossover> crossover;
  double crossover_prob = 0.9;
  // Binary single-point crossover cuts only between substrings (variables)
  // when true, anywhere between two bits when false (or with one variable).
  bool cut_at_substring = true;
  // Binary: probability per bit, unset means 1/(total bits).
  // Real: probability per gene, unset means 1/dim.
  std::optional<double> mutation_prob;
  // Real: Gaussian sigma as a fraction of (upper - lower).
  double mutation_sigma = 0.1;
  double blend_alpha = 0.5;
  int elites = 1;
  // Stop early once the best cost is <= target_cost.
  double target_cost = -std::numeric_limits<double>::infinity();
  std::uint64_t seed = 0;
};

// The options each coding accepts, with ranges, defaults and docs (the one
// contract of GA.real / GA.binary keywords and ml_ga's name/value pairs).
// Real coding refuses cut_at_substring; binary coding refuses mutation_sigma
// and blend_alpha, and its rules refuse blend crossover.
const OptionTable<GAOptions>& ga_option_table(Coding coding);

// Throws std::invalid_argument naming the offending field ("population", ...):
// the coding's table.
void validate(const GAOptions& opt, Coding coding);

// The options with every unset optional replaced by what it means for this
// coding and chromosome: crossover blend (real) or single_point (binary),
// mutation_prob 1 / genes (genes = dim, or n_vars * bits).
GAOptions resolved(const GAOptions& opt, Coding coding, Eigen::Index genes);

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

// The buffers of one run. A workspace reused for runs of the same sizes
// makes the generation loop allocation-free; GeneticAlgorithm::run without
// one uses a workspace of the calling thread.
struct GAWorkspace {
  std::mt19937_64 rng;
  // Binary chromosomes of at most 64 bits are packed into one word each, bit
  // i of the chromosome at word bit 63 - i, so a substring is one shift and
  // mask away; longer chromosomes use one byte per bit (chrom).
  std::vector<std::uint64_t> word, child_word;   // binary, packed: one per individual
  std::vector<std::uint8_t> chrom, child_chrom;  // binary, unpacked: pop x (n*bits)
  MatX X, childX;                                // dim x pop, decoded / real genes
  VecX cost, child_cost;
  std::vector<int> parents, order;
  VecX weights;
  // Cumulative Binomial(genes, p) table (as 32-bit thresholds) for the
  // number of mutated genes per child (used when genes <= 64), cached for
  // the last (genes, p).
  std::uint64_t flip_cdf[65] = {};
  Eigen::Index flip_genes = -1;
  double flip_p = -1.0;
  bool busy = false;  // a run is using it (a cost that itself runs a GA)
};

// A GA's configuration: coding, sizes, bounds and options. run() is const
// and returns its result by value, so one GA can run in several threads at
// once, each with its own workspace.
class GeneticAlgorithm {
 public:
  // Binary: n variables of `bits` bits each (see the file comment).
  static GeneticAlgorithm binary(int n_vars, int bits, const VecX& scale,
                                 const GAOptions& opt = {});
  // Real-coded inside [lower, upper] (clipped). An unset opt.crossover is
  // blend (BLX-alpha); single_point and uniform swap whole genes.
  static GeneticAlgorithm real(const VecX& lower, const VecX& upper, const GAOptions& opt = {});

  // Runs with options().seed unless a seed is given. Same seed, same result.
  GAResult run(const Objective& cost) const;
  GAResult run(const Objective& cost, std::uint64_t seed) const;
  GAResult run(const Objective& cost, std::uint64_t seed, GAWorkspace& ws) const;

  GAOptions& options() { return opt_; }
  const GAOptions& options() const { return opt_; }
  // The options with the coding's meaning of every unset optional.
  GAOptions resolved_options() const { return resolved(opt_, coding_, genes()); }
  Eigen::Index dim() const { return n_; }
  // Genes per chromosome: n_vars * bits (binary) or dim (real).
  Eigen::Index genes() const { return coding_ == Coding::binary ? n_ * bits_ : n_; }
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
  void build_tables();
  void prepare(GAWorkspace& ws, int population) const;

  Coding coding_ = Coding::real;
  Eigen::Index n_ = 0;
  int bits_ = 0;
  VecX scale_, lower_, upper_;
  GAOptions opt_;
  bool packed_ = false;  // binary chromosomes of <= 64 bits, one word each
  // Packed with bits <= 8: value of every substring of every variable
  // (n x 2^bits), so decoding is one table load per variable.
  std::vector<double> substring_value_;
};

}  // namespace motionlab
