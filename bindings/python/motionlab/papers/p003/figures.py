"""Paper 003 (EMCOA, GA and A* for a holonomic mobile robot): figures 6-9,
tables 3-4, the immigration study (table 5, ours) and the claims table, on
our maps (docs/models/p003.md), which have the features the paper
describes but are not the paper's rooms.

Every function takes ``quick`` (fewer seeds and smaller images, for the
tests) and returns a figure with notes or a :class:`Table`. The tables, the
figures and the claims read the same sweeps through ``figures.shared``, so
each number of the report comes from one run. Every path is scored by one
function, ``p003.path_cost`` (eq. 7 on the map the path was driven on).

>>> from motionlab.papers.p003 import figures as f
>>> [n for n in dir(f) if n.startswith(("fig", "table"))]
['fig06_emcoa_vs_mcoa', 'fig07_emcoa_vs_ga_zigzag', 'fig08_three_planners', 'fig09_replanning', 'table03_known_map', 'table04_unknown_map', 'table05_immigration']
"""
from __future__ import annotations

import math

import numpy as np

from ... import _core as core
from . import scenario
from ...figures import Claim, Table, claims, item, shared
from ...figures.style import mark_goal, mark_start, rounded
from . import runner, tasks


COLORS = {"emcoa": "C3", "mcoa": "C0", "ga": "C2", "coa": "C4", "astar": "C1", "astar_length": "C5"}
NAMES = {"emcoa": "EMCOA", "mcoa": "MCOA", "ga": "GA", "coa": "COA", "astar": "A*",
         "astar_length": "A* (length)"}
#: The planners of tables 3 and 4, in row order: the paper's three, MCOA, the textbook A*.
TABLE_METHODS = ("emcoa", "mcoa", "ga", "astar", "astar_length")
#: GA of fig. 7: the paper's population 50; 180 generations spend about EMCOA's evaluations.
GA_FIG7 = {"population": 50, "generations": 180}


def _seeds(quick):
    return list(range(3 if quick else 30))


def _size(quick):
    return (560, 480) if quick else (1000, 860)


def map_image(known, world=None, robot_radius=0.2):
    """Grey levels of a map for ``Axes.heatmap``: free 1, inflated margin 0.82,
    mapped obstacle 0.25, unmapped obstacle (in ``world`` only) 0.55.
    Returns (xs, ys, Z) with Z[i, j] at (xs[j], ys[i]).

    >>> import motionlab as ml
    >>> from motionlab.papers.p003 import figures as f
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
    xs, ys, Z = map_image(env.map, world, runner.SETTINGS["robot_radius"])
    ax.heatmap(xs, ys, Z, colormap="gray", vmin=0.0, vmax=1.0)


def _ends(ax, env):
    # black disc and star (figures/style.py): not the GA's green or A*'s orange
    mark_start(ax, env.start)
    mark_goal(ax, env.goal)


# ----------------------------------------------------------- shared sweeps
def _key(overrides):
    return tuple(sorted((overrides or {}).items()))


def plans(env_name, method, quick, **overrides):
    """The global plans of ``method`` on a known map for the figure run's
    seeds (30, quick: 3), computed once per run (``figures.shared``); A* is
    deterministic and planned once.

    >>> from motionlab.papers.p003 import figures as f
    >>> [p.seed for p in f.plans("two_walls", "astar", quick=True)]
    [0]
    """
    seeds = [0] if method in ("astar", "astar_length") else _seeds(quick)
    return shared(("p003", "plans", env_name, method, _key(overrides), quick),
                  lambda: [runner.plan_global(env_name, method, s, **overrides) for s in seeds])


def representative(ps):
    """(median, failing): the successful plan of median cost (lower median)
    and, when some seed failed, the failing plan of median cost (None when
    every seed succeeded). Without a success the median is over all plans.

    >>> from motionlab.papers.p003 import figures as f
    >>> m, bad = f.representative(f.plans("two_walls", "astar", quick=True))
    >>> m.seed, bad is None
    (0, True)
    """
    ok = sorted((p for p in ps if p.collision_free), key=lambda p: (p.cost, p.seed))
    bad = sorted((p for p in ps if not p.collision_free), key=lambda p: (p.cost, p.seed))
    med = ok[(len(ok) - 1) // 2] if ok else bad[(len(bad) - 1) // 2]
    fail = bad[(len(bad) - 1) // 2] if (bad and ok) else None
    return med, fail


def _paths_figure(env_name, methods, title, quick, overrides=None, show_failure=()):
    from ... import render

    env = scenario.env(env_name)
    w, h = _size(quick)
    fig = render.Figure(width=w, height=h)
    ax = _axes(fig, env, title)
    _draw_map(ax, env)
    notes = []
    for m in methods:
        ps = plans(env_name, m, quick, **(overrides or {}).get(m, {}))
        med, fail = representative(ps)
        ok = sum(p.collision_free for p in ps)
        n = len(ps)
        tag = "median-cost seed" if med.collision_free else "no seed succeeded; median cost"
        ax.line(med.path, color=COLORS[m], width=3.0, style="solid" if med.collision_free else "dashed",
                label=f"{NAMES[m]} {ok}/{n} ok; seed {med.seed}: {med.length:.2f} m, cost {med.cost:.2f}")
        if m not in ("astar", "astar_length"):
            ax.markers(med.path[1:-1], color=COLORS[m], size=7, shape="o")
        notes.append(f"{NAMES[m]}: collision-free in {ok}/{n} seeds; shown: the {tag} (seed {med.seed}), "
                     f"length {med.length:.2f} m, eq. 7 cost {med.cost:.2f}, {med.evaluations} evaluations, "
                     f"{1000 * med.cpu_time:.1f} ms CPU.")
        if fail is not None and m in show_failure:
            ax.line(fail.path, color=COLORS[m], width=2.0, style="dashed",
                    label=f"{NAMES[m]} failing seed {fail.seed}: cost {fail.cost:.0f}")
            notes.append(f"{NAMES[m]} failing seed {fail.seed} (median cost among the {n - ok} failures, "
                         f"{fail.cost:.1f}): dashed, its best path still collides.")
    _ends(ax, env)
    ax.legend(loc="best")
    return fig, " ".join(notes)


# --------------------------------------------------------------------- fig 6
@item("p003", "fig", 6, "emcoa_vs_mcoa",
      "EMCOA passes smoothly through two non-aligned gaps (path 1); MCOA with its fixed motion coefficient "
      "0.8 gets stuck in a local minimum (path 2) and stops.")
def fig06_emcoa_vs_mcoa(quick=False):
    n = len(_seeds(quick))
    fig, notes = _paths_figure("two_walls", ["emcoa", "mcoa"], f"two_walls: EMCOA vs MCOA (median-cost seed of {n})",
                               quick, show_failure=("mcoa", "emcoa"))
    return fig, ("Map two_walls (ours). Dark: obstacles; light grey: the 0.2 m inflation. Each planner's "
                 f"representative run is its median-cost seed among the successful ones of {n} seeds (solid); "
                 "dashed: a failing seed (median cost among the failures) where one exists. The legend gives "
                 "each planner's success count. " + notes)


# --------------------------------------------------------------------- fig 7
@item("p003", "fig", 7, "emcoa_vs_ga_zigzag",
      "Zig-zag corridor with a concave pocket: EMCOA guides the robot to the goal leaving the local "
      "minimum behind; the GA (population 50) is trapped.")
def fig07_emcoa_vs_ga_zigzag(quick=False):
    n = len(_seeds(quick))
    fig, notes = _paths_figure("zigzag", ["emcoa", "ga"], f"zigzag: EMCOA vs GA (pop. 50), median-cost seed of {n}",
                               quick, overrides={"ga": GA_FIG7}, show_failure=("ga", "emcoa"))
    return fig, ("Map zigzag (ours); GA with population 50 as in the paper's fig. 7 and 180 generations "
                 "(about EMCOA's evaluation budget). Solid: the median-cost successful seed; dashed: a failing "
                 "seed (median cost among the failures) where one exists. " + notes)


def turning_points(env, robot_radius=0.2):
    """Interior vertices of the A* path after greedy string pulling (jump to
    the furthest later point seen in a straight line on the inflated map): a
    rough lower bound on the via points a collision-free polyline needs.

    >>> from motionlab.papers.p003 import figures as f
    >>> f.turning_points("two_walls") <= 6
    True
    """
    env = scenario.env(env) if isinstance(env, str) else env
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
    n = len(_seeds(quick))
    fig, notes = _paths_figure("u_shape", ["emcoa", "ga", "astar", "astar_length"],
                               f"u_shape: EMCOA, GA (pop. 600), A* (median-cost seed of {n})", quick,
                               show_failure=("ga",))
    k = runner.SETTINGS["via_points"]
    return fig, (f"Map u_shape (ours). A*: the costmap variant (each move also pays the eq. 7 clearance term, "
                 f"r_o = 0.6 m, as the paper's ROS costmap did) and the textbook length-only A*; both are "
                 f"deterministic. The string-pulled A* path needs {turning_points('u_shape')} turning points, the "
                 f"via-point planners have k = {k}. " + notes)


# ------------------------------------------------------------- unknown map
def unknown_rows(quick):
    """Rows of the navigate sweep on scenarios A-E (``tasks.compare``), once per run."""
    from ... import experiments as ex

    def run():
        return tasks.compare(envs=list(runner.UNKNOWN), methods=list(TABLE_METHODS),
                             seeds=len(_seeds(quick)), progress=False, n_workers=ex.default_workers())

    return shared(("p003", "unknown", quick), run)


def _median_seed(rows):
    ok = sorted((r for r in rows if r["success"]), key=lambda r: (r["cost"], r["seed"]))
    return ok[(len(ok) - 1) // 2]["seed"] if ok else None


# --------------------------------------------------------------------- fig 9
@item("p003", "fig", 9, "replanning",
      "Partially unknown u_shape room: the robot follows the global plan and replans when the LiDAR sees an "
      "unmapped object; scenarios A-E (none, {2}, {2,4}, {2,4,5}, {2,4,5,6} present) give the yellow, green, "
      "blue, purple and red paths.")
def fig09_replanning(quick=False):
    from ... import render

    rows = unknown_rows(quick)
    sc_e = scenario.scenario("E")
    w, h = _size(quick)
    fig = render.Figure(width=w, height=h)
    ax = _axes(fig, sc_e, "u_shape_unknown: EMCOA, executed paths of scenarios A-E")
    _draw_map(ax, sc_e, world=sc_e.world)
    colors = {"A": "y", "B": "g", "C": "b", "D": "m", "E": "r"}
    notes = []
    for letter in scenario.SCENARIOS:
        rs = [r for r in rows if r["env"] == f"u_shape_unknown/{letter}" and r["method"] == "emcoa"]
        ok = sum(bool(r["success"]) for r in rs)
        seed = _median_seed(rs)
        sc = scenario.scenario(letter)
        if seed is None:
            notes.append(f"{letter}: EMCOA reached the goal in none of {len(rs)} seeds; nothing drawn.")
            continue
        r = core.navigate(sc.world, sc.map, sc.start, sc.goal, planner="emcoa", seed=seed,
                          robot_radius=runner.SETTINGS["robot_radius"])
        ax.line(r.trajectory[:, 1:3], color=colors[letter], width=2.5,
                label=f"{letter}: {ok}/{len(rs)} ok; seed {seed}: {r.length:.2f} m, {r.replans} replans")
        pts = np.array([ev.pose[:2] for ev in r.log[1:]]) if r.replans else np.zeros((0, 2))
        if len(pts):
            ax.markers(pts, color=colors[letter], size=11, shape="s")
        notes.append(f"{letter} (unmapped present {sc.present}): EMCOA reached in {ok}/{len(rs)} seeds; shown "
                     f"the median-cost seed {seed}: {r.time:.2f} s, {r.length:.2f} m, {r.replans} replans at "
                     f"t = {[round(ev.time, 1) for ev in r.log[1:]]} s.")
    _ends(ax, sc_e)
    ax.legend(loc="best")
    head = ("Mid grey: the unmapped objects 2, 4, 5, 6 (all drawn; each scenario's world holds only its own). "
            "Squares: where the robot replanned. Each scenario shows EMCOA's median-cost successful seed. ")
    return fig, head + " ".join(notes)


# --------------------------------------------------------------------- tables
COLUMNS = ["algorithm", "successes_count", "runs_count", "success_fraction", "replans_mean_count", "time_mean_s",
           "time_sd_s", "time_best_s", "length_mean_m", "length_sd_m", "length_best_m", "cost_mean_m", "cost_sd_m",
           "cost_best_m", "cpu_mean_ms"]
#: The paper's values beside ours in tables 3 and 4 (empty where the paper has none).
PAPER_COLUMNS = ["paper_time_best_s", "paper_length_best_m", "paper_cpu_s", "paper_note"]
#: Decimals of each measured quantity: time on the 0.05 s control step, length to the
#: millimetre, eq. 7 cost to 0.01, CPU to 0.1 ms, means of counts and fractions to 0.001.
DECIMALS = {"time": 2, "length": 3, "cost": 2, "cpu": 1, "fraction": 3, "replans": 2}


def _stats(vals):
    v = np.asarray([x for x in vals], float)
    if not len(v):
        return math.nan, math.nan, math.nan
    return float(v.mean()), float(v.std(ddof=1)) if len(v) > 1 else 0.0, float(v.min())


def summary_row(label, rows):
    """One table row from run rows (dicts with success, time, length, cost,
    replans, cpu_time): time, length and cost over the successful runs.

    >>> from motionlab.papers.p003 import figures as f
    >>> r = f.summary_row("X", [{"success": True, "time": 2.0, "length": 1.0, "cost": 3.0, "replans": 1,
    ...                          "cpu_time": 0.01}, {"success": False, "time": float("nan"),
    ...                          "length": float("nan"), "cost": float("nan"), "replans": 0, "cpu_time": 0.03}])
    >>> r[:5], r[11], r[-1]
    (['X', 1, 2, 0.5, 0.5], 3.0, 20.0)
    """
    ok = [r for r in rows if r["success"]]
    d = DECIMALS
    out = [label, len(ok), len(rows), rounded(len(ok) / len(rows), d["fraction"]) if rows else math.nan,
           rounded(float(np.mean([r["replans"] for r in rows])), d["replans"]) if rows else math.nan]
    for q in ("time", "length", "cost"):
        out += [rounded(v, d[q]) for v in _stats(r[q] for r in ok)]
    out.append(rounded(1000 * float(np.mean([r["cpu_time"] for r in rows])), d["cpu"]) if rows else math.nan)
    return out


def known_rows(env_name, quick):
    """Table-3 style rows (one per run) of every table planner on a known map:
    the shared plans, each driven by ``follow_path`` when collision-free."""

    def run():
        out = []
        for m in TABLE_METHODS:
            for p in plans(env_name, m, quick):
                row = {"env": env_name, "method": m, "seed": p.seed, "success": p.collision_free,
                       "cost": p.cost if p.collision_free else math.nan, "replans": 0, "cpu_time": p.cpu_time,
                       "time": math.nan, "length": math.nan, "path": p.path}
                if p.collision_free:
                    f = core.follow_path(p.path)
                    row.update(time=f.time, length=f.length)
                out.append(row)
        return out

    return shared(("p003", "known_rows", env_name, quick), run)


@item("p003", "table", 3, "known_map",
      "Known u_shape room, best of 30 runs: EMCOA 21.46 s / 6.68 m, GA 32.67 s / 10.48 m, A* 24.81 s / 8.13 m.")
def table03_known_map(quick=False):
    rows = known_rows("u_shape", quick)
    p3, cpu = runner.PAPER_TABLE3, runner.PAPER_CPU
    out = [summary_row(NAMES[m], [r for r in rows if r["method"] == m])
           + ([p3[m][0], p3[m][1], cpu[m], "best of 30 runs"] if m in p3 else ["", "", "", "not in the paper"])
           for m in TABLE_METHODS]
    paper = [[NAMES[m], t, L] for m, (t, L) in p3.items()]
    n = len(_seeds(quick))
    notes = (f"Ours over {n} seeds{' (quick mode: reduced from 30)' if quick else ''} (A*: deterministic, one "
             "plan); time, length and cost over the successful runs; cost = eq. 7 of the path on the map "
             "(p003.path_cost, the same function for every planner); CPU per global plan on this machine. "
             "A* is the costmap variant (moves pay the clearance term, r_o = 0.6 m, the paper's costmap "
             "inflation radius); A* (length) is the textbook variant. Cuckoo immigration: the direct form "
             "(see table 5 for eq. 3). Paper: best of 30 runs, CPU per plan on a "
             "1.66 GHz Atom: EMCOA 2.5 s, GA 2.4 s, A* 6 s (paper_cpu_s). Our map is not the paper's room. Cost: "
             "eq. 7 in metres (path length + clearance penalty in m + 1000 per colliding sample).")
    return Table(COLUMNS + PAPER_COLUMNS, out,
                 paper={"columns": ["algorithm", "traversed time [s]", "path length [m]"], "rows": paper},
                 notes=notes)


@item("p003", "table", 4, "unknown_map",
      "Partially unknown u_shape room: EMCOA 23.46 s / 7.31 m; GA fails (> 45 s, no path); A* 30.82 s / 8.39 m.")
def table04_unknown_map(quick=False):
    rows = unknown_rows(quick)
    p4 = runner.PAPER_TABLE4
    note4 = {"emcoa": "scenario E", "ga": "scenario E: failed (over 45 s, no path)",
             "astar": "scenario E (printed 839, read 8.39 m)"}
    out = []
    for letter in scenario.SCENARIOS:
        for m in TABLE_METHODS:
            rs = [r for r in rows if r["env"] == f"u_shape_unknown/{letter}" and r["method"] == m]
            if letter == "E" and m in p4:
                t, L = p4[m]
                paper_cells = ["" if t is None else t, "" if L is None else L, "", note4[m]]
            else:
                paper_cells = ["", "", "", "not in the paper" if letter == "E" else ""]
            out.append([letter] + summary_row(NAMES[m], rs) + paper_cells)
    paper = [["EMCOA", 23.46, 7.31], ["GA", "> 45 (failed)", "N/A"], ["A*", 30.82, 8.39]]
    n = len(_seeds(quick))
    notes = (f"Scenarios A-E (A: no unmapped object present; B: {{2}}; C: {{2, 4}}; D: {{2, 4, 5}}; E: all), "
             f"driven by navigate with LiDAR and replanning, {n} seeds{' (quick mode: reduced from 30)' if quick else ''}"
             "; success = the goal reached without touching the true map; replans = planner calls after the "
             "first (mean over all runs); cost = eq. 7 of the executed trajectory on the scenario's true map "
             "(decimated to one vertex per cell); success needs the body (0.15 m) clear of the world, while eq. 7 "
             "counts samples inside the 0.2 m inflation as collisions (1000 each), so a grazing success can cost "
             "over 1000. The paper's table 4 is its scenario E (printed A* length 839, read 8.39 m).")
    return Table(["scenario"] + COLUMNS + PAPER_COLUMNS, out,
                 paper={"columns": ["algorithm", "traversed time [s]", "path length [m]"], "rows": paper},
                 notes=notes)


# ---------------------------------------------------------- immigration study
IMMIGRATION_ENVS = ("u_shape", "zigzag", "two_walls")


def immigration_rows(quick):
    """Per (map, planner, form): the plans with ``immigration="eq3"`` and
    ``"direct"``; the form of ``p003.SETTINGS`` reuses the figures' plans."""
    default = runner.SETTINGS["cuckoo"]["immigration"]
    out = []
    for env_name in IMMIGRATION_ENVS:
        for m in ("emcoa", "mcoa"):
            for form in ("eq3", "direct"):
                ps = plans(env_name, m, quick) if form == default else plans(env_name, m, quick, immigration=form)
                out.append((env_name, m, form, ps))
    return out


@item("p003", "table", 5, "immigration",
      "(ours) Eq. 3 of the paper scales the immigration step by min(|x - v_h|, |x - v_l|); measured against "
      "the form without that factor.")
def table05_immigration(quick=False):
    out = []
    for env_name, m, form, ps in immigration_rows(quick):
        ok = [p for p in ps if p.collision_free]
        c = sorted(p.cost for p in ok)
        out.append([env_name, NAMES[m], form, len(ok), len(ps), rounded(len(ok) / len(ps), DECIMALS["fraction"]),
                    rounded(float(np.median(c)), DECIMALS["cost"]) if c else math.nan,
                    rounded(min(c), DECIMALS["cost"]) if c else math.nan, "none: our study of eq. 3"])
    default = runner.SETTINGS["cuckoo"]["immigration"]
    notes = (f"Known maps, {len(_seeds(quick))} seeds per row; cost = eq. 7 over the successful plans. eq3: the "
             "paper's eq. 3 with its factor (the distance to the nearer face of the box, in metres); direct: "
             f"without it. The tables and figures use '{default}'.")
    return Table(["map", "algorithm", "immigration", "successes_count", "runs_count", "success_fraction",
                  "cost_median_m", "cost_best_m", "paper"], out, notes=notes)


# --------------------------------------------------------------------- claims
def _row(rows, method, env=None):
    rs = [r for r in rows if r["method"] == method and (env is None or r["env"] == env)]
    return summary_row(NAMES[method], rs)


def route_crossings(seeds=range(1000, 1010)):
    """For scenarios B-E: the share of seeds whose known-map EMCOA plan (and
    the one A* plan) crosses that scenario's true world inflated by the robot
    radius - whether the unmapped objects stand in the way. Seeds 1000+ are
    used by no test and no figure.

    >>> from motionlab.papers.p003 import figures as f
    >>> c = f.route_crossings(seeds=[1000])
    >>> sorted(c), c["E"]["astar"] in (0.0, 1.0)
    (['B', 'C', 'D', 'E'], True)
    """
    p3 = runner
    e = scenario.env("u_shape_unknown")
    em = [p3.plan_global(e, "emcoa", s) for s in seeds]
    a = p3.plan_global(e, "astar")
    rr = p3.SETTINGS["robot_radius"]
    out = {}
    for letter in "BCDE":
        w = scenario.scenario(letter).world.inflate(rr)
        out[letter] = {"emcoa": float(np.mean([w.polyline_collides(p.path) for p in em])),
                       "astar": float(w.polyline_collides(a.path)), "seeds": len(em)}
    return out


@claims("p003")
def claims_p003(quick=False):
    """The comparisons of paper 003's text and tables, ours beside them."""
    k3 = known_rows("u_shape", quick)
    unk = unknown_rows(quick)
    E = [r for r in unk if r["env"] == "u_shape_unknown/E"]
    def v(row, name):  # a column of a summary_row by its name
        return row[COLUMNS.index(name)]

    em, ga, a, al, mc = (_row(k3, m) for m in ("emcoa", "ga", "astar", "astar_length", "mcoa"))
    eE, gE, aE = (_row(E, m) for m in ("emcoa", "ga", "astar"))
    n = len(_seeds(quick))
    out = []
    gap = v(em, "cost_best_m") - v(a, "cost_best_m")
    out.append(Claim("u_shape known map: EMCOA's path is shorter than A*'s (table 3, best of 30)",
                     "6.68 m vs 8.13 m",
                     f"{v(em, 'length_best_m'):.2f} m vs {v(a, 'length_best_m'):.2f} m (costmap A*); textbook A* "
                     f"{v(al, 'length_best_m'):.2f} m",
                     "holds" if v(em, "length_best_m") < v(a, "length_best_m") else "does not hold",
                     "" if v(em, "length_best_m") < v(a, "length_best_m") else
                     "both minimise the same eq. 7 cost; A* is optimal on the grid, so its path is longer "
                     "only where the cost favours clearance."))
    out.append(Claim("u_shape known map: EMCOA's path costs less than A*'s on the same objective (implied)",
                     "EMCOA better", f"eq. 7 cost best {v(em, 'cost_best_m'):.2f} vs {v(a, 'cost_best_m'):.2f} "
                     f"(gap {gap:+.2f})",
                     "holds" if gap < 0 else "does not hold",
                     "" if gap < 0 else
                     f"the costmap A* is optimal on the same per-cell cost, so a 6-via-point path can beat it only "
                     f"through grid discretisation; measured gap {gap:+.2f}."))
    out.append(Claim("u_shape known map: EMCOA's traversal is faster than A*'s (table 3)", "21.46 s vs 24.81 s",
                     f"{v(em, 'time_best_s'):.2f} s vs {v(a, 'time_best_s'):.2f} s",
                     "holds" if v(em, "time_best_s") < v(a, "time_best_s") else "does not hold",
                     "" if v(em, "time_best_s") < v(a, "time_best_s") else
                     "A*'s staircase path is longer and turns more often than EMCOA's, not less."))
    ok_ga = v(ga, "successes_count")
    ga_worse = math.isnan(v(ga, "length_best_m")) or v(ga, "length_best_m") > v(em, "length_best_m")
    out.append(Claim("u_shape known map: the GA's path is the longest (table 3)", "10.48 m (EMCOA 6.68 m)",
                     f"GA {v(ga, 'length_best_m'):.2f} m ({ok_ga}/{n} ok) vs EMCOA {v(em, 'length_best_m'):.2f} m",
                     "holds" if ga_worse else "does not hold",
                     "" if ga_worse else "with 600 individuals the GA finds as short a path as EMCOA here."))
    out.append(Claim("MCOA gets stuck where EMCOA passes (fig. 6, two_walls)", "MCOA stuck",
                     _fig_counts("two_walls", ("emcoa", "mcoa"), quick),
                     *_fail_verdict("two_walls", "emcoa", "mcoa", quick)))
    out.append(Claim("GA (population 50) is trapped in the zig-zag pocket where EMCOA arrives (fig. 7)", "GA trapped",
                     _fig_counts("zigzag", ("emcoa", "ga"), quick, {"ga": GA_FIG7}),
                     *_fail_verdict("zigzag", "emcoa", "ga", quick, GA_FIG7)))
    # unknown map (scenario E = the paper's table 4)
    out.append(Claim("unknown map (E): EMCOA reaches the goal", "23.46 s / 7.31 m",
                     f"{v(eE, 'successes_count')}/{n} ok; best {v(eE, 'time_best_s'):.2f} s / "
                     f"{v(eE, 'length_best_m'):.2f} m, replans {v(eE, 'replans_mean_count'):.1f}",
                     "holds" if v(eE, "success_fraction") >= 0.5 else "partly",
                     "" if v(eE, "success_fraction") >= 0.5 else "EMCOA fails in most seeds on our map."))
    out.append(Claim("unknown map (E): the GA fails (no path in 45 s)", "failed",
                     f"{v(gE, 'successes_count')}/{n} ok",
                     "holds" if v(gE, "success_fraction") <= 0.2 else
                     ("partly" if v(gE, "success_fraction") < 0.8 else "does not hold"),
                     "" if v(gE, "success_fraction") <= 0.2 else
                     f"the GA (600 x 15) reaches the goal in {v(gE, 'successes_count')} of {n} seeds on our map."))
    shorter = v(eE, "length_best_m") < v(aE, "length_best_m")
    out.append(Claim("unknown map (E): EMCOA shorter than A* (table 4)", "7.31 m vs 8.39 m",
                     f"{v(eE, 'length_best_m'):.2f} m vs {v(aE, 'length_best_m'):.2f} m",
                     "holds" if shorter else "does not hold",
                     "" if shorter else "the costmap A* replans optimally on the same cost; its route is shorter."))
    k_e, k_k = v(eE, "length_best_m"), v(em, "length_best_m")
    out.append(Claim("unknown map costs EMCOA a longer path than the known map (table 4 vs 3)", "7.31 m > 6.68 m",
                     f"{k_e:.2f} m > {k_k:.2f} m", "holds" if k_e > k_k else "does not hold",
                     "" if k_e > k_k else "the unmapped objects do not lengthen the best EMCOA route on our map."))
    # the scenarios differ and the objects are in the way
    lens = {x: _row([r for r in unk if r["env"] == f"u_shape_unknown/{x}"], "emcoa") for x in "ABCDE"}
    reps = ", ".join(f"{x} {v(lens[x], 'replans_mean_count'):.1f}" for x in "ABCDE")
    more = all(v(lens[x], "replans_mean_count") >= v(lens["A"], "replans_mean_count") for x in "BCDE") and \
        v(lens["E"], "replans_mean_count") > 0.5
    out.append(Claim("the robot replans when the LiDAR sees unmapped objects (fig. 9, A-E)", "replans in B-E",
                     f"EMCOA mean replans {reps}", "holds" if more else "partly",
                     "" if more else "some scenarios rarely trigger a replan on our map."))
    cr = shared(("p003", "crossings", quick), lambda: route_crossings(range(1000, 1003 if quick else 1030)))
    many = sum(cr[x]["emcoa"] > 0.5 and cr[x]["astar"] > 0.5 for x in "BCDE")
    out.append(Claim("(ours) the known-map routes cross the unmapped objects, seeds 1000+ unused elsewhere",
                     "objects 2, 4, 5, 6 in the way",
                     "; ".join(f"{x}: EMCOA {round(cr[x]['emcoa'] * cr[x]['seeds'])}/{cr[x]['seeds']} seeds, "
                               f"A* {'yes' if cr[x]['astar'] else 'no'}"
                               for x in "BCDE"),
                     "holds" if many >= 3 else "partly",
                     "" if many >= 3 else f"only {many} of B-E block both routes in most seeds."))
    out.append(Claim("CPU time per global plan: EMCOA 2.5 s, GA 2.4 s, A* 6 s (A* slowest)", "A* slowest",
                     f"EMCOA {v(em, 'cpu_mean_ms'):.0f} ms, GA {v(ga, 'cpu_mean_ms'):.0f} ms, A* "
                     f"{v(a, 'cpu_mean_ms'):.0f} ms",
                     "holds" if v(a, "cpu_mean_ms") > max(v(em, "cpu_mean_ms"), v(ga, "cpu_mean_ms"))
                     else "does not hold",
                     "" if v(a, "cpu_mean_ms") > max(v(em, "cpu_mean_ms"), v(ga, "cpu_mean_ms")) else
                     "our A* is native code on a 0.05 m grid of ~16 000 cells; it plans in milliseconds."))
    return out, ("Every 'ours' is read from this run's sweeps (the tables' plans and navigate runs); best = the "
                 "smallest over the successful seeds, as the paper's tables report.")


def _fig_counts(env_name, methods, quick, overrides=None):
    parts = []
    for m in methods:
        ps = plans(env_name, m, quick, **(overrides or {}).get(m, {}))
        parts.append(f"{NAMES[m]} {sum(p.collision_free for p in ps)}/{len(ps)} collision-free")
    return ", ".join(parts)


def _fail_verdict(env_name, good, bad, quick, bad_overrides=None):
    g = plans(env_name, good, quick)
    b = plans(env_name, bad, quick, **(bad_overrides or {}))
    kg, kb = sum(p.collision_free for p in g), sum(p.collision_free for p in b)
    sg, sb = kg / len(g), kb / len(b)
    if sb <= 0.2 and sg >= 0.8:
        return "holds", ""
    if sb < sg:
        return "partly", (f"{NAMES[bad]} fails more often ({len(b) - kb} of {len(b)} seeds) than {NAMES[good]} "
                          f"({len(g) - kg} of {len(g)}), but not always.")
    return "does not hold", (f"{NAMES[bad]} succeeds in {kb} of {len(b)} seeds, {NAMES[good]} in "
                             f"{kg} of {len(g)}.")
