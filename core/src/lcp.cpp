// LCP solvers: Lemke (tableau with lexicographic ratio test), projected
// Gauss-Seidel, enumeration. See lcp.hpp.
#include "motionlab/lcp.hpp"

#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace motionlab {

const char* to_string(LCPStatus s) {
  switch (s) {
    case LCPStatus::solved: return "solved";
    case LCPStatus::ray_termination: return "ray_termination";
    case LCPStatus::max_iterations: return "max_iterations";
    case LCPStatus::no_solution: return "no_solution";
  }
  return "unknown";
}

namespace {

template <class Mat>
void check_problem(const Mat& M, const Eigen::Ref<const VecX>& q) {
  if (M.rows() == 0 || M.cols() == 0) invalid("M", "must not be empty");
  if (M.rows() != M.cols())
    invalid("M", "must be square, got (" + fmt(M.rows()) + ", " + fmt(M.cols()) + ")");
  // Any NaN or inf turns the sum of x * 0 into NaN; one vectorised pass,
  // several times faster than allFinite() on a large M.
  if (!std::isfinite((M.array() * 0.0).sum())) require_finite(M, "M");
  require_size(q, M.rows(), "q");
  require_finite(q, "q");
}

// Pivot tolerance relative to the largest entry of the entering column, and
// the tolerance under which two ratios count as tied.
constexpr double kPivotTol = 1e-12;
constexpr double kTieTol = 1e-12;

}  // namespace

namespace {
template <class Mat>
void measure(const Mat& M, const Eigen::Ref<const VecX>& q, LcpResult& r) {
  r.w.resize(q.size());
  r.w.noalias() = M * r.z;
  r.w += q;
  r.residual = 0.0;
  for (Eigen::Index i = 0; i < q.size(); ++i) r.residual = std::max(r.residual, std::abs(std::min(r.z[i], r.w[i])));
  r.complementarity = std::abs(r.z.dot(r.w));
}
}  // namespace

void lcp_measure(const Eigen::Ref<const MatX>& M, const Eigen::Ref<const VecX>& q, LcpResult& r) { measure(M, q, r); }

void LemkeSolver::reserve_common(int n) {
  if (n <= cap_) return;
  cap_ = n;
  basis_.resize(n);
  ties_.reserve(n);
  ratio_.resize(n);
}

void LemkeSolver::reserve(int n) {
  reserve_common(n);
  reserve_tableau(n);  // the tableau form, or the fallback of long product-form runs
  if (form_ == LemkeForm::product) reserve_product(n);
}

void LemkeSolver::reserve_tableau(int n) {
  if (n <= tcap_) return;
  tcap_ = n;
  T_.resize(n, 2 * n + 2);
  col_.resize(n);
  row_.resize(2 * n + 2);
}

int LemkeSolver::product_limit(int n) { return 2 * n + 2; }

void LemkeSolver::reserve_product(int n) {
  if (n <= pcap_) return;
  pcap_ = n;
  const int limit = product_limit(n);
  E_.resize(n, limit);
  for (VecX* v : {&d_, &x_, &v_}) v->resize(n);
  piv_.resize(limit);
  er_.resize(limit);
  ec_.resize(limit);
}

// The dense tableau: the entering column, the values and the columns of
// B^-1 are read straight from T; a pivot updates all 2n+2 columns.
template <class Mat>
struct LemkeSolver::TableauForm {
  Eigen::Block<MatX> T;
  Eigen::VectorBlock<VecX> col, row;
  int n, rhs;
  TableauForm(LemkeSolver& s, const Mat& M, const Eigen::Ref<const VecX>& q, int n_)
      : T(s.T_.topLeftCorner(n_, 2 * n_ + 2)), col(s.col_.head(n_)), row(s.row_.head(2 * n_ + 2)), n(n_),
        rhs(2 * n_ + 1) {
    // Tableau of w - M z - e z0 = q with the slack basis w.
    T.leftCols(n).setIdentity();
    T.middleCols(n, n) = -M;
    T.col(2 * n).setConstant(-1.0);
    T.col(rhs) = q;
  }
  void load(int /*enter*/) {}
  const double* dcol(int enter) const { return T.col(enter).data(); }
  const double* xcol() const { return T.col(rhs).data(); }
  const double* wcol(int j) const { return T.col(j).data(); }  // column j of B^-1
  void pivot(int r, int c) {
    row = T.row(r).transpose() / T(r, c);
    col = T.col(c);
    col[r] = 0.0;
    T.row(r) = row.transpose();
    T.noalias() -= col * row.transpose();
    T(r, c) = 1.0;
  }
};

// The product form (lcp.hpp): B^-1 = E_p ... E_1, one eta per pivot,
// stored as the pivot row r_t, the pivot value and the pivot column with a
// zero in row r_t. Applying E_t to a column does to it exactly what pivot t
// of the tableau did to that column (same operations, same order), so a
// column built here equals, bit for bit, the tableau's column: the two forms
// take identical pivots. A column is built only when needed: the entering
// one at every pivot, the slack columns j (= column j of B^-1) in a tie
// break. After `limit` pivots the eta file costs more per pivot than the
// tableau, so the form builds the tableau by replaying its pivots and
// carries on with it.
template <class Mat>
struct LemkeSolver::ProductForm {
  LemkeSolver& s;
  const Mat& M;
  const Eigen::Ref<const VecX>& q;
  int n, limit, p = 0;
  std::optional<TableauForm<Mat>> tab;
  ProductForm(LemkeSolver& s_, const Mat& M_, const Eigen::Ref<const VecX>& q_, int n_)
      : s(s_), M(M_), q(q_), n(n_), limit(product_limit(n_)) {
    s.x_.head(n) = q;
  }
  // Column `var` of the current tableau, into a.
  void column(int var, Eigen::VectorBlock<VecX> a) const {
    if (var < n) {
      a.setZero();
      a[var] = 1.0;
    } else if (var == 2 * n) {
      a.setConstant(-1.0);
    } else {
      a = -M.col(var - n);
    }
    for (int t = 0; t < p; ++t) {
      const int r = s.er_[t];
      if (a[r] == 0.0) continue;  // E_t leaves the column as it is
      const double f = a[r] / s.piv_[t];
      a.noalias() -= f * s.E_.col(t).head(n);
      a[r] = f;
    }
  }
  void load(int enter) {
    if (!tab) column(enter, s.d_.head(n));
  }
  const double* dcol(int enter) const { return tab ? tab->dcol(enter) : s.d_.data(); }
  const double* xcol() const { return tab ? tab->xcol() : s.x_.data(); }
  const double* wcol(int j) {
    if (tab) return tab->wcol(j);
    column(j, s.v_.head(n));
    return s.v_.data();
  }
  void pivot(int r, int c) {
    if (!tab && p == limit) {
      s.reserve_tableau(n);
      tab.emplace(s, M, q, n);
      for (int t = 0; t < p; ++t) tab->pivot(s.er_[t], s.ec_[t]);
    }
    if (tab) {
      tab->pivot(r, c);
      return;
    }
    auto e = s.E_.col(p).head(n);
    e = s.d_.head(n);
    const double piv = e[r];
    e[r] = 0.0;
    auto x = s.x_.head(n);
    const double theta = x[r] / piv;
    x.noalias() -= theta * e;
    x[r] = theta;
    s.er_[p] = r;
    s.ec_[p] = c;
    s.piv_[p] = piv;
    ++p;
  }
};

template <class Mat>
void LemkeSolver::solve_impl(const Mat& M, const Eigen::Ref<const VecX>& q, LcpResult& out, int max_pivots) {
  const int n = static_cast<int>(q.size());
  out.z.resize(n);
  out.pivots = 0;
  if (q.minCoeff() >= 0.0) {  // z = 0 already solves it
    out.z.setZero();
    out.status = LCPStatus::solved;
    measure(M, q, out);
    return;
  }
  reserve_common(n);
  if (form_ == LemkeForm::product) {
    reserve_product(n);
    ProductForm<Mat> f(*this, M, q, n);
    run(f, M, q, out, max_pivots);
  } else {
    reserve_tableau(n);
    TableauForm<Mat> f(*this, M, q, n);
    run(f, M, q, out, max_pivots);
  }
}

// The pivoting rules, shared by both forms.
template <class Form, class Mat>
void LemkeSolver::run(Form& f, const Mat& M, const Eigen::Ref<const VecX>& q, LcpResult& out, int max_pivots) {
  const int n = static_cast<int>(q.size());
  const int z0 = 2 * n;
  for (int i = 0; i < n; ++i) basis_[i] = i;
  auto pivot = [&](int r, int c) {
    const int leaving = basis_[r];
    f.pivot(r, c);
    basis_[r] = c;
    ++out.pivots;
    return leaving;
  };

  // First pivot: z0 enters at the level that makes every row feasible; the
  // most negative q_i leaves. Among ties the lexicographic rule (rows of
  // [q | I]) prefers the largest index.
  int r = 0;
  for (int i = 1; i < n; ++i)
    if (q[i] <= q[r]) r = i;
  f.load(z0);
  int leaving = pivot(r, z0);
  out.status = LCPStatus::max_iterations;
  while (true) {
    if (leaving == z0) {
      out.status = LCPStatus::solved;
      break;
    }
    if (out.pivots >= max_pivots) break;
    const int enter = leaving < n ? leaving + n : leaving - n;  // the complement of the leaver
    f.load(enter);
    const double* d = f.dcol(enter);
    const double* x = f.xcol();
    double* ratio = ratio_.data();
    // Ratio test over rows with a positive entry in the entering column.
    double dmax = 0.0;
    for (int i = 0; i < n; ++i) dmax = std::max(dmax, std::abs(d[i]));
    const double ptol = kPivotTol * std::max(1.0, dmax);
    double theta = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i) {
      ratio[i] = d[i] > ptol ? x[i] / d[i] : std::numeric_limits<double>::infinity();
      theta = std::min(theta, ratio[i]);
    }
    if (!std::isfinite(theta)) {  // secondary ray: z0 can grow without bound
      out.status = LCPStatus::ray_termination;
      break;
    }
    const double ttol = kTieTol * (1.0 + std::abs(theta));
    ties_.clear();
    int artificial = -1;
    for (int i = 0; i < n; ++i)
      if (ratio[i] <= theta + ttol) {
        ties_.push_back(i);
        if (basis_[i] == z0) artificial = i;
      }
    if (artificial >= 0) {
      r = artificial;  // z0 leaves first: that ends the method with a solution
    } else {
      // Lexicographic tie break on the rows of B^-1 (the w columns) scaled by
      // the pivot column: makes every pivot strictly decrease a lexicographic
      // objective, so no basis repeats.
      for (int j = 0; j < n && ties_.size() > 1; ++j) {
        const double* bj = f.wcol(j);
        double best = std::numeric_limits<double>::infinity();
        for (int i : ties_) best = std::min(best, bj[i] / d[i]);
        const double tol = kTieTol * (1.0 + std::abs(best));
        size_t k = 0;
        for (int i : ties_)
          if (bj[i] / d[i] <= best + tol) ties_[k++] = i;
        ties_.resize(k);
      }
      r = ties_.front();
    }
    leaving = pivot(r, enter);
  }
  out.z.setZero();
  for (int i = 0; i < n; ++i)
    if (basis_[i] >= n && basis_[i] < z0) out.z[basis_[i] - n] = std::max(0.0, f.xcol()[i]);
  measure(M, q, out);
}

void LemkeSolver::solve(const Eigen::Ref<const MatX>& M, const Eigen::Ref<const VecX>& q, LcpResult& out,
                        int max_pivots) {
  check_problem(M, q);
  validate(LemkeOptions{max_pivots});
  solve_impl(M, q, out, max_pivots);
}

void LemkeSolver::solve_row_major(const RowMajorRef& M, const Eigen::Ref<const VecX>& q, LcpResult& out, int max_pivots) {
  check_problem(M, q);
  validate(LemkeOptions{max_pivots});
  solve_impl(M, q, out, max_pivots);
}

void LemkeSolver::solve_unchecked(const Eigen::Ref<const MatX>& M, const Eigen::Ref<const VecX>& q,
                                  LcpResult& out, int max_pivots) {
  solve_impl(M, q, out, max_pivots);
}

// int budgets: the upper end keeps a front end's integer inside int.
const OptionTable<LemkeOptions>& lcp_lemke_option_table() {
  static const OptionTable<LemkeOptions> t = OptionTable<LemkeOptions>("lcp_lemke").add(
      "max_pivots", &LemkeOptions::max_pivots, "pivot budget (z0 entering counts)", within(1, 2147483647));
  return t;
}

const OptionTable<PgsOptions>& lcp_pgs_option_table() {
  using O = PgsOptions;
  static const OptionTable<O> t =
      OptionTable<O>("lcp_pgs")
          .add("omega", &O::omega, "over-relaxation factor", OptionRange{0.0, 2.0, true, true})
          .add("tol", &O::tol, "stop once max |min(z, w)| <= tol", positive())
          .add("max_iterations", &O::max_iterations, "sweep budget", within(1, 2147483647));
  return t;
}

void validate(const LemkeOptions& o) { lcp_lemke_option_table().validate(o); }
void validate(const PgsOptions& o) { lcp_pgs_option_table().validate(o); }

LcpResult lcp_lemke(const Eigen::Ref<const MatX>& M, const Eigen::Ref<const VecX>& q, int max_pivots) {
  LemkeSolver s;
  LcpResult r;
  s.solve(M, q, r, max_pivots);
  return r;
}

LcpResult lcp_lemke(const Eigen::Ref<const MatX>& M, const Eigen::Ref<const VecX>& q, const LemkeOptions& o) {
  return lcp_lemke(M, q, o.max_pivots);
}

LcpResult lcp_pgs(const Eigen::Ref<const MatX>& M, const Eigen::Ref<const VecX>& q, double omega, double tol,
                  int max_iter) {
  return lcp_pgs(M, q, PgsOptions{omega, tol, max_iter});
}

LcpResult lcp_pgs(const Eigen::Ref<const MatX>& M, const Eigen::Ref<const VecX>& q, const PgsOptions& options) {
  check_problem(M, q);
  validate(options);
  const double omega = options.omega, tol = options.tol;
  const int max_iter = options.max_iterations;
  const Eigen::Index n = q.size();
  for (Eigen::Index i = 0; i < n; ++i)
    if (!(M(i, i) > 0.0))
      invalid("M", "projected Gauss-Seidel needs a positive diagonal (M[" + fmt(i) + ", " + fmt(i) +
                       "] = " + fmt(M(i, i)) + ")");
  LcpResult r;
  r.z = VecX::Zero(n);
  r.status = LCPStatus::max_iterations;
  // Rows of M are read often: a row-major copy keeps them contiguous.
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Mr = M;
  VecX z_prev(n);  // last finite iterate, kept in case the sweeps overflow (tiny diagonal)
  for (r.pivots = 1; r.pivots <= max_iter; ++r.pivots) {
    z_prev = r.z;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double wi = Mr.row(i).dot(r.z) + q[i];
      r.z[i] = std::max(0.0, r.z[i] - omega * wi / Mr(i, i));
    }
    lcp_measure(M, q, r);
    if (!r.z.allFinite() || !r.w.allFinite() || !std::isfinite(r.complementarity)) {
      // diverged (e.g. a tiny diagonal): the last finite iterate, status max_iterations
      r.z = z_prev;
      lcp_measure(M, q, r);
      return r;
    }
    if (r.residual <= tol) {
      r.status = LCPStatus::solved;
      return r;
    }
  }
  r.pivots = max_iter;
  return r;
}

LcpResult lcp_enum(const Eigen::Ref<const MatX>& M, const Eigen::Ref<const VecX>& q) {
  check_problem(M, q);
  const int n = static_cast<int>(q.size());
  if (n > kEnumMaxN)
    invalid("M", "enumeration is limited to n <= " + fmt(kEnumMaxN) + " (got n = " + fmt(n) + ")");
  const double scale = 1.0 + M.cwiseAbs().maxCoeff() + q.cwiseAbs().maxCoeff();
  const double tol = 1e-10 * scale;
  // Index sets by increasing size, so the trivial z = 0 is tried first.
  std::vector<unsigned> masks(1u << n);
  for (unsigned m = 0; m < masks.size(); ++m) masks[m] = m;
  std::stable_sort(masks.begin(), masks.end(),
                   [](unsigned a, unsigned b) { return __builtin_popcount(a) < __builtin_popcount(b); });
  LcpResult r;
  r.z = VecX::Zero(n);
  std::vector<int> S;
  for (unsigned mask : masks) {
    ++r.pivots;
    S.clear();
    for (int i = 0; i < n; ++i)
      if (mask & (1u << i)) S.push_back(i);
    const int k = static_cast<int>(S.size());
    VecX zS = VecX::Zero(k);
    if (k > 0) {
      MatX A(k, k);
      VecX rhs(k);
      for (int a = 0; a < k; ++a) {
        rhs[a] = -q[S[a]];
        for (int b = 0; b < k; ++b) A(a, b) = M(S[a], S[b]);
      }
      // Minimum-norm least squares: also handles the singular blocks of PSD M;
      // the residual check below rejects inconsistent systems.
      zS = A.completeOrthogonalDecomposition().solve(rhs);
      if (!zS.allFinite() || (A * zS - rhs).cwiseAbs().maxCoeff() > tol) continue;
      if (zS.minCoeff() < -tol) continue;
    }
    r.z.setZero();
    for (int a = 0; a < k; ++a) r.z[S[a]] = std::max(0.0, zS[a]);
    lcp_measure(M, q, r);
    if (r.w.minCoeff() >= -tol) {
      r.status = LCPStatus::solved;
      return r;
    }
  }
  r.z.setZero();
  lcp_measure(M, q, r);
  r.status = LCPStatus::no_solution;
  return r;
}

}  // namespace motionlab
