// MEX commands for PlanarArm: planar_arm, arm_fk, arm_fk_batch, arm_jacobian.
// An arm travels through Octave as a plain struct (lengths, base, base_angle)
// and is rebuilt, and so validated, on every call.
#include <cstring>

#include "mex_args.hpp"
#include "mex_types.hpp"
#include "mexutil.hpp"
#include "motionlab/kinematics.hpp"

namespace motionlab_mex {

// Rebuilds a PlanarArm from the struct made by ml_planar_arm. Also used by
// mod_ik.cpp (declared there).
motionlab::PlanarArm arm_from_struct(const mxArray* a, const char* name) {
  if (a == nullptr || !mxIsStruct(a) || mxGetNumberOfElements(a) != 1)
    motionlab::invalid(name, "must be an arm struct made by ml_planar_arm");
  auto field = [&](const char* f) { return struct_field(a, f, name, "ml_planar_arm"); };
  const auto L = arg_vector(field("lengths"), "lengths");
  const auto b = arg_vector(field("base"), "base", 2);
  const double phi0 = arg_scalar(field("base_angle"), "base_angle");
  return motionlab::PlanarArm(L, motionlab::Vec2(b[0], b[1]), phi0);
}

}  // namespace motionlab_mex

using namespace motionlab_mex;

// planar_arm(lengths [, base [, base_angle]]) -> struct
static void cmd_planar_arm(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 1, 3, "planar_arm");
  const auto L = arg_vector(prhs[0], "lengths");
  motionlab::Vec2 base = motionlab::Vec2::Zero();
  if (nrhs > 1) {
    const auto b = arg_vector(prhs[1], "base", 2);
    base = motionlab::Vec2(b[0], b[1]);
  }
  const double phi0 = nrhs > 2 ? arg_scalar(prhs[2], "base_angle") : 0.0;
  const motionlab::PlanarArm arm(L, base, phi0);  // validates
  plhs[0] = make_struct({{"lengths", to_mx(Eigen::MatrixXd(arm.lengths().transpose()))},
                         {"base", to_mx(Eigen::MatrixXd(arm.base().transpose()))},
                         {"base_angle", to_mx(arm.base_angle())}});
}

// arm_fk(arm, q) -> (n+1) x 2
static void cmd_arm_fk(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 2, 2, "arm_fk");
  const auto arm = arm_from_struct(prhs[0], "arm");
  const auto q = arg_vector(prhs[1], "q", arm.n());
  mxArray* out = mxCreateDoubleMatrix(static_cast<mwSize>(arm.n() + 1), 2, mxREAL);
  Eigen::Map<motionlab::JointPoints> p(mxGetPr(out), arm.n() + 1, 2);
  arm.fk_into(q, p);
  plhs[0] = out;
}

// arm_fk_batch(arm, Q) -> m x (n+1) x 2 (Q is m x n)
static void cmd_arm_fk_batch(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 2, 2, "arm_fk_batch");
  const auto arm = arm_from_struct(prhs[0], "arm");
  const auto Q = arg_matrix(prhs[1], "Q", -1, arm.n());
  const mwSize dims[3] = {static_cast<mwSize>(Q.rows()), static_cast<mwSize>(arm.n() + 1), 2};
  mxArray* out = mxCreateNumericArray(3, dims, mxDOUBLE_CLASS, mxREAL);
  // The core's m x 2(n+1) column-major layout is the m x (n+1) x 2 array.
  Eigen::Map<Eigen::MatrixXd> o(mxGetPr(out), Q.rows(), 2 * (arm.n() + 1));
  arm.fk_batch_into(Q, o);
  plhs[0] = out;
}

// arm_jacobian(arm, q) -> 2 x n
static void cmd_arm_jacobian(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 2, 2, "arm_jacobian");
  const auto arm = arm_from_struct(prhs[0], "arm");
  const auto q = arg_vector(prhs[1], "q", arm.n());
  mxArray* out = mxCreateDoubleMatrix(2, static_cast<mwSize>(arm.n()), mxREAL);
  Eigen::Map<motionlab::Jacobian> J(mxGetPr(out), 2, arm.n());
  arm.jacobian_into(q, J);
  plhs[0] = out;
}

// arm_end_effector(arm, q) -> 1 x 2
static void cmd_arm_end_effector(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 2, 2, "arm_end_effector");
  const auto arm = arm_from_struct(prhs[0], "arm");
  const auto q = arg_vector(prhs[1], "q", arm.n());
  plhs[0] = to_mx(Eigen::MatrixXd(arm.end_effector(q).transpose()));
}

// arm_segments(arm, q) -> n x 4, row i = [ax ay bx by] of link i
static void cmd_arm_segments(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 2, 2, "arm_segments");
  const auto arm = arm_from_struct(prhs[0], "arm");
  const auto q = arg_vector(prhs[1], "q", arm.n());
  const auto segs = arm.segments(q);
  Eigen::MatrixXd S(static_cast<Eigen::Index>(segs.size()), 4);
  for (size_t i = 0; i < segs.size(); ++i)
    S.row(static_cast<Eigen::Index>(i)) << segs[i].a.x(), segs[i].a.y(), segs[i].b.x(), segs[i].b.y();
  plhs[0] = to_mx(S);
}

MOTIONLAB_MEX_COMMAND("planar_arm", cmd_planar_arm)
MOTIONLAB_MEX_COMMAND("arm_end_effector", cmd_arm_end_effector)
MOTIONLAB_MEX_COMMAND("arm_segments", cmd_arm_segments)
MOTIONLAB_MEX_COMMAND("arm_fk", cmd_arm_fk)
MOTIONLAB_MEX_COMMAND("arm_fk_batch", cmd_arm_fk_batch)
MOTIONLAB_MEX_COMMAND("arm_jacobian", cmd_arm_jacobian)
