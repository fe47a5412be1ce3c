// MEX commands of the LCP solvers: lcp_lemke, lcp_pgs, lcp_enum.
// Each returns struct(z, w, status, pivots, residual, complementarity).
#include <cmath>

#include "mex_options.hpp"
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

// M and q as they come: a non-square or mismatched M / q is reported by the core.
MatX arg_M(const mxArray* a) { return arg_matrix(a, "M", -1, -1, false); }
VecX arg_q(const mxArray* a) { return arg_vector(a, "q", -1, false); }

}  // namespace

static void cmd_lcp_lemke(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 2) need_args(nrhs, 2, 2, "lcp_lemke");
  const LemkeOptions o = options_from_pairs(lcp_lemke_option_table(), Options(nrhs, prhs, 2));
  plhs[0] = lcp_struct(lcp_lemke(arg_M(prhs[0]), arg_q(prhs[1]), o));
}

static void cmd_lcp_pgs(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 2) need_args(nrhs, 2, 2, "lcp_pgs");
  Options opts(nrhs, prhs, 2);
  if (std::string(opts.spelled("max_iterations", "max_iter")) == "max_iter") {  // the old spelling, renamed
    opts.values["max_iterations"] = opts.values["max_iter"];
    opts.values.erase("max_iter");
  }
  const PgsOptions o = options_from_pairs(lcp_pgs_option_table(), opts);
  plhs[0] = lcp_struct(lcp_pgs(arg_M(prhs[0]), arg_q(prhs[1]), o));
}

static void cmd_lcp_enum(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 2, 2, "lcp_enum");
  plhs[0] = lcp_struct(lcp_enum(arg_M(prhs[0]), arg_q(prhs[1])));
}

MOTIONLAB_MEX_COMMAND("lcp_lemke", cmd_lcp_lemke)
MOTIONLAB_MEX_COMMAND("lcp_pgs", cmd_lcp_pgs)
MOTIONLAB_MEX_COMMAND("lcp_enum", cmd_lcp_enum)
