// The replanning loop of docs/models/p003.md (see navigate.hpp for the rules).
#include "motionlab/navigate.hpp"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "motionlab/astar.hpp"
#include "motionlab/cuckoo.hpp"
#include "motionlab/evolution.hpp"
#include "motionlab/pathcost.hpp"

namespace motionlab {

const char* to_string(ReplanReason r) {
  switch (r) {
    case ReplanReason::initial: return "initial";
    case ReplanReason::blocked: return "blocked";
  }
  return "?";
}

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

namespace {

// The planning map kept up to date cell by cell: marking one known cell
// blocks every free cell whose centre lies within the radius of its centre
// (GridMap::inflate's rule), and remembers which cells changed in this scan.
class IncrementalInflation {
 public:
  IncrementalInflation(GridMap& inflated, double radius) : map_(inflated), fresh_(static_cast<size_t>(inflated.cells()), 0) {
    const double res = inflated.resolution();
    const int k = static_cast<int>(std::floor(radius / res));
    for (int dr = -k; dr <= k; ++dr)
      for (int dc = -k; dc <= k; ++dc)
        if ((dr * dr + dc * dc) * res * res <= radius * radius * (1 + 1e-12)) offsets_.emplace_back(dr, dc);
  }
  void mark(int row, int col) {
    for (auto [dr, dc] : offsets_) {
      const int r = row + dr, c = col + dc;
      if (!map_.in_bounds(r, c) || map_.state(r, c) != CellState::free) continue;
      map_.set_state(r, c, CellState::occupied);
      const auto i = static_cast<size_t>(map_.index(r, c));
      fresh_[i] = 1;
      fresh_list_.push_back(i);
    }
  }
  bool any_fresh() const { return !fresh_list_.empty(); }
  bool fresh(int row, int col) const {
    return map_.in_bounds(row, col) && fresh_[static_cast<size_t>(map_.index(row, col))] != 0;
  }
  void clear_fresh() {
    for (size_t i : fresh_list_) fresh_[i] = 0;
    fresh_list_.clear();
  }

 private:
  GridMap& map_;
  std::vector<std::pair<int, int>> offsets_;
  std::vector<std::uint8_t> fresh_;
  std::vector<size_t> fresh_list_;
};

// Does the polyline pos -> vertices[first..] pass through a fresh cell?
// Sampled every quarter cell (cheap and dense enough for a yes/no on cells
// that come in discs of radius robot_radius).
bool remaining_crosses(const GridMap& map, const IncrementalInflation& inf, const Vec2& pos, const MatX& V,
                       Eigen::Index first) {
  const double h = 0.25 * map.resolution();
  Vec2 a = pos;
  int row, col;
  for (Eigen::Index i = first; i < V.rows(); ++i) {
    const Vec2 b = V.row(i).transpose();
    const double L = (b - a).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(L / h)));
    for (int j = 0; j <= n; ++j) {
      map.to_cell(a + (static_cast<double>(j) / n) * (b - a), row, col);
      if (inf.fresh(row, col)) return true;
    }
    a = b;
  }
  return false;
}

// Nearest free cell centre within `reach` metres of p (p itself when its cell is free).
bool nearest_free(const GridMap& m, const Vec2& p, double reach, Vec2& out) {
  int row, col;
  m.to_cell(p, row, col);
  if (!m.blocked(row, col)) {
    out = p;
    return true;
  }
  const int k = static_cast<int>(std::ceil(reach / m.resolution()));
  double best = std::numeric_limits<double>::infinity();
  for (int dr = -k; dr <= k; ++dr)
    for (int dc = -k; dc <= k; ++dc) {
      if (m.blocked(row + dr, col + dc)) continue;
      const Vec2 c = m.to_world(row + dr, col + dc);
      const double d = (c - p).norm();
      if (d <= reach && d < best) {
        best = d;
        out = c;
      }
    }
  return std::isfinite(best);
}

}  // namespace

const OptionTable<NavigateOptions>& navigate_option_table() {
  using O = NavigateOptions;
  static const OptionTable<O> t = [] {
    OptionTable<O> t("navigate");
    t.add("seed", &O::seed, "seed of the LiDAR noise and of the planner calls (seed + call index)")
        .add("robot_radius", &O::robot_radius, "inflation of the planning map, m", non_negative())
        .add("body_radius", &O::body_radius, "the robot's body for the check against the true map, m", non_negative())
        .add("v_max", &O::v_max, "speed limit, m/s", positive())
        .add("a_max", &O::a_max, "acceleration limit, m/s^2", positive())
        .add("dt", &O::dt, "simulation step and trajectory sampling, s", positive())
        .add("goal_tol", &O::goal_tol, "distance from the goal that counts as reached, m", non_negative())
        .add("max_time", &O::max_time, "simulated time budget, s", positive())
        .add("max_replans", &O::max_replans, "replans after the initial plan", within(0, 1000000000))
        .rule([](const O& o) { require(o.max_time / o.dt < 1e8, "dt", "too small for max_time"); });
    return t;
  }();
  return t;
}

void validate(const NavigateOptions& o) { navigate_option_table().validate(o); }

NavigationResult navigate(const GridMap& world_map, const GridMap& known_map, const Vec2& start, const Vec2& goal,
                          const GlobalPlanner& planner, const NavigateOptions& o) {
  // ---- validation, before any work
  require(world_map.width() > 0 && world_map.height() > 0, "world_map", "is empty");
  require(known_map.width() == world_map.width() && known_map.height() == world_map.height() &&
              known_map.resolution() == world_map.resolution() && known_map.origin() == world_map.origin(),
          "known_map", "must have the world map's size, resolution and origin");
  require_finite(start, "start");
  require_finite(goal, "goal");
  require(static_cast<bool>(planner), "planner", "must be a callable planner");
  validate(o);

  NavigationResult res;
  res.known = known_map;
  GridMap inflated = known_map.inflate(o.robot_radius);
  require(!inflated.is_occupied(start), "start", "lies in an obstacle of the known map inflated by robot_radius");
  require(!inflated.is_occupied(goal), "goal", "lies in an obstacle of the known map inflated by robot_radius");
  const GridMap body = world_map.inflate(o.body_radius);
  IncrementalInflation inc(inflated, o.robot_radius);
  Lidar lidar = o.lidar;
  lidar.reset(o.seed);

  std::vector<double> traj;  // rows of 4
  Vec2 pos = start, vel = Vec2::Zero();
  double heading = 0.0, t = 0.0;
  auto record = [&]() {
    traj.insert(traj.end(), {t, pos.x(), pos.y(), heading});
  };

  std::uint64_t calls = 0;
  SpeedProfile prof;
  double tau = 0.0;  // time along the current profile

  // Calls the planner from the current pose; false when it found nothing.
  auto plan = [&](ReplanReason reason, int new_cells) -> bool {
    ReplanEvent ev;
    ev.time = t;
    ev.pose = Vec3(pos.x(), pos.y(), heading);
    ev.reason = reason;
    ev.new_cells = new_cells;
    Vec2 from;
    const bool backed = !nearest_free(inflated, pos, 1.0, from) ? false : (from != pos);
    if (inflated.is_occupied(pos) && !backed) {
      res.log.push_back(ev);  // boxed in: nothing free within reach
      return false;
    }
    const PlanRequest req{res.known, inflated, from, goal, o.robot_radius, o.seed + calls++};
    MatX P;
    const double c0 = thread_cpu_seconds();
    bool ok = planner(req, P);
    ev.cpu_time = thread_cpu_seconds() - c0;
    res.planning_time += ev.cpu_time;
    if (ok) {
      require(P.cols() == 2 && P.rows() >= 1, "planner", "must return a (k, 2) path");
      require_finite(P, "planner");
      // Prefix the robot's position (and the backing-out point), append the goal when close.
      std::vector<Vec2> pts;
      pts.push_back(pos);
      if (backed) pts.push_back(from);
      for (Eigen::Index i = 0; i < P.rows(); ++i) {
        const Vec2 q = P.row(i).transpose();
        if ((q - pts.back()).norm() > 1e-12) pts.push_back(q);
      }
      if ((pts.back() - goal).norm() <= o.goal_tol && (pts.back() - goal).norm() > 1e-12) pts.push_back(goal);
      ev.path.resize(static_cast<Eigen::Index>(pts.size()), 2);
      for (size_t i = 0; i < pts.size(); ++i) ev.path.row(static_cast<Eigen::Index>(i)) = pts[i].transpose();
      // Keep the speed that is compatible with the change of direction.
      double v0 = vel.norm();
      if (v0 > 0.0 && ev.path.rows() >= 2) {
        const Vec2 d = (ev.path.row(1) - ev.path.row(0)).transpose();
        const double c = std::clamp(d.dot(vel) / (d.norm() * v0), -1.0, 1.0);
        v0 = std::min(v0, o.v_max * 0.5 * (1.0 + c));
      }
      prof = SpeedProfile(ev.path, o.v_max, o.a_max, v0);
      tau = 0.0;
    }
    ev.success = ok;
    res.log.push_back(std::move(ev));
    return ok;
  };

  bool done = false;
  if (!plan(ReplanReason::initial, 0)) {
    res.status = PlanStatus::no_path;
    done = true;
  } else if (res.log.back().path.rows() >= 2) {
    const Vec2 d = (res.log.back().path.row(1) - res.log.back().path.row(0)).transpose();
    heading = std::atan2(d.y(), d.x());
  }
  record();

  const double period = lidar.period();
  double next_scan = 0.0;
  while (!done) {
    // 1-2. scan, learn, replan if the rest of the plan is now blocked
    if (t >= next_scan - 1e-9) {
      next_scan += period;
      const LidarScan s = lidar.scan(world_map, Vec3(pos.x(), pos.y(), heading));
      int added = 0;
      for (Eigen::Index i = 0; i < s.points.rows(); ++i) {
        // Noise-free: the cell the beam stopped in (the return point itself can
        // round into the free neighbour where a beam grazes a cell corner).
        // Noisy: the cell the return point falls in, nudged along the beam.
        int row = static_cast<int>(s.cells(i, 0)), col = static_cast<int>(s.cells(i, 1));
        if (lidar.noise_sigma() > 0.0) {
          const Vec2 q = s.points.row(i).transpose();
          const Vec2 u = (q - pos).normalized();
          res.known.to_cell(q + 1e-6 * u, row, col);
        }
        if (!res.known.in_bounds(row, col) || res.known.state(row, col) == CellState::occupied) continue;
        res.known.set_state(row, col, CellState::occupied);
        inc.mark(row, col);
        ++added;
      }
      if (inc.any_fresh()) {
        double arc = 0.0;
        Vec2 p_, v_;
        prof.state(tau, p_, v_, &arc);
        // First vertex strictly ahead of the robot.
        Eigen::Index first = 0;
        const MatX& V = prof.vertices();
        double s_acc = 0.0;
        for (first = 1; first < V.rows(); ++first) {
          s_acc += (V.row(first) - V.row(first - 1)).norm();
          if (s_acc > arc + 1e-12) break;
        }
        const bool crossed = remaining_crosses(inflated, inc, pos, V, first);
        inc.clear_fresh();
        if (crossed) {
          if (res.replans >= o.max_replans) {
            res.status = PlanStatus::max_iterations;
            break;
          }
          ++res.replans;
          if (!plan(ReplanReason::blocked, added)) {
            res.status = PlanStatus::no_path;
            break;
          }
        }
      }
    }
    // 3. advance along the profile
    if (tau >= prof.duration()) {
      res.status = (pos - goal).norm() <= o.goal_tol + 1e-12 ? PlanStatus::reached : PlanStatus::no_path;
      break;
    }
    if (t + 0.5 * o.dt > o.max_time) {
      res.status = PlanStatus::max_iterations;
      break;
    }
    const Vec2 prev = pos;
    tau = std::min(tau + o.dt, prof.duration());
    t += o.dt;
    prof.state(tau, pos, vel);
    if (vel.squaredNorm() > 0.0) heading = std::atan2(vel.y(), vel.x());
    res.length += (pos - prev).norm();
    record();
    // 4. the truth
    if (body.segment_collides(prev, pos)) {
      res.collided = true;
      res.status = PlanStatus::collision;
      break;
    }
  }
  res.time = t;
  res.trajectory = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 4, Eigen::RowMajor>>(
      traj.data(), static_cast<Eigen::Index>(traj.size() / 4), 4);
  return res;
}

// ---- the global-planner adapter ----------------------------------------------

namespace {

enum class Method { astar, ga, coa, mcoa, emcoa };

Method parse_method(const std::string& m) {
  if (m == "astar" || m == "astar_length") return Method::astar;
  if (m == "ga") return Method::ga;
  if (m == "coa") return Method::coa;
  if (m == "mcoa") return Method::mcoa;
  if (m == "emcoa") return Method::emcoa;
  invalid("planner", "unknown method '" + m + "' (use 'astar', 'astar_length', 'ga', 'coa', 'mcoa' or 'emcoa')");
}

void validate(const GlobalPlannerSettings& s) {
  require(s.via_points >= 1, "via_points", "must be at least 1 (got " + fmt(s.via_points) + ")");
  require_nonnegative(s.safety_radius, "safety_radius");
  require_nonnegative(s.gamma, "gamma");
  require_nonnegative(s.collision_cost, "collision_cost");
  require(s.ga_population >= 2, "ga_population", "must be at least 2 (got " + fmt(s.ga_population) + ")");
  require(s.ga_generations >= 0, "ga_generations", "must be non-negative (got " + fmt(s.ga_generations) + ")");
  require(s.ga_crossover_prob >= 0 && s.ga_crossover_prob <= 1, "ga_crossover_prob", "must be in [0, 1]");
  require(s.cuckoo_population >= 2, "cuckoo_population", "must be at least 2 (got " + fmt(s.cuckoo_population) + ")");
  require(s.cuckoo_max_iterations >= 0, "cuckoo_max_iterations", "must be non-negative");
  parse_astar_variant(s.astar_variant);
}

// `inflated` is `map` inflated by robot_radius (the caller has it already
// in navigate(); plan_global computes it).
GlobalPlan plan_on(const GridMap& map, const GridMap& inflated, const Vec2& start, const Vec2& goal, Method method,
                   std::uint64_t seed, double robot_radius, const GlobalPlannerSettings& s) {
  GlobalPlan out;
  const double c0 = thread_cpu_seconds();
  if (inflated.is_occupied(start) || inflated.is_occupied(goal)) {
    // A newly seen obstacle can cover the goal: there is no path, not an error.
    out.cpu_time = thread_cpu_seconds() - c0;
    return out;
  }
  if (method == Method::astar) {
    AStarOptions ao;
    ao.variant = parse_astar_variant(s.astar_variant);
    ao.r_o = s.safety_radius;
    ao.gamma = s.gamma;
    int sr, sc, gr, gc;
    inflated.to_cell(start, sr, sc);
    inflated.to_cell(goal, gr, gc);
    // The clearance of the robot's map (not of the inflated one), as in the via-point cost.
    const AStarResult a = astar_cells(inflated, ao.variant == AStarVariant::costmap ? map.clearance() : MatX(), sr, sc,
                                      gr, gc, ao);
    out.status = a.status;
    if (a.status == PlanStatus::reached) {
      // The cell path with the exact start and goal in place of their cell centres.
      out.path = a.path;
      out.path.row(0) = start.transpose();
      out.path.row(out.path.rows() - 1) = goal.transpose();
      if (inflated.polyline_collides(out.path)) out.path = a.path;  // keep the cell centres then
      for (Eigen::Index i = 1; i < out.path.rows(); ++i) out.length += (out.path.row(i) - out.path.row(i - 1)).norm();
      out.cost = polyline_cost(map, out.path, s.safety_radius, s.gamma, s.collision_cost, robot_radius).cost;
    }
    out.evaluations = a.expanded;
    out.cpu_time = thread_cpu_seconds() - c0;
    return out;
  }
  const ViaPointCost cost(map, start, goal, s.via_points, s.safety_radius, s.gamma, s.collision_cost, robot_radius);
  VecX best;
  if (method == Method::ga) {
    GAOptions o;
    o.population = s.ga_population;
    o.generations = s.ga_generations;
    o.crossover_prob = s.ga_crossover_prob;
    o.selection = Selection::tournament;
    o.seed = seed;
    GeneticAlgorithm ga = GeneticAlgorithm::real(cost.lower(), cost.upper(), o);
    const GAResult r = ga.run(cost);
    best = r.best;
    out.cost = r.best_cost;
    out.evaluations = r.evaluations;
    out.history = r.history;
  } else {
    CuckooOptions o;
    o.population = s.cuckoo_population;
    o.max_iterations = s.cuckoo_max_iterations;
    o.seed = seed;
    const CuckooVariant v = method == Method::coa ? CuckooVariant::coa
                            : method == Method::mcoa ? CuckooVariant::mcoa
                                                     : CuckooVariant::emcoa;
    const CuckooResult r = cuckoo_optimize(cost, cost.lower(), cost.upper(), v, o);
    best = r.best;
    out.cost = r.best_cost;
    out.evaluations = r.evaluations;
    out.history = r.history;
  }
  out.path = cost.path(best);
  out.length = cost.length(best);
  // Found only when no sample collides AND the exact traversal agrees.
  const PathCostTerms t = cost.terms(best);
  out.status = (t.collisions == 0 && !inflated.polyline_collides(out.path)) ? PlanStatus::reached
                                                                             : PlanStatus::no_path;
  out.cpu_time = thread_cpu_seconds() - c0;
  return out;
}

}  // namespace

GlobalPlan plan_global(const GridMap& map, const Vec2& start, const Vec2& goal, const std::string& method,
                       std::uint64_t seed, double robot_radius, const GlobalPlannerSettings& settings) {
  const Method m = parse_method(method);
  GlobalPlannerSettings s = settings;
  if (method == "astar_length") s.astar_variant = "length";  // the textbook A* by name
  require(map.width() > 0 && map.height() > 0, "map", "is empty");
  require_finite(start, "start");
  require_finite(goal, "goal");
  require_nonnegative(robot_radius, "robot_radius");
  validate(s);
  const GridMap inflated = map.inflate(robot_radius);
  require(!inflated.is_occupied(start), "start", "lies in an obstacle of the map inflated by robot_radius");
  require(!inflated.is_occupied(goal), "goal", "lies in an obstacle of the map inflated by robot_radius");
  return plan_on(map, inflated, start, goal, m, seed, robot_radius, s);
}

GlobalPlanner make_global_planner(const std::string& method, const GlobalPlannerSettings& settings) {
  const Method m = parse_method(method);
  GlobalPlannerSettings s = settings;
  if (method == "astar_length") s.astar_variant = "length";
  validate(s);
  return [m, s](const PlanRequest& rq, MatX& path) {
    const GlobalPlan p = plan_on(rq.known, rq.inflated, rq.start, rq.goal, m, rq.seed, rq.robot_radius, s);
    if (p.status != PlanStatus::reached) return false;
    path = p.path;
    return true;
  };
}

}  // namespace motionlab
