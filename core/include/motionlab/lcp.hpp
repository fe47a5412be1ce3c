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

// Reusable Lemke workspace. After the first call of a given size (or any
// smaller size) the pivot loop allocates nothing: the tableau lives in a
// buffer that only grows.
class LemkeSolver {
 public:
  LemkeSolver() = default;
  explicit LemkeSolver(int capacity) { reserve(capacity); }
  void reserve(int n);

  // Validated entry point (M square n x n, q length n, all finite, n >= 1).
  void solve(const Eigen::Ref<const MatX>& M, const Eigen::Ref<const VecX>& q, LcpResult& out,
             int max_pivots = kLemkeMaxPivots);
  // Same without validation, for hot loops whose inputs are known good.
  void solve_unchecked(const Eigen::Ref<const MatX>& M, const Eigen::Ref<const VecX>& q,
                       LcpResult& out, int max_pivots = kLemkeMaxPivots);

 private:
  MatX T_;                 // tableau [I | -M | -e | q] after pivots (rows n, cols 2n+2)
  VecX col_, row_;         // pivot column / row buffers
  std::vector<int> basis_; // basic variable of each row: 0..n-1 w, n..2n-1 z, 2n z0
  std::vector<int> ties_;  // rows tied in the ratio test
  int cap_ = 0;
};

LcpResult lcp_lemke(const Eigen::Ref<const MatX>& M, const Eigen::Ref<const VecX>& q,
                    int max_pivots = kLemkeMaxPivots);

// Projected Gauss-Seidel: z_i <- max(0, z_i - omega (M z + q)_i / M_ii),
// sweeping i = 0..n-1, until |min(z, w)|_inf <= tol. omega in (0, 2).
LcpResult lcp_pgs(const Eigen::Ref<const MatX>& M, const Eigen::Ref<const VecX>& q, double omega = 1.0,
                  double tol = 1e-10, int max_iter = 10000);

// Tries every complementary index set (by increasing size) and returns the
// first that solves the problem; n <= kEnumMaxN.
LcpResult lcp_enum(const Eigen::Ref<const MatX>& M, const Eigen::Ref<const VecX>& q);

// Fills w = M z + q, residual and complementarity of a candidate z.
void lcp_measure(const Eigen::Ref<const MatX>& M, const Eigen::Ref<const VecX>& q, LcpResult& r);

}  // namespace motionlab
