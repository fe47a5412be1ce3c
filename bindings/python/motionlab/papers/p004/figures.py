"""Paper 004 (complementarity-based kinodynamic planning): figures 2, 3, 5-10,
the level-expansion results of section V (table 1), the RRT success rates at
equal node budget and at equal simulated time (table 2) and the claims table.

Every function takes ``quick`` (smaller images, grids and seed counts, for
the tests) and returns a figure (plus notes) or a :class:`Table`.

>>> import motionlab.figures as mf
>>> [i.name for i in mf.items("p004")][:2]
['p004_fig02_point_robot_path', 'p004_fig03_point_robot_velocity']
"""
from __future__ import annotations

import functools

import numpy as np

from ... import _core as core
from . import scenario, tasks
from ...figures import Claim, Table, claims, item, shared
from ...figures.style import mark_goal, mark_start, rounded

P004 = scenario


def _size(quick):
    return (512, 384) if quick else (1024, 768)


# ------------------------------------------------------------------ runs
@functools.lru_cache(maxsize=None)
def _example1_run():
    """The single PD input of example 1, run through the complementarity stepping."""
    ex = P004.example(1)
    r = core.level_expansion(ex["robot"], ex["start"], ex["goal"], max_levels=1,
                             **P004.planner_options(ex, dt=ex["duration"]))
    return ex, r


@functools.lru_cache(maxsize=None)
def _example2_run():
    ex = P004.example(2)
    r = core.level_expansion(ex["robot"], ex["start"], ex["goal"], **P004.planner_options(ex))
    return ex, r


@functools.lru_cache(maxsize=None)
def cspace_grid(n: int = 181, scene: str = "passages"):
    """Clearance of the example-2 arm on an n x n grid over [-pi, pi]^2:
    (q1s, q2s, C) with C[i, j] the clearance at (q1s[j], q2s[i]).

    >>> q1, q2, C = cspace_grid(5)
    >>> C.shape, bool(C[2, 2] > 0)     # q = (0, 0): the stretched arm misses the circles
    ((5, 5), True)
    """
    ex = P004.example(2, scene)
    robot = ex["robot"]
    qs = np.linspace(-np.pi, np.pi, n)
    C = np.empty((n, n))
    for i, q2 in enumerate(qs):
        for j, q1 in enumerate(qs):
            C[i, j] = robot.clearance((q1, q2))
    return qs, qs, C


def _snapshot_rows(r, k):
    """k path rows spread evenly in time, first and last included."""
    return np.unique(np.linspace(0, len(r.path) - 1, k).round().astype(int))


def _draw_cspace(ax, ex, r, n, mark_rows=None, mark_colors=None):
    q1s, q2s, C = cspace_grid(n)
    ax.heatmap(q1s, q2s, (C > 0).astype(float), colormap="gray", vmin=-0.5, vmax=1.0)
    ax.line(r.path[:, :2], color="C3", width=2.5, label=f"path ({len(r.path) - 1} steps)")
    nodes = r.nodes[r.path_nodes]
    ax.markers(nodes[:, :2], color="k", size=9, shape="s", label="tree nodes on the path")
    mark_start(ax, ex["start"][:2], label="S (start)")
    mark_goal(ax, ex["goal"][:2], label="G (goal)")
    if mark_rows is not None:  # each snapshot in its arm's colour of the workspace panel, on top of S and G
        for k, i in enumerate(mark_rows):
            ax.markers(r.path[i:i + 1, :2], color="k", size=10, shape="o")
            ax.markers(r.path[i:i + 1, :2], color=mark_colors[k % len(mark_colors)], size=6, shape="o")


def _draw_arm(ax, ex, q, color, width=3.0, label=None):
    robot = ex["robot"]
    P = np.vstack([[0.0, 0.0], robot.elbow(q), robot.tip(q)])
    ax.line(P, color=color, width=width, label=label)
    ax.markers(P[:2], color="k", size=6, shape="o")


def _draw_circles(ax, ex):
    for i, (x, y, R) in enumerate(ex["circles"]):
        ax.circle((x, y), R, fill=(0.45, 0.45, 0.45, 1.0), edge="k", label="obstacles" if i == 0 else None)


# --------------------------------------------------------------------- fig 2
@item("p004", "fig", 2, "point_robot_path",
      "Path of the point robot through the narrow passage between sawtooth obstacles, driven by a "
      "single force toward the goal; the robot slides along the teeth.")
def fig02_point_robot_path(quick=False):
    from ... import render

    ex, r = _example1_run()
    w, h = _size(quick)
    fig = render.Figure(width=w, height=h)
    x0, x1, y0, y1 = ex["domain"]
    ax = fig.axes(rect=(0.08, 0.12, 0.88, 0.78), xlim=(x0 - 0.1, x1 + 0.1), ylim=(y0 - 0.1, y1 + 0.1),
                  title="Example 1: one PD pull to the goal, complementarity time stepping",
                  xlabel="x [m]", ylabel="y [m]", equal_aspect=True, grid=True)
    for k, p in enumerate(ex["walls"] + ex["teeth"]):
        ax.polygon(p, fill=(0.55, 0.55, 0.55, 1.0), edge="k", label="obstacles" if k == 0 else None)
    ax.line(np.vstack([ex["start"][:2], ex["goal"][:2]]), color=(0.3, 0.3, 0.3), width=1.0, style="dashed",
            label="straight line start-goal")
    ax.line(r.path[:, :2], color="C3", width=2.5, label=f"path ({r.path_t[-1]:.1f} s)")
    mark_start(ax, ex["start"][:2])
    mark_goal(ax, ex["goal"][:2])
    ax.legend(loc="best")
    psi = min(ex["robot"].clearance(q) for q in r.path[:, :2])
    notes = (f"The sawtooth is our design (the paper prints no coordinates). Start {ex['start'][:2].tolist()}, "
             f"goal {ex['goal'][:2].tolist()}, m = 1, Kp = Kd = I, h = eps = 0.01 as in the paper. The goal region "
             f"(|q - q_g| <= {ex['goal_tol']}, |v| <= {ex['goal_vel_tol']}) is entered after {r.path_t[-1]:.2f} s; "
             f"the smallest clearance along the path is {psi:.4f} (the safety distance is {ex['eps']}). "
             "The same pull with plain Euler steps runs into the first tooth.")
    return fig, notes


# --------------------------------------------------------------------- fig 3
@item("p004", "fig", 3, "point_robot_velocity",
      "Velocity of the point robot: vx drops to 0 at the walls and vy changes sign as momentum "
      "carries it down the teeth; both decay to 0 near the goal because of the damping term.")
def fig03_point_robot_velocity(quick=False):
    from matplotlib.figure import Figure

    ex, r = _example1_run()
    w, h = _size(quick)
    fig = Figure(figsize=(w / 100, h / 100), dpi=100)
    ax = fig.add_subplot()
    ax.plot(r.path_t, r.path[:, 2], color="tab:blue", lw=2, label="vx")
    ax.plot(r.path_t, r.path[:, 3], color="tab:red", lw=2, label="vy")
    ax.axhline(0, color="0.5", lw=0.8)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("velocity [m/s]")
    ax.set_title("Example 1: velocity of the point robot")
    ax.grid(alpha=0.3)
    ax.legend(loc="best")
    fig.tight_layout()
    return fig, "Velocities of the path of figure 2 (every time step h = 0.01 s)."


# --------------------------------------------------------------------- fig 5
@item("p004", "fig", 5, "arm_cspace_path",
      "C-space of the 2R arm: free space in white, the configurations of the collision-free trajectory "
      "as black squares, start S and goal G.")
def fig05_arm_cspace_path(quick=False):
    from ... import render

    ex, r = _example2_run()
    w, h = _size(quick)
    fig = render.Figure(width=w, height=round(0.82 * h))  # the square C-space and its legend fill the canvas
    # a square plot area, so equal aspect fills it with exactly [-pi, pi]^2
    side = 0.78 * h / w
    ax = fig.axes(rect=(0.5 - side / 2 + 0.03, 0.12, side, 0.78), xlim="angle", ylim="angle",
                  title="Example 2: C-space and the level-expansion path",
                  xlabel="q1 [rad]", ylabel="q2 [rad]", equal_aspect=True, grid=True)
    _draw_cspace(ax, ex, r, 91 if quick else 301)
    ax.legend(loc="outside")  # beside the square C-space, where the canvas has room
    wS, wG = free_width(ex["start"][:2]), free_width(ex["goal"][:2])
    notes = (f"Obstacle circles (x, y, R) = {ex['circles'].tolist()} are our choice, placed so that the free "
             f"C-space has two narrow passages joined by the large free region on the left: the start sits at the "
             f"closed end of one (free width {wS:.3f} rad), the goal at the closed end of the other ({wG:.3f} rad). "
             "The circle nearest the base is within link 1's reach; its C-obstacle is the vertical wall. "
             f"Level expansion with the paper's input set (the goal pull and one maximum torque per joint, signs "
             f"{ex['input_signs'].astype(int).tolist()}) and the paper's stuck rule found the path in {r.levels} "
             f"levels with {r.n_nodes} tree nodes (paper: {P004.PAPER_LEVELS} levels, {P004.PAPER_NODES} nodes); "
             "the squares are the tree nodes on the path.")
    return fig, notes


def _time_series(quick, title, ylabel, series):
    from matplotlib.figure import Figure

    w, h = _size(quick)
    fig = Figure(figsize=(w / 100, h / 100), dpi=100)
    axs = fig.subplots(len(series), 1, sharex=True, squeeze=False)[:, 0]
    for ax, (label, t, y, col, yl) in zip(axs, series):
        ax.plot(t, y, color=col, lw=1.6)
        ax.set_title(label, fontsize=10)
        ax.set_ylabel(yl)
        ax.grid(alpha=0.3)
    axs[-1].set_xlabel("time [s]")
    fig.suptitle(title)
    fig.tight_layout()
    return fig


# --------------------------------------------------------------------- fig 6
@item("p004", "fig", 6, "arm_joint_rates",
      "Joint angle rates of the 2R arm along the solution from start to goal.")
def fig06_arm_joint_rates(quick=False):
    ex, r = _example2_run()
    fig = _time_series(quick, "Example 2: joint rates", "rad/s", [
        ("joint 1 rate q1'", r.path_t, r.path[:, 2], "tab:blue", "rad/s"),
        ("joint 2 rate q2'", r.path_t, r.path[:, 3], "tab:red", "rad/s"),
    ])
    rows = r.path_node_rows
    notes = (f"Rates every h = 0.01 s; the tree nodes (input switches) are at t = "
             f"{', '.join(f'{r.path_t[i]:.2f}' for i in rows)} s.")
    return fig, notes


def _joint_inputs(quick, joint):
    ex, r = _example2_run()
    t = r.path_t[:-1]
    h = ex["h"]
    j = joint - 1
    fig = _time_series(quick, f"Example 2: joint {joint}", "", [
        (f"(a) applied torque P_app / h at joint {joint} during the search", t, r.inputs.applied[:, j] / h,
         "tab:blue", "N m"),
        (f"(b) contact impulses mapped to joint {joint}, (W p)_{joint}", t, r.inputs.contact[:, j], "tab:red",
         "N m s"),
        (f"(c) final collision-free input impulse (P_app + W p)_{joint}", t, r.inputs.final[:, j], "tab:green",
         "N m s"),
    ])
    active = int((np.abs(r.inputs.contact[:, j]) > 0).sum())
    notes = (f"Per time step of the solution path ({len(t)} steps): {active} steps have a non-zero contact "
             f"impulse at joint {joint}; the largest is {np.abs(r.inputs.contact[:, j]).max():.4g} N m s. "
             "Subplot (c) is (a) times h plus (b).")
    return fig, notes


# --------------------------------------------------------------------- figs 7, 8
@item("p004", "fig", 7, "joint1_inputs",
      "(a) applied torque at joint 1 used for the simulation, (b) contact impulses transformed to joint 1, "
      "(c) the final collision-free input impulse for joint 1.")
def fig07_joint1_inputs(quick=False):
    return _joint_inputs(quick, 1)


@item("p004", "fig", 8, "joint2_inputs",
      "(a) applied torque at joint 2 used for the simulation, (b) contact impulses transformed to joint 2, "
      "(c) the final collision-free input impulse for joint 2.")
def fig08_joint2_inputs(quick=False):
    return _joint_inputs(quick, 2)


def _snapshots(quick, part):
    from ... import render

    ex, r = _example2_run()
    rows = _snapshot_rows(r, 8)
    half = len(rows) // 2
    sel = rows[:half] if part == 0 else rows[half:]
    w, h = _size(quick)
    fig = render.Figure(width=w, height=h)
    which = "first" if part == 0 else "last"
    # square plot areas: with equal aspect each shows exactly its limits (+-pi for the angles)
    side = min(0.42 * w, 0.76 * h)
    sw, sh = side / w, side / h
    ws = fig.axes(rect=(0.06, 0.12, sw, sh), xlim=(-2.1, 2.1), ylim=(-2.1, 2.1),
                  title=f"workspace: {which} {len(sel)} snapshots", xlabel="x [m]", ylabel="y [m]",
                  equal_aspect=True, grid=True)
    _draw_circles(ws, ex)
    cols = ["C0", "C2", "C4", "C1", "C5", "C6", "C7", "C8"]
    for k, i in enumerate(sel):
        _draw_arm(ws, ex, r.path[i, :2], cols[k % len(cols)], label=f"t = {r.path_t[i]:.2f} s")
    ws.legend(loc="best")
    cs = fig.axes(rect=(0.56, 0.12, sw, sh), xlim="angle", ylim="angle",
                  title="the same configurations in C-space", xlabel="q1 [rad]", ylabel="q2 [rad]",
                  equal_aspect=True, grid=True)
    _draw_cspace(cs, ex, r, 61 if quick else 181, mark_rows=sel, mark_colors=cols)
    notes = (f"Snapshots at t = {', '.join(f'{r.path_t[i]:.2f}' for i in sel)} s of the level-expansion path "
             "(eight snapshots spread evenly in time, split over figures 9 and 10).")
    return fig, notes


# --------------------------------------------------------------------- figs 9, 10
@item("p004", "fig", 9, "arm_snapshots_first",
      "The first four configurations of the 2R arm's path from start to goal, in the workspace.")
def fig09_arm_snapshots_first(quick=False):
    return _snapshots(quick, 0)


@item("p004", "fig", 10, "arm_snapshots_last",
      "The remaining configurations of the 2R arm's path, in the workspace and the C-space.")
def fig10_arm_snapshots_last(quick=False):
    return _snapshots(quick, 1)


# ------------------------------------------------------------------ tables
def free_width(q, scene="passages", step=1e-3, directions=180, reach=3.0):
    """Free width of the example-2 C-space at configuration ``q``: the
    shortest free chord through ``q`` over ``directions`` directions (rad),
    sampled every ``step`` rad (a free chord ends at the first sample with
    clearance below 0).

    >>> bool(free_width((0.227, 1.947)) < 0.3)     # the start's narrow passage
    True
    """
    robot = P004.example(2, scene)["robot"]
    q = np.asarray(q, float)
    ts = np.arange(step, reach, step)
    best = np.inf
    for th in np.linspace(0.0, np.pi, directions, endpoint=False):
        d = np.array([np.cos(th), np.sin(th)])
        length = 0.0
        for sgn in (1.0, -1.0):
            hit = next((t for t in ts if robot.clearance(q + sgn * t * d) < 0.0), reach)
            length += hit
        best = min(best, length)
    return best


SIGN_PAIRS = ((1, -1), (1, 1), (-1, -1), (-1, 1))


def level_expansion_variants(scene="passages"):
    """Level expansion on example 2 (``scene``) for every sign pair of the
    paper's 3-input set and for the 5-input set under both stuck rules:
    {label: RRTResult}.

    >>> r = level_expansion_variants()
    >>> r["one_sign (-1, -1), reject"].status.name
    'reached'
    """
    ex = P004.example(2, scene)
    out = {}
    for sg in SIGN_PAIRS:
        out[f"one_sign {sg}, reject"] = core.level_expansion(
            ex["robot"], ex["start"], ex["goal"], **P004.planner_options(ex, input_signs=sg))
    for rule in ("reject", "truncate"):
        out[f"both_signs, {rule}"] = core.level_expansion(
            ex["robot"], ex["start"], ex["goal"], **P004.planner_options(ex, input_set="both_signs",
                                                                            stuck_rule=rule))
    return out


@item("p004", "table", 1, "text_results",
      "Example 2 was solved by level expansion in three iterations with 27 tree nodes, with an input set of "
      "one input along each independently actuated coordinate and one directly towards the goal; an input that "
      "leaves the robot stuck is rejected after two time steps.")
def table01_text_results(quick=False):
    ex = P004.example(2)
    runs = shared(("p004", "level_expansion"), lambda: {s: level_expansion_variants(s) for s in ("passages", "open")})
    default = f"one_sign {tuple(int(v) for v in ex['input_signs'])}, reject"
    rows = []
    for scene in ("passages", "open"):
        for label, r in runs[scene].items():
            tag = " (our default)" if (scene == "passages" and label == default) else ""
            # the paper's one run used its 3-input set and the reject rule: its numbers beside those rows
            papers = label.startswith("one_sign") and label.endswith("reject")
            rows.append([scene, label + tag, r.status.name, r.levels, r.n_nodes, r.rejected,
                         P004.PAPER_LEVELS if papers else "", P004.PAPER_NODES if papers else ""])
    paper = {"columns": ["quantity", "paper"],
             "rows": [["levels", P004.PAPER_LEVELS], ["tree nodes", P004.PAPER_NODES],
                      ["inputs per node", "3 (goal pull + one per joint)"]]}
    wS, wG = free_width(ex["start"][:2]), free_width(ex["goal"][:2])
    notes = ("Level expansion on example 2 for each input set and stuck rule: 'one_sign (s1, s2)' is the paper's set "
             "(the goal pull plus the maximum torque s_i u_max on joint i), 'both_signs' the 5-input set (+- u_max "
             "per joint); 'reject' is the paper's stuck rule (a stuck, blocked or infeasible segment is thrown away), "
             "'truncate' keeps the stuck segment up to where it stopped. Nodes include the root; the search stops "
             "at the first node in the goal region "
             f"(|q - q_g| <= {ex['goal_tol']}, |v| <= {ex['goal_vel_tol']}). Scene 'passages' is our default: free "
             f"width {wS:.3f} rad at the start and {wG:.3f} rad at the goal; 'open' is the earlier scene without "
             "the passages. Our default signs are (-1, -1): the start's passage opens toward -q1, and the goal lies "
             "toward -q2.")
    notes += (" paper_levels_count, paper_tree_nodes_count: the paper's one run (its own scene, its input set and "
              "stuck rule), beside each of our runs with that input set and rule.")
    return Table(["scene", "input set, stuck rule", "status", "levels_count", "tree_nodes_count",
                  "rejected_inputs_count", "paper_levels_count", "paper_tree_nodes_count"], rows, paper, notes)


DTS = (0.1, 0.5, 2.0)
PLANNERS = (("euler", "basic RRT"), ("complementarity", "complementarity RRT"))
REFERENCE_DT = 2.0  # the equal-time budgets are scaled from this duration


def _sweep_sizes(quick):
    """(seeds, node budget at the reference duration)."""
    return (4, 20) if quick else (100, 100)


def _budgets(base):
    """{(dt, kind): node budget}: equal nodes = base; equal time = base * 2 s / dt."""
    out = {}
    for dt in DTS:
        out[(dt, "equal nodes")] = base
        out[(dt, "equal time")] = int(round(base * REFERENCE_DT / dt))
    return out


def rrt_sweep(quick=False):
    """Successes of the basic and the complementarity RRT on both examples,
    for every input duration of ``DTS`` at an equal node budget and at an
    equal simulated time (node budget scaled by 2 s / dt), through
    ``motionlab.experiments``: a DataFrame with one row per run.

    >>> df = rrt_sweep(quick=True)
    >>> sorted(df["variant"].unique())
    ['complementarity', 'euler']
    """
    from ... import experiments as ex

    seeds, base = _sweep_sizes(quick)
    budgets = sorted(set(_budgets(base).items()), key=lambda kv: (kv[0][0], kv[1]))
    points = []
    for n in (1, 2):
        for prop, _ in PLANNERS:
            for (dt, _kind), b in budgets:
                p = {"example": n, "variant": prop, "dt": dt, "budget": b}
                if p not in points:  # at dt = 2 s the two budgets coincide: run it once
                    points.append(p)
    return ex.run(tasks.rrt, ex.Grid(points), seeds=seeds, n_workers=ex.default_workers(), progress=False,
                  raise_errors=True)


def _rates(quick):
    """{(example, planner, dt, kind): (successes, seeds, budget)} from the shared sweep."""
    df = shared(("p004", "rrt", quick), lambda: rrt_sweep(quick))
    seeds, base = _sweep_sizes(quick)
    out = {}
    for (dt, kind), b in _budgets(base).items():
        for n in (1, 2):
            for prop, _ in PLANNERS:
                sel = df[(df.example == n) & (df.variant == prop) & (df.dt == dt) & (df.budget == b)]
                out[(n, prop, dt, kind)] = (int(sel.success.sum()), len(sel), b)
    return out


@item("p004", "table", 2, "rrt_success",
      "The basic RRT found no solution with dt = 0.1 s, for example 2 and for example 1 (there with a random "
      "input, the goal force and the coordinate inputs); with complementarity the result depends less on dt.")
def table02_rrt_success(quick=False):
    rates = _rates(quick)
    seeds, base = _sweep_sizes(quick)
    rows = []
    for n in (1, 2):
        for kind in ("equal nodes", "equal time"):
            for prop, name in PLANNERS:
                for dt in DTS:
                    k, m, b = rates[(n, prop, dt, kind)]
                    # the paper: the basic RRT found no solution at dt = 0.1 s (number of runs not given)
                    paper_k = 0 if (prop == "euler" and dt == 0.1) else ""
                    rows.append([f"example {n}", P004.example(n)["variant"], name, dt, kind, b, rounded(b * dt, 6),
                                 m, k, rounded(k / m, 3), paper_k])
    paper = {"columns": ["claim", "paper"],
             "rows": [["basic RRT, dt = 0.1 s, example 1", "no solution"],
                      ["basic RRT, dt = 0.1 s, example 2", "no solution"]]}
    notes = (f"Success over {seeds} seeds per row"
             + (" (quick mode: few seeds and small budgets; the full run uses 100 seeds)" if quick else "")
             + f". 'equal nodes': every dt gets {base} tree nodes; 'equal time': the node budget is {base} x "
               f"{REFERENCE_DT:g} s / dt, so every tree can hold the same simulated time ({base * REFERENCE_DT:g} s "
               "of input). At dt = 2 s the two budgets are one run. At most 20 samples per node. Input set: the "
               "goal pull, one maximum input per coordinate (the scenario's signs) and one random input.")
    notes += (" paper_successes_count: the paper's basic RRT found no solution at dt = 0.1 s (0 successes; it "
              "does not say of how many runs); it prints no other success numbers.")
    return Table(["example", "scene", "planner", "dt_s", "budget kind", "max_nodes_count", "max_simulated_time_s",
                  "seeds_count", "successes_count", "success_fraction", "paper_successes_count"], rows, paper, notes)


def _verdict(ok, partly=False):
    return "holds" if ok else ("partly" if partly else "does not hold")


@claims("p004")
def claims_p004(quick=False):
    """The paper's claims beside ours, from the same runs as the figures and tables."""
    ex1, r1 = _example1_run()
    ex2, r2 = _example2_run()
    rates = _rates(quick)
    seeds, base = _sweep_sizes(quick)
    out = []
    psi = min(ex1["robot"].clearance(q) for q in r1.path[:, :2])
    out.append(Claim("example 1: one force toward the goal reaches it through the sawtooth passage",
                     "reached", f"{r1.status.name} after {r1.path_t[-1]:.2f} s, smallest clearance {psi:.4f} m",
                     _verdict(r1.status.name == "reached"),
                     "" if r1.status.name == "reached" else "the PD pull did not reach the goal region"))
    out.append(Claim("example 2: level expansion solves it in three levels", str(P004.PAPER_LEVELS),
                     f"{r2.levels} ({r2.status.name})", _verdict(r2.status.name == "reached" and r2.levels == 3),
                     "" if (r2.status.name == "reached" and r2.levels == 3)
                     else f"our scene needs {r2.levels} levels with the paper's input set"))
    ok_nodes = r2.status.name == "reached" and r2.n_nodes <= P004.PAPER_NODES
    out.append(Claim("example 2: level expansion uses 27 tree nodes", str(P004.PAPER_NODES), f"{r2.n_nodes}",
                     "partly" if ok_nodes else "does not hold",
                     (f"our tree is smaller ({r2.n_nodes} nodes, root included): the search stops at the first goal "
                      "node, and our circles are our own placement, so the count depends on the scene and the signs"
                      if ok_nodes else f"{r2.n_nodes} nodes with the paper's input set on our scene")))
    for n in (1, 2):
        for kind in ("equal nodes", "equal time"):
            kb, m, b = rates[(n, "euler", 0.1, kind)]
            kc, _, _ = rates[(n, "complementarity", 0.1, kind)]
            holds = kb == 0
            better = kc > kb
            reason = ""
            if not holds:
                reason = (f"the basic RRT solved {kb} of {m} runs with {b} nodes of 0.1 s"
                          + (f"; the complementarity RRT solved {kc}" if better else
                             f", the complementarity RRT {kc}: at this budget dt = 0.1 s is not a failure"))
            elif not better:
                reason = (f"the complementarity RRT fails too ({kc} of {m}): with {b} nodes of 0.1 s neither "
                          "planner gets far, so the failure is the budget's, not the basic RRT's")
            out.append(Claim(f"example {n}: the basic RRT finds no solution with dt = 0.1 s ({kind}, {b} nodes)",
                             "no solution", f"basic {kb}/{m}, complementarity {kc}/{m}",
                             "holds" if (holds and better) else ("partly" if holds else "does not hold"), reason))
    for n in (1, 2):
        fr = {prop: [rates[(n, prop, dt, "equal time")][0] / rates[(n, prop, dt, "equal time")][1] for dt in DTS]
              for prop, _ in PLANNERS}
        fb, fc = fr["euler"], fr["complementarity"]
        never_worse = all(c >= b for b, c in zip(fb, fc))
        worst_better = min(fc) > min(fb)
        txt = ("success at equal time, dt = " + ", ".join(f"{dt:g}" for dt in DTS) + " s: basic "
               + ", ".join(f"{v:.2f}" for v in fb) + "; complementarity " + ", ".join(f"{v:.2f}" for v in fc))
        if never_worse and worst_better:
            verdict, reason = "holds", ""
        elif never_worse:
            verdict = "partly"
            reason = (f"the complementarity RRT is never worse, but both have the same worst case "
                      f"({min(fc):.2f} at dt = {DTS[int(np.argmin(fc))]:g} s)")
        else:
            worse = [f"{dt:g}" for dt, b, c in zip(DTS, fb, fc) if c < b]
            verdict = "does not hold"
            reason = f"the complementarity RRT succeeds less often than the basic RRT at dt = {', '.join(worse)} s"
        out.append(Claim(f"example {n}: with complementarity the result depends less on dt",
                         "less sensitive to dt (stated, no numbers)", txt, verdict, reason))
    notes = (f"RRT rows: {seeds} seeds per setting, node budget {base} at dt = 2 s ('equal nodes' keeps it for every "
             f"dt, 'equal time' scales it by 2 s / dt); the numbers are those of table 2.")
    return out, notes
