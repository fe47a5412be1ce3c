#include "motionlab/evolution.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

namespace motionlab {

const char* to_string(GAStatus s) { return s == GAStatus::completed ? "completed" : "target_reached"; }


const char* to_string(Selection s) { return s == Selection::tournament ? "tournament" : "roulette"; }
const char* to_string(Crossover c) {
  return c == Crossover::single_point ? "single_point" : c == Crossover::uniform ? "uniform" : "blend";
}
const char* to_string(Coding c) { return c == Coding::binary ? "binary" : "real"; }

namespace {

OptionTable<GAOptions> make_table(Coding coding) {
  using O = GAOptions;
  const bool bin = coding == Coding::binary;
  OptionTable<O> t(bin ? "GA.binary" : "GA.real");
  // The upper bound of population limits what gets allocated, so a typo is an
  // error rather than bad_alloc.
  t.add("population", &O::population, "individuals per generation", within(2, 1000000))
      .add("generations", &O::generations, "generations to run", non_negative())
      .choice("selection", &O::selection, {"tournament", "roulette"}, "how parents are picked")
      .add("tournament_size", &O::tournament_size, "contenders per tournament", at_least(1))
      .choice("crossover", &O::crossover, {"single_point", "uniform", "blend"},
              bin ? "recombination of two parents' bits (blend needs real coding)"
                  : "recombination of two parents' genes (blend: BLX-alpha)",
              bin ? "'single_point'" : "'blend'")
      .add("crossover_prob", &O::crossover_prob, "probability that a pair recombines", within(0, 1));
  if (bin) {
    t.add("cut_at_substring", &O::cut_at_substring, "single-point cuts fall between variables only")
        .add("mutation_prob", &O::mutation_prob, "bit-flip probability per bit", within(0, 1),
             "1 / (n_vars * bits)")
        .refuse("mutation_sigma", "binary coding flips bits; mutation_sigma is the real coding's Gaussian step")
        .refuse("blend_alpha", "binary coding has no blend crossover (blend_alpha is real coding's)");
  } else {
    t.refuse("cut_at_substring", "real coding has no substrings: its single-point cuts fall between genes")
        .add("mutation_prob", &O::mutation_prob, "Gaussian mutation probability per gene", within(0, 1), "1 / dim")
        .add("mutation_sigma", &O::mutation_sigma, "Gaussian step as a fraction of upper - lower", non_negative())
        .add("blend_alpha", &O::blend_alpha, "BLX-alpha's widening of the parents' interval", non_negative());
  }
  t.add("elites", &O::elites, "best individuals copied unchanged (at most population - 1)", non_negative())
      .add("target_cost", &O::target_cost, "stop once the best cost reaches it", extended(any_value()))
      .add("seed", &O::seed, "seed of the run's generator")
      .rule([](const O& o) {
        require(o.elites < o.population, "elites",
                "must lie in [0, population - 1] (got " + fmt(o.elites) + ")");
      });
  if (bin)
    t.rule([](const O& o) {
      if (o.crossover == Crossover::blend)
        invalid("crossover", "blend crossover needs a real-coded GA (use single_point or uniform)");
    });
  return t;
}

}  // namespace

const OptionTable<GAOptions>& ga_option_table(Coding coding) {
  static const OptionTable<GAOptions> tables[2] = {make_table(Coding::binary), make_table(Coding::real)};
  return tables[static_cast<int>(coding)];
}

void validate(const GAOptions& o, Coding coding) { ga_option_table(coding).validate(o); }

GAOptions resolved(const GAOptions& opt, Coding coding, Eigen::Index genes) {
  GAOptions o = opt;
  if (!o.crossover) o.crossover = coding == Coding::real ? Crossover::blend : Crossover::single_point;
  if (!o.mutation_prob) o.mutation_prob = 1.0 / static_cast<double>(std::max<Eigen::Index>(genes, 1));
  return o;
}

GeneticAlgorithm GeneticAlgorithm::binary(int n_vars, int bits, const VecX& scale,
                                          const GAOptions& opt) {
  require(n_vars >= 1, "n_vars", "must be at least 1 (got " + fmt(n_vars) + ")");
  // Two bits at least (sign + one magnitude bit); at most 53 so that the
  // magnitude is an exact double.
  require(bits >= 2 && bits <= 53, "bits", "must lie in [2, 53] (got " + fmt(bits) + ")");
  require_size(scale, n_vars, "scale");
  require_finite(scale, "scale");
  require((scale.array() > 0.0).all(), "scale", "must be positive");
  validate(opt, Coding::binary);
  GeneticAlgorithm ga;
  ga.coding_ = Coding::binary;
  ga.n_ = n_vars;
  ga.bits_ = bits;
  ga.scale_ = scale;
  const double umax = std::ldexp(1.0, bits - 1) - 1.0;
  ga.upper_ = umax * scale;
  ga.lower_ = -ga.upper_;
  ga.opt_ = opt;
  ga.build_tables();
  return ga;
}

GeneticAlgorithm GeneticAlgorithm::real(const VecX& lower, const VecX& upper,
                                        const GAOptions& opt) {
  require_nonempty(lower, "lower");
  require_finite(lower, "lower");
  require_size(upper, lower.size(), "upper");
  require_finite(upper, "upper");
  require((lower.array() <= upper.array()).all(), "lower", "must not exceed upper");
  validate(opt, Coding::real);
  GeneticAlgorithm ga;
  ga.coding_ = Coding::real;
  ga.n_ = lower.size();
  ga.lower_ = lower;
  ga.upper_ = upper;
  ga.opt_ = opt;
  ga.build_tables();
  return ga;
}

VecX GeneticAlgorithm::max_abs() const {
  if (coding_ == Coding::binary) return upper_;
  return lower_.cwiseAbs().cwiseMax(upper_.cwiseAbs());
}

void GeneticAlgorithm::decode_into(const std::uint8_t* chrom, Eigen::Ref<VecX> out) const {
  for (Eigen::Index i = 0; i < n_; ++i) {
    const std::uint8_t* s = chrom + i * bits_;
    // Integer accumulation (bits <= 53, so the magnitude converts exactly).
    std::uint64_t u = 0;
    for (int b = 1; b < bits_; ++b) u = (u << 1) | (s[b] & 1u);
    const double v = static_cast<double>(u) * scale_[i];
    out[i] = s[0] ? -v : v;
  }
}

VecX GeneticAlgorithm::decode(const std::vector<std::uint8_t>& bits) const {
  require(coding_ == Coding::binary, "bits", "decode needs a binary-coded GA");
  const std::size_t L = static_cast<std::size_t>(n_) * bits_;
  require(bits.size() == L, "bits",
          "expected " + fmt(L) + " values, got " + fmt(bits.size()));
  for (std::uint8_t b : bits) require(b <= 1, "bits", "entries must be 0 or 1");
  VecX out(n_);
  decode_into(bits.data(), out);
  return out;
}

// What depends on the configuration alone: the packed layout and the
// substring value table (bits and scale are fixed at construction).
void GeneticAlgorithm::build_tables() {
  packed_ = coding_ == Coding::binary && static_cast<std::size_t>(n_) * bits_ <= 64;
  substring_value_.clear();
  if (packed_ && bits_ <= 8) {
    const int F = 1 << bits_;
    substring_value_.resize(static_cast<std::size_t>(n_) * F);
    for (Eigen::Index i = 0; i < n_; ++i)
      for (int f = 0; f < F; ++f) {
        const double v = static_cast<double>(f & (F / 2 - 1)) * scale_[i];
        substring_value_[static_cast<std::size_t>(i) * F + f] = (f & (F / 2)) ? -v : v;
      }
  }
}

// Sizes ws for this GA and population (a no-op when it already fits).
void GeneticAlgorithm::prepare(GAWorkspace& ws, int P) const {
  const std::size_t L = coding_ == Coding::binary ? static_cast<std::size_t>(n_) * bits_ : 0;
  const std::size_t Lb = packed_ ? 0 : L;
  if (ws.X.rows() == n_ && ws.X.cols() == P && ws.chrom.size() == Lb * P &&
      ws.word.size() == (packed_ ? static_cast<std::size_t>(P) : 0))
    return;
  ws.chrom.assign(Lb * P, 0);
  ws.child_chrom.assign(Lb * P, 0);
  ws.word.assign(packed_ ? P : 0, 0);
  ws.child_word.assign(packed_ ? P : 0, 0);
  ws.X.resize(n_, P);
  ws.childX.resize(n_, P);
  ws.cost.resize(P);
  ws.child_cost.resize(P);
  ws.parents.assign(P + 1, 0);
  ws.order.assign(P, 0);
  ws.weights.resize(P);
}

namespace {

// Draws for the generation loop. The generator (mt19937_64, ~5 ns a draw)
// is the main cost of the loop, so each 64-bit output is cut into 16- or
// 32-bit pieces: small indices (parents, cut points, mutated positions) and
// Bernoulli decisions do not need 64 bits each.
struct Draws {
  std::mt19937_64& g;
  std::uint64_t buf = 0;
  int left = 0;
  explicit Draws(std::mt19937_64& gen) : g(gen) {}
  std::uint32_t take(int k) {  // k in {16, 32}; leftover bits are dropped
    if (left < k) {
      buf = g();
      left = 64;
    }
    const std::uint32_t r = static_cast<std::uint32_t>(buf & ((std::uint64_t{1} << k) - 1));
    buf >>= k;
    left -= k;
    return r;
  }
  // Exactly uniform on [0, n), 1 <= n < 2^32: Lemire's multiply-shift with
  // the rejection step that removes the bias. 16-bit pieces for n <= 4096
  // (a rejection then has probability < n / 2^16), 32-bit ones above.
  std::uint32_t index(std::uint32_t n) {
    const int k = n <= 4096 ? 16 : 32;
    const std::uint64_t range = std::uint64_t{1} << k, low = range - 1;
    std::uint64_t m = static_cast<std::uint64_t>(take(k)) * n;
    if ((m & low) < n) {
      const std::uint64_t t = (range - n) % n;
      while ((m & low) < t) m = static_cast<std::uint64_t>(take(k)) * n;
    }
    return static_cast<std::uint32_t>(m >> k);
  }
  // True with probability thr / 2^32 (thr in [0, 2^32]).
  bool below(std::uint64_t thr) { return take(32) < thr; }
  double uniform01() { return rnd::uniform01(g); }  // 53 bits from a full draw
};

// p as a threshold for Draws::below: the probability is rounded to a
// multiple of 2^-32 (at most 2.4e-10 away; 0 and 1 stay exact).
std::uint64_t threshold32(double p) {
  if (!(p > 0.0)) return 0;
  if (p >= 1.0) return std::uint64_t{1} << 32;
  return static_cast<std::uint64_t>(std::llround(std::ldexp(p, 32)));
}

// A uniformly random set of k of the positions 0..L-1 (L <= 64) as a bit
// mask (bit p = position p). Rejection of repeats is cheap because the
// smaller of the set and its complement is drawn.
std::uint64_t random_subset(Draws& d, int L, int k) {
  const bool complement = 2 * k > L;
  const int m = complement ? L - k : k;
  std::uint64_t mask = 0;
  for (int c = 0; c < m;) {
    const std::uint64_t bit = std::uint64_t{1} << d.index(static_cast<std::uint32_t>(L));
    if (!(mask & bit)) {
      mask |= bit;
      ++c;
    }
  }
  if (complement) mask ^= (L == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << L) - 1);
  return mask;
}

// Number of mutated genes of a child: inverse transform on the cumulative
// Binomial(L, p) table held as 32-bit thresholds (expected L*p + 1
// comparisons).
// cdf has 65 entries, those past L equal to 2^32.
int binomial_draw(Draws& d, const std::uint64_t* cdf) {
  const std::uint64_t u = d.take(32);
  // K is small and its value unpredictable: count the first four steps
  // without branches (the table is increasing), scan on only when K >= 4.
  int k = (u >= cdf[0]) + (u >= cdf[1]) + (u >= cdf[2]) + (u >= cdf[3]);
  if (k == 4)
    while (u >= cdf[k]) ++k;  // cdf[L] == 2^32 > u ends the scan
  return k;
}

// Independent per-gene mutation with probability p is the same as drawing
// K ~ Binomial(L, p) and then a uniform K-subset; this draws the mask of
// mutated positions that way (two or three draws instead of one per gene).
std::uint64_t mutation_mask(Draws& d, int L, const std::uint64_t* cdf) {
  const int k = binomial_draw(d, cdf);
  if (k >= 2) return random_subset(d, L, k);
  // K = 0 or 1 (the usual case at p = 1/L): one position, kept or not
  // without a branch on K.
  const std::uint64_t bit = std::uint64_t{1} << d.index(static_cast<std::uint32_t>(L));
  return bit & (std::uint64_t{0} - static_cast<std::uint64_t>(k));
}

double bit_double(std::uint64_t u) {
  double d;
  std::memcpy(&d, &u, sizeof d);
  return d;
}
std::uint64_t double_bits(double d) {
  std::uint64_t u;
  std::memcpy(&u, &d, sizeof u);
  return u;
}

void check_costs(const Eigen::Ref<const VecX>& c) {
  for (Eigen::Index i = 0; i < c.size(); ++i) {
    if (std::isnan(c[i])) invalid("cost", "returned NaN for a candidate");
  }
}

}  // namespace

GAResult GeneticAlgorithm::run(const Objective& cost) const { return run(cost, opt_.seed); }

GAResult GeneticAlgorithm::run(const Objective& cost, std::uint64_t seed) const {
  thread_local GAWorkspace mine;
  if (!mine.busy) return run(cost, seed, mine);
  GAWorkspace nested;  // a cost that runs a GA itself
  return run(cost, seed, nested);
}

GAResult GeneticAlgorithm::run(const Objective& cost, std::uint64_t seed, GAWorkspace& ws) const {
  validate(opt_, coding_);
  require(cost.dim() == n_, "cost",
          "dimension " + fmt(cost.dim()) + " does not match the GA's " + fmt(n_));
  require(!ws.busy, "ws", "is in use by another run");
  struct Busy {
    bool& b;
    explicit Busy(bool& f) : b(f) { b = true; }
    ~Busy() { b = false; }
  } busy(ws.busy);
  const GAOptions o = resolved_options();
  const GAOptions& opt_ = o;  // the resolved options below
  prepare(ws, o.population);
  std::mt19937_64& rng_ = ws.rng;
  rng_.seed(seed);
  Draws draw(rng_);
  MatX &X_ = ws.X, &childX_ = ws.childX;
  VecX &cost_ = ws.cost, &child_cost_ = ws.child_cost, &weights_ = ws.weights;
  std::vector<std::uint64_t> &word_ = ws.word, &child_word_ = ws.child_word;
  std::vector<std::uint8_t> &chrom_ = ws.chrom, &child_chrom_ = ws.child_chrom;
  std::vector<int>& order_ = ws.order;
  std::uint64_t* flip_cdf_ = ws.flip_cdf;
  auto evaluate_population = [&cost](Eigen::Index first, Eigen::Index count, MatX& X, VecX& c) {
    if (count <= 0) return;
    cost.evaluate(X.middleCols(first, count), c.segment(first, count));
    check_costs(c.segment(first, count));
  };

  const int P = opt_.population;
  const int E = opt_.elites;
  const bool bin = coding_ == Coding::binary;
  const bool packed = packed_;
  const Eigen::Index L = bin ? n_ * bits_ : n_;  // genes per chromosome
  const double pm = *opt_.mutation_prob;
  const Crossover crossover = *opt_.crossover;
  // Mutation of chromosomes of <= 64 genes draws whole masks from the
  // Binomial(L, pm) table; longer ones draw the geometric gaps between
  // mutated genes.
  const bool mask_mutation = pm > 0.0 && pm < 1.0 && L <= 64;
  if (mask_mutation && (ws.flip_genes != L || ws.flip_p != pm)) {
    // pmf_k = C(L,k) pm^k (1-pm)^(L-k), built in logs so that extreme pm
    // cannot underflow the recurrence; normalised against rounding.
    const double lq = std::log1p(-pm), lr = std::log(pm) - lq;
    double lc = 0.0, acc = 0.0;
    double pmf[65];
    for (Eigen::Index k = 0; k <= L; ++k) {
      pmf[k] = std::exp(lc + static_cast<double>(k) * lr + static_cast<double>(L) * lq);
      acc += pmf[k];
      lc += std::log(static_cast<double>(L - k) / static_cast<double>(k + 1));
    }
    double run_sum = 0.0;
    for (Eigen::Index k = 0; k <= L; ++k) {
      run_sum += pmf[k];
      flip_cdf_[k] = threshold32(run_sum / acc);
    }
    for (Eigen::Index k = L; k <= 64; ++k) flip_cdf_[k] = std::uint64_t{1} << 32;
    ws.flip_genes = L;
    ws.flip_p = pm;
  }
  const double inv_log_keep = pm > 0.0 && pm < 1.0 ? 1.0 / std::log1p(-pm) : 0.0;
  auto skip = [&]() -> Eigen::Index {
    const double g = std::floor(std::log(1.0 - rnd::uniform01(rng_)) * inv_log_keep);
    return g < static_cast<double>(L) ? static_cast<Eigen::Index>(g) : L;
  };
  // Packed layout: chromosome bit i sits at word bit 63 - i.
  const int Li = static_cast<int>(L);
  const std::uint64_t valid = packed ? (~std::uint64_t{0} << (64 - Li)) : 0;
  const int b = bits_;
  const std::uint64_t field_mask = packed ? (std::uint64_t{1} << b) - 1 : 0;
  const std::uint64_t mag_mask = packed ? (std::uint64_t{1} << (b - 1)) - 1 : 0;
  const double* sc = scale_.data();
  const double* table = substring_value_.empty() ? nullptr : substring_value_.data();
  const Eigen::Index n = n_;
  auto decode_word = [&](std::uint64_t w, double* out) {
    int shift = 64 - b;
    if (table) {
      for (Eigen::Index i = 0; i < n; ++i, shift -= b)
        out[i] = table[(i << b) + static_cast<Eigen::Index>((w >> shift) & field_mask)];
      return;
    }
    for (Eigen::Index i = 0; i < n_; ++i, shift -= b) {
      const std::uint64_t f = (w >> shift) & field_mask;
      // Magnitude (< 2^52) to double by the 2^52 exponent trick and the sign
      // as the sign bit: integer work only, no int-to-double conversion whose
      // false register dependency chained the iterations together.
      const double u = bit_double(0x4330000000000000ull | (f & mag_mask)) - 0x1.0p52;
      out[i] = bit_double(double_bits(u * sc[i]) ^ ((f >> (b - 1)) << 63));
    }
  };
  // Mutation mask over positions 0..L-1 mapped to the packed layout.
  auto packed_flips = [&]() -> std::uint64_t {
    if (pm >= 1.0) return valid;
    if (!(pm > 0.0)) return 0;
    const std::uint64_t m = mutation_mask(draw, Li, flip_cdf_);
    return m << (64 - Li);  // position p -> bit p + 64 - L: any fixed bijection
                            // onto the L used bits keeps the subset uniform
  };
  rnd::NormalPairs normal;
  GAResult R;
  R.best.resize(n_);
  R.history.reserve(static_cast<std::size_t>(opt_.generations) + 1);
  R.evaluations = 0;
  R.generations = 0;
  R.status = GAStatus::completed;

  // Initial population: uniform random bits or uniform in the box.
  if (packed) {
    for (int j = 0; j < P; ++j) {
      word_[j] = rng_() & valid;
      decode_word(word_[j], X_.col(j).data());
    }
  } else if (bin) {
    std::uint64_t bitsrc = 0;
    for (std::size_t i = 0; i < chrom_.size(); ++i) {  // 64 random bits per draw
      if ((i & 63) == 0) bitsrc = rng_();
      chrom_[i] = static_cast<std::uint8_t>((bitsrc >> (i & 63)) & 1u);
    }
    for (int j = 0; j < P; ++j) decode_into(&chrom_[static_cast<std::size_t>(j) * L], X_.col(j));
  } else {
    for (int j = 0; j < P; ++j)
      for (Eigen::Index i = 0; i < n_; ++i) X_(i, j) = rnd::uniform(rng_, lower_[i], upper_[i]);
  }
  evaluate_population(0, P, X_, cost_);
  R.evaluations += P;

  auto record = [&]() {
    Eigen::Index k;
    const double c = cost_.minCoeff(&k);
    R.history.push_back(c);
    if (R.history.size() == 1 || c < R.best_cost) {
      R.best_cost = c;
      R.best = X_.col(k);
    }
  };
  record();

  const std::uint32_t P32 = static_cast<std::uint32_t>(P);
  const std::uint64_t cross_thr = threshold32(opt_.crossover_prob);
  const int T = opt_.tournament_size;
  const bool tournament = opt_.selection == Selection::tournament;
  // Parent choice on the current population (cost_).
  auto select = [&]() -> int {
    const double* c = cost_.data();
    if (tournament) {
      // Branch-free comparisons: which contender wins is a coin toss that a
      // branch predictor cannot learn.
      int w = static_cast<int>(draw.index(P32));
      double cw = c[w];
      for (int t = 1; t < T; ++t) {
        const int k = static_cast<int>(draw.index(P32));
        const double ck = c[k];
        const bool better = ck < cw;
        w = better ? k : w;
        cw = better ? ck : cw;
      }
      return w;
    }
    const double total = weights_[P - 1];
    if (!(total > 0.0)) return static_cast<int>(draw.index(P32));
    const double u = draw.uniform01() * total;
    const double* w = weights_.data();
    const int k = static_cast<int>(std::upper_bound(w, w + P, u) - w);
    return std::min(k, P - 1);
  };

  for (int g = 1; g <= opt_.generations; ++g) {
    if (R.best_cost <= opt_.target_cost) break;

    if (!tournament) {
      // Cumulative weights (c_max - c_i) + (c_max - c_min)/P over finite costs.
      double cmin = std::numeric_limits<double>::infinity(), cmax = -cmin;
      for (int j = 0; j < P; ++j)
        if (std::isfinite(cost_[j])) {
          cmin = std::min(cmin, cost_[j]);
          cmax = std::max(cmax, cost_[j]);
        }
      const double floor = (cmax - cmin) / P;
      double acc = 0.0;
      for (int j = 0; j < P; ++j) {
        if (std::isfinite(cost_[j])) acc += (cmax - cost_[j]) + floor;
        weights_[j] = acc;
      }
    }

    // Elites: the E best of the current population go to slots 0..E-1
    // (ties to the lower index).
    if (E > 0) {
      auto better = [&](int a, int b2) {
        return cost_[a] < cost_[b2] || (cost_[a] == cost_[b2] && a < b2);
      };
      if (E == 1) {  // the common case: one scan, no sort
        int k = 0;
        for (int j = 1; j < P; ++j)
          if (better(j, k)) k = j;
        order_[0] = k;
      } else {
        for (int j = 0; j < P; ++j) order_[j] = j;
        std::partial_sort(order_.begin(), order_.begin() + E, order_.end(), better);
      }
      for (int e = 0; e < E; ++e) {
        const int k = order_[e];
        childX_.col(e) = X_.col(k);
        child_cost_[e] = cost_[k];
        if (packed)
          child_word_[e] = word_[k];
        else if (bin)
          std::copy_n(&chrom_[static_cast<std::size_t>(k) * L], L,
                      &child_chrom_[static_cast<std::size_t>(e) * L]);
      }
    }

    // Children in pairs into slots E..P-1 (the last pair may keep one child).
    for (int j = E; j < P; j += 2) {
      const int a = select(), bb = select();
      const bool two = j + 1 < P;
      const bool cross = draw.below(cross_thr);
      if (packed) {
        const std::uint64_t pa = word_[a], pb = word_[bb];
        std::uint64_t c1 = pa, c2 = pb;
        if (cross) {
          std::uint64_t swap;  // positions taken from the other parent
          if (crossover == Crossover::single_point) {
            int cut;
            if (opt_.cut_at_substring && n_ >= 2)
              cut = b * static_cast<int>(1 + draw.index(static_cast<std::uint32_t>(n_ - 1)));
            else
              cut = 1 + static_cast<int>(draw.index(static_cast<std::uint32_t>(Li - 1)));
            swap = valid & ~(~std::uint64_t{0} << (64 - cut));  // positions cut..L-1
          } else {  // uniform: one random bit per position
            swap = rng_() & valid;
          }
          const std::uint64_t d = (pa ^ pb) & swap;
          c1 ^= d;
          c2 ^= d;
        }
        c1 ^= packed_flips();
        child_word_[j] = c1;
        decode_word(c1, childX_.col(j).data());
        if (two) {
          c2 ^= packed_flips();
          child_word_[j + 1] = c2;
          decode_word(c2, childX_.col(j + 1).data());
        }
      } else if (bin) {
        const std::uint8_t* pa = &chrom_[static_cast<std::size_t>(a) * L];
        const std::uint8_t* pb = &chrom_[static_cast<std::size_t>(bb) * L];
        std::uint8_t* c1 = &child_chrom_[static_cast<std::size_t>(j) * L];
        std::uint8_t* c2 = two ? c1 + L : nullptr;
        std::copy_n(pa, L, c1);
        if (two) std::copy_n(pb, L, c2);
        if (cross) {
          if (crossover == Crossover::single_point) {
            Eigen::Index cut;
            if (opt_.cut_at_substring && n_ >= 2)
              cut = bits_ * static_cast<Eigen::Index>(
                                1 + draw.index(static_cast<std::uint32_t>(n_ - 1)));
            else
              cut = 1 + static_cast<Eigen::Index>(draw.index(static_cast<std::uint32_t>(L - 1)));
            for (Eigen::Index i = cut; i < L; ++i) {
              c1[i] = pb[i];
              if (two) c2[i] = pa[i];
            }
          } else {  // uniform: one random bit per position, 64 per draw
            std::uint64_t bitsrc = 0;
            for (Eigen::Index i = 0; i < L; ++i) {
              if ((i & 63) == 0) bitsrc = rng_();
              if ((bitsrc >> (i & 63)) & 1u) {
                c1[i] = pb[i];
                if (two) c2[i] = pa[i];
              }
            }
          }
        }
        for (int c = 0; c < (two ? 2 : 1); ++c) {
          std::uint8_t* ch = c1 + c * L;
          // Bit-flip mutation with probability pm per bit, drawn as the
          // geometric gaps between flipped bits (about L*pm draws instead of L).
          if (pm >= 1.0) {
            for (Eigen::Index i = 0; i < L; ++i) ch[i] ^= 1u;
          } else if (pm > 0.0) {
            for (Eigen::Index i = skip(); i < L; i += 1 + skip()) ch[i] ^= 1u;
          }
          decode_into(ch, childX_.col(j + c));
        }
      } else {
        double* c1 = childX_.col(j).data();
        double* c2 = two ? childX_.col(j + 1).data() : nullptr;
        const double* xa = X_.col(a).data();
        const double* xb = X_.col(bb).data();
        std::copy_n(xa, n_, c1);
        if (two) std::copy_n(xb, n_, c2);
        if (cross) {
          if (crossover == Crossover::blend) {
            for (Eigen::Index i = 0; i < n_; ++i) {
              const double lo = std::min(xa[i], xb[i]), hi = std::max(xa[i], xb[i]);
              const double d = opt_.blend_alpha * (hi - lo);
              c1[i] = rnd::uniform(rng_, lo - d, hi + d);
              if (two) c2[i] = rnd::uniform(rng_, lo - d, hi + d);
            }
          } else if (crossover == Crossover::single_point) {
            if (n_ >= 2) {
              const Eigen::Index cut =
                  1 + static_cast<Eigen::Index>(draw.index(static_cast<std::uint32_t>(n_ - 1)));
              for (Eigen::Index i = cut; i < n_; ++i) {
                c1[i] = xb[i];
                if (two) c2[i] = xa[i];
              }
            }
          } else {  // uniform
            for (Eigen::Index i = 0; i < n_; ++i)
              if (rng_() >> 63) {
                c1[i] = xb[i];
                if (two) c2[i] = xa[i];
              }
          }
        }
        for (int c = 0; c < (two ? 2 : 1); ++c) {
          double* ch = c ? c2 : c1;
          // Gaussian mutation of each gene with probability pm, then the box.
          auto mutate = [&](Eigen::Index i) {
            ch[i] += opt_.mutation_sigma * (upper_[i] - lower_[i]) * normal(rng_);
          };
          if (pm >= 1.0) {
            for (Eigen::Index i = 0; i < n_; ++i) mutate(i);
          } else if (mask_mutation) {
            for (std::uint64_t m = mutation_mask(draw, Li, flip_cdf_); m; m &= m - 1)
              mutate(__builtin_ctzll(m));
          } else if (pm > 0.0) {
            for (Eigen::Index i = skip(); i < n_; i += 1 + skip()) mutate(i);
          }
          for (Eigen::Index i = 0; i < n_; ++i) ch[i] = std::clamp(ch[i], lower_[i], upper_[i]);
        }
      }
    }

    evaluate_population(E, P - E, childX_, child_cost_);
    R.evaluations += P - E;
    // The children become the population (O(1) swaps, no allocation).
    X_.swap(childX_);
    cost_.swap(child_cost_);
    chrom_.swap(child_chrom_);
    word_.swap(child_word_);
    R.generations = g;
    record();
  }
  if (R.best_cost <= opt_.target_cost) R.status = GAStatus::target_reached;
  return R;
}

}  // namespace motionlab
