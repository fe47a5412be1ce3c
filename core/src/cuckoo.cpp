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

void validate(const CuckooOptions& o) {
  require(o.population >= 2, "population", "must be at least 2 (got " + fmt(o.population) + ")");
  require(o.min_eggs >= 1, "min_eggs", "must be at least 1 (got " + fmt(o.min_eggs) + ")");
  require(o.max_eggs >= o.min_eggs, "max_eggs",
          "must be at least min_eggs (got " + fmt(o.max_eggs) + " < " + fmt(o.min_eggs) + ")");
  require_positive(o.alpha, "alpha");
  require_nonnegative(o.sigma, "sigma");
  require_positive(o.b, "b");
  require_finite(o.motion_coefficient, "motion_coefficient");
  require_positive(o.mc_cap, "mc_cap");
  require(o.max_population < 0 || o.max_population >= 2, "max_population",
          "must be at least 2, or negative for 2 * population (got " + fmt(o.max_population) +
              ")");
  // Bounds on what gets allocated, so a typo is an error rather than bad_alloc.
  require(o.population <= 1000000, "population", "must be at most 1000000 (got " + fmt(o.population) + ")");
  require(o.max_population <= 1000000, "max_population",
          "must be at most 1000000 (got " + fmt(o.max_population) + ")");
  require(static_cast<double>(o.max_eggs) * std::max(o.population, o.max_population) <= 1e7, "max_eggs",
          "too large: max_eggs * population exceeds 1e7 eggs per iteration (got " + fmt(o.max_eggs) + ")");
  require(o.clusters >= 1, "clusters", "must be at least 1 (got " + fmt(o.clusters) + ")");
  require(o.kmeans_iterations >= 1, "kmeans_iterations",
          "must be at least 1 (got " + fmt(o.kmeans_iterations) + ")");
  require(o.max_iterations >= 0, "max_iterations",
          "must be non-negative (got " + fmt(o.max_iterations) + ")");
  require_nonnegative(o.variance_tol, "variance_tol");
  require(!std::isnan(o.target_cost), "target_cost", "must not be NaN");
  require(o.immigration == CuckooImmigration::eq3 || o.immigration == CuckooImmigration::direct, "immigration",
          "unknown form");
}

CuckooOptimizer::CuckooOptimizer(const VecX& lower, const VecX& upper, CuckooVariant variant,
                                 const CuckooOptions& opt)
    : variant_(variant), opt_(opt) {
  require_nonempty(lower, "lower");
  require_finite(lower, "lower");
  require_size(upper, lower.size(), "upper");
  require_finite(upper, "upper");
  require((lower.array() <= upper.array()).all(), "lower", "must not exceed upper");
  validate(opt_);
  lower_ = lower;
  upper_ = upper;
  range_ = upper - lower;
  prepare();
}

double CuckooOptimizer::fixed_motion_coefficient() const {
  if (opt_.motion_coefficient >= 0.0) return opt_.motion_coefficient;
  return variant_ == CuckooVariant::coa ? 2.0 : 0.8;
}

void CuckooOptimizer::prepare() {
  const int P = opt_.population;
  const int M = opt_.max_population < 0 ? 2 * P : opt_.max_population;
  if (P == prepared_pop_ && M == prepared_max_ && opt_.clusters == prepared_k_ &&
      opt_.max_iterations == prepared_iter_ && eggs_cap_ == std::max(P, M) * opt_.max_eggs)
    return;
  const Eigen::Index d = lower_.size();
  const int H = std::max(P, M);  // most habitats alive at once
  eggs_cap_ = static_cast<Eigen::Index>(H) * opt_.max_eggs;
  H_.resize(d, H);
  hc_.resize(H);
  pool_.resize(d, H + eggs_cap_);
  pool_c_.resize(H + eggs_cap_);
  n_eggs_.assign(H, 0);
  order_.assign(H + eggs_cap_, 0);
  label_.assign(H, 0);
  count_.assign(opt_.clusters, 0);
  centres_.resize(d, 2 * opt_.clusters);
  group_cost_.resize(opt_.clusters);
  q_buf_.resize(H);
  lo_fence_.resize(d);
  hi_fence_.resize(d);
  w_.resize(H);
  result_.best.resize(d);
  result_.history.reserve(static_cast<std::size_t>(opt_.max_iterations) + 1);
  result_.mc_history.reserve(static_cast<std::size_t>(opt_.max_iterations));
  prepared_pop_ = P;
  prepared_max_ = M;
  prepared_k_ = opt_.clusters;
  prepared_iter_ = opt_.max_iterations;
}

// Lloyd's k-means on habitats 0..m-1 in box-normalised coordinates; writes
// label_[j]. Initial centres: k distinct habitats drawn with the run's generator.
void CuckooOptimizer::kmeans(Eigen::Index m) {
  const Eigen::Index d = lower_.size();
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

const CuckooResult& CuckooOptimizer::run(const Objective& cost) { return run(cost, opt_.seed); }

const CuckooResult& CuckooOptimizer::run(const Objective& cost, std::uint64_t seed) {
  validate(opt_);
  require(cost.dim() == dim(), "cost",
          "dimension " + fmt(cost.dim()) + " does not match the bounds' " + fmt(dim()));
  prepare();
  rng_.seed(seed);
  const Eigen::Index d = dim();
  const int Nmax = prepared_max_;
  const double mc_fixed = fixed_motion_coefficient();
  const bool mutate = variant_ != CuckooVariant::coa && opt_.sigma > 0.0;
  const bool eq3 = opt_.immigration == CuckooImmigration::eq3;
  rnd::NormalPairs normal;
  CuckooResult& R = result_;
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
    kmeans(m);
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
  CuckooOptimizer o(lower, upper, variant, opt);
  return o.run(cost);
}

}  // namespace motionlab
