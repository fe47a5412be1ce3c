// Linear complementarity problems (docs/models/p004.md, section 1):
//
//   find z >= 0 with w = M z + q >= 0 and z^T w = 0.
//
// Three solvers: Lemke's complementary pivoting (covering vector e, the
// lexicographic ratio test against cycling), projected Gauss-Seidel with
// over-relaxation (symmetric PSD M with a positive diagonal), and brute-force
// enumeration of the complementary index sets (n <= 12; the test oracle).
#pragma once

#include <vector>

#include "motionlab/common.hpp"
#include "motionlab/option_table.hpp"

namespace motionlab {

enum class LCPStatus {
  solved,           // z, w satisfy the conditions (to rounding)
  ray_termination,  // Lemke left along a secondary ray: no solution found (e.g. infeasible)
  max_iterations,   // pivot / sweep budget used up
  no_solution,      // enumeration only: no complementary index set gives a solution
};

const char* to_string(LCPStatus s);

enum class LcpMethod { lemke, pgs };

struct LcpResult {
  VecX z, w;                          // w = M z + q, recomputed from z
  LCPStatus status = LCPStatus::max_iterations;
  int pivots = 0;                     // Lemke: pivots (z0 entering counts); PGS: sweeps; enum: sets tried
  double residual = 0.0;              // |min(z, w)|_inf
  double complementarity = 0.0;       // |z^T w|
};

// Default Lemke budget: enough for Murty's exponential family up to n = 13.
constexpr int kLemkeMaxPivots = 10000;
// Largest n lcp_enum accepts (2^12 = 4096 index sets).
constexpr int kEnumMaxN = 12;

// Two forms of the same pivoting method (docs/models/p004.md, "Lemke's
// method: product form and tableau"). They take identical pivots, bit for
// bit, and so return identical results:
//  * tableau: the dense tableau [I | -M | -e | q] (n x 2n+2); each pivot
//    updates all of it, O(n^2) per pivot whatever the pivot count.
//  * product (the default): the product form of the basis inverse,
//    B^-1 = E_p ... E_1, one eta vector per pivot. Only the columns the
//    method reads are built: the entering one at each pivot (the etas applied
//    to a column of [I | -M | -e], O(n p) at pivot p) and, in a tie break,
//    columns of B^-1. A run of P pivots costs O(n P^2) instead of O(n^2 P):
//    at n = 200 and ~100 pivots about 10x less time than the tableau, and it
//    is faster at every size we measured (n = 2 .. 200). An eta repeats the
//    tableau's own arithmetic on that column, which is why the pivots agree
//    exactly. Past 2n+2 pivots (Murty-like runs) the etas cost more than the
//    tableau, so the solver rebuilds the tableau by replaying the pivots and
//    finishes with it.
enum class LemkeForm { product, tableau };

// Reusable Lemke workspace. After the first call of a given size (or any
// smaller size) the pivot loop allocates nothing: the buffers only grow.
class LemkeSolver {
 public:
  LemkeSolver() = default;
  explicit LemkeSolver(int capacity, LemkeForm form = LemkeForm::product) : form_(form) { reserve(capacity); }
  // Sizes the buffers for problems up to size n (the product form also
  // reserves its tableau fallback, so that no run allocates).
  void reserve(int n);
  void set_form(LemkeForm f) { form_ = f; }
  LemkeForm form() const { return form_; }

  // Validated entry point (M square n x n, q length n, all finite, n >= 1).
  void solve(const Eigen::Ref<const MatX>& M, const Eigen::Ref<const VecX>& q, LcpResult& out,
             int max_pivots = kLemkeMaxPivots);
  // The same (validated) for a row-major M, e.g. a NumPy array in C order,
  // read in place instead of copied.
  using RowMajorRef = Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;
  void solve_row_major(const RowMajorRef& M, const Eigen::Ref<const VecX>& q, LcpResult& out,
                       int max_pivots = kLemkeMaxPivots);
  // Same without validation, for hot loops whose inputs are known good.
  void solve_unchecked(const Eigen::Ref<const MatX>& M, const Eigen::Ref<const VecX>& q,
                       LcpResult& out, int max_pivots = kLemkeMaxPivots);

 private:
  template <class Mat>
  struct TableauForm;
  template <class Mat>
  struct ProductForm;
  template <class Mat>
  void solve_impl(const Mat& M, const Eigen::Ref<const VecX>& q, LcpResult& out, int max_pivots);
  template <class Form, class Mat>
  void run(Form& f, const Mat& M, const Eigen::Ref<const VecX>& q, LcpResult& out, int max_pivots);
  void reserve_common(int n);
  void reserve_tableau(int n);
  void reserve_product(int n);

  LemkeForm form_ = LemkeForm::product;
  std::vector<int> basis_; // basic variable of each row: 0..n-1 w, n..2n-1 z, 2n z0
  std::vector<int> ties_;  // rows tied in the ratio test
  VecX ratio_;             // ratio test values
  int cap_ = 0;            // size of basis_ / ties_
  // tableau form
  MatX T_;                 // tableau [I | -M | -e | q] after pivots (rows n, cols 2n+2)
  VecX col_, row_;         // pivot column / row buffers
  int tcap_ = 0;
  // product form
  static int product_limit(int n);  // etas kept before switching to the tableau
  MatX E_;                 // eta columns (pivot column, zero in the pivot row), one per pivot
  VecX piv_;               // pivot values
  std::vector<int> er_, ec_;  // pivot rows, entering variables
  VecX d_, x_, v_;         // entering column, basic values, a column of B^-1
  int pcap_ = 0;
};

// The solvers' settings, each with its option table (the one contract of
// the Python keywords and the Octave name/value pairs).
struct LemkeOptions {
  int max_pivots = kLemkeMaxPivots;  // pivot budget (z0 entering counts)
};
struct PgsOptions {
  double omega = 1.0;          // over-relaxation, in (0, 2)
  double tol = 1e-10;          // stop once |min(z, w)|_inf <= tol
  int max_iterations = 10000;  // sweep budget
};
const OptionTable<LemkeOptions>& lcp_lemke_option_table();
const OptionTable<PgsOptions>& lcp_pgs_option_table();
// Throw std::invalid_argument naming the offending option (the tables).
void validate(const LemkeOptions& options);
void validate(const PgsOptions& options);

LcpResult lcp_lemke(const Eigen::Ref<const MatX>& M, const Eigen::Ref<const VecX>& q,
                    int max_pivots = kLemkeMaxPivots);
LcpResult lcp_lemke(const Eigen::Ref<const MatX>& M, const Eigen::Ref<const VecX>& q, const LemkeOptions& options);

// Projected Gauss-Seidel: z_i <- max(0, z_i - omega (M z + q)_i / M_ii),
// sweeping i = 0..n-1, until |min(z, w)|_inf <= tol. omega in (0, 2).
LcpResult lcp_pgs(const Eigen::Ref<const MatX>& M, const Eigen::Ref<const VecX>& q, double omega = 1.0,
                  double tol = 1e-10, int max_iter = 10000);
LcpResult lcp_pgs(const Eigen::Ref<const MatX>& M, const Eigen::Ref<const VecX>& q, const PgsOptions& options);

// Tries every complementary index set (by increasing size) and returns the
// first that solves the problem; n <= kEnumMaxN.
LcpResult lcp_enum(const Eigen::Ref<const MatX>& M, const Eigen::Ref<const VecX>& q);

// Fills w = M z + q, residual and complementarity of a candidate z.
void lcp_measure(const Eigen::Ref<const MatX>& M, const Eigen::Ref<const VecX>& q, LcpResult& r);

}  // namespace motionlab
