// MEX commands of the fuzzy-GA two-arm planner: two_arm_cell, plan_fugatp.
// A cell travels through Octave as a struct with the two arm structs; a case
// as a struct (start_a, goal_a, start_b, goal_b, mode), see ml_p000_case.
#include "mex_args.hpp"
#include "mex_options.hpp"
#include "mex_types.hpp"
#include "mexutil.hpp"
#include "motionlab/fugatp.hpp"

using namespace motionlab_mex;

namespace {

const mxArray* struct_field(const mxArray* s, const char* name, const char* f) {
  return motionlab_mex::struct_field(s, f, name);
}

motionlab::TwoArmCell cell_from_struct(const mxArray* s) {
  if (s == nullptr || !mxIsStruct(s) || mxGetNumberOfElements(s) != 1)
    motionlab::invalid("cell", "must be a cell struct made by ml_two_arm_cell");
  return motionlab::TwoArmCell(arm_from_struct(struct_field(s, "cell", "arm_a"), "arm_a"),
                               arm_from_struct(struct_field(s, "cell", "arm_b"), "arm_b"));
}

motionlab::FugatpCase case_from_struct(const mxArray* s, const motionlab::TwoArmCell& cell) {
  if (s == nullptr || !mxIsStruct(s) || mxGetNumberOfElements(s) != 1)
    motionlab::invalid("case", "must be a case struct (see ml_p000_case)");
  motionlab::FugatpCase c;
  c.start_a = arg_vector(struct_field(s, "case", "start_a"), "start_a", cell.arm_a().n());
  c.start_b = arg_vector(struct_field(s, "case", "start_b"), "start_b", cell.arm_b().n());
  const auto ga = arg_vector(struct_field(s, "case", "goal_a"), "goal_a", 2);
  const auto gb = arg_vector(struct_field(s, "case", "goal_b"), "goal_b", 2);
  c.goal_a = motionlab::Vec2(ga[0], ga[1]);
  c.goal_b = motionlab::Vec2(gb[0], gb[1]);
  const mxArray* mode = mxGetField(s, 0, "mode");
  if (mode != nullptr) {
    const std::string m = arg_string(mode, "mode");
    if (m == "dynamic") c.dynamic = true;
    else if (m != "static") motionlab::invalid("mode", "must be 'static' or 'dynamic'");
  }
  return c;
}

mxArray* arm_struct(const motionlab::PlanarArm& arm) {
  return make_struct({{"lengths", to_mx(Eigen::MatrixXd(arm.lengths().transpose()))},
                      {"base", to_mx(Eigen::MatrixXd(arm.base().transpose()))},
                      {"base_angle", to_mx(arm.base_angle())}});
}

mxArray* row(const Eigen::VectorXd& v) { return to_mx(Eigen::MatrixXd(v.transpose())); }

}  // namespace

// two_arm_cell(arm_a, arm_b) -> struct(arm_a, arm_b)
static void cmd_two_arm_cell(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 2, 2, "two_arm_cell");
  const auto a = arm_from_struct(prhs[0], "arm_a");
  const auto b = arm_from_struct(prhs[1], "arm_b");
  plhs[0] = make_struct({{"arm_a", arm_struct(a)}, {"arm_b", arm_struct(b)}});
}

// The planner's name/value options through the core's table. The variant
// first: it selects the defaults (fugatp_options) the other options override.
static motionlab::FugatpOptions fugatp_options(const Options& opts) {
  const auto& t = motionlab::fugatp_option_table();
  motionlab::FugatpOptions o;
  if (const mxArray* v = opts.get("variant")) {
    t.set(o, "variant", option_value(t.spec("variant"), v));
    o = motionlab::fugatp_options(o.variant);
  }
  return options_from_pairs(t, opts, o);
}

// plan_fugatp(cell, case, name/value options) -> result struct
static void cmd_plan_fugatp(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 2) motionlab::invalid("plan_fugatp", "expected cell, case and name/value options");
  const auto cell = cell_from_struct(prhs[0]);
  const auto c = case_from_struct(prhs[1], cell);
  const Options opts(nrhs, prhs, 2);
  Options planner = opts;  // seed and dt are the command's, not the planner's options
  planner.values.erase("seed");
  planner.values.erase("dt");
  const motionlab::FugatpOptions o = fugatp_options(planner);
  // The seed converted as every table's seed option is (same words as Python's).
  static const motionlab::OptionSpec seed_spec{"seed", motionlab::OptionKind::seed};
  const mxArray* sd = opts.get("seed");
  const std::uint64_t seed = sd ? motionlab::option_seed(seed_spec, option_value(seed_spec, sd)) : 0;
  const auto r = motionlab::plan_fugatp(cell, c, o, seed);
  const auto tr = opts.get("dt") ? r.trajectory(arg_scalar(opts.get("dt"), "dt")) : r.trajectory();
  mxArray* traj = make_struct({{"times", to_mx(Eigen::MatrixXd(tr.times))},
                               {"q", to_mx(tr.q)},
                               {"qd", to_mx(tr.qd)},
                               {"qdd", to_mx(tr.qdd)}});
  plhs[0] = make_struct({{"status", to_mx(std::string(motionlab::to_string(r.status)))},
                         {"segments", to_mx(static_cast<double>(r.segments))},
                         {"q_a", to_mx(r.a.q)},
                         {"q_b", to_mx(r.b.q)},
                         {"dq_ga_a", to_mx(r.a.dq_ga)},
                         {"dq_ga_b", to_mx(r.b.dq_ga)},
                         {"dq_fuzzy_a", to_mx(r.a.dq_fuzzy)},
                         {"dq_fuzzy_b", to_mx(r.b.dq_fuzzy)},
                         {"dq_a", to_mx(r.a.dq)},
                         {"dq_b", to_mx(r.b.dq)},
                         {"error_a", to_mx(Eigen::MatrixXd(r.a.error))},
                         {"error_b", to_mx(Eigen::MatrixXd(r.b.error))},
                         {"min_distance", to_mx(Eigen::MatrixXd(r.min_distance))},
                         {"start_distance", to_mx(r.start_distance)},
                         {"evaluations", to_mx(static_cast<double>(r.evaluations))},
                         {"trajectory", traj}});
  (void)row;
}

// fugatp_fitness(arm, q, goal, lambda_ext = 0.05) -> eq. 4 fitness of one pose
static void cmd_fugatp_fitness(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 3, 4, "fugatp_fitness");
  const motionlab::PlanarArm arm = arm_from_struct(prhs[0], "arm");
  const double lambda_ext = nrhs > 3 ? arg_scalar(prhs[3], "lambda_ext") : 0.05;
  plhs[0] = to_mx(motionlab::fugatp_fitness(arm, arg_vector(prhs[1], "q", arm.n()),
                                            motionlab::Vec2(arg_vector(prhs[2], "goal", 2)), lambda_ext));
}

// fugatp_link_apf(arm, q, other, q_other, options) -> n x 1 potentials on links i..n
static void cmd_fugatp_link_apf(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 4) need_args(nrhs, 4, 4, "fugatp_link_apf");
  const motionlab::PlanarArm arm = arm_from_struct(prhs[0], "arm");
  const motionlab::PlanarArm other = arm_from_struct(prhs[2], "other");
  const motionlab::FugatpOptions o = fugatp_options(Options(nrhs, prhs, 4));
  plhs[0] = to_mx(Eigen::MatrixXd(motionlab::fugatp_link_apf(arm, arg_vector(prhs[1], "q", arm.n()), other,
                                                             arg_vector(prhs[3], "q_other", other.n()), o)));
}

// fugatp_correction(arm, q, goal, start_error, other, q_other, options) -> [dq, inputs]
static void cmd_fugatp_correction(int nlhs, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 6) need_args(nrhs, 6, 6, "fugatp_correction");
  const motionlab::PlanarArm arm = arm_from_struct(prhs[0], "arm");
  const motionlab::PlanarArm other = arm_from_struct(prhs[4], "other");
  const motionlab::FugatpOptions o = fugatp_options(Options(nrhs, prhs, 6));
  motionlab::MatX inputs;
  const motionlab::VecX dq = motionlab::fugatp_correction(
      arm, arg_vector(prhs[1], "q", arm.n()), motionlab::Vec2(arg_vector(prhs[2], "goal", 2)),
      arg_scalar(prhs[3], "start_error"), other, arg_vector(prhs[5], "q_other", other.n()), o, &inputs);
  plhs[0] = to_mx(Eigen::MatrixXd(dq));
  if (nlhs > 1) plhs[1] = to_mx(inputs);
}

MOTIONLAB_MEX_COMMAND("two_arm_cell", cmd_two_arm_cell)
MOTIONLAB_MEX_COMMAND("plan_fugatp", cmd_plan_fugatp)
MOTIONLAB_MEX_COMMAND("fugatp_fitness", cmd_fugatp_fitness)
MOTIONLAB_MEX_COMMAND("fugatp_link_apf", cmd_fugatp_link_apf)
MOTIONLAB_MEX_COMMAND("fugatp_correction", cmd_fugatp_correction)
