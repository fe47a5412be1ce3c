// MEX commands of the LCP solvers: lcp_lemke, lcp_pgs, lcp_enum.
// Each returns struct(z, w, status, pivots, residual, complementarity).
#include <cmath>

#include "mexutil.hpp"
#include "motionlab/lcp.hpp"

using namespace motionlab;
using namespace motionlab_mex;

namespace {

mxArray* lcp_struct(const LcpResult& r) {
  return make_struct({{"z", to_mx(MatX(r.z))},
                      {"w", to_mx(MatX(r.w))},
                      {"status", to_mx(std::string(to_string(r.status)))},
                      {"pivots", to_mx(static_cast<double>(r.pivots))},
                      {"residual", to_mx(r.residual)},
                      {"complementarity", to_mx(r.complementarity)}});
}

int count_option(const Options& o, const char* name, int dflt) {
  const double v = o.scalar(name, dflt);
  if (v != std::floor(v) || v < 1 || v > 2147483647.0) invalid(name, "must be a positive integer");
  return static_cast<int>(v);
}

// M and q as they come: a non-square or mismatched M / q is reported by the core.
MatX arg_M(const mxArray* a) { return arg_matrix(a, "M", -1, -1, false); }
VecX arg_q(const mxArray* a) { return arg_vector(a, "q", -1, false); }

}  // namespace

static void cmd_lcp_lemke(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 2) need_args(nrhs, 2, 2, "lcp_lemke");
  const Options o(nrhs, prhs, 2);
  o.check_known({"max_pivots"});
  plhs[0] = lcp_struct(lcp_lemke(arg_M(prhs[0]), arg_q(prhs[1]), count_option(o, "max_pivots", kLemkeMaxPivots)));
}

static void cmd_lcp_pgs(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 2) need_args(nrhs, 2, 2, "lcp_pgs");
  const Options o(nrhs, prhs, 2);
  o.check_known({"omega", "tol", "max_iterations", "max_iter"});
  plhs[0] = lcp_struct(lcp_pgs(arg_M(prhs[0]), arg_q(prhs[1]), o.scalar("omega", 1.0), o.scalar("tol", 1e-10),
                               count_option(o, o.spelled("max_iterations", "max_iter"), 10000)));
}

static void cmd_lcp_enum(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 2, 2, "lcp_enum");
  plhs[0] = lcp_struct(lcp_enum(arg_M(prhs[0]), arg_q(prhs[1])));
}

MOTIONLAB_MEX_COMMAND("lcp_lemke", cmd_lcp_lemke)
MOTIONLAB_MEX_COMMAND("lcp_pgs", cmd_lcp_pgs)
MOTIONLAB_MEX_COMMAND("lcp_enum", cmd_lcp_enum)
