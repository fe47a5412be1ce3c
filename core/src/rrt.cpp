// Kinodynamic RRTs and level expansion (docs/models/p004.md); see rrt.hpp.
#include "motionlab/rrt.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <utility>

#include "motionlab/random.hpp"

namespace motionlab {

const char* to_string(RRTPropagation p) {
  return p == RRTPropagation::euler ? "euler" : "complementarity";
}

RRTPropagation rrt_propagation_from_string(const std::string& s, const char* name) {
  if (s == "euler") return RRTPropagation::euler;
  if (s == "complementarity") return RRTPropagation::complementarity;
  invalid(name, "must be 'euler' or 'complementarity' (got '" + s + "')");
}

const char* to_string(RRTInputSet s) { return s == RRTInputSet::one_sign ? "one_sign" : "both_signs"; }

RRTInputSet rrt_input_set_from_string(const std::string& s, const char* name) {
  if (s == "one_sign") return RRTInputSet::one_sign;
  if (s == "both_signs") return RRTInputSet::both_signs;
  invalid(name, "must be 'one_sign' or 'both_signs' (got '" + s + "')");
}

const char* to_string(RRTStuckRule r) { return r == RRTStuckRule::reject ? "reject" : "truncate"; }

RRTStuckRule rrt_stuck_rule_from_string(const std::string& s, const char* name) {
  if (s == "reject") return RRTStuckRule::reject;
  if (s == "truncate") return RRTStuckRule::truncate;
  invalid(name, "must be 'reject' or 'truncate' (got '" + s + "')");
}

namespace {

OptionTable<RRTOptions> make_rrt_table(const char* owner, bool rrt, bool level) {
  using O = RRTOptions;
  OptionTable<O> t(owner);
  const std::string nodes = rrt && level ? "the planner's budget"
                            : rrt        ? std::to_string(kRRTMaxNodes)
                                         : std::to_string(kLevelMaxNodes);
  t.choice("propagation", &O::propagation, {"euler", "complementarity"},
           "plain Euler (a segment that collides is dropped) or the complementarity time stepping")
      .add("dt", &O::dt, "duration of one input, s", positive())
      .include(&O::step, step_option_table(), {"h", "eps"})
      .add("u_max", &O::u_max, "magnitude of the coordinate inputs (eq. 9)", positive())
      .add("goal_tol", &O::goal_tol, "goal region: norm of q - q_goal at most this", positive())
      .add("goal_vel_tol", &O::goal_vel_tol, "goal region: norm of v - v_goal at most this", positive())
      // every node stores its propagated edge: a bound, so a typo is an error rather than an out-of-memory kill
      .add("max_nodes", &O::max_nodes, "tree size budget, root included", within(1, 10000000), nodes);
  const std::string sampling_only = "the level expansion does not sample: it applies every input to every node";
  if (rrt) {
    t.add("max_iterations", &O::max_iterations, "sample budget", at_least(1), "20 * max_nodes")
        .add("seed", &O::seed, "seed of the sampling")
        .add("goal_bias", &O::goal_bias, "probability of sampling the goal state", within(0, 1))
        .add("random_input", &O::random_input, "add one random input per extension");
  } else {
    t.refuse("max_iterations", sampling_only)
        .refuse("seed", sampling_only)
        .refuse("goal_bias", sampling_only)
        .refuse("random_input", sampling_only);
  }
  t.choice("input_set", &O::input_set, {"one_sign", "both_signs"},
           "one signed input per coordinate (the paper's) or both signs")
      .choice("stuck_rule", &O::stuck_rule, {"reject", "truncate"},
              "a stuck, blocked or infeasible segment is dropped (the paper's) or kept up to where it stopped");
  if (level)
    t.add("max_levels", &O::max_levels, "levels to expand", at_least(1));
  else
    t.refuse("max_levels", "only the level expansion has levels (the RRT's budgets are max_nodes and max_iterations)");
  if (rrt && level) t.add("move_tol", &O::move_tol, "a kept segment moves at least this far (state metric)", non_negative());
  return t;
}

}  // namespace

const OptionTable<RRTOptions>& rrt_option_table(RRTPlanner planner) {
  static const OptionTable<RRTOptions> tables[2] = {make_rrt_table("KinoRRT", true, false),
                                                    make_rrt_table("level_expansion", false, true)};
  return tables[static_cast<int>(planner)];
}

RRTOptions resolved(const RRTOptions& options, RRTPlanner planner) {
  RRTOptions o = options;
  if (!o.max_nodes) o.max_nodes = planner == RRTPlanner::rrt ? kRRTMaxNodes : kLevelMaxNodes;
  if (!o.max_iterations) o.max_iterations = 20 * *o.max_nodes;
  return o;
}

void RRTOptions::check(int dof, bool sampling) const {
  // Every field by name, whichever planner: the table of both.
  static const OptionTable<RRTOptions> all = make_rrt_table("RRTOptions", true, true);
  const Eigen::Index n = 2 * dof;
  all.validate(*this);
  step.check(dof);
  if (input_signs.size() != 0) {
    require_size(input_signs, dof, "input_signs");
    require((input_signs.array().abs() == 1.0).all(), "input_signs", "must hold +1 or -1 per coordinate");
  }
  if (Kp.size() != 0) {
    require_shape(Kp, dof, dof, "Kp");
    require_finite(Kp, "Kp");
  }
  if (Kd.size() != 0) {
    require_shape(Kd, dof, dof, "Kd");
    require_finite(Kd, "Kd");
  }
  if (weights.size() != 0) {
    require_size(weights, n, "weights");
    require_finite(weights, "weights");
    require((weights.array() >= 0.0).all(), "weights", "must be non-negative");
    require((weights.head(dof).array() > 0.0).all(), "weights", "the q weights must be positive");
  }
  if (sampling && (lower.size() != 0 || upper.size() != 0)) {
    require_size(lower, n, "lower");
    require_size(upper, n, "upper");
    require_finite(lower, "lower");
    require_finite(upper, "upper");
    require((lower.array() < upper.array()).all(), "lower", "must be below upper in every coordinate");
  }
}

namespace {

MatX gain_or_identity(const MatX& K, int dof) { return K.size() == 0 ? MatX(MatX::Identity(dof, dof)) : K; }

// One stored segment of the tree: the states after each step (the edge's
// first state is the parent's) and the per-step inputs.
struct EdgeData {
  MatX q, v;       // (steps + 1) x dof, row 0 the parent state
  MatX P_app, Wp;  // steps x dof
};

// Tree storage shared by the planners: flat node states for a cache-friendly
// nearest-neighbour scan, and the edge data.
struct Tree {
  int n = 0;  // state size 2 dof
  std::vector<double> x;
  std::vector<int> parent, input, steps, depth;
  std::vector<VecX> u;
  std::vector<EdgeData> seg;
  int size() const { return static_cast<int>(parent.size()); }
  const double* state(int i) const { return x.data() + static_cast<size_t>(i) * n; }
};

void copy_rows(const MatX& from, int rows, MatX& to) { to = from.topRows(rows); }

}  // namespace

KinoRRT::KinoRRT(const Robot& robot, const VecX& start, const VecX& goal, RRTOptions options)
    : robot_(robot), start_(start), goal_(goal), opt_(resolved(options, RRTPlanner::rrt)) {
  const int dof = robot_.dof();
  const Eigen::Index n = 2 * dof;
  require_size(start_, n, "start");
  require_finite(start_, "start");
  require_size(goal_, n, "goal");
  require_finite(goal_, "goal");
  opt_.check(dof, true);
  const double cs = robot_.clearance(start_.head(dof));
  if (cs < 0.0) invalid("start", "is in collision (clearance " + fmt(cs) + ")");
  const double cg = robot_.clearance(goal_.head(dof));
  if (cg < 0.0) invalid("goal", "is in collision (clearance " + fmt(cg) + ")");
  opt_.Kp = gain_or_identity(opt_.Kp, dof);
  opt_.Kd = gain_or_identity(opt_.Kd, dof);
  if (opt_.weights.size() == 0) {
    w_ = VecX::Constant(n, kRRTVelocityWeight);
    w_.head(dof).setOnes();
  } else {
    w_ = opt_.weights;
  }
  if (opt_.lower.size() == 0 || opt_.upper.size() == 0) {
    // Default sampling box: the start/goal box grown by max(1, |dq|) in q,
    // and +-1 in v (documented in the Python docstring).
    const VecX qs = start_.head(dof), qg = goal_.head(dof);
    const double grow = std::max(1.0, (qg - qs).norm());
    opt_.lower.resize(n);
    opt_.upper.resize(n);
    opt_.lower.head(dof) = qs.cwiseMin(qg).array() - grow;
    opt_.upper.head(dof) = qs.cwiseMax(qg).array() + grow;
    opt_.lower.tail(dof).setConstant(-1.0);
    opt_.upper.tail(dof).setConstant(1.0);
  }
  if (opt_.input_signs.size() == 0) {
    // The paper does not print its signs: by default each coordinate input
    // points the way the goal lies from the start in that coordinate.
    signs_.resize(dof);
    for (int i = 0; i < dof; ++i) signs_[i] = goal_[i] < start_[i] ? -1.0 : 1.0;
  } else {
    signs_ = opt_.input_signs;
  }
}

std::vector<InputLaw> KinoRRT::input_set() const {
  const int dof = robot_.dof();
  std::vector<InputLaw> laws;
  laws.push_back(InputLaw::pd(goal_.head(dof), opt_.Kp, opt_.Kd));
  for (int i = 0; i < dof; ++i) {
    for (double s : {1.0, -1.0}) {
      if (opt_.input_set == RRTInputSet::one_sign && s != signs_[i]) continue;
      VecX u = VecX::Zero(dof);
      u[i] = s * opt_.u_max;
      laws.push_back(InputLaw::constant(u));
    }
  }
  return laws;
}

double KinoRRT::distance2(const double* x, const double* y) const {
  double d = 0.0;
  for (Eigen::Index i = 0; i < w_.size(); ++i) {
    const double e = x[i] - y[i];
    d += w_[i] * e * e;
  }
  return d;
}

bool KinoRRT::in_goal(const double* x) const {
  const int dof = robot_.dof();
  double dq = 0.0, dv = 0.0;
  for (int i = 0; i < dof; ++i) {
    dq += (x[i] - goal_[i]) * (x[i] - goal_[i]);
    dv += (x[dof + i] - goal_[dof + i]) * (x[dof + i] - goal_[dof + i]);
  }
  return dq <= opt_.goal_tol * opt_.goal_tol && dv <= opt_.goal_vel_tol * opt_.goal_vel_tol;
}

namespace {

// Shared machinery of one planning run: propagates an input from a node,
// applies the acceptance rules and adds nodes.
class Search {
 public:
  Search(const KinoRRT& planner, const RRTOptions& opt)
      : p_(planner), opt_(opt), dof_(planner.robot().dof()), stepper_(planner.robot()) {
    tree_.n = 2 * dof_;
    q0_.resize(dof_);
    v0_.resize(dof_);
    xe_.resize(2 * dof_);
    add_root(planner.start());
  }

  Tree& tree() { return tree_; }
  int propagations = 0, rejected = 0;

  // Applies `law` from node `from`. On acceptance, `out` holds the segment
  // (truncated) and the return value is its number of steps (> 0); 0 when
  // rejected. reached is set when the segment was cut at the goal region.
  int try_input(int from, const InputLaw& law, Propagation& out, bool& reached) {
    ++propagations;
    reached = false;
    const double* x = tree_.state(from);
    for (int i = 0; i < dof_; ++i) {
      q0_[i] = x[i];
      v0_[i] = x[dof_ + i];
    }
    const bool euler = opt_.propagation == RRTPropagation::euler;
    propagate_into(stepper_, q0_, v0_, law, opt_.dt, opt_.step, euler, out);
    if (euler && out.collision) return reject();
    int steps = out.steps;
    // Cut at the first state inside the goal region.
    for (int k = 1; k <= steps; ++k) {
      state_of(out, k, xe_);
      if (p_.in_goal(xe_.data())) {
        steps = k;
        reached = true;
        break;
      }
    }
    // The paper's rule: a segment that got stuck (or blocked, or needed an
    // infeasible input) is thrown away whole.
    if (!reached && opt_.stuck_rule == RRTStuckRule::reject && out.status != StepStatus::ok) return reject();
    if (steps == 0) return reject();
    state_of(out, steps, xe_);
    if (!reached && p_.distance2(xe_.data(), x) <= opt_.move_tol * opt_.move_tol) return reject();
    return steps;
  }

  // Adds the segment `prop` (first `steps` steps) as a child of `from`.
  int add(int from, int input, const VecX& u, const Propagation& prop, int steps) {
    state_of(prop, steps, xe_);
    tree_.x.insert(tree_.x.end(), xe_.data(), xe_.data() + xe_.size());
    tree_.parent.push_back(from);
    tree_.input.push_back(input);
    tree_.steps.push_back(steps);
    tree_.depth.push_back(tree_.depth[static_cast<size_t>(from)] + 1);
    tree_.u.push_back(u);
    EdgeData s;
    copy_rows(prop.q, steps + 1, s.q);
    copy_rows(prop.v, steps + 1, s.v);
    copy_rows(prop.P_app, steps, s.P_app);
    copy_rows(prop.Wp, steps, s.Wp);
    tree_.seg.push_back(std::move(s));
    return tree_.size() - 1;
  }

  int nearest(const double* x) const {
    int best = 0;
    double bd = std::numeric_limits<double>::infinity();
    for (int i = 0; i < tree_.size(); ++i) {
      const double d = p_.distance2(tree_.state(i), x);
      if (d < bd) {
        bd = d;
        best = i;
      }
    }
    return best;
  }

  void state_of(const Propagation& prop, int k, VecX& x) const {
    for (int i = 0; i < dof_; ++i) {
      x[i] = prop.q(k, i);
      x[dof_ + i] = prop.v(k, i);
    }
  }

  RRTResult result(PlanStatus status, int goal_node) const;

 private:
  int reject() {
    ++rejected;
    return 0;
  }
  void add_root(const VecX& x) {
    tree_.x.assign(x.data(), x.data() + x.size());
    tree_.parent.push_back(-1);
    tree_.input.push_back(-1);
    tree_.steps.push_back(0);
    tree_.depth.push_back(0);
    tree_.u.push_back(VecX::Constant(dof_, std::numeric_limits<double>::quiet_NaN()));
    EdgeData s;
    s.q = x.head(dof_).transpose();
    s.v = x.tail(dof_).transpose();
    s.P_app.resize(0, dof_);
    s.Wp.resize(0, dof_);
    tree_.seg.push_back(std::move(s));
  }

  const KinoRRT& p_;
  const RRTOptions& opt_;
  int dof_;
  Stepper stepper_;
  Tree tree_;
  VecX q0_, v0_, xe_;
};

RRTResult Search::result(PlanStatus status, int goal_node) const {
  RRTResult r;
  r.status = status;
  r.propagation = opt_.propagation;
  const int N = tree_.size(), n = tree_.n;
  r.n_nodes = N;
  r.nodes.resize(N, n);
  r.edge_u.resize(N, dof_);
  r.edge_duration.resize(N);
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < n; ++j) r.nodes(i, j) = tree_.state(i)[j];
    r.edge_u.row(i) = tree_.u[static_cast<size_t>(i)].transpose();
    r.edge_duration[i] = tree_.steps[static_cast<size_t>(i)] * opt_.step.h;
  }
  r.parents = tree_.parent;
  r.input_index = tree_.input;
  r.edge_steps = tree_.steps;
  r.depth = tree_.depth;
  r.segments.reserve(static_cast<size_t>(N));
  for (const auto& s : tree_.seg) {
    MatX xs(s.q.rows(), n);
    xs << s.q, s.v;
    r.segments.push_back(std::move(xs));
  }
  r.goal_node = goal_node;
  r.propagations = propagations;
  r.rejected = rejected;
  if (goal_node < 0) {
    r.path.resize(0, n);
    r.path_t.resize(0);
    r.inputs.applied.resize(0, dof_);
    r.inputs.contact.resize(0, dof_);
    r.inputs.final.resize(0, dof_);
    return r;
  }
  for (int i = goal_node; i >= 0; i = tree_.parent[static_cast<size_t>(i)]) r.path_nodes.push_back(i);
  std::reverse(r.path_nodes.begin(), r.path_nodes.end());
  int total = 0;
  for (int id : r.path_nodes) total += tree_.steps[static_cast<size_t>(id)];
  r.path.resize(total + 1, n);
  r.path_t.resize(total + 1);
  r.inputs.applied.resize(total, dof_);
  r.inputs.contact.resize(total, dof_);
  int row = 0;
  r.path.block(0, 0, 1, dof_) = tree_.seg[0].q.row(0);
  r.path.block(0, dof_, 1, dof_) = tree_.seg[0].v.row(0);
  r.path_node_rows.push_back(0);
  for (size_t k = 1; k < r.path_nodes.size(); ++k) {
    const EdgeData& s = tree_.seg[static_cast<size_t>(r.path_nodes[k])];
    const int m = static_cast<int>(s.P_app.rows());
    r.path.block(row + 1, 0, m, dof_) = s.q.bottomRows(m);
    r.path.block(row + 1, dof_, m, dof_) = s.v.bottomRows(m);
    r.inputs.applied.middleRows(row, m) = s.P_app;
    r.inputs.contact.middleRows(row, m) = s.Wp;
    row += m;
    r.path_node_rows.push_back(row);
  }
  for (int k = 0; k <= total; ++k) r.path_t[k] = k * opt_.step.h;
  r.inputs.final = r.inputs.applied + r.inputs.contact;
  return r;
}

}  // namespace

RRTResult KinoRRT::plan() const {
  const int dof = robot_.dof();
  const int n = 2 * dof;
  Search search(*this, opt_);
  std::mt19937_64 rng(opt_.seed);  // drawn with rnd:: (random.hpp): the same numbers on every platform
  const std::vector<InputLaw> fixed = input_set();
  const int n_fixed = static_cast<int>(fixed.size());
  // The random input's law is reused: only its u changes per iteration, so
  // the extension loop allocates nothing once the buffers have grown.
  InputLaw random_law = InputLaw::constant(VecX::Zero(dof));
  VecX& u = random_law.u;
  VecX xr(n), xe(n);
  const VecX nan_u = VecX::Constant(dof, std::numeric_limits<double>::quiet_NaN());
  Propagation best, cur;
  int iterations = 0;
  int goal_node = -1;
  if (in_goal(start_.data())) goal_node = 0;
  while (goal_node < 0 && iterations < *opt_.max_iterations && search.tree().size() < *opt_.max_nodes) {
    ++iterations;
    // Sample: the goal with probability goal_bias, else uniform in the box.
    if (rnd::uniform01(rng) < opt_.goal_bias) {
      xr = goal_;
    } else {
      for (int i = 0; i < n; ++i) xr[i] = rnd::uniform(rng, opt_.lower[i], opt_.upper[i]);
    }
    // The random input is drawn every iteration (also when unused) so the
    // random stream does not depend on the propagation results.
    for (int i = 0; i < dof; ++i) u[i] = rnd::uniform(rng, -opt_.u_max, opt_.u_max);
    const int near = search.nearest(xr.data());
    const int n_inputs = n_fixed + (opt_.random_input ? 1 : 0);
    int best_input = -1, best_steps = 0;
    bool best_reached = false;
    double best_d = std::numeric_limits<double>::infinity();
    for (int k = 0; k < n_inputs; ++k) {
      const InputLaw& law = k < n_fixed ? fixed[static_cast<size_t>(k)] : random_law;
      bool reached = false;
      const int steps = search.try_input(near, law, cur, reached);
      if (steps == 0) continue;
      search.state_of(cur, steps, xe);
      const double d = distance2(xe.data(), xr.data());
      // A segment into the goal region wins; otherwise the end state nearest the sample.
      if ((reached && !best_reached) || (reached == best_reached && d < best_d)) {
        std::swap(best, cur);
        best_input = k;
        best_steps = steps;
        best_reached = reached;
        best_d = d;
      }
    }
    if (best_input < 0) continue;
    const VecX& eu = best_input == 0 ? nan_u : (best_input < n_fixed ? fixed[static_cast<size_t>(best_input)].u : u);
    const int id = search.add(near, best_input, eu, best, best_steps);
    if (best_reached) goal_node = id;
  }
  PlanStatus status = goal_node >= 0 ? PlanStatus::reached : PlanStatus::max_iterations;
  RRTResult r = search.result(status, goal_node);
  r.iterations = iterations;
  r.levels = goal_node >= 0 ? r.depth[static_cast<size_t>(goal_node)] : 0;
  return r;
}

RRTResult KinoRRT::expand_levels() const {
  Search search(*this, opt_);
  const std::vector<InputLaw> fixed = input_set();
  const int dof = robot_.dof();
  const VecX nan_u = VecX::Constant(dof, std::numeric_limits<double>::quiet_NaN());
  Propagation cur;
  std::vector<int> frontier{0}, next;
  int goal_node = in_goal(start_.data()) ? 0 : -1;
  int levels = 0;
  PlanStatus status = PlanStatus::max_iterations;
  bool budget = false;
  while (goal_node < 0 && !budget) {
    if (levels == opt_.max_levels) break;
    ++levels;
    next.clear();
    for (int node : frontier) {
      for (size_t k = 0; k < fixed.size() && goal_node < 0; ++k) {
        if (search.tree().size() >= *opt_.max_nodes) {
          budget = true;
          break;
        }
        bool reached = false;
        const int steps = search.try_input(node, fixed[k], cur, reached);
        if (steps == 0) continue;
        const int id = search.add(node, static_cast<int>(k), k == 0 ? nan_u : fixed[k].u, cur, steps);
        next.push_back(id);
        if (reached) goal_node = id;
      }
      if (goal_node >= 0 || budget) break;
    }
    if (goal_node < 0 && next.empty()) {
      status = PlanStatus::no_path;
      break;
    }
    std::swap(frontier, next);
  }
  if (goal_node >= 0) status = PlanStatus::reached;
  RRTResult r = search.result(status, goal_node);
  r.levels = goal_node >= 0 ? r.depth[static_cast<size_t>(goal_node)] : levels;
  r.iterations = search.propagations;
  return r;
}

RRTResult level_expansion(const Robot& robot, const VecX& start, const VecX& goal, RRTOptions options) {
  KinoRRT planner(robot, start, goal, resolved(options, RRTPlanner::level_expansion));
  return planner.expand_levels();
}

Propagation resimulate_edge(const Robot& robot, const RRTResult& tree, int i, const VecX& goal_state,
                            const RRTOptions& options) {
  const int dof = robot.dof();
  require(i >= 1 && i < tree.n_nodes, "i", "must name a non-root node (got " + fmt(i) + ")");
  require_size(goal_state, 2 * dof, "goal");
  const int parent = tree.parents[static_cast<size_t>(i)];
  const VecX q0 = tree.nodes.row(parent).head(dof).transpose();
  const VecX v0 = tree.nodes.row(parent).tail(dof).transpose();
  const int k = tree.input_index[static_cast<size_t>(i)];
  InputLaw law = k == 0 ? InputLaw::pd(goal_state.head(dof), gain_or_identity(options.Kp, dof),
                                       gain_or_identity(options.Kd, dof))
                        : InputLaw::constant(tree.edge_u.row(i).transpose());
  Stepper stepper(robot);
  Propagation out;
  propagate_into(stepper, q0, v0, law, tree.edge_steps[static_cast<size_t>(i)] * options.step.h, options.step,
                 tree.propagation == RRTPropagation::euler, out);
  return out;
}

namespace {
ConvexPolygon polygon(std::initializer_list<double> xy) {
  MatX m(static_cast<Eigen::Index>(xy.size() / 2), 2);
  Eigen::Index i = 0;
  for (auto it = xy.begin(); it != xy.end(); it += 2, ++i) {
    m(i, 0) = *it;
    m(i, 1) = *(it + 1);
  }
  return make_convex_polygon(m);
}
VecX values(std::initializer_list<double> v) {
  VecX out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double x : v) out[i++] = x;
  return out;
}
}  // namespace

P004Example p004_example(int number, const std::string& variant) {
  require(number == 1 || number == 2, "number", "must be 1 or 2 (got " + fmt(number) + ")");
  if (number == 1)
    require(variant.empty() || variant == "sawtooth", "variant", "example 1 has one variant, 'sawtooth' (got '" + variant + "')");
  else
    require(variant.empty() || variant == "passages" || variant == "open", "variant",
            "example 2 is 'passages' (default) or 'open' (got '" + variant + "')");
  P004Example ex;
  RRTOptions& o = ex.options;
  o.step.h = 0.01;
  o.step.eps = 0.01;
  o.dt = 2.0;
  o.u_max = 2.0;
  o.input_set = RRTInputSet::one_sign;
  o.stuck_rule = RRTStuckRule::reject;
  o.goal_tol = 0.05;
  o.goal_vel_tol = 0.1;
  if (number == 1) {
    Obstacles ob;
    // Walls just outside the free rectangle [0, 5.5] x [0, 2].
    ob.polygons.push_back(polygon({-0.5, 2.0, 6.0, 2.0, 6.0, 2.3, -0.5, 2.3}));
    ob.polygons.push_back(polygon({-0.5, -0.3, 6.0, -0.3, 6.0, 0.0, -0.5, 0.0}));
    ob.polygons.push_back(polygon({-0.3, 0.0, 0.0, 0.0, 0.0, 2.0, -0.3, 2.0}));
    ob.polygons.push_back(polygon({5.5, 0.0, 5.8, 0.0, 5.8, 2.0, 5.5, 2.0}));
    // Sawtooth teeth from the floor and from the ceiling.
    ob.polygons.push_back(polygon({1.0, 0.0, 2.0, 0.0, 1.5, 1.3}));
    ob.polygons.push_back(polygon({1.8, 2.0, 2.3, 0.6, 2.8, 2.0}));
    ob.polygons.push_back(polygon({2.6, 0.0, 3.6, 0.0, 3.1, 1.3}));
    ob.polygons.push_back(polygon({3.4, 2.0, 3.9, 0.6, 4.4, 2.0}));
    ex.robot = std::make_shared<PointRobot>(ob, 1.0);
    ex.start = values({0.4, 0.9, 0.0, 0.0});
    ex.goal = values({5.0, 0.5, 0.0, 0.0});
    o.Kp = MatX::Identity(2, 2);
    o.Kd = MatX::Identity(2, 2);
    o.input_signs = values({1.0, -1.0});
    o.lower = values({0.0, 0.0, -2.0, -2.0});
    o.upper = values({5.5, 2.0, 2.0, 2.0});
    ex.duration = 30.0;
  } else {
    std::vector<Circle> cs(3);
    const bool open = variant == "open";
    const double xyr[2][9] = {
        {0.542, 0.54, 0.132, 1.326, 1.225, 0.146, 0.843, 0.905, 0.143},     // passages
        {0.155, 1.412, 0.197, 0.795, 1.112, 0.259, 1.249, 1.225, 0.181}};  // open
    for (int k = 0; k < 3; ++k) {
      cs[k].c = Vec2(xyr[open][3 * k], xyr[open][3 * k + 1]);
      cs[k].r = xyr[open][3 * k + 2];
    }
    ex.robot = std::make_shared<TwoLinkDynamics>(cs);
    ex.start = values({0.227, 1.947, 0.0, 0.0});
    ex.goal = values({0.57, 0.17, 0.0, 0.0});
    o.Kp = 3.0 * MatX::Identity(2, 2);
    o.Kd = 4.0 * MatX::Identity(2, 2);
    // joint 1 turns the way the start's passage opens, joint 2 toward the goal
    o.input_signs = values({-1.0, -1.0});
    const double pi = 3.14159265358979323846;
    o.lower = values({-pi, -pi, -2.0, -2.0});
    o.upper = values({pi, pi, 2.0, 2.0});
    ex.duration = 10.0;
  }
  return ex;
}

}  // namespace motionlab
