"""Paper 003 (EMCOA, GA and A* for a holonomic mobile robot): figures 6-9 and
tables 3-4, on our maps (spec 03 section 1), which have the features the
paper describes but are not the paper's rooms.

Every function takes ``quick`` (fewer seeds and smaller images, for the
tests) and returns a figure with notes or a :class:`Table`.

>>> from motionlab.figures import p003 as f
>>> [n for n in dir(f) if n.startswith(("fig", "table"))]
['fig06_emcoa_vs_mcoa', 'fig07_emcoa_vs_ga_zigzag', 'fig08_three_planners', 'fig09_replanning', 'table03_known_map', 'table04_unknown_map']
"""
from __future__ import annotations

import math

import numpy as np

from .. import _core as core
from .. import scenarios
from . import Table, item

def _runner():
    # Imported on use: ``python -m motionlab.p003`` must not find the module
    # already imported by the package (motionlab imports the figures).
    from .. import p003

    return p003


COLORS = {"emcoa": "C3", "mcoa": "C0", "ga": "C2", "coa": "C4", "astar": "C1"}
NAMES = {"emcoa": "EMCOA", "mcoa": "MCOA", "ga": "GA", "coa": "COA", "astar": "A*"}


def _size(quick):
    return (560, 480) if quick else (1000, 860)


def map_image(known, world=None, robot_radius=0.2):
    """Grey levels of a map for ``Axes.heatmap``: free 1, inflated margin 0.82,
    mapped obstacle 0.25, unmapped obstacle (in ``world`` only) 0.55.
    Returns (xs, ys, Z) with Z[i, j] at (xs[j], ys[i]).

    >>> import motionlab as ml
    >>> from motionlab.figures import p003 as f
    >>> xs, ys, Z = f.map_image(ml.scenarios.p003.env("two_walls").map)
    >>> Z.shape == (len(ys), len(xs)), sorted(set(Z.ravel().tolist()))
    (True, [0.25, 0.82, 1.0])
    """
    occ = known.occupied
    infl = known.inflate(robot_radius).occupied
    Z = np.where(occ, 0.25, np.where(infl, 0.82, 1.0))
    if world is not None:
        Z = np.where(world.occupied & ~occ, 0.55, Z)
    res = known.resolution
    ox, oy = known.origin
    xs = ox + (np.arange(known.width) + 0.5) * res
    ys = oy + (np.arange(known.height) + 0.5) * res
    return xs, ys, Z


def _axes(fig, env, title, rect=(0.1, 0.11, 0.86, 0.81)):
    lo, hi = env.map.lower, env.map.upper
    return fig.axes(rect=rect, xlim=(lo[0], hi[0]), ylim=(lo[1], hi[1]), title=title, xlabel="x [m]",
                    ylabel="y [m]", equal_aspect=True, grid=False)


def _draw_map(ax, env, world=None):
    xs, ys, Z = map_image(env.map, world, _runner().SETTINGS["robot_radius"])
    ax.heatmap(xs, ys, Z, colormap="gray", vmin=0.0, vmax=1.0)


def _ends(ax, env):
    ax.markers(np.asarray([env.start]), color="C2", size=12, shape="o", label="start")
    ax.markers(np.asarray([env.goal]), color="C1", size=15, shape="*", label="goal")


def _best_of(env, method, seeds, **overrides):
    """The best plan over seeds: collision-free first, then the lowest cost."""
    plans = [_runner().plan_global(env, method, s, **overrides) for s in seeds]
    return min(plans, key=lambda p: (not p.collision_free, p.cost)), plans


def _describe(p, plans):
    ok = sum(q.collision_free for q in plans)
    state = "collision-free" if p.collision_free else "COLLIDES (no feasible plan found)"
    return (f"{NAMES[p.method]}: best of {len(plans)} seeds (seed {p.seed}) {state}, length {p.length:.2f} m, "
            f"cost {p.cost:.2f}, {p.evaluations} evaluations, {1000 * p.cpu_time:.1f} ms CPU; "
            f"collision-free in {ok}/{len(plans)} seeds.")


def _paths_figure(env_name, methods, title, quick, overrides=None):
    from .. import render

    env = scenarios.p003.env(env_name)
    seeds = range(3 if quick else 30)
    w, h = _size(quick)
    fig = render.Figure(width=w, height=h)
    ax = _axes(fig, env, title)
    _draw_map(ax, env)
    notes = []
    for m in methods:
        p, plans = _best_of(env, m, seeds if m != "astar" else [0], **(overrides or {}).get(m, {}))
        style = "solid" if p.collision_free else "dashed"
        ax.line(p.path, color=COLORS[m], width=3.0, style=style,
                label=f"{NAMES[m]} {p.length:.2f} m" + ("" if p.collision_free else " (collides)"))
        if m != "astar":
            ax.markers(p.path[1:-1], color=COLORS[m], size=7, shape="o")
        notes.append(_describe(p, plans))
    _ends(ax, env)
    ax.legend(loc="best")
    return fig, " ".join(notes)


# --------------------------------------------------------------------- fig 6
@item("p003", "fig", 6, "emcoa_vs_mcoa",
      "EMCOA passes smoothly through two non-aligned gaps (path 1); MCOA with its fixed motion coefficient "
      "0.8 gets stuck in a local minimum (path 2) and stops.")
def fig06_emcoa_vs_mcoa(quick=False):
    fig, notes = _paths_figure("two_walls", ["emcoa", "mcoa"], "two_walls: EMCOA vs MCOA (best of the seeds)",
                               quick)
    return fig, ("Map two_walls (ours). Dark: obstacles; light grey: the 0.2 m inflation. Solid: collision-free on "
                 "the inflated map; dashed: the best path found still collides. " + notes)


# --------------------------------------------------------------------- fig 7
@item("p003", "fig", 7, "emcoa_vs_ga_zigzag",
      "Zig-zag corridor with a concave pocket: EMCOA guides the robot to the goal leaving the local "
      "minimum behind; the GA (population 50) is trapped.")
def fig07_emcoa_vs_ga_zigzag(quick=False):
    fig, notes = _paths_figure("zigzag", ["emcoa", "ga"], "zigzag: EMCOA vs GA (population 50)", quick,
                               overrides={"ga": {"population": 50, "generations": 180}})
    return fig, ("Map zigzag (ours); GA with population 50 as in the paper's fig. 7 and 180 generations "
                 "(about EMCOA's evaluation budget). " + notes)


def turning_points(env, robot_radius=0.2):
    """Interior vertices of the A* path after greedy string pulling (jump to
    the furthest later point seen in a straight line on the inflated map): a
    rough lower bound on the via points a collision-free polyline needs.

    >>> from motionlab.figures import p003 as f
    >>> f.turning_points("two_walls") <= 6
    True
    """
    env = scenarios.p003.env(env) if isinstance(env, str) else env
    inf = env.map.inflate(robot_radius)
    P = np.asarray(core.astar(inf, env.start, env.goal).path)
    i, n = 0, 0
    while i < len(P) - 1:
        j = len(P) - 1
        while j > i + 1 and inf.polyline_collides(np.array([P[i], P[j]])):
            j -= 1
        i = j
        n += 1
    return n - 1


# --------------------------------------------------------------------- fig 8
@item("p003", "fig", 8, "three_planners",
      "u_shape room (walls W1-W5, six objects, door frame, U-shaped obstacle near the goal): EMCOA's path is "
      "the shortest (6.68 m), A* 8.13 m, GA 10.48 m.")
def fig08_three_planners(quick=False):
    fig, notes = _paths_figure("u_shape", ["emcoa", "ga", "astar"], "u_shape: EMCOA, GA (population 600) and A*",
                               quick)
    k = _runner().SETTINGS["via_points"]
    return fig, (f"Map u_shape (ours). The string-pulled A* path needs {turning_points('u_shape')} turning "
                 f"points, the via-point planners have k = {k}. " + notes)


# --------------------------------------------------------------------- fig 9
def _scenario_runs(quick):
    """Per scenario the navigate run with EMCOA when it reaches the goal for
    some seed, else with A*."""
    runs = {}
    for letter in scenarios.p003.SCENARIOS:
        sc = scenarios.p003.scenario(letter)
        chosen = None
        for seed in range(2 if quick else 5):
            r = core.navigate(sc.world, sc.map, sc.start, sc.goal, planner="emcoa", seed=seed)
            if r.status == core.PlanStatus.reached and not r.collided:
                chosen = ("emcoa", seed, r)
                break
        if chosen is None:
            chosen = ("astar", 0, core.navigate(sc.world, sc.map, sc.start, sc.goal, planner="astar"))
        runs[letter] = (sc,) + chosen
    return runs


@item("p003", "fig", 9, "replanning",
      "Partially unknown u_shape room: the robot follows the global plan and replans when the LiDAR sees an "
      "unmapped object; scenarios A-E (none, {2}, {2,4}, {2,4,5}, {2,4,5,6} present) give the yellow, green, "
      "blue, purple and red paths.")
def fig09_replanning(quick=False):
    from .. import render

    runs = _scenario_runs(quick)
    sc_e = runs["E"][0]
    w, h = _size(quick)
    fig = render.Figure(width=w, height=h)
    ax = _axes(fig, sc_e, "u_shape_unknown: executed paths of scenarios A-E")
    _draw_map(ax, sc_e, world=sc_e.world)
    colors = {"A": "y", "B": "g", "C": "b", "D": "m", "E": "r"}
    notes = []
    for letter, (sc, method, seed, r) in runs.items():
        ax.line(r.trajectory[:, 1:3], color=colors[letter], width=2.5,
                label=f"{letter}: {NAMES[method]}, {r.time:.1f} s, {r.length:.2f} m, {r.replans} replans")
        pts = np.array([ev.pose[:2] for ev in r.log[1:]]) if r.replans else np.zeros((0, 2))
        if len(pts):
            ax.markers(pts, color=colors[letter], size=10, shape="s")
        notes.append(f"{letter} (unmapped present {sc.present}): {NAMES[method]} seed {seed}, "
                     f"{r.status.name}, collided={r.collided}, {r.time:.2f} s, {r.length:.2f} m, "
                     f"{r.replans} replans at t = {[round(ev.time, 1) for ev in r.log[1:]]} s.")
    _ends(ax, sc_e)
    ax.legend(loc="best")
    used = {m for (_, m, _, _) in runs.values()}
    head = ("Mid grey: the unmapped objects 2, 4, 5, 6 (drawn for scenario E; each scenario's world holds only its "
            "own). Squares: where the robot replanned. ")
    if "astar" in used:
        head += ("EMCOA found no collision-free initial plan on our u_shape map for the seeds tried, so A* "
                 "is the global planner where EMCOA failed (see table 4). ")
    return fig, head + " ".join(notes)


# --------------------------------------------------------------------- tables
def _table(env_name, quick, paper_rows, paper_cols):
    from .. import experiments as ex

    seeds = 3 if quick else 30
    # compare() runs the seeds through motionlab.experiments; MOTIONLAB_WORKERS
    # (the figure command's --workers) puts them in a process pool.
    rows = _runner().compare(envs=[env_name], methods=["emcoa", "mcoa", "ga", "astar"], seeds=seeds, progress=False,
                             n_workers=ex.default_workers())
    out = []
    summ = _runner().summarize(rows)
    for s in summ:
        out.append([NAMES[s["method"]], f"{100 * s['success_rate']:.0f} %",
                    s["time_mean"], s["time_sd"], s["time_best"], s["length_mean"], s["length_sd"],
                    s["length_best"], 1000 * s["cpu_time_mean"], 1000 * s["cpu_time_sd"]])
    ok = [s for s in summ if s["success_rate"] > 0]
    order_len = " < ".join(NAMES[s["method"]] for s in sorted(ok, key=lambda s: s["length_best"]))
    order_time = " < ".join(NAMES[s["method"]] for s in sorted(ok, key=lambda s: s["time_best"]))
    failed = [NAMES[s["method"]] for s in summ if s["success_rate"] == 0]
    notes = (f"Ours over {seeds} seeds{' (quick mode: reduced from 30)' if quick else ''}; time and length over "
             f"the successful runs, CPU time per global plan on this machine. Best traversed time: "
             f"{order_time or 'none succeeded'}; best path length: {order_len or 'none succeeded'}."
             + (f" Never successful: {', '.join(failed)}." if failed else ""))
    cols = ["algorithm", "success", "time mean [s]", "time sd", "time best", "length mean [m]", "length sd",
            "length best", "cpu mean [ms]", "cpu sd"]
    return Table(cols, out, paper={"columns": paper_cols, "rows": paper_rows}, notes=notes)


@item("p003", "table", 3, "known_map",
      "Known u_shape room, best of 30 runs: EMCOA 21.46 s / 6.68 m, GA 32.67 s / 10.48 m, A* 24.81 s / 8.13 m.")
def table03_known_map(quick=False):
    paper = [[NAMES[m], t, L] for m, (t, L) in _runner().PAPER_TABLE3.items()]
    t = _table("u_shape", quick, paper, ["algorithm", "traversed time [s]", "path length [m]"])
    t.notes += (" Paper ordering: EMCOA < A* < GA in both time and length; paper CPU per plan on a 1.66 GHz "
                "Atom: EMCOA 2.5 s, GA 2.4 s, A* 6 s. Our maps differ from the paper's rooms: on our u_shape "
                "the door lies near the straight start-goal line, so the routes are shorter than the paper's; "
                f"the string-pulled A* path has {turning_points('u_shape')} turning points against k = "
                f"{_runner().SETTINGS['via_points']} via points. Failed runs keep a path through the U or W1, "
                "a local minimum of the via-point cost.")
    return t


@item("p003", "table", 4, "unknown_map",
      "Partially unknown u_shape room: EMCOA 23.46 s / 7.31 m; GA fails (> 45 s, no path); A* 30.82 s / 8.39 m.")
def table04_unknown_map(quick=False):
    paper = [["EMCOA", 23.46, 7.31], ["GA", "> 45 (failed)", "N/A"], ["A*", 30.82, 8.39]]
    t = _table("u_shape_unknown", quick, paper, ["algorithm", "traversed time [s]", "path length [m]"])
    t.notes += (" Scenario E (objects 2, 4, 5, 6 unmapped and present), driven with LiDAR and replanning; a run "
                "succeeds when it reaches the goal without touching the true map. Paper ordering: "
                "EMCOA < A*, GA failed. The paper printed A*'s length as 839; we read 8.39 m.")
    return t
