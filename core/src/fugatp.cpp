#include "motionlab/fugatp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "motionlab/evolution.hpp"
#include "motionlab/fuzzy.hpp"
#include "motionlab/geometry.hpp"
#include "motionlab/line_field.hpp"

namespace motionlab {

namespace {

// One evaluation of a correction unit (allocation-free).
inline double unit_correction(FuzzySystem& unit, double side, double apf, double err) {
  const double in[3] = {side, apf, err};
  double out = 0.0;
  unit.evaluate(in, &out);
  return out;
}

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// splitmix64: decorrelated per-step seeds from (run seed, segment, arm).
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

double default_dq_max(Eigen::Index n) { return (n <= 3 ? 3.0 : 1.0) * kDeg; }

LineFieldParams field_params(const FugatpOptions& o) {
  LineFieldParams p;
  p.s = o.s;
  p.r = o.r;
  p.beta = o.beta;
  p.m = o.m;
  return p;
}

// The options the run actually uses: the paper variant switches every
// addition of ours off (docs/models/p000.md, "Variants").
FugatpOptions effective_options(const FugatpOptions& in) {
  FugatpOptions o = in;
  if (o.variant == FugatpVariant::paper) {
    o.apf_weight = o.apf_weight_settled = 0.0;
    o.detour = 0.0;
    o.goal_fade = false;
    o.escape_window = 0;
    o.fuzzy_gate = false;
    o.guard = 0.0;
  }
  return o;
}

OptionTable<FugatpOptions> make_table() {
  using O = FugatpOptions;
  OptionTable<O> t("plan_fugatp");
  const OptionRange below_one{0.0, 1.0, false, true};  // [0, 1)
  t.choice("variant", &O::variant, {"enhanced", "paper"},
           "planner structure (paper: eq. 4 and the fuzzy units only; applied before the other options)")
      .add("fuzzy", &O::fuzzy, "fuzzy correction units (false: no collision avoidance)")
      .add("ga", &O::ga, "GA step (false: the fuzzy units alone, which have no goal)")
      // A bound on the trace allocated up front, so a typo is an error rather than bad_alloc.
      .add("max_segments", &O::max_segments, "segment budget", within(1, 1000000))
      .add("bits", &O::bits, "bits per joint of the GA (1 sign + bits-1 magnitude)", within(2, 16))
      .add("dq_max", &O::dq_max, "largest GA increment per joint, radians", positive(),
           "3 degrees (at most 3 joints), 1 degree (more)")
      .add("lambda_ext", &O::lambda_ext, "weight of eq. 4's extension term", non_negative())
      .add("apf_weight", &O::apf_weight, "GA obstacle term against a moving arm (ours; 0 = eq. 4 alone)", non_negative())
      .add("apf_weight_settled", &O::apf_weight_settled, "GA obstacle term against a settled arm (ours)", non_negative())
      .add("population", &O::population, "GA population per step", within(2, 1000000))
      .add("generations", &O::generations, "GA generations per step", non_negative())
      .add("tournament", &O::tournament, "GA tournament size", at_least(1))
      .add("crossover", &O::crossover, "GA single-point crossover probability", within(0, 1))
      .add("mutation", &O::mutation, "GA bit-flip probability", within(0, 1), "1 / (n bits)")
      .add("elitism", &O::elitism, "GA elites (at most population - 1)", non_negative())
      .add("kappa", &O::kappa, "distal propagation weight", within(0, 1))
      .add("correction_gain", &O::correction_gain, "units' output scale, in dq_max", within_open_closed(0, 10))
      .add("fd_step", &O::fd_step, "finite-difference step of d APF / d q_i, radians", positive())
      .add("guard", &O::guard, "contact guard, in units of r (ours; 0 = off)", non_negative())
      .add("s", &O::s, "influence distance of the link-link field", positive())
      .add("r", &O::r, "contact distance of the link-link field (below s)", positive())
      .add("beta", &O::beta, "slope of the link-link field", positive())
      .add("m", &O::m, "cap of the link-link field (above beta)")
      .add("goal_tol", &O::goal_tol, "end-effector error that counts as reached", positive())
      .add("stall_window", &O::stall_window, "segments without progress before a stall stop", at_least(1))
      .add("stall_tol", &O::stall_tol, "progress that resets the stall window", non_negative())
      .add("escape_window", &O::escape_window, "segments without progress before an escape (ours; 0 = off)",
           non_negative())
      .add("escape_segments", &O::escape_segments, "segments of one escape", at_least(1))
      .add("max_escapes", &O::max_escapes, "escapes per arm", non_negative())
      .add("retract_fraction", &O::retract_fraction, "escape aim: base + fraction (tip - base)", below_one)
      .add("detour", &O::detour, "detour distance round the other arm's tip (ours; 0 = off)", non_negative())
      .add("fuzzy_gate", &O::fuzzy_gate, "a unit corrects only when the GA's step raises its APF (ours)")
      .add("goal_fade", &O::goal_fade, "obstacle term and corrections fade near the goal (ours)")
      .rule([](const O& o) {
        require(o.elitism < o.population, "elitism",
                "must lie in [0, population - 1] (got " + fmt(o.elitism) + ")");
        validate(field_params(o));  // r < s, m > beta
      });
  return t;
}

}  // namespace

const OptionTable<FugatpOptions>& fugatp_option_table() {
  static const OptionTable<FugatpOptions> t = make_table();
  return t;
}

void validate(const FugatpOptions& o) { fugatp_option_table().validate(o); }

namespace {

void validate_options(const FugatpOptions& o) { validate(o); }

// Joint points of an arm in struct-of-arrays form (n+1 points), plus each
// link's bounding circle (centre, half length) once bounds() has run.
struct Pose {
  std::vector<double> x, y, cx, cy, h;
  void resize(Eigen::Index n) {
    x.assign(static_cast<std::size_t>(n + 1), 0.0);
    y.assign(static_cast<std::size_t>(n + 1), 0.0);
    cx.assign(static_cast<std::size_t>(n), 0.0);
    cy.assign(static_cast<std::size_t>(n), 0.0);
    h.assign(static_cast<std::size_t>(n), 0.0);
  }
  Vec2 p(Eigen::Index j) const { return Vec2(x[static_cast<std::size_t>(j)], y[static_cast<std::size_t>(j)]); }
  void bounds() {
    for (std::size_t k = 0; k < cx.size(); ++k) {
      cx[k] = 0.5 * (x[k] + x[k + 1]);
      cy[k] = 0.5 * (y[k] + y[k + 1]);
      h[k] = 0.5 * std::hypot(x[k + 1] - x[k], y[k + 1] - y[k]);
    }
  }
};

void fk(const PlanarArm& arm, const double* q, Pose& out) {
  arm.fk_unchecked(q, 1, out.x.data(), out.y.data(), 1);
}

// Largest Po over the other arm's links for own link a-b. Pairs whose
// bounding circles are farther apart than s contribute nothing and are
// skipped with one cheap test (most pairs in a two-arm cell); `other` must
// have its bounds().
inline double link_potential(const Vec2& a, const Vec2& b, const Pose& other, Eigen::Index n_other,
                             const LineFieldParams& p) {
  const double cx = 0.5 * (a.x() + b.x()), cy = 0.5 * (a.y() + b.y());
  const double ha = 0.5 * (b - a).norm();
  double sum = 0.0;
  for (Eigen::Index l = 0; l < n_other; ++l) {
    const std::size_t u = static_cast<std::size_t>(l);
    const double reach = ha + other.h[u] + p.s;
    const double dx = other.cx[u] - cx, dy = other.cy[u] - cy;
    if (dx * dx + dy * dy >= reach * reach) continue;
    sum = std::max(sum, line_obstacle_potential(
                            segment_segment_distance(a, b, other.p(l), other.p(l + 1)).distance, p));
  }
  return sum;
}

// P[k] = potential of the other arm's links on own link k, k = first..n-1.
void link_potentials(const Pose& own, Eigen::Index n, const Pose& other, Eigen::Index n_other,
                     const LineFieldParams& p, Eigen::Index first, double* P) {
  for (Eigen::Index k = first; k < n; ++k) P[k] = link_potential(own.p(k), own.p(k + 1), other, n_other, p);
}

double total_potential(const Pose& own, Eigen::Index n, const Pose& other, Eigen::Index n_other,
                       const LineFieldParams& p) {
  double sum = 0.0;
  for (Eigen::Index k = 0; k < n; ++k)
    sum = std::max(sum, link_potential(own.p(k), own.p(k + 1), other, n_other, p));
  return sum;
}

double min_link_distance(const Pose& A, Eigen::Index na, const Pose& B, Eigen::Index nb) {
  double best = std::numeric_limits<double>::infinity();
  for (Eigen::Index k = 0; k < na; ++k)
    for (Eigen::Index l = 0; l < nb; ++l)
      best = std::min(best, segment_segment_distance(A.p(k), A.p(k + 1), B.p(l), B.p(l + 1)).distance);
  return best;
}

// True when the straight move of the tip from p to t keeps at least
// `clear` from every link of the other arm.
bool sight_clear(const Vec2& p, const Vec2& t, const Pose& other, Eigen::Index n_other, double clear) {
  for (Eigen::Index l = 0; l < n_other; ++l)
    if (segment_segment_distance(p, t, other.p(l), other.p(l + 1)).distance < clear) return false;
  return true;
}

// Where the GA aims this segment (detour, see fugatp.hpp): the goal when the
// straight way of the tip to it is clear of the other arm; otherwise a point
// at distance d around the other arm's free tip T (the only way past a chain
// anchored at its base): on the goal's side of its last link, straight
// ahead of it, or on the tip's own side, the first of these the tip can see.
Vec2 detour_aim(const Vec2& tip, const Vec2& goal, const Pose& other, Eigen::Index n_other, double d,
                double clear) {
  if (sight_clear(tip, goal, other, n_other, clear)) return goal;
  const Vec2 T = other.p(n_other), prev = other.p(n_other - 1);
  Vec2 u = T - prev;
  const double len = u.norm();
  if (!(len > 0.0)) return goal;
  u /= len;
  const Vec2 nrm(-u.y(), u.x());
  const double side_goal = orient2d(prev, T, goal) >= 0.0 ? 1.0 : -1.0;
  const double side_tip = orient2d(prev, T, tip) >= 0.0 ? 1.0 : -1.0;
  const double c = d * std::sqrt(0.5);
  const Vec2 v_goal = T + c * (u + side_goal * nrm), v_ahead = T + d * u, v_tip = T + c * (u + side_tip * nrm);
  if (sight_clear(tip, v_goal, other, n_other, clear)) return v_goal;
  if (sight_clear(tip, v_ahead, other, n_other, clear)) return v_ahead;
  return v_tip;
}

// Everything one arm needs during a run; sized once, reused every segment.
struct ArmPlanner {
  const PlanarArm* arm = nullptr;
  Eigen::Index n = 0;
  Vec2 goal = Vec2::Zero();
  double dq_max = 0.0, start_error = 1.0, lambda_ext = 0.05, motion_bound = 0.0;
  VecX q, q_trial, q_fd, dq_ga, corr, dq_fuzzy, dq;
  Pose pose, pose_fd;
  std::vector<double> P, P_now, P_fd;
  // Escape state: while retracting, the GA aims at `target` instead of the goal.
  bool retracting = false;
  Vec2 target = Vec2::Zero(), aim = Vec2::Zero();
  int retract_until = 0, escapes = 0, best_at = 0;
  double best_error = 0.0;
  const Vec2& ga_goal() const { return retracting ? target : aim; }

  void setup(const PlanarArm& a, const Vec2& g, const FugatpOptions& o) {
    arm = &a;
    n = a.n();
    goal = g;
    aim = g;
    dq_max = o.dq_max.value_or(default_dq_max(n));
    // No point of the arm moves farther than sum_k dq_max * (length from
    // joint k to the tip) in one segment (chord <= arc).
    motion_bound = 0.0;
    for (Eigen::Index k = 0; k < n; ++k) motion_bound += dq_max * a.lengths().tail(n - k).sum();
    lambda_ext = o.lambda_ext;
    q.setZero(n);
    q_trial.setZero(n);
    q_fd.setZero(n);
    dq.setZero(n);
    dq_ga.setZero(n);
    corr.setZero(n);
    dq_fuzzy.setZero(n);
    pose.resize(n);
    pose_fd.resize(n);
    P.assign(static_cast<std::size_t>(n), 0.0);
    P_now.assign(static_cast<std::size_t>(n), 0.0);
    P_fd.assign(static_cast<std::size_t>(n), 0.0);
  }

  double error_at(const VecX& qq) {
    fk(*arm, qq.data(), pose);
    return (pose.p(n) - goal).norm();
  }
  // Length of the remaining route of the tip (pose must be current): the
  // error, or via the detour point while one is in use. Progress (stall
  // detection, escape) is measured on it, so a detour that first takes the
  // tip away from its goal does not count as a stall.
  double route() const {
    const Vec2 tip = pose.p(n);
    if (aim == goal) return (tip - goal).norm();
    return (tip - aim).norm() + (aim - goal).norm();
  }
};

// The GA cost of eq. 4 for one arm: 1/f = 1 + error + lambda (1 - R/R_max)
// at q + dq, one candidate dq per column. Const interface, mutable buffers
// (the engine calls it from its generation loop; nothing is allocated).
//
// Speed: a binary candidate's increments are integer multiples of m_inc, so
// the absolute link angle k of q + dq is theta_k(q) + j m_inc with an integer
// j in [-levels (k+1), levels (k+1)]. Its cosine and sine come from the
// angle-sum formula with a table of cos/sin(j m_inc) built once per run and
// cos/sin(theta_k(q)) once per segment: no sincos per candidate.
class StepCost : public Objective {
 public:
  StepCost(const PlanarArm& arm, double m_inc, int levels)
      : n_(arm.n()), arm_(&arm), m_inc_(m_inc), span_(static_cast<int>(levels * arm.n())) {
    q_.setZero(n_);
    c0_.setZero(n_);
    s0_.setZero(n_);
    pose_.resize(n_);
    cos_t_.resize(2 * span_ + 1);
    sin_t_.resize(2 * span_ + 1);
    for (int j = -span_; j <= span_; ++j) {
      cos_t_[j + span_] = std::cos(j * m_inc);
      sin_t_[j + span_] = std::sin(j * m_inc);
    }
  }
  void set(const VecX& q, const Vec2& goal, double lambda_ext, const Pose* other, Eigen::Index n_other,
           const LineFieldParams& lp, double apf_weight) {
    q_ = q;
    goal_ = goal;
    lambda_ = lambda_ext;
    other_ = other;
    n_other_ = n_other;
    lp_ = lp;
    // The obstacle term is measured in units of Po(r).
    w_ = apf_weight / (lp.beta * (lp.s - lp.r));
    double theta = arm_->base_angle();
    for (Eigen::Index k = 0; k < n_; ++k) {
      theta += q_[k];
      c0_[k] = std::cos(theta);
      s0_[k] = std::sin(theta);
    }
  }
  Eigen::Index dim() const override { return n_; }
  void evaluate(const Eigen::Ref<const MatX>& X, Eigen::Ref<VecX> cost) const override {
    const Vec2 base = arm_->base();
    const double rmax = arm_->reach();
    const VecX& L = arm_->lengths();
    for (Eigen::Index c = 0; c < X.cols(); ++c) {
      double x = base.x(), y = base.y();
      pose_.x[0] = x;
      pose_.y[0] = y;
      long j = 0;
      for (Eigen::Index k = 0; k < n_; ++k) {
        j += std::lround(X(k, c) / m_inc_);
        const double cd = cos_t_[j + span_], sd = sin_t_[j + span_];
        x += L[k] * (c0_[k] * cd - s0_[k] * sd);
        y += L[k] * (s0_[k] * cd + c0_[k] * sd);
        pose_.x[static_cast<std::size_t>(k + 1)] = x;
        pose_.y[static_cast<std::size_t>(k + 1)] = y;
      }
      const Vec2 tip(x, y);
      const double err = (goal_ - tip).norm();
      double v = 1.0 + err + lambda_ * (1.0 - (tip - base).norm() / rmax);
      if (w_ > 0.0 && other_ != nullptr) v += w_ * total_potential(pose_, n_, *other_, n_other_, lp_);
      cost[c] = v;
    }
  }

 private:
  Eigen::Index n_;
  const PlanarArm* arm_;
  double m_inc_;
  long span_;
  VecX q_, c0_, s0_;
  std::vector<double> cos_t_, sin_t_;
  Vec2 goal_ = Vec2::Zero();
  double lambda_ = 0.05, w_ = 0.0;
  const Pose* other_ = nullptr;
  Eigen::Index n_other_ = 0;
  LineFieldParams lp_;
  mutable Pose pose_;
};

// Fuzzy correction of arm `ap` at its proposed pose ap.q_trial against the
// other arm's pose `other` (n_other links). Writes ap.corr (raw unit outputs)
// and ap.dq_fuzzy (radians, after distal propagation). `inputs`, if given,
// receives side/apf/error per joint.
void fuzzy_correction(ArmPlanner& ap, const Pose& other, Eigen::Index n_other, FuzzySystem& unit,
                      const LineFieldParams& lp, double apf_scale, const FugatpOptions& o,
                      MatX* inputs, const double* P_now = nullptr) {
  const Eigen::Index n = ap.n;
  fk(*ap.arm, ap.q_trial.data(), ap.pose);
  link_potentials(ap.pose, n, other, n_other, lp, 0, ap.P.data());
  const double err = (ap.pose.p(n) - ap.goal).norm();
  const double err_in = std::clamp(err / ap.start_error, 0.0, 1.0);
  // APF on links i..n-1: the largest link potential from i on.
  double suffix = 0.0, suffix_now = 0.0;
  for (Eigen::Index i = n - 1; i >= 0; --i) {
    suffix = std::max(suffix, ap.P[static_cast<std::size_t>(i)]);
    if (P_now != nullptr) suffix_now = std::max(suffix_now, P_now[static_cast<std::size_t>(i)]);
    // Gate (see fugatp.hpp): a GA step that does not raise the APF on links
    // i..n-1 needs no correction at joint i.
    if (P_now != nullptr && suffix <= suffix_now) {
      ap.corr[i] = 0.0;
      if (inputs != nullptr) inputs->row(i).setZero();
      continue;
    }
    const double apf_in = std::min(1.0, suffix / apf_scale);
    double side = 0.0;
    if (suffix > 0.0) {
      // Central difference of the APF on links i..n-1 in q_i; the links
      // before i do not move when q_i turns.
      double up = 0.0, down = 0.0;
      for (int sgn = -1; sgn <= 1; sgn += 2) {
        ap.q_fd = ap.q_trial;
        ap.q_fd[i] += sgn * o.fd_step;
        fk(*ap.arm, ap.q_fd.data(), ap.pose_fd);
        link_potentials(ap.pose_fd, n, other, n_other, lp, i, ap.P_fd.data());
        double s = 0.0;
        for (Eigen::Index k = i; k < n; ++k) s = std::max(s, ap.P_fd[static_cast<std::size_t>(k)]);
        (sgn > 0 ? up : down) = s;
      }
      // left (-1): the APF grows with positive rotation of joint i.
      if (up > down) side = -1.0;
      else if (up < down) side = 1.0;
    }
    ap.corr[i] = unit_correction(unit, side, apf_in, err_in);
    if (inputs != nullptr) {
      (*inputs)(i, 0) = side;
      (*inputs)(i, 1) = apf_in;
      (*inputs)(i, 2) = err_in;
    }
  }
  // Distal propagation: joint i also receives kappa^(j-i) of joint j's correction.
  double acc = 0.0;
  for (Eigen::Index i = n - 1; i >= 0; --i) {
    acc = ap.corr[i] + o.kappa * acc;
    ap.dq_fuzzy[i] = o.correction_gain * acc * ap.dq_max;
  }
}

void check_arm_inputs(const PlanarArm& arm, const VecX& start, const Vec2& goal, const char* sname,
                      const char* gname) {
  require_size(start, arm.n(), sname);
  require_finite(start, sname);
  require_finite(goal, gname);
  const double d = (goal - arm.base()).norm();
  // A small relative slack: a goal exactly at full stretch (the B goals of
  // tables 1-2) must not fail on rounding.
  if (d > arm.reach() * (1.0 + 1e-9)) invalid(gname, "lies outside the arm's reach (unreachable goal)");
  if (d < arm.inner_reach()) invalid(gname, "lies inside the arm's inner reach (unreachable goal)");
}

}  // namespace

FugatpVariant fugatp_variant(const std::string& name) {
  if (name == "enhanced") return FugatpVariant::enhanced;
  if (name == "paper") return FugatpVariant::paper;
  invalid("variant", "must be 'enhanced' or 'paper' (got '" + name + "')");
}

const char* to_string(FugatpVariant v) { return v == FugatpVariant::paper ? "paper" : "enhanced"; }

FugatpOptions fugatp_options(FugatpVariant v) {
  FugatpOptions o;
  o.variant = v;
  if (v == FugatpVariant::paper) {
    // docs/models/p000.md, "The paper variant": each value measured there.
    o.kappa = 1.0;
    o.correction_gain = 4.0;
    o.s = 0.35;
  }
  return o;
}

double TwoArmCell::min_distance(const Eigen::Ref<const VecX>& q_a, const Eigen::Ref<const VecX>& q_b) const {
  require_size(q_a, a_.n(), "q_a");
  require_finite(q_a, "q_a");
  require_size(q_b, b_.n(), "q_b");
  require_finite(q_b, "q_b");
  Pose A, B;
  A.resize(a_.n());
  B.resize(b_.n());
  fk(a_, q_a.data(), A);
  fk(b_, q_b.data(), B);
  return min_link_distance(A, a_.n(), B, b_.n());
}

TwoArmCell two_arm_cell_paper(int dof) {
  if (dof == 3) return TwoArmCell(PlanarArm(VecX::Constant(3, 0.7)), PlanarArm(VecX::Constant(3, 0.7), Vec2(3.6, 0.0), 3.14159265358979323846));
  if (dof == 7) return TwoArmCell(PlanarArm(VecX::Constant(7, 0.6)), PlanarArm(VecX::Constant(7, 0.6), Vec2(5.95, 0.0), 3.14159265358979323846));
  invalid("dof", "must be 3 or 7 (the cells of docs/models/p000.md)");
}

double fugatp_fitness(const PlanarArm& arm, const Eigen::Ref<const VecX>& q, const Vec2& goal,
                      double lambda_ext) {
  require_finite(goal, "goal");
  require_finite(lambda_ext, "lambda_ext");
  require_nonnegative(lambda_ext, "lambda_ext");  // as FugatpOptions: a negative weight can zero the denominator
  const Vec2 tip = arm.end_effector(q);
  return 1.0 / (1.0 + (goal - tip).norm() + lambda_ext * (1.0 - (tip - arm.base()).norm() / arm.reach()));
}

VecX fugatp_link_apf(const PlanarArm& arm, const Eigen::Ref<const VecX>& q, const PlanarArm& other,
                     const Eigen::Ref<const VecX>& q_other, const FugatpOptions& options) {
  require_size(q, arm.n(), "q");
  require_finite(q, "q");
  require_size(q_other, other.n(), "q_other");
  require_finite(q_other, "q_other");
  const LineFieldParams lp = field_params(options);
  validate(lp);
  Pose A, B;
  A.resize(arm.n());
  B.resize(other.n());
  fk(arm, q.data(), A);
  fk(other, q_other.data(), B);
  B.bounds();
  std::vector<double> P(static_cast<std::size_t>(arm.n()));
  link_potentials(A, arm.n(), B, other.n(), lp, 0, P.data());
  VecX out(arm.n());
  double s = 0.0;
  for (Eigen::Index i = arm.n() - 1; i >= 0; --i) out[i] = s = std::max(s, P[static_cast<std::size_t>(i)]);
  return out;
}

VecX fugatp_correction(const PlanarArm& arm, const Eigen::Ref<const VecX>& q, const Vec2& goal,
                       double start_error, const PlanarArm& other, const Eigen::Ref<const VecX>& q_other,
                       const FugatpOptions& options, MatX* inputs) {
  require_size(q, arm.n(), "q");
  require_finite(q, "q");
  require_finite(goal, "goal");
  require_positive(start_error, "start_error");
  require_size(q_other, other.n(), "q_other");
  require_finite(q_other, "q_other");
  validate_options(options);
  const FugatpOptions o = effective_options(options);
  const LineFieldParams lp = field_params(o);
  ArmPlanner ap;
  ap.setup(arm, goal, o);
  ap.start_error = start_error;
  ap.q_trial = q;
  Pose B;
  B.resize(other.n());
  fk(other, q_other.data(), B);
  B.bounds();
  FuzzySystem unit = correction_unit();
  if (inputs != nullptr) inputs->setZero(arm.n(), 3);
  fuzzy_correction(ap, B, other.n(), unit, lp, lp.beta * (lp.s - lp.r), o, inputs);
  return ap.dq_fuzzy;
}

FugatpResult plan_fugatp(const TwoArmCell& cell, const FugatpCase& problem, const FugatpOptions& options,
                         std::uint64_t seed) {
  const PlanarArm& A = cell.arm_a();
  const PlanarArm& B = cell.arm_b();
  check_arm_inputs(A, problem.start_a, problem.goal_a, "start_a", "goal_a");
  check_arm_inputs(B, problem.start_b, problem.goal_b, "start_b", "goal_b");
  validate_options(options);
  const FugatpOptions o = effective_options(options);
  const LineFieldParams lp = field_params(o);
  // The unit's apf input is 1 at the edge of the contact zone (DO = r):
  // the corrections are then at full strength before contact.
  const double apf_scale = lp.beta * (lp.s - lp.r);

  const bool dyn = problem.dynamic;
  ArmPlanner pa, pb;
  pa.setup(A, problem.goal_a, o);
  pb.setup(B, problem.goal_b, o);
  pa.q = problem.start_a;
  pb.q = problem.start_b;
  fk(A, pa.q.data(), pa.pose);
  fk(B, pb.q.data(), pb.pose);
  const double d0 = min_link_distance(pa.pose, A.n(), pb.pose, B.n());
  if (!(d0 > o.r)) invalid("start_a", "the two arms start closer than the contact distance r");

  FugatpResult res;
  res.dynamic = dyn;
  res.goal_tol = o.goal_tol;
  res.r = o.r;
  res.start_distance = d0;
  const double ea0 = pa.error_at(pa.q), eb0 = pb.error_at(pb.q);
  // Error normalisation of the units; a start already at the goal keeps
  // the input at 1 ("nonzero") until it is reached.
  pa.start_error = std::max(ea0, o.goal_tol);
  pb.start_error = std::max(eb0, o.goal_tol);

  FuzzySystem unit = correction_unit();
  GAOptions go;
  go.population = o.population;
  go.generations = o.generations;
  go.tournament_size = o.tournament;
  go.crossover_prob = o.crossover;
  go.mutation_prob = o.mutation;
  go.elites = o.elitism;
  go.cut_at_substring = true;
  const double levels = static_cast<double>((1 << (o.bits - 1)) - 1);
  GeneticAlgorithm ga_a = GeneticAlgorithm::binary(static_cast<int>(A.n()), o.bits,
                                                   VecX::Constant(A.n(), pa.dq_max / levels), go);
  GeneticAlgorithm ga_b = GeneticAlgorithm::binary(static_cast<int>(B.n()), o.bits,
                                                   VecX::Constant(B.n(), pb.dq_max / levels), go);
  StepCost cost_a(A, pa.dq_max / levels, static_cast<int>(levels)),
      cost_b(B, pb.dq_max / levels, static_cast<int>(levels));

  // Trace storage for the whole budget up front; trimmed at the end.
  const Eigen::Index K = o.max_segments;
  auto init_trace = [K](FugatpArmTrace& t, Eigen::Index n) {
    t.q.setZero(K + 1, n);
    t.dq_ga.setZero(K, n);
    t.dq_fuzzy.setZero(K, n);
    t.dq.setZero(K, n);
    t.error.setZero(K + 1);
  };
  init_trace(res.a, A.n());
  init_trace(res.b, B.n());
  res.min_distance.setZero(K);
  res.a.q.row(0) = pa.q.transpose();
  res.b.q.row(0) = pb.q.transpose();
  res.a.error[0] = ea0;
  res.b.error[0] = eb0;

  // Frozen copy of the other arm's pose at the start of each segment.
  Pose other_a, other_b;
  other_a.resize(A.n());
  other_b.resize(B.n());

  double best_err = ea0 + (dyn ? eb0 : 0.0);
  pa.best_error = ea0;
  pb.best_error = eb0;
  int best_at = 0;
  double motion_window = 0.0;
  PlanStatus status = PlanStatus::max_iterations;
  int k = 0;
  const double clear = 0.5 * (o.r + o.s);
  GAWorkspace ws_a, ws_b;  // one per arm: each keeps its sizes, so no step allocates
  auto plan_arm = [&](ArmPlanner& ap, const GeneticAlgorithm& ga, GAWorkspace& ws, StepCost& cost, const Pose& other,
                      Eigen::Index n_other, std::uint64_t step_seed, FugatpArmTrace& tr, bool other_settled) {
    fk(*ap.arm, ap.q.data(), ap.pose);
    double fade = 1.0;
    // The detour needs a landmark that stays put: only around a settled arm.
    ap.aim = o.detour > 0.0 && other_settled ? detour_aim(ap.pose.p(ap.n), ap.goal, other, n_other, o.detour, clear) : ap.goal;
    if (o.fuzzy && o.fuzzy_gate) link_potentials(ap.pose, ap.n, other, n_other, lp, 0, ap.P_now.data());
    if (o.ga) {
      // The extension term of eq. 4 only serves the true goal.
      const bool to_goal = !ap.retracting && ap.aim == ap.goal;
      // The obstacle term fades out over the last 2 % of the start error
      // (where the units' "error is zero" set takes over): near a goal
      // inside the influence zone accuracy must win over clearance.
      // Only against a settled arm (static, or at its goal): a moving arm
      // must still be able to push this one aside near its goal.
      if (o.goal_fade && other_settled) fade = std::min(1.0, (ap.pose.p(ap.n) - ap.goal).norm() / (0.02 * ap.start_error));
      // Early out (exact): when no candidate can come within s of the other
      // arm, the obstacle term is 0 for all of them and is not evaluated.
      double w = (other_settled ? o.apf_weight_settled : o.apf_weight) * fade;
      if (w > 0.0 && min_link_distance(ap.pose, ap.n, other, n_other) > lp.s + ap.motion_bound) w = 0.0;
      cost.set(ap.q, ap.ga_goal(), to_goal ? ap.lambda_ext : 0.0, &other, n_other, lp, w);
      const GAResult g = ga.run(cost, step_seed, ws);
      ap.dq_ga = g.best;
      res.evaluations += g.evaluations;
    } else {
      ap.dq_ga.setZero();
    }
    ap.q_trial = ap.q + ap.dq_ga;
    if (o.fuzzy) {
      fuzzy_correction(ap, other, n_other, unit, lp, apf_scale, o, nullptr,
                       o.fuzzy_gate ? ap.P_now.data() : nullptr);
      // Same fade for the units: in the error-zero region their "error is
      // zero -> Z" rule should switch them off, but the centre of sets only
      // averages Z with the apf rules, which would hold the tip off a goal
      // that lies inside the influence zone (7-dof IV). The contact guard
      // still protects r there.
      ap.dq_fuzzy *= fade;
    } else {
      ap.dq_fuzzy.setZero();
    }
    ap.dq = ap.dq_ga + ap.dq_fuzzy;
    if (o.fuzzy && o.guard > 0.0) {
      // Contact guard: a final increment that would end closer than
      // guard * r to the other arm (and closer than now) is halved, up to
      // four times, then dropped.
      fk(*ap.arm, ap.q.data(), ap.pose_fd);
      const double now = min_link_distance(ap.pose_fd, ap.n, other, n_other);
      const double lim = std::min(now, o.guard * o.r);
      for (int h = 0; h <= 4; ++h) {
        ap.q_trial = ap.q + ap.dq;
        fk(*ap.arm, ap.q_trial.data(), ap.pose_fd);
        if (min_link_distance(ap.pose_fd, ap.n, other, n_other) >= lim) break;
        ap.dq *= (h < 4 ? 0.5 : 0.0);
      }
    }
    tr.dq_ga.row(k) = ap.dq_ga.transpose();
    tr.dq_fuzzy.row(k) = ap.dq_fuzzy.transpose();
    tr.dq.row(k) = ap.dq.transpose();
  };

  const bool a_done0 = ea0 < o.goal_tol, b_done0 = !dyn || eb0 < o.goal_tol;
  if (a_done0 && b_done0) status = PlanStatus::reached;
  while (status == PlanStatus::max_iterations && k < K) {
    // Both arms plan against the other's pose at the start of the segment.
    fk(A, pa.q.data(), other_a);
    fk(B, pb.q.data(), other_b);
    other_a.bounds();
    other_b.bounds();
    const std::uint64_t s0 = mix(seed ^ mix(static_cast<std::uint64_t>(k)));
    // Settled: static, or within 10 % of its start error of its goal, so
    // that an arm nudged off its goal by the other still counts as settled
    // (with goal_tol the detour switched on and off as the arm at its goal
    // gave way, and dynamic III cycled).
    const double settle_b = std::max(o.goal_tol, 0.1 * pb.start_error);
    const double settle_a = std::max(o.goal_tol, 0.1 * pa.start_error);
    plan_arm(pa, ga_a, ws_a, cost_a, other_b, B.n(), mix(s0 ^ 0xA), res.a, !dyn || res.b.error[k] < settle_b);
    if (dyn) plan_arm(pb, ga_b, ws_b, cost_b, other_a, A.n(), mix(s0 ^ 0xB), res.b, res.a.error[k] < settle_a);
    // Apply the increments together (equal priority).
    pa.q += res.a.dq.row(k).transpose();
    if (dyn) pb.q += res.b.dq.row(k).transpose();
    motion_window += res.a.dq.row(k).cwiseAbs().sum() + (dyn ? res.b.dq.row(k).cwiseAbs().sum() : 0.0);
    const double ea = pa.error_at(pa.q), eb = pb.error_at(pb.q);
    res.a.q.row(k + 1) = pa.q.transpose();
    res.b.q.row(k + 1) = pb.q.transpose();
    res.a.error[k + 1] = ea;
    res.b.error[k + 1] = eb;
    const double dmin = min_link_distance(pa.pose, A.n(), pb.pose, B.n());
    res.min_distance[k] = dmin;
    ++k;
    if (!(dmin > o.r)) {
      status = PlanStatus::collision;
      break;
    }
    if (ea < o.goal_tol && (!dyn || eb < o.goal_tol)) {
      status = PlanStatus::reached;
      break;
    }
    // Escape from a trap (our addition): an arm whose error has not improved
    // for escape_window segments folds toward its base for a while.
    auto escape = [&](ArmPlanner& ap, double err) {
      if (ap.retracting) {
        const Vec2 tip = ap.pose.p(ap.n);
        if ((tip - ap.target).norm() < o.goal_tol * 5.0 || k >= ap.retract_until) {
          ap.retracting = false;
          ap.best_error = err;
          ap.best_at = k;
        }
        return;
      }
      if (err < ap.best_error - o.stall_tol) {
        ap.best_error = err;
        ap.best_at = k;
      } else if (o.escape_window > 0 && k - ap.best_at >= o.escape_window && ap.escapes < o.max_escapes &&
                 err >= o.goal_tol) {
        const Vec2 base = ap.arm->base();
        ap.target = base + o.retract_fraction * (ap.pose.p(ap.n) - base);
        ap.retracting = true;
        ap.retract_until = k + o.escape_segments;
        ++ap.escapes;
      }
    };
    const double ra = pa.route(), rb = dyn ? pb.route() : 0.0;
    escape(pa, ra);
    if (dyn) escape(pb, rb);
    const double e = ra + rb;
    const bool escaping = pa.retracting || pb.retracting;
    if (escaping) {
      best_at = k;
      motion_window = 0.0;
    } else if (e < best_err - o.stall_tol) {
      best_err = e;
      best_at = k;
      motion_window = 0.0;
    } else if (k - best_at >= o.stall_window) {
      // No progress for a whole window: still moving = oscillation.
      status = motion_window > 1e-9 ? PlanStatus::oscillation : PlanStatus::local_minimum;
      break;
    }
  }
  res.status = status;
  res.segments = k;
  auto trim = [k](FugatpArmTrace& t) {
    t.q.conservativeResize(k + 1, Eigen::NoChange);
    t.dq_ga.conservativeResize(k, Eigen::NoChange);
    t.dq_fuzzy.conservativeResize(k, Eigen::NoChange);
    t.dq.conservativeResize(k, Eigen::NoChange);
    t.error.conservativeResize(k + 1);
  };
  trim(res.a);
  trim(res.b);
  res.min_distance.conservativeResize(k);
  return res;
}

FugatpTrajectory FugatpResult::trajectory(double dt) const {
  require_finite(dt, "dt");
  require_positive(dt, "dt");
  if (!(dt * dt > 0.0)) invalid("dt", "too small: dt^2 underflows, so the accelerations would be 0/0");
  const Eigen::Index k = segments, na = a.q.cols(), nb = b.q.cols();
  FugatpTrajectory t;
  t.times.resize(k + 1);
  t.q.resize(k + 1, na + nb);
  for (Eigen::Index i = 0; i <= k; ++i) t.times[i] = static_cast<double>(i) * dt;
  t.q.leftCols(na) = a.q;
  t.q.rightCols(nb) = b.q;
  t.qd.setZero(k + 1, na + nb);
  t.qdd.setZero(k + 1, na + nb);
  for (Eigen::Index i = 0; i <= k; ++i) {
    const Eigen::Index im = std::max<Eigen::Index>(i - 1, 0), ip = std::min<Eigen::Index>(i + 1, k);
    t.qd.row(i) = (t.q.row(ip) - t.q.row(im)) / (2.0 * dt);
    t.qdd.row(i) = (t.q.row(ip) - 2.0 * t.q.row(i) + t.q.row(im)) / (dt * dt);
  }
  return t;
}

}  // namespace motionlab
