// MEX command of A* on a grid map (struct from ml_grid_map / ml_grid_map_load,
// or an MlGridMap, whose clearance and inflated map are reused).
#include "mex_options.hpp"
#include "mex_types.hpp"
#include "mexutil.hpp"
#include "motionlab/astar.hpp"

using namespace motionlab;
using namespace motionlab_mex;

namespace {

// motionlab::astar on a live map: the same checks in the same order, then
// the search on the object's cached inflated map with its cached clearance.
AStarResult astar_live(MapObject& m, const Vec2& start, const Vec2& goal, double inflate, const AStarOptions& o) {
  require_finite(start, "start");
  require_finite(goal, "goal");
  require_nonnegative(inflate, "inflate");
  int sr, sc, gr, gc;
  m.value.to_cell(start, sr, sc);
  m.value.to_cell(goal, gr, gc);
  if (!m.value.in_bounds(sr, sc)) invalid("start", "lies outside the map");
  if (!m.value.in_bounds(gr, gc)) invalid("goal", "lies outside the map");
  const MatX none;
  const MatX& clearance = o.variant == AStarVariant::costmap ? m.clearance() : none;
  return astar_cells(m.inflated(inflate, "inflate"), clearance, sr, sc, gr, gc, o);
}

// r = ml_astar(m, start, goal, 'inflate', radius, 'variant', 'costmap', 'r_o', 0.6, 'gamma', 1)
// r.status ('reached' | 'no_path'), r.path (k x 2), r.cells (k x 2, 1-based
// [row col]), r.length (metres), r.clearance, r.cost, r.expanded.
void cmd_astar(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 3) need_args(nrhs, 3, 3, "astar");
  Options opts(nrhs, prhs, 3);
  // 'inflate' is astar's own argument; every other pair is an AStarOptions field.
  const double inflate = take_pairs(opts, {"inflate"}).scalar("inflate", 0.0);
  const auto m = map_arg(prhs[0], "m");
  const Vec2 start = arg_vector(prhs[1], "start", 2);
  const Vec2 goal = arg_vector(prhs[2], "goal", 2);
  const AStarOptions o = options_from_pairs(astar_option_table(), opts);
  const AStarResult r = m.live() ? astar_live(*m, start, goal, inflate, o) : astar(m->value, start, goal, inflate, o);
  MatX cells = r.cells.cast<double>();
  cells.array() += 1.0;
  plhs[0] = make_struct({{"status", to_mx(std::string(to_string(r.status)))},
                         {"path", to_mx(r.path)},
                         {"cells", to_mx(cells)},
                         {"length", to_mx(r.length)},
                         {"clearance", to_mx(r.clearance)},
                         {"cost", to_mx(r.cost)},
                         {"expanded", to_mx(static_cast<double>(r.expanded))}});
}

}  // namespace

MOTIONLAB_MEX_COMMAND("astar", cmd_astar)
