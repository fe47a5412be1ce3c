// MEX commands for IK: ik_jacobian, ik_halfangle.
#include "mexutil.hpp"
#include "motionlab/ik.hpp"

#include "mex_options.hpp"
#include "mex_types.hpp"

using namespace motionlab_mex;

namespace {
mxArray* row(const Eigen::VectorXd& v) { return to_mx(Eigen::MatrixXd(v.transpose())); }
}  // namespace

// ik_jacobian(arm, target, q0, 'tol', t, 'max_iterations', k, 'damping', d, 'lower', lo, 'upper', hi)
// -> struct(q, status, iterations, error, limited); the options are ik_option_table()'s
// ('damping', [] means adaptive), beside the joint limits 'lower' and 'upper'.
static void cmd_ik_jacobian(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 3) need_args(nrhs, 3, 3, "ik_jacobian");
  const auto arm = arm_from_struct(prhs[0], "arm");
  const auto t = arg_vector(prhs[1], "target", 2);
  const auto q0 = arg_vector(prhs[2], "q0", arm.n());
  Options opts = respelled(Options(nrhs, prhs, 3), "max_iterations", "max_iter");
  if (const mxArray* d = opts.get("damping"); d && mxIsEmpty(d)) opts.values.erase("damping");  // [] = adaptive
  motionlab::IKOptions o = options_from_pairs(motionlab::ik_option_table(), opts, {"lower", "upper"});
  if (const mxArray* lo = opts.get("lower")) o.lower = arg_vector(lo, "lower", arm.n(), false);
  if (const mxArray* hi = opts.get("upper")) o.upper = arg_vector(hi, "upper", arm.n(), false);
  const motionlab::IKResult r = motionlab::ik_jacobian(arm, motionlab::Vec2(t[0], t[1]), q0, o);
  plhs[0] = make_struct({{"q", row(r.q)},
                         {"status", to_mx(std::string(motionlab::to_string(r.status)))},
                         {"iterations", to_mx(static_cast<double>(r.iterations))},
                         {"error", to_mx(r.error)},
                         {"limited", mxCreateLogicalScalar(r.limited)}});
}

// ik_halfangle(L1, L2, targets, 'base', b, 'base_angle', a) -> struct(elbow_up, elbow_down, reachable)
static void cmd_ik_halfangle(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 3) need_args(nrhs, 3, 3, "ik_halfangle");
  const double L1 = arg_scalar(prhs[0], "L1"), L2 = arg_scalar(prhs[1], "L2");
  const auto T = arg_matrix(prhs[2], "targets", -1, 2);
  const Options opts(nrhs, prhs, 3);
  opts.check_known({"base", "base_angle"});
  motionlab::Vec2 base = motionlab::Vec2::Zero();
  if (const mxArray* b = opts.get("base")) {
    const auto bv = arg_vector(b, "base", 2);
    base = motionlab::Vec2(bv[0], bv[1]);
  }
  const double phi0 = opts.scalar("base_angle", 0.0);
  motionlab::HalfAngleBatch s;
  motionlab::ik_halfangle_batch(L1, L2, T, base, phi0, s);
  mxArray* reach = mxCreateLogicalMatrix(static_cast<mwSize>(T.rows()), 1);
  mxLogical* rp = mxGetLogicals(reach);
  for (Eigen::Index i = 0; i < T.rows(); ++i) rp[i] = s.reachable[i];
  plhs[0] = make_struct({{"elbow_up", to_mx(s.elbow_up)},
                         {"elbow_down", to_mx(s.elbow_down)},
                         {"reachable", reach}});
}

MOTIONLAB_MEX_COMMAND("ik_jacobian", cmd_ik_jacobian)
MOTIONLAB_MEX_COMMAND("ik_halfangle", cmd_ik_halfangle)
