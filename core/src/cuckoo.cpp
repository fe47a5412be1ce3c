#include "motionlab/cuckoo.hpp"

#include <algorithm>
#include <cmath>

namespace motionlab {

namespace {

// Unvalidated kernel of emcoa_motion_coefficient for the hot loop.
inline double mc_kernel(double U, double b, bool inside, double cap) {
  const double base = std::abs(1.0 - U / b);
  if (inside) return std::pow(base, b);
  // base == 0 gives +inf, which the cap turns into cap.
  return std::min(std::pow(base, -b - 1.0), cap);
}

// Quantile p of sorted v[0..n-1], linear interpolation between order
// statistics (numpy's default).
inline double quantile_sorted(const double* v, Eigen::Index n, double p) {
  const double pos = p * static_cast<double>(n - 1);
  const Eigen::Index lo = static_cast<Eigen::Index>(std::floor(pos));
  const Eigen::Index hi = std::min(lo + 1, n - 1);
  const double f = pos - static_cast<double>(lo);
  return v[lo] + f * (v[hi] - v[lo]);
}

void check_costs(const Eigen::Ref<const VecX>& c) {
  for (Eigen::Index i = 0; i < c.size(); ++i)
    if (std::isnan(c[i])) invalid("cost", "returned NaN for a candidate");
}

}  // namespace

CuckooImmigration parse_cuckoo_immigration(const std::string& name) {
  if (name == "eq3") return CuckooImmigration::eq3;
  if (name == "direct") return CuckooImmigration::direct;
  invalid("immigration", "unknown form '" + name + "' (use 'eq3' or 'direct')");
}

const char* to_string(CuckooImmigration m) { return m == CuckooImmigration::eq3 ? "eq3" : "direct"; }

const char* to_string(CuckooStatus s) {
  switch (s) {
    case CuckooStatus::completed: return "completed";
    case CuckooStatus::converged: return "converged";
    default: return "target_reached";
  }
}

namespace {
inline double immigrate_kernel(double x, double best, double lo, double hi, double mc, double u, bool eq3) {
  // eq. 3's factor: the distance to the nearer face of the box.
  const double face = eq3 ? std::min(std::abs(x - hi), std::abs(x - lo)) : 1.0;
  return x + mc * u * face * (best - x);
}
}  // namespace

double cuckoo_immigrate(double x, double best, double lower, double upper, double mc, double u,
                        CuckooImmigration form) {
  require_finite(x, "x");
  require_finite(best, "best");
  require_finite(lower, "lower");
  require_finite(upper, "upper");
  require(lower <= upper, "lower", "must not exceed upper");
  require_finite(mc, "mc");
  require_nonnegative(mc, "mc");
  require(u >= 0.0 && u <= 1.0, "u", "must lie in [0, 1] (got " + fmt(u) + ")");
  return immigrate_kernel(x, best, lower, upper, mc, u, form == CuckooImmigration::eq3);
}

double emcoa_motion_coefficient(double U, double b, bool inside_fences, double cap) {
  require_finite(U, "U");
  require(U >= 0.0 && U <= 1.0, "U", "must lie in [0, 1] (got " + fmt(U) + ")");
  require_positive(b, "b");
  require_positive(cap, "cap");
  return mc_kernel(U, b, inside_fences, cap);
}

const char* to_string(CuckooVariant v) {
  return v == CuckooVariant::coa ? "COA" : v == CuckooVariant::mcoa ? "MCOA" : "EMCOA";
}

namespace {

OptionTable<CuckooOptions> make_table(CuckooVariant v) {
  using O = CuckooOptions;
  OptionTable<O> t(to_string(v));
  // Upper bounds on what gets allocated, so a typo is an error rather than bad_alloc.
  t.add("population", &O::population, "initial habitats N_pop", within(2, 1000000))
      .add("max_eggs", &O::max_eggs, "most eggs per cuckoo n_max", at_least(1))
      .add("min_eggs", &O::min_eggs, "fewest eggs per cuckoo n_min", at_least(1))
      .add("alpha", &O::alpha, "egg-laying radius factor", positive());
  if (v == CuckooVariant::coa) t.refuse("sigma", "COA has no mutation step (use MCOA)");
  else t.add("sigma", &O::sigma, "mutation step, in the variables' units", non_negative());
  if (v == CuckooVariant::emcoa) {
    t.add("b", &O::b, "non-uniformity of eq. 5-6 (the paper's range is (0.5, 2])", positive())
        .add("mc_cap", &O::mc_cap, "cap on eq. 6's large motion coefficient", positive())
        .refuse("motion_coefficient",
                "EMCOA draws its motion coefficient per coordinate (eq. 5-6): set b and mc_cap");
  } else {
    const std::string why = std::string("only EMCOA has it (") + to_string(v) + " uses motion_coefficient)";
    t.refuse("b", why).refuse("mc_cap", why);
    t.add("motion_coefficient", &O::motion_coefficient, "immigration step MC", non_negative(),
          v == CuckooVariant::coa ? "2" : "0.8");
  }
  t.add("max_population", &O::max_population, "survivors N_max", within(2, 1000000), "2 * population")
      .add("clusters", &O::clusters, "k of the k-means grouping", at_least(1))
      .add("kmeans_iterations", &O::kmeans_iterations, "Lloyd iterations of the grouping", at_least(1))
      .add("max_iterations", &O::max_iterations, "iteration budget", non_negative())
      .add("variance_tol", &O::variance_tol, "stop when the habitats' normalised variance falls below", non_negative())
      .add("target_cost", &O::target_cost, "stop once the best cost reaches it", extended(any_value()))
      .add("seed", &O::seed, "seed of the run's generator")
      .choice("immigration", &O::immigration, {"eq3", "direct"}, "form of step 6 (eq3: the paper's)")
      .rule([](const O& o) {
        require(o.max_eggs >= o.min_eggs, "max_eggs",
                "must be at least min_eggs (got " + fmt(o.max_eggs) + " < " + fmt(o.min_eggs) + ")");
        require(static_cast<double>(o.max_eggs) * std::max(o.population, o.max_population.value_or(0)) <= 1e7,
                "max_eggs",
                "too large: max_eggs * population exceeds 1e7 eggs per iteration (got " + fmt(o.max_eggs) + ")");
      });
  return t;
}

}  // namespace

const OptionTable<CuckooOptions>& cuckoo_option_table(CuckooVariant v) {
  static const OptionTable<CuckooOptions> tables[3] = {
      make_table(CuckooVariant::coa), make_table(CuckooVariant::mcoa), make_table(CuckooVariant::emcoa)};
  return tables[static_cast<int>(v)];
}

void validate(const CuckooOptions& o, CuckooVariant variant) { cuckoo_option_table(variant).validate(o); }

CuckooOptions resolved(const CuckooOptions& opt, CuckooVariant variant) {
  CuckooOptions o = opt;
  if (!o.max_population) o.max_population = 2 * o.population;
  if (!o.motion_coefficient) o.motion_coefficient = variant == CuckooVariant::coa ? 2.0 : 0.8;
  return o;
}

CuckooOptimizer::CuckooOptimizer(const VecX& lower, const VecX& upper, CuckooVariant variant,
                                 const CuckooOptions& opt)
    : variant_(variant), opt_(opt) {
  require_nonempty(lower, "lower");
  require_finite(lower, "lower");
  require_size(upper, lower.size(), "upper");
  require_finite(upper, "upper");
  require((lower.array() <= upper.array()).all(), "lower", "must not exceed upper");
  validate(opt_, variant_);
  lower_ = lower;
  upper_ = upper;
  range_ = upper - lower;
}

double CuckooOptimizer::fixed_motion_coefficient() const { return *resolved(opt_, variant_).motion_coefficient; }

// Sizes ws for these options (a no-op when it already fits).
void CuckooOptimizer::prepare(CuckooWorkspace& ws, const CuckooOptions& o) const {
  const int H = std::max(o.population, *o.max_population);  // most habitats alive at once
  const Eigen::Index d = lower_.size();
  const Eigen::Index eggs_cap = static_cast<Eigen::Index>(H) * o.max_eggs;
  if (ws.H.rows() == d && ws.H.cols() == H && ws.eggs_cap == eggs_cap &&
      ws.centres.cols() == 2 * o.clusters)
    return;
  ws.eggs_cap = eggs_cap;
  ws.H.resize(d, H);
  ws.hc.resize(H);
  ws.pool.resize(d, H + eggs_cap);
  ws.pool_c.resize(H + eggs_cap);
  ws.n_eggs.assign(H, 0);
  ws.order.assign(H + eggs_cap, 0);
  ws.label.assign(H, 0);
  ws.count.assign(o.clusters, 0);
  ws.centres.resize(d, 2 * o.clusters);
  ws.group_cost.resize(o.clusters);
  ws.q_buf.resize(H);
  ws.lo_fence.resize(d);
  ws.hi_fence.resize(d);
  ws.w.resize(H);
}

// Lloyd's k-means on habitats 0..m-1 in box-normalised coordinates; writes
// label_[j]. Initial centres: k distinct habitats drawn with the run's generator.
void CuckooOptimizer::kmeans(CuckooWorkspace& ws, Eigen::Index m) const {
  const Eigen::Index d = lower_.size();
  MatX& H_ = ws.H;
  MatX& centres_ = ws.centres;
  std::vector<int>& order_ = ws.order;
  std::vector<int>& label_ = ws.label;
  std::vector<int>& count_ = ws.count;
  std::mt19937_64& rng_ = ws.rng;
  const int k = static_cast<int>(std::min<Eigen::Index>(opt_.clusters, m));
  auto z = [&](Eigen::Index i, Eigen::Index j) {
    return range_[i] > 0.0 ? (H_(i, j) - lower_[i]) / range_[i] : 0.0;
  };
  // Partial Fisher-Yates over order_ to pick k distinct starting habitats.
  for (Eigen::Index j = 0; j < m; ++j) order_[j] = static_cast<int>(j);
  for (int c = 0; c < k; ++c) {
    const Eigen::Index r = c + static_cast<Eigen::Index>(rnd::index(rng_, m - c));
    std::swap(order_[c], order_[r]);
    for (Eigen::Index i = 0; i < d; ++i) centres_(i, c) = z(i, order_[c]);
  }
  for (int it = 0; it < opt_.kmeans_iterations; ++it) {
    bool changed = false;
    for (Eigen::Index j = 0; j < m; ++j) {
      int best = 0;
      double bd = std::numeric_limits<double>::infinity();
      for (int c = 0; c < k; ++c) {
        double s = 0.0;
        for (Eigen::Index i = 0; i < d; ++i) {
          const double t = z(i, j) - centres_(i, c);
          s += t * t;
        }
        if (s < bd) {
          bd = s;
          best = c;
        }
      }
      if (it == 0 || label_[j] != best) changed = true;
      label_[j] = best;
    }
    if (!changed) break;
    // Means into the accumulator half of centres_; an empty cluster keeps its centre.
    centres_.rightCols(opt_.clusters).setZero();
    std::fill(count_.begin(), count_.end(), 0);
    for (Eigen::Index j = 0; j < m; ++j) {
      const int c = label_[j];
      ++count_[c];
      for (Eigen::Index i = 0; i < d; ++i) centres_(i, opt_.clusters + c) += z(i, j);
    }
    for (int c = 0; c < k; ++c)
      if (count_[c] > 0) centres_.col(c) = centres_.col(opt_.clusters + c) / count_[c];
  }
}

CuckooResult CuckooOptimizer::run(const Objective& cost) const { return run(cost, opt_.seed); }

CuckooResult CuckooOptimizer::run(const Objective& cost, std::uint64_t seed) const {
  thread_local CuckooWorkspace mine;
  if (!mine.busy) return run(cost, seed, mine);
  CuckooWorkspace nested;  // a cost that runs an optimiser itself
  return run(cost, seed, nested);
}

CuckooResult CuckooOptimizer::run(const Objective& cost, std::uint64_t seed, CuckooWorkspace& ws) const {
  validate(opt_, variant_);
  require(cost.dim() == dim(), "cost",
          "dimension " + fmt(cost.dim()) + " does not match the bounds' " + fmt(dim()));
  require(!ws.busy, "ws", "is in use by another run");
  struct Busy {
    bool& b;
    explicit Busy(bool& f) : b(f) { b = true; }
    ~Busy() { b = false; }
  } busy(ws.busy);
  const CuckooOptions o = resolved(opt_, variant_);
  const CuckooOptions& opt_ = o;  // the resolved options below
  prepare(ws, o);
  std::mt19937_64& rng_ = ws.rng;
  rng_.seed(seed);
  MatX &H_ = ws.H, &pool_ = ws.pool;
  VecX &hc_ = ws.hc, &pool_c_ = ws.pool_c, &w_ = ws.w, &group_cost_ = ws.group_cost;
  VecX &q_buf_ = ws.q_buf, &lo_fence_ = ws.lo_fence, &hi_fence_ = ws.hi_fence;
  std::vector<int> &n_eggs_ = ws.n_eggs, &order_ = ws.order, &label_ = ws.label, &count_ = ws.count;
  const Eigen::Index d = dim();
  const int Nmax = *o.max_population;
  const double mc_fixed = *o.motion_coefficient;
  const bool mutate = variant_ != CuckooVariant::coa && opt_.sigma > 0.0;
  const bool eq3 = opt_.immigration == CuckooImmigration::eq3;
  rnd::NormalPairs normal;
  CuckooResult R;
  R.best.resize(d);
  R.history.reserve(static_cast<std::size_t>(opt_.max_iterations) + 1);
  R.mc_history.reserve(static_cast<std::size_t>(opt_.max_iterations));
  R.status = CuckooStatus::completed;
  R.history.clear();
  R.mc_history.clear();
  R.evaluations = 0;
  R.iterations = 0;

  // Step 1: habitats uniform in the box.
  Eigen::Index m = opt_.population;
  for (Eigen::Index j = 0; j < m; ++j)
    for (Eigen::Index i = 0; i < d; ++i) H_(i, j) = rnd::uniform(rng_, lower_[i], upper_[i]);
  cost.evaluate(H_.leftCols(m), hc_.head(m));
  check_costs(hc_.head(m));
  R.evaluations += m;
  {
    Eigen::Index k;
    R.best_cost = hc_.head(m).minCoeff(&k);
    R.best = H_.col(k);
  }
  R.history.push_back(R.best_cost);

  for (int it = 1; it <= opt_.max_iterations; ++it) {
    if (R.best_cost <= opt_.target_cost) break;

    // Step 2: eggs from the Boltzmann share of the normalised costs.
    double cmin = std::numeric_limits<double>::infinity(), cmax = -cmin;
    for (Eigen::Index j = 0; j < m; ++j)
      if (std::isfinite(hc_[j])) {
        cmin = std::min(cmin, hc_[j]);
        cmax = std::max(cmax, hc_[j]);
      }
    const double span = cmax > cmin ? cmax - cmin : 0.0;
    double wsum = 0.0;
    for (Eigen::Index j = 0; j < m; ++j) {
      const double cn = !std::isfinite(hc_[j]) ? 1.0 : span > 0.0 ? (hc_[j] - cmin) / span : 0.0;
      w_[j] = std::exp(-cn);
      wsum += w_[j];
    }
    Eigen::Index n_total = 0;
    for (Eigen::Index j = 0; j < m; ++j) {
      n_eggs_[j] = static_cast<int>(
          std::lround((opt_.max_eggs - opt_.min_eggs) * w_[j] / wsum + opt_.min_eggs));
      n_total += n_eggs_[j];
    }

    // Step 3: lay eggs uniformly inside each mother's ellipsoid of radii ELR.
    pool_.leftCols(m) = H_.leftCols(m);
    pool_c_.head(m) = hc_.head(m);
    Eigen::Index e = m;
    const double inv_d = 1.0 / static_cast<double>(d);
    for (Eigen::Index j = 0; j < m; ++j) {
      const double share = opt_.alpha * static_cast<double>(n_eggs_[j]) /
                           static_cast<double>(n_total);
      for (int q = 0; q < n_eggs_[j]; ++q, ++e) {
        double nrm = 0.0;
        for (Eigen::Index i = 0; i < d; ++i) {
          pool_(i, e) = normal(rng_);
          nrm += pool_(i, e) * pool_(i, e);
        }
        nrm = std::sqrt(nrm);
        const double r = std::pow(rnd::uniform01(rng_), inv_d) / (nrm > 0.0 ? nrm : 1.0);
        for (Eigen::Index i = 0; i < d; ++i)
          pool_(i, e) = std::clamp(H_(i, j) + share * range_[i] * r * pool_(i, e), lower_[i],
                                   upper_[i]);
      }
    }
    cost.evaluate(pool_.middleCols(m, n_total), pool_c_.segment(m, n_total));
    check_costs(pool_c_.segment(m, n_total));
    R.evaluations += n_total;

    // Step 4: the Nmax best of mothers and eggs survive, sorted (column 0 = best).
    const Eigen::Index P = m + n_total;
    const Eigen::Index keep = std::min<Eigen::Index>(Nmax, P);
    for (Eigen::Index j = 0; j < P; ++j) order_[j] = static_cast<int>(j);
    std::partial_sort(order_.begin(), order_.begin() + keep, order_.begin() + P,
                      [&](int a, int b) {
                        return pool_c_[a] < pool_c_[b] || (pool_c_[a] == pool_c_[b] && a < b);
                      });
    for (Eigen::Index j = 0; j < keep; ++j) {
      H_.col(j) = pool_.col(order_[j]);
      hc_[j] = pool_c_[order_[j]];
    }
    m = keep;

    // Step 5: groups; the best group has the lowest mean cost.
    kmeans(ws, m);
    const int k = static_cast<int>(std::min<Eigen::Index>(opt_.clusters, m));
    std::fill(count_.begin(), count_.end(), 0);
    group_cost_.setZero();
    for (Eigen::Index j = 0; j < m; ++j) {
      ++count_[label_[j]];
      group_cost_[label_[j]] += hc_[j];
    }
    int gbest = -1;
    double gmean = std::numeric_limits<double>::infinity();
    for (int c = 0; c < k; ++c)
      if (count_[c] > 0) {
        const double mean = group_cost_[c] / count_[c];
        if (gbest < 0 || mean < gmean) {
          gbest = c;
          gmean = mean;
        }
      }

    // EMCOA fences per coordinate from the best group's quartiles.
    if (variant_ == CuckooVariant::emcoa) {
      for (Eigen::Index i = 0; i < d; ++i) {
        Eigen::Index n = 0;
        for (Eigen::Index j = 0; j < m; ++j)
          if (label_[j] == gbest) q_buf_[n++] = H_(i, j);
        std::sort(q_buf_.data(), q_buf_.data() + n);
        const double q1 = quantile_sorted(q_buf_.data(), n, 0.25);
        const double q3 = quantile_sorted(q_buf_.data(), n, 0.75);
        lo_fence_[i] = q1 - 1.5 * (q3 - q1);
        hi_fence_[i] = q3 + 1.5 * (q3 - q1);
      }
    }

    // Steps 6-7: immigration toward x_best (column 0, kept) and mutation.
    double mc_sum = 0.0;
    for (Eigen::Index j = 1; j < m; ++j) {
      for (Eigen::Index i = 0; i < d; ++i) {
        double& x = H_(i, j);
        double mc = mc_fixed;
        if (variant_ == CuckooVariant::emcoa) {
          const bool inside = x >= lo_fence_[i] && x <= hi_fence_[i];
          mc = mc_kernel(rnd::uniform01(rng_), opt_.b, inside, opt_.mc_cap);
        }
        mc_sum += mc;
        x = std::clamp(immigrate_kernel(x, H_(i, 0), lower_[i], upper_[i], mc, rnd::uniform01(rng_), eq3), lower_[i],
                       upper_[i]);
        if (mutate) x = std::clamp(x + opt_.sigma * normal(rng_), lower_[i], upper_[i]);
      }
    }
    R.mc_history.push_back(variant_ == CuckooVariant::emcoa && m > 1
                               ? mc_sum / static_cast<double>((m - 1) * d)
                               : mc_fixed);

    // Step 8: evaluate the moved habitats, record, test the stops.
    if (m > 1) {
      cost.evaluate(H_.middleCols(1, m - 1), hc_.segment(1, m - 1));
      check_costs(hc_.segment(1, m - 1));
      R.evaluations += m - 1;
    }
    {
      Eigen::Index kbest;
      const double c = hc_.head(m).minCoeff(&kbest);
      if (c < R.best_cost) {
        R.best_cost = c;
        R.best = H_.col(kbest);
      }
    }
    R.history.push_back(R.best_cost);
    R.iterations = it;

    if (opt_.variance_tol > 0.0) {
      double v = 0.0;
      for (Eigen::Index i = 0; i < d; ++i) {
        if (!(range_[i] > 0.0)) continue;
        const double mean = H_.row(i).head(m).mean();
        const double var = (H_.row(i).head(m).array() - mean).square().sum() /
                           static_cast<double>(m);
        v += var / (range_[i] * range_[i]);
      }
      if (v / static_cast<double>(d) < opt_.variance_tol) {
        R.status = CuckooStatus::converged;
        break;
      }
    }
  }
  if (R.best_cost <= opt_.target_cost) R.status = CuckooStatus::target_reached;
  return R;
}

CuckooResult cuckoo_optimize(const Objective& cost, const VecX& lower, const VecX& upper,
                             CuckooVariant variant, const CuckooOptions& opt) {
  return CuckooOptimizer(lower, upper, variant, opt).run(cost);
}

}  // namespace motionlab
