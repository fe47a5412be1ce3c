// MEX commands of the mobile base: mecanum kinematics, the path follower,
// the LiDAR and the replanning loop. A Mecanum base and a LiDAR travel
// through Octave as plain structs and are rebuilt, and so re-validated, on
// every call; so are grid maps given as structs (an MlGridMap is used live,
// see mod_grid.cpp).
#include <cmath>

#include "mex_args.hpp"
#include "mex_options.hpp"
#include "mex_types.hpp"
#include "mex_options.hpp"
#include "mexutil.hpp"
#include "motionlab/mobile.hpp"
#include "motionlab/navigate.hpp"

using namespace motionlab;
using namespace motionlab_mex;

namespace {

Lidar lidar_from_struct(const mxArray* s) {
  if (s == nullptr || !mxIsStruct(s) || mxGetNumberOfElements(s) != 1)
    invalid("lidar", "must be a LiDAR struct (from ml_lidar)");
  auto field = [&](const char* f) { return struct_field(s, f, "lidar", "ml_lidar"); };
  return Lidar(arg_scalar(field("range_min"), "lidar.range_min"), arg_scalar(field("range_max"), "lidar.range_max"),
               arg_scalar(field("fov"), "lidar.fov"), arg_scalar(field("step"), "lidar.step"),
               arg_scalar(field("rate"), "lidar.rate"), arg_scalar(field("noise_sigma"), "lidar.noise_sigma"),
               seed_value(field("seed"), "lidar.seed"));
}

mxArray* lidar_struct(const Lidar& l) {
  return make_struct({{"range_min", to_mx(l.range_min())}, {"range_max", to_mx(l.range_max())},
                      {"fov", to_mx(l.fov())}, {"step", to_mx(l.step())}, {"rate", to_mx(l.rate())},
                      {"noise_sigma", to_mx(l.noise_sigma())}, {"seed", to_mx(static_cast<double>(l.seed()))},
                      {"beams", to_mx(static_cast<double>(l.beams()))}});
}

// ml_lidar('range_max', 5.6, ...) -> struct
void cmd_lidar(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  const Lidar l(options_from_pairs(lidar_option_table(), Options(nrhs, prhs, 0)));
  plhs[0] = lidar_struct(l);
}

// ml_lidar_scan(lidar, m, pose) -> struct; the noise comes from lidar.seed (same seed, same scan).
void cmd_lidar_scan(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 3, 3, "lidar_scan");
  Lidar l = lidar_from_struct(prhs[0]);
  const auto ma = map_arg(prhs[1], "m");
  const GridMap& m = ma->value;
  const Vec3 pose = arg_vector(prhs[2], "pose", 3);
  const LidarScan s = l.scan(m, pose);
  MatX cells(s.cells.rows(), 2);
  for (Eigen::Index i = 0; i < s.cells.rows(); ++i) cells.row(i) << s.cells(i, 0) + 1, s.cells(i, 1) + 1;
  mxArray* hit = mxCreateLogicalMatrix(static_cast<mwSize>(s.hit.size()), 1);
  for (Eigen::Index i = 0; i < s.hit.size(); ++i) mxGetLogicals(hit)[i] = s.hit[i];
  plhs[0] = make_struct({{"angles", to_mx(MatX(s.angles))}, {"ranges", to_mx(MatX(s.ranges))}, {"hit", hit},
                         {"points", to_mx(s.points)}, {"cells", to_mx(cells)}});
}

// ml_navigate(world, known, start, goal, 'planner', 'astar', 'seed', 0, ...)
void cmd_navigate(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 4) invalid("navigate", "expected world, known, start, goal and name/value options");
  const auto world_arg = map_arg(prhs[0], "world");
  const auto known_arg = map_arg(prhs[1], "known");
  const GridMap& world = world_arg->value;
  const GridMap& known = known_arg->value;
  const Vec2 start = arg_vector(prhs[2], "start", 2), goal = arg_vector(prhs[3], "goal", 2);
  const Options opts(nrhs, prhs, 4);
  Options numeric = opts;  // planner and lidar are not numbers: read beside the table
  numeric.values.erase("planner");
  numeric.values.erase("lidar");
  NavigateOptions o = options_from_pairs(navigate_option_table(), numeric);
  if (const mxArray* l = opts.get("lidar")) o.lidar = lidar_from_struct(l);
  const std::string method = opts.get("planner") ? arg_string(opts.get("planner"), "planner") : "astar";
  const NavigationResult r = navigate(world, known, start, goal, make_global_planner(method), o);

  const char* names[] = {"time", "pose", "reason", "success", "path", "cpu_time", "new_cells"};
  mxArray* log = mxCreateStructMatrix(static_cast<mwSize>(r.log.size()), 1, 7, names);
  for (size_t i = 0; i < r.log.size(); ++i) {
    const ReplanEvent& e = r.log[i];
    const auto k = static_cast<mwIndex>(i);
    mxSetField(log, k, "time", to_mx(e.time));
    mxSetField(log, k, "pose", to_mx(MatX(e.pose.transpose())));
    mxSetField(log, k, "reason", to_mx(std::string(to_string(e.reason))));
    mxSetField(log, k, "success", mxCreateLogicalScalar(e.success));
    mxSetField(log, k, "path", to_mx(e.path.rows() ? e.path : MatX(0, 2)));
    mxSetField(log, k, "cpu_time", to_mx(e.cpu_time));
    mxSetField(log, k, "new_cells", to_mx(static_cast<double>(e.new_cells)));
  }
  plhs[0] = make_struct({{"status", to_mx(std::string(to_string(r.status)))},
                         {"trajectory", to_mx(r.trajectory)},
                         {"time", to_mx(r.time)},
                         {"length", to_mx(r.length)},
                         {"replans", to_mx(static_cast<double>(r.replans))},
                         {"log", log},
                         {"collided", mxCreateLogicalScalar(r.collided)},
                         {"planning_time", to_mx(r.planning_time)},
                         {"known", map_struct(r.known)}});
}

Mecanum mecanum_from_struct(const mxArray* s) {
  if (s == nullptr || !mxIsStruct(s) || mxGetNumberOfElements(s) != 1)
    invalid("base", "must be a mecanum struct (from ml_mecanum)");
  auto field = [&](const char* f) {
    return arg_scalar(struct_field(s, f, "base", "ml_mecanum"), (std::string("base.") + f).c_str());
  };
  return Mecanum(field("r"), field("half_wheelbase"), field("half_track"));
}

// ml_mecanum(r, half_wheelbase, half_track, name, value, ...) -> struct: up to
// three values in that order, then name/value pairs, as Python's signature.
void cmd_mecanum(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  const auto& t = mecanum_option_table();
  const char* names[] = {"r", "half_wheelbase", "half_track"};
  // The pairs start at the first of the three places holding an option's
  // name; any other value there (a number, a stray string) is positional.
  auto is_name = [&](const mxArray* a) { return mxIsChar(a) && t.find(arg_string(a, "option name")) != nullptr; };
  int k = 0;
  while (k < nrhs && k < 3 && !is_name(prhs[k])) ++k;
  MecanumParams p;
  for (int i = 0; i < k; ++i) t.set(p, names[i], OptionValue{arg_scalar(prhs[i], names[i], false)});
  p = options_from_pairs(t, Options(nrhs, prhs, k), p);
  const Mecanum m(p);
  plhs[0] = make_struct({{"r", to_mx(m.r())}, {"half_wheelbase", to_mx(m.half_wheelbase())},
                         {"half_track", to_mx(m.half_track())}});
}

// Rows of twists (m x 3) -> rows of wheel speeds (m x 4); a 3-vector gives a 1 x 4 row.
void cmd_mecanum_inverse(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 2, 2, "mecanum_inverse");
  const Mecanum m = mecanum_from_struct(prhs[0]);
  const bool vec = mxGetNumberOfElements(prhs[1]) == 3 && (mxGetM(prhs[1]) == 1 || mxGetN(prhs[1]) == 1);
  if (vec) {
    const Vec3 t = arg_vector(prhs[1], "twist", 3);
    plhs[0] = to_mx(MatX(m.inverse(t).transpose()));
  } else {
    plhs[0] = to_mx(m.inverse_batch(arg_matrix(prhs[1], "twist", -1, 3)));
  }
}

void cmd_mecanum_forward(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 2, 2, "mecanum_forward");
  const Mecanum m = mecanum_from_struct(prhs[0]);
  const bool vec = mxGetNumberOfElements(prhs[1]) == 4 && (mxGetM(prhs[1]) == 1 || mxGetN(prhs[1]) == 1);
  if (vec) {
    const Vec4 w = arg_vector(prhs[1], "wheels", 4);
    plhs[0] = to_mx(MatX(m.forward(w).transpose()));
  } else {
    plhs[0] = to_mx(m.forward_batch(arg_matrix(prhs[1], "wheels", -1, 4)));
  }
}

// ml_follow_path(path, 'v_max', .., 'a_max', .., 'dt', .., 'v0', ..)
void cmd_follow_path(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 1) invalid("path", "missing (k x 2 polyline)");
  const MatX P = arg_matrix(prhs[0], "path", -1, 2);
  const FollowResult r = follow_path(P, options_from_pairs(follow_option_table(), Options(nrhs, prhs, 1)));
  plhs[0] = make_struct({{"time", to_mx(r.time)}, {"length", to_mx(r.length)},
                         {"trajectory", to_mx(r.trajectory)}, {"velocity", to_mx(r.velocity)}});
}

}  // namespace

MOTIONLAB_MEX_COMMAND("mecanum", cmd_mecanum)
MOTIONLAB_MEX_COMMAND("mecanum_inverse", cmd_mecanum_inverse)
MOTIONLAB_MEX_COMMAND("mecanum_forward", cmd_mecanum_forward)
MOTIONLAB_MEX_COMMAND("follow_path", cmd_follow_path)
MOTIONLAB_MEX_COMMAND("lidar", cmd_lidar)
MOTIONLAB_MEX_COMMAND("lidar_scan", cmd_lidar_scan)
MOTIONLAB_MEX_COMMAND("navigate", cmd_navigate)
