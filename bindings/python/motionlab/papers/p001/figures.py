"""Paper 001 (two-link planar arm): figures 3-7 and tables 1-3, two figures of
ours (8: IK error against the node spacing; 9: the start of the path beside the
paper's table 2 in both readings) and the claims table.

Every function takes ``quick`` (smaller grids and images, for the tests) and
returns a figure (plus notes for the report) or a :class:`Table`.

>>> from motionlab.papers.p001 import figures as p001
>>> t = p001.table03_scenario()
>>> t.rows[0]
['obstacle 1', 30.0, 10.0, 30, 10]
"""
from __future__ import annotations

import numpy as np

from ... import _core as core
from . import scenario
from ...figures import Claim, Table, claims, item, shared
from ...figures.style import MPL_GOAL, MPL_START, mark_goal, mark_start, rounded

# Display cap for the potential: the repulsive part is unbounded at a point
# obstacle, so pictures clip it (the values themselves are not changed).
U_CAP = 4000.0


def _size(quick):
    return (512, 384) if quick else (1024, 768)


def field_setup():
    """The field scenario of figures 5-7 and its gradient path:
    (scenario dict, ``PotentialField``, start, ``plan_gradient`` result).

    >>> from motionlab.papers.p001 import figures
    >>> sc, f, start, path = figures.field_setup()
    >>> path.status.name, start.tolist()
    ('reached', [0.0, 0.0])
    """
    sc = scenario.load()["field"]
    f = scenario.field()
    start = np.asarray(sc["start"], float)
    path = core.plan_gradient(f, start, step=sc["step"], goal_tol=sc["goal_tol"])
    return sc, f, start, path


def grid_axis(lo, hi, n, through=()):
    """About n increasing nodes from lo to hi that include every value of
    ``through`` (the obstacles' coordinates): a point obstacle's peak is then
    sampled on its top, not beside it at a height that depends on where the
    grid happens to fall. Even nodes closer than a third of the spacing to a
    required value are dropped.

    >>> grid_axis(0.0, 10.0, 6, through=[3.0]).tolist()
    [0.0, 2.0, 3.0, 4.0, 6.0, 8.0, 10.0]
    >>> grid_axis(0.0, 10.0, 6, through=[4.5]).tolist()
    [0.0, 2.0, 4.5, 6.0, 8.0, 10.0]
    """
    xs = np.linspace(lo, hi, n)
    t = np.asarray([v for v in through if lo <= v <= hi], float)
    if t.size:
        h = (hi - lo) / (n - 1)
        far = np.abs(xs[:, None] - t[None, :]).min(axis=1) >= h / 3
        far[[0, -1]] = True
        xs = np.unique(np.r_[xs[far], t])
    return xs


def field_grid(f, sc, n):
    """The potential and the force on a grid of about n x n nodes through the
    obstacles: (xs, ys, U, Fx, Fy), with U[i, j] at (xs[j], ys[i]).

    >>> from motionlab.papers.p001 import figures
    >>> sc, f, _, _ = figures.field_setup()
    >>> xs, ys, U, Fx, Fy = figures.field_grid(f, sc, 11)
    >>> U.shape == (len(ys), len(xs)), bool(30.0 in xs and 50.0 in ys)
    (True, True)
    """
    x0, x1, y0, y1 = sc["domain"]
    obs = np.asarray(sc["obstacles"], float)
    xs = grid_axis(x0, x1, n, obs[:, 0])
    ys = grid_axis(y0, y1, n, obs[:, 1])
    U, Fx, Fy = f.grid(xs, ys)
    return xs, ys, U, Fx, Fy


def _square_rect(fig, left, bottom, height):
    """An axes rect whose plot area is square on screen, ``height`` of the figure
    high: with equal aspect a square domain then fills it to the axes."""
    return (left, bottom, height * fig.height / fig.width, height)


def _mark_scene(ax, sc, path=None):
    obs = np.asarray(sc["obstacles"], float)
    if path is not None:
        ax.line(path.path, color="C3", width=2.5, label=f"path ({path.status.name}, {len(path.path)} points)")
    ax.markers(obs, color="k", size=11, shape="x", label="obstacles")
    mark_start(ax, sc["start"])
    mark_goal(ax, sc["goal"])


def diagonal_offset(P, start, goal):
    """Signed distance of the points ``P`` from the start-goal line (positive to
    its left, i.e. on the side of (30, 50) for paper 001's scene).

    >>> diagonal_offset(np.array([[0.0, 1.0], [1.0, 0.0]]), (0, 0), (1, 1)).round(4).tolist()
    [0.7071, -0.7071]
    """
    P = np.atleast_2d(np.asarray(P, float))
    a = np.asarray(start, float)
    u = np.asarray(goal, float) - a
    u = u / np.linalg.norm(u)
    w = P - a
    return u[0] * w[:, 1] - u[1] * w[:, 0]


def _dist_to_polyline(X, P):
    """Distance of each point of X to the polyline P (the nearest of its segments)."""
    A, B = P[:-1], P[1:]
    AB = B - A
    L2 = np.maximum(np.einsum("kd,kd->k", AB, AB), 1e-300)
    w = np.clip(np.einsum("ikd,kd->ik", X[:, None, :] - A[None], AB) / L2, 0.0, 1.0)
    C = A[None] + w[..., None] * AB[None]
    return np.linalg.norm(X[:, None, :] - C, axis=2).min(axis=1)


def paper_nodes(reading=None):
    """The paper's table 2 nodes as points: ``"literal"`` (x, y) as printed, or
    ``"swapped"`` (y, x), the reading our scenario uses (``None``: the scenario's)."""
    pn = scenario.load()["paper_path_nodes"]
    reading = reading or pn["reading"]
    if reading not in ("literal", "swapped"):
        raise ValueError(f"reading: expected 'literal' or 'swapped', got {reading!r}")
    x, y = np.asarray(pn["x"], float), np.asarray(pn["y"], float)
    return np.c_[y, x] if reading == "swapped" else np.c_[x, y]


def _path_summary(f, sc):
    """Planner run and the numbers the table 2 / fig 6 notes and the claims quote."""
    start, goal = np.asarray(sc["start"], float), np.asarray(sc["goal"], float)
    path = core.plan_gradient(f, start, step=sc["step"], goal_tol=sc["goal_tol"])
    P = path.path
    off = diagonal_offset(P, start, goal)
    k = int(np.argmax(np.abs(off) > 1.0)) if (np.abs(off) > 1.0).any() else -1
    # which way round (30, 50), the obstacle on the left of the diagonal: the path
    # passes beyond it when it gets farther from the diagonal than the obstacle
    far = float(diagonal_offset(np.asarray(sc["obstacles"], float), start, goal).max())
    side = "round the left of all obstacles" if off.max() > far else "between the obstacles"
    return dict(path=path, offset=off, max_offset=float(np.abs(off).max()), side=side,
                leave_at=P[k] if k >= 0 else None, clearance=float(f.clearance(P).min()),
                fit_swapped=float(_dist_to_polyline(paper_nodes("swapped"), P).max()),
                fit_literal=float(_dist_to_polyline(paper_nodes("literal"), P).max()))


def _gain_scan():
    """Every gain pair of the scenario's ``table2_scan``: does the path reach the
    goal, how far does it leave the diagonal, how close does it come to the
    paper's nodes in each reading, and can the step after (5, 5) go to (6, 4)?"""
    sc = scenario.load()
    fsc, grid = sc["field"], sc["table2_scan"]
    rows = []
    for eta in grid["eta"]:
        for rho0 in grid["rho0"]:
            f = scenario.field(eta=eta, rho0=rho0)
            s = _path_summary(f, fsc)
            F = f.force(np.array([5.0, 5.0]))
            rows.append(dict(eta=float(eta), rho0=float(rho0), reached=s["path"].status.name == "reached",
                             max_offset=s["max_offset"], fit_swapped=s["fit_swapped"],
                             fit_literal=s["fit_literal"],
                             literal_turn=bool(F[0] > 0.0 > F[1])))  # downhill towards (6, 4)
    ok = [r for r in rows if r["reached"]]
    best = min(ok, key=lambda r: r["fit_swapped"]) if ok else None
    return dict(rows=rows, best=best)


def _table2_data():
    sc = scenario.load()["field"]
    return dict(summary=_path_summary(scenario.field(), sc), scan=_gain_scan())


def _t2():
    return shared(("p001", "table2"), _table2_data)


# --------------------------------------------------------------------- fig 3
@item("p001", "fig", 3, "spline_profiles",
      "Joint position, velocity, acceleration and jerk of the two-cubic, three-node trajectory "
      "(blue, red, green, magenta) over time.")
def fig03_spline_profiles(quick=False):
    # matplotlib's object API draws with Agg without touching pyplot's global
    # backend, so a notebook's inline plotting is left as it was.
    from matplotlib.figure import Figure

    s = scenario.load()["spline"]
    ts = core.min_node_spacing(s["p0"], s["v0"], s["p1"], s["p2"], s["v2"], s["v_max"])
    c = core.two_cubic(s["p0"], s["v0"], s["p1"], s["p2"], s["v2"], ts)
    t = np.linspace(0.0, 2.0 * ts, 200 if quick else 800)
    w, h = _size(quick)
    fig = Figure(figsize=(w / 100, h / 100), dpi=100)
    ax = fig.add_subplot()
    names = ["position [rad]", "velocity [rad/s]", "acceleration [rad/s²]", "jerk [rad/s³]"]
    for k, (col, name) in enumerate(zip(["tab:blue", "tab:red", "tab:green", "m"], names)):
        ax.plot(t, np.ravel(c(t, derivative=k)), color=col, lw=2, label=name)
    ax.axhline(s["v_max"], color="tab:red", ls=":", lw=1, label=r"$v_{max}$")
    for tn in (0.0, ts, 2 * ts):
        ax.axvline(tn, color="0.6", lw=0.8)
    ax.set_xlabel("time [s]")
    ax.set_title(f"two cubics through 3 nodes, smallest node spacing ts = {ts:.4f} s for v_max = {s['v_max']}")
    ax.grid(alpha=0.3)
    ax.legend(loc="best")
    fig.tight_layout()
    notes = (f"Inputs are our choice (the paper does not print them): p0={s['p0']}, v0={s['v0']}, "
             f"p1={s['p1']}, p2={s['p2']}, v2={s['v2']}, v_max={s['v_max']}. The node spacing is the "
             f"smallest that keeps |q'| <= v_max over the whole curve: ts = {ts:.6f} s; "
             f"via velocity {c.via_velocity:.6f} rad/s.")
    return fig, notes


# --------------------------------------------------------------------- fig 4
def _ik_targets():
    sc, f, start, path = field_setup()
    P = path.path
    mid = P[len(P) // 2]
    return np.vstack([P[0], mid, P[-1]]), path


@item("p001", "fig", 4, "arm_poses",
      "The arm at its start, intermediate and final positions, elbow-up and elbow-down solutions.")
def fig04_arm_poses(quick=False):
    arm = scenario.arm()
    targets, _ = _ik_targets()
    L1, L2 = arm.lengths
    s = core.ik_halfangle(L1, L2, targets, base=tuple(arm.base), base_angle=arm.base_angle)
    w, h = _size(quick)
    from ... import render

    fig = render.Figure(width=w, height=h)
    ax = fig.axes(rect=(0.08, 0.1, 0.86, 0.8), xlim=(-40, 240), ylim=(-90, 150),
                  title="Two-link arm: start, intermediate and final poses (half-angle IK)",
                  xlabel="x", ylabel="y", equal_aspect=True, grid=True)
    names = ["start", "intermediate", "final"]
    for i in range(len(targets)):
        up = arm.fk(s.elbow_up[i])
        down = arm.fk(s.elbow_down[i])
        ax.line(up, color="C0", width=3.0, label="elbow up" if i == 0 else None)
        ax.line(down, color="C1", width=3.0, style="dashed", label="elbow down" if i == 0 else None)
        ax.markers(up[1:2], color="C0", size=8, shape="o")
        ax.markers(down[1:2], color="C1", size=8, shape="o")
        ax.text(targets[i, 0] + 4, targets[i, 1] + 6, names[i], size=15)
    ax.markers(targets, color="C3", size=12, shape="*", label="targets")
    ax.markers(np.asarray([arm.base]), color="k", size=12, shape="s", label="base")
    th = np.linspace(0, np.pi, 200)
    ax.line(np.c_[arm.base[0] + arm.reach * np.cos(th), arm.base[1] + arm.reach * np.sin(th)],
            color="gray", width=1.0, style="dotted", label="reach")
    ax.legend()
    notes = (f"Arm of our choice (the paper gives no link lengths): L1 = L2 = {L1:g}, base at "
             f"({arm.base[0]:g}, {arm.base[1]:g}). Targets: the path's start, middle point "
             f"({targets[1, 0]:.2f}, {targets[1, 1]:.2f}) and end.")
    return fig, notes


# --------------------------------------------------------------------- fig 5
@item("p001", "fig", 5, "potential_mesh",
      "3-D mesh of the potential with the obstacles, the start, the goal and the end effector's path.")
def fig05_potential_mesh(quick=False):
    from ... import render

    sc, f, start, path = field_setup()
    xs, ys, U, _, _ = field_grid(f, sc, 41 if quick else 121)
    Z = np.minimum(U, U_CAP)
    w, h = _size(quick)
    fig = render.Figure(width=w, height=h)
    x0, x1, y0, y1 = sc["domain"]
    ax = fig.axes3d(rect=(0.0, 0.0, 1.0, 1.0), xlim=(x0, x1), ylim=(y0, y1), zlim=(0, U_CAP),
                    elev=35.0, azim=-125.0, title="Potential U = U_att + U_rep (clipped at %g)" % U_CAP,
                    xlabel="x", ylabel="y", zlabel="U")
    ax.surface(xs, ys, Z, colormap="viridis", vmin=0, vmax=U_CAP, shading=True, wireframe=not quick)
    P = path.path
    Up = np.minimum(f.potential(P), U_CAP)
    ax.line(np.c_[P, Up + 30.0], color="r", width=3.0, label="path")
    obs = np.asarray(sc["obstacles"], float)
    # Each obstacle on top of its peak; the grid passes through the obstacles (grid_axis),
    # so the three identical obstacles show the same (clipped) peak.
    peaks = obstacle_peaks(xs, ys, Z, obs)
    ax.markers(np.c_[obs, peaks], color="k", size=10, shape="x", label="obstacles")
    # leaders at each peak's height to the back wall, where the z ticks are: in an
    # oblique view a farther top sits higher on screen, so the eye needs them to compare
    for k, (o, zp) in enumerate(zip(obs, peaks)):
        ax.line(np.array([[o[0], o[1], zp], [o[0], y1, zp]]), color=(0.35, 0.35, 0.35), width=1.2,
                label=None)  # explained in the notes: a legend entry would squeeze the box
    g = np.asarray(sc["goal"], float)
    mark_start(ax, [start[0], start[1], min(f.potential(start), U_CAP) + 30.0])
    mark_goal(ax, [g[0], g[1], 0.0])
    ax.legend(loc="outside")
    return fig, (f"Gains are our choice: zeta={f.zeta:g}, d={f.d:g}, eta={f.eta:g}, rho0={f.rho0:g}. "
                 f"{len(xs)} x {len(ys)} nodes, through the obstacle points, so each peak is sampled on its "
                 f"top: peaks {', '.join(f'{v:.0f}' for v in peaks)} (U is unbounded at a point obstacle; "
                 f"drawn clipped at {U_CAP:g}). In the oblique view a farther top sits higher on screen; the grey leaders carry "
                 "each peak's height to the back wall, where the z axis can be read.")


def obstacle_peaks(xs, ys, Z, obs):
    """The grid's largest value within one node of each obstacle: the height
    its peak is drawn at.

    >>> obstacle_peaks(np.arange(3.0), np.arange(3.0), np.eye(3), np.array([[1.0, 1.0]])).tolist()
    [1.0]
    """
    out = []
    for x, y in np.asarray(obs, float):
        j, i = int(np.abs(xs - x).argmin()), int(np.abs(ys - y).argmin())
        out.append(float(Z[max(i - 1, 0):i + 2, max(j - 1, 0):j + 2].max()))
    return np.array(out)


# --------------------------------------------------------------------- fig 6
def contour_figure(quick=False, width=None, height=None):
    """Fig. 6 composition, shared by the figure runner and the render benchmark."""
    from ... import render

    sc, f, start, path = field_setup()
    xs, ys, U, _, _ = field_grid(f, sc, 61 if quick else 241)
    w, h = _size(quick)
    fig = render.Figure(width=width or w, height=height or h)
    x0, x1, y0, y1 = sc["domain"]
    # a square plot area: with equal aspect the square domain fills it, so the
    # contours (sampled over the domain) reach the axes
    ax = fig.axes(rect=_square_rect(fig, 0.15, 0.12, 0.8), xlim=(x0, x1), ylim=(y0, y1),
                  title="Equipotential lines and the collision-free path", xlabel="x", ylabel="y",
                  equal_aspect=True)
    levels = np.linspace(50.0, U_CAP, 30)
    ax.contour(xs, ys, np.minimum(U, U_CAP), levels=levels, colormap="viridis", width=1.2, vmin=0, vmax=U_CAP)
    _mark_scene(ax, sc, path)
    ax.legend()
    ax.colorbar(colormap="viridis", vmin=0.0, vmax=U_CAP, label="U")
    return fig, path


@item("p001", "fig", 6, "potential_contour",
      "Contour plot of the potential: obstacle peaks, the goal's global minimum and the collision-free path.")
def fig06_potential_contour(quick=False):
    fig, path = contour_figure(quick)
    sm = _t2()["summary"]
    f = scenario.field()
    return fig, (f"Gradient descent with step 1 and goal tolerance 1, gains eta = {f.eta:g}, rho0 = {f.rho0:g} "
                 f"(our choices, see table 2): status {path.status.name}, {len(path.path)} points, "
                 f"{path.iterations} iterations. The path bends {sm['side']}, up to "
                 f"{sm['max_offset']:.1f} from the start-goal diagonal, never closer than {sm['clearance']:.1f} "
                 f"to an obstacle; the paper's table 2 is {_reading_text()}.")


# --------------------------------------------------------------------- fig 7
@item("p001", "fig", 7, "force_quiver",
      "Quiver plot of the force field (the negative gradient) with the obstacles.")
def fig07_force_quiver(quick=False):
    from ... import render

    sc, f, start, path = field_setup()
    n = 16 if quick else 30
    x0, x1, y0, y1 = sc["domain"]
    # arrows at the centres of n x n cells, each centred on its cell, so no
    # arrow of the first or last row or column sticks out of the axes
    spacing = (x1 - x0) / n
    xs = x0 + (np.arange(n) + 0.5) * spacing
    ys = y0 + (np.arange(n) + 0.5) * (y1 - y0) / n
    U, Fx, Fy = f.grid(xs, ys)
    X, Y = np.meshgrid(xs, ys)
    P = np.c_[X.ravel(), Y.ravel()]
    V = np.c_[Fx.ravel(), Fy.ravel()]
    mag = np.linalg.norm(V, axis=1)
    ok = np.isfinite(mag) & (mag > 0)
    # Arrows show direction at a common length; the magnitude spans orders of
    # magnitude near the obstacles and would hide the rest of the field.
    V = np.where(ok[:, None], V / np.where(ok, mag, 1.0)[:, None], 0.0)
    length = 0.8 * spacing
    w, h = _size(quick)
    fig = render.Figure(width=w, height=h)
    ax = fig.axes(rect=_square_rect(fig, 0.14, 0.12, 0.8), xlim=(x0, x1), ylim=(y0, y1),
                  title="Force field F = -grad U (unit arrows)", xlabel="x", ylabel="y", equal_aspect=True)
    ax.quiver(P[ok] - 0.5 * length * V[ok], V[ok], color="C0", scale=length, width=1.2, head=0.35)
    _mark_scene(ax, sc, None)
    ax.legend()
    return fig, (f"{n} x {n} arrows at the cell centres, each centred on its point; arrows have a common length "
                 "and show the force's direction; the force grows without bound at a point obstacle.")


# --------------------------------------------------------------------- fig 9
@item("p001", "fig", 9, "path_start",
      "Not in the paper: the start of our path beside the paper's table 2 nodes, read as printed and "
      "with x and y swapped, and the path of textbook-sized gains.")
def fig09_path_start(quick=False):
    from matplotlib.figure import Figure

    sc = scenario.load()["field"]
    sm = _t2()["summary"]
    weak = core.plan_gradient(scenario.field(eta=2e4, rho0=15.0), np.asarray(sc["start"], float),
                              step=sc["step"], goal_tol=sc["goal_tol"])
    f = scenario.field()
    w, h = _size(quick)
    fig = Figure(figsize=(w / 100, h / 100), dpi=100)
    obs = np.asarray(sc["obstacles"], float)
    for k, lim in enumerate([(-10, 110), (-1, 13)]):
        ax = fig.add_subplot(1, 2, k + 1)
        P = sm["path"].path
        ax.plot(P[:, 0], P[:, 1], ".-", color="C3", ms=3, lw=1.5, label=f"ours, eta {f.eta:g}, rho0 {f.rho0:g}")
        ax.plot(weak.path[:, 0], weak.path[:, 1], "-", color="0.5", lw=1.2, label="eta 2e4, rho0 15")
        lit, swp = paper_nodes("literal"), paper_nodes("swapped")
        ax.plot(lit[:, 0], lit[:, 1], "s--", color="k", ms=4, lw=0.8, mfc="none", label="paper, as printed")
        ax.plot(swp[:, 0], swp[:, 1], "^-", color="C0", ms=5, lw=0.8, label="paper, x and y swapped")
        ax.plot(obs[:, 0], obs[:, 1], "kx", ms=9, mew=2, label="obstacles")
        ax.plot(*sc["goal"], **MPL_GOAL)
        ax.plot(*sc["start"], **MPL_START)
        ax.set_xlim(*lim)
        ax.set_ylim(*lim)
        ax.set_aspect("equal")
        ax.grid(alpha=0.3)
        ax.set_title("whole path" if k == 0 else "first nodes")
        ax.set_xlabel("x")
        ax.set_ylabel("y")
    fig.tight_layout(rect=(0.0, 0.12, 1.0, 1.0))
    # one legend below both panels, in the room the equal aspect leaves
    fig.legend(*ax.get_legend_handles_labels(), loc="lower center", ncol=3, fontsize=7 if quick else 10,
               frameon=False)
    notes = (f"Our path (status {sm['path'].status.name}) leaves the diagonal at ({sm['leave_at'][0]:.1f}, "
             f"{sm['leave_at'][1]:.1f}) on the side the swapped reading turns to; the largest distance of a "
             f"swapped paper node to it is {sm['fit_swapped']:.2f} (as printed: {sm['fit_literal']:.2f}). With "
             f"eta 2e4, rho0 15 the path stays within {np.abs(diagonal_offset(weak.path, sc['start'], sc['goal'])).max():.2f} "
             "of the diagonal.")
    return fig, notes


# ------------------------------------------------------------------ tables
def nodes_at_spacing(P, spacing):
    """Nodes along the polyline ``P`` at equal arc-length spacing as close to
    ``spacing`` as fits a whole number of intervals (both ends included).
    Returns (nodes, actual spacing).

    >>> n, h = nodes_at_spacing(np.array([[0.0, 0.0], [10.0, 0.0]]), 3.0)
    >>> len(n), round(h, 4)
    (4, 3.3333)
    """
    if not np.isfinite(spacing) or spacing <= 0:
        raise ValueError(f"spacing: expected a positive number, got {spacing!r}")
    P = np.asarray(P, float)
    s = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(P, axis=0), axis=1))]
    n = max(1, int(round(s[-1] / spacing)))
    t = np.linspace(0.0, s[-1], n + 1)
    return np.c_[np.interp(t, s, P[:, 0]), np.interp(t, s, P[:, 1])], float(s[-1] / n)


def ik_tracking_errors(spacing, iterate=False):
    """|x|, |y| position errors at the intermediate (middle) and final node when
    the arm follows the field path through nodes ``spacing`` apart, each node
    reached from the previous configuration by one undamped Jacobian update
    (``iterate=False``, what a non-iterated method leaves) or iterated to the
    scenario's tolerance. Returns ([xerr1, yerr1, xerr2, yerr2], actual spacing)."""
    sc = scenario.load()
    arm = scenario.arm()
    _, _, _, path = field_setup()
    nodes, h = nodes_at_spacing(path.path, spacing)
    L1, L2 = arm.lengths
    trk = sc["ik_tracking"]
    s0 = core.ik_halfangle(L1, L2, nodes[0], base=tuple(arm.base), base_angle=arm.base_angle)
    q = np.array(s0.elbow_up if trk["elbow"] == "up" else s0.elbow_down, float)
    kw = dict(max_iterations=200, tol=trk["tol"]) if iterate else dict(max_iterations=1, damping=0.0, tol=trk["tol"])
    mid, last = len(nodes) // 2, len(nodes) - 1
    errs = {}
    for k in range(1, len(nodes)):
        q = np.asarray(core.ik_jacobian(arm, nodes[k], q, **kw).q)
        if k in (mid, last):
            errs[k] = np.abs(arm.end_effector(q) - nodes[k])
    return [errs[mid][0], errs[mid][1], errs[last][0], errs[last][1]], h


def _spacing_sweep():
    trk = scenario.load()["ik_tracking"]
    rows = [(h, e) for e, h in (ik_tracking_errors(s) for s in trk["spacing_sweep"])]
    H = np.array([r[0] for r in rows])
    E = np.array([r[1] for r in rows])
    # slope of log(mean error) against log(spacing): 2 for a second-order residual
    slope = float(np.polyfit(np.log(H), np.log(E.mean(axis=1)), 1)[0])
    # the sweep's spacing whose mean error is nearest (in ratio) to the paper's mean
    best = float(H[np.argmin(np.abs(np.log(E.mean(axis=1) / np.mean(_paper_ik()))))])
    one, h = ik_tracking_errors(trk["node_spacing"])
    it, _ = ik_tracking_errors(trk["node_spacing"], iterate=True)
    return dict(spacing=H, errors=E, slope=slope, best=best, default=dict(spacing=h, one=one, iterated=it))


def _sweep():
    return shared(("p001", "spacing"), _spacing_sweep)


#: Table 1's error columns: |x| and |y| error at the intermediate (1) and final (2) node.
IK_COLUMNS = ["xerr1_lu", "yerr1_lu", "xerr2_lu", "yerr2_lu"]


def _paper_ik():
    pe = scenario.load()["paper_ik_errors"]
    return [pe["xerr1"], pe["yerr1"], pe["xerr2"], pe["yerr2"]]


@item("p001", "table", 1, "ik_errors",
      "Position errors of the Jacobian IK at the intermediate and final nodes: "
      "xerr1 0.0190, yerr1 0.0432, xerr2 0.0107, yerr2 0.0664.")
def table01_ik_errors(quick=False):
    trk = scenario.load()["ik_tracking"]
    d = _sweep()["default"]
    h = d["spacing"]
    # errors to 1e-6 (the paper prints 4 decimals); the iterated ones are below the tolerance and show as 0
    rows = [[f"one Jacobian update per node, node spacing {h:.3g}"] + [rounded(v, 6) for v in d["one"]],
            [f"iterated to tol {trk['tol']:g}, node spacing {h:.3g}"] + [rounded(v, 6) for v in d["iterated"]],
            ["paper table 1 (its node spacing not given)"] + list(_paper_ik())]
    paper = {"columns": IK_COLUMNS, "rows": [_paper_ik()]}
    one = np.asarray(d["one"])
    notes = (f"The end effector follows the field path through nodes {h:.3f} apart (our choice, nearest to "
             f"{trk['node_spacing']:g} that divides the path evenly; of the spacings of fig. 8, {_sweep()['best']:.3g} "
             f"gives the mean error nearest the paper's), elbow {trk['elbow']}; the intermediate node is "
             f"the middle one. One update per node leaves errors {one.min():.4f}-{one.max():.4f} against the "
             f"paper's {min(_paper_ik()):.4f}-{max(_paper_ik()):.4f}. The error grows like the spacing to the power "
             f"{_sweep()['slope']:.2f} (fig. 8): a Jacobian step is exact to first order only. The paper does not say "
             "where its nodes or arm are, so only the magnitude is comparable. Iterating removes the error to the "
             f"tolerance (largest {max(d['iterated']):.1e}, shown to 1e-6 as 0). Lengths in lu, the paper's unnamed "
             "workspace unit (its obstacles at 30 and 50, the goal at 100).")
    return Table(["method"] + IK_COLUMNS, rows, paper, notes)


@item("p001", "fig", 8, "ik_error_vs_spacing",
      "Not in the paper: the one-update IK errors of table 1 against the node spacing, "
      "with the paper's four values marked.")
def fig08_ik_error_vs_spacing(quick=False):
    from matplotlib.figure import Figure

    sw = _sweep()
    d = sw["default"]
    w, h = _size(quick)
    fig = Figure(figsize=(w / 100, h / 100), dpi=100)
    ax = fig.add_subplot()
    names = ["xerr1 (intermediate)", "yerr1 (intermediate)", "xerr2 (final)", "yerr2 (final)"]
    cols = ["tab:blue", "tab:orange", "tab:green", "tab:red"]
    for k in range(4):
        ax.loglog(sw["spacing"], sw["errors"][:, k], "o-", color=cols[k], lw=1.5, ms=4, label=names[k])
        ax.axhline(_paper_ik()[k], color=cols[k], ls="--", lw=1)
    ax.plot([], [], "k--", lw=1, label="paper table 1 (dashed, same colours)")
    ax.axvline(d["spacing"], color="0.4", ls=":", lw=1.2, label=f"our default spacing {d['spacing']:.2f}")
    ref = sw["errors"].mean(axis=1)[0] * (sw["spacing"] / sw["spacing"][0]) ** 2
    ax.loglog(sw["spacing"], ref, color="0.6", lw=3, alpha=0.4, label="slope 2 (spacing squared)")
    from matplotlib.ticker import NullFormatter, ScalarFormatter

    ax.set_xticks([0.5, 1, 2, 3, 4, 6])
    ax.xaxis.set_major_formatter(ScalarFormatter())
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.set_xlabel("node spacing along the path")
    ax.set_ylabel("position error after one Jacobian update")
    ax.set_title(f"Table 1's error grows like spacing^{sw['slope']:.2f}")
    ax.grid(alpha=0.3, which="both")
    ax.legend(loc="lower right", fontsize=7 if quick else 8)
    fig.tight_layout()
    notes = (f"Spacings {', '.join(f'{v:.3g}' for v in sw['spacing'])} (each the nearest to the asked value that "
             f"divides the path evenly). Fitted slope of log(mean error) against log(spacing): {sw['slope']:.3f}. "
             f"The paper's values lie between our spacings {_bracket(sw)}.")
    return fig, notes


def _bracket(sw):
    """The sweep's spacings whose largest error lies just below and above the paper's largest."""
    top = max(_paper_ik())
    emax = sw["errors"].max(axis=1)
    lo = [h for h, e in zip(sw["spacing"], emax) if e <= top]
    hi = [h for h, e in zip(sw["spacing"], emax) if e > top]
    return f"{max(lo):.3g} and {min(hi):.3g}" if lo and hi else "(outside the sweep)"


def _reading_text():
    return ("read with x and y swapped (MATLAB's row/column order), so that its turn (5, 5) -> (4, 6) is away "
            "from (30, 10)")


@item("p001", "table", 2, "path_nodes",
      "A subset of the path nodes from the potential field: x 2..10, y 2, 3, 4, 5, 4, 4, 4, 4, 4.")
def table02_path_nodes(quick=False):
    sc = scenario.load()
    d = _t2()
    sm, scan = d["summary"], d["scan"]
    P = sm["path"].path[1:10]
    lit, swp = paper_nodes("literal"), paper_nodes("swapped")
    dist = _dist_to_polyline(swp, sm["path"].path)
    rows = [[k + 1, rounded(P[k, 0], 4), rounded(P[k, 1], 4), int(lit[k, 0]), int(lit[k, 1]), int(swp[k, 0]),
             int(swp[k, 1]), rounded(dist[k], 4)] for k in range(len(P))]
    f = scenario.field()
    n_turn = sum(r["literal_turn"] for r in scan["rows"])
    b = scan["best"]
    la = sm["leave_at"]
    notes = (f"Reading: the paper's table is {_reading_text()}; literally it would turn towards the two lower obstacles, which no gain "
             f"pair of our scan allows ({n_turn} of {len(scan['rows'])} pairs have a downhill direction towards "
             f"(6, 4) at (5, 5): the nearer obstacles push harder in -x than in -y). Gains eta = {f.eta:g}, "
             f"rho0 = {f.rho0:g} (our choice: the best fit in the scan, eta {b['eta']:g}, rho0 {b['rho0']:g}, "
             f"among the {sum(r['reached'] for r in scan['rows'])} pairs that reach the goal). Our path leaves the "
             f"diagonal (by more than 1) at ({la[0]:.1f}, {la[1]:.1f}), goes up to {sm['max_offset']:.1f} from it "
             f"{sm['side']} and reaches the goal ({sm['path'].status.name}). Our nodes are 1 apart "
             f"along the path, the paper's lie on an integer grid, so node k is compared by position only: the "
             f"last column is the distance of the paper's swapped node to our path (largest "
             f"{sm['fit_swapped']:.2f}; literal reading {sm['fit_literal']:.2f}).")
    return Table(["node_index", "x_ours_lu", "y_ours_lu", "x_paper_lu", "y_paper_lu", "x_paper_swapped_lu",
                  "y_paper_swapped_lu", "paper_swapped_to_our_path_lu"], rows, None, notes)


@item("p001", "table", 3, "scenario",
      "Trial obstacle positions (30, 10), (30, 50), (50, 10); start (0, 0), goal (100, 100).")
def table03_scenario(quick=False):
    sc = scenario.load()["field"]
    paper_rows = [[30, 10], [30, 50], [50, 10], [0, 0], [100, 100]]  # the paper's table 3
    ours = [(f"obstacle {i + 1}", x, y) for i, (x, y) in enumerate(sc["obstacles"])]
    ours += [("start", *sc["start"]), ("goal", *sc["goal"])]
    rows = [[w, float(x), float(y)] + p for (w, x, y), p in zip(ours, paper_rows)]
    paper = {"columns": ["x_lu", "y_lu"], "rows": paper_rows}
    return Table(["what", "x_lu", "y_lu", "x_paper_lu", "y_paper_lu"], rows, paper,
                 "Identical to the paper (this is its input); lu: the paper's unnamed workspace length unit.")


# ------------------------------------------------------------------ claims
def _spline_checks():
    """Fig. 3's two cubics: the jumps of position, velocity and acceleration at
    the via node, and the peak speed over the curve against v_max."""
    import numpy.polynomial.polynomial as npp

    s = scenario.load()["spline"]
    ts = core.min_node_spacing(s["p0"], s["v0"], s["p1"], s["p2"], s["v2"], s["v_max"])
    c = core.two_cubic(s["p0"], s["v0"], s["p1"], s["p2"], s["v2"], ts)
    a = np.asarray(c.coeffs)  # (2, 4), absolute time, ascending powers
    t1 = float(np.asarray(c.t_nodes)[1])
    jumps = []
    for k in range(3):  # derivative k of each cubic at t1, from its coefficients
        vals = [npp.polyval(t1, npp.polyder(a[i], k)) for i in range(2)]
        jumps.append(abs(vals[0] - vals[1]))
    t = np.linspace(0.0, 2.0 * ts, 20001)
    vpeak = float(np.abs(np.ravel(c(t, derivative=1))).max())
    return dict(jumps=jumps, vpeak=vpeak, v_max=s["v_max"], ts=ts)


def _halfangle_vs_acos():
    """Largest round-trip error |fk(ik(x)) - x| of the half-angle IK and of the
    law of cosines (acos for both angles) for targets just inside the reach."""
    L1, L2 = scenario.arm().lengths
    arm0 = core.PlanarArm([L1, L2])
    th = np.linspace(-3.0, 3.0, 41)
    worst_h = worst_a = 0.0
    for dl in (1e-8, 1e-10, 1e-12, 1e-14):
        r = (L1 + L2) * (1.0 - dl)
        T = np.c_[r * np.cos(th), r * np.sin(th)]
        r2 = (T ** 2).sum(axis=1)
        q2 = -np.arccos(np.clip((r2 - L1 ** 2 - L2 ** 2) / (2 * L1 * L2), -1, 1))  # elbow up
        q1 = np.arctan2(T[:, 1], T[:, 0]) + np.arccos(
            np.clip((r2 + L1 ** 2 - L2 ** 2) / (2 * L1 * np.sqrt(r2)), -1, 1))
        qh = np.asarray(core.ik_halfangle(L1, L2, T).elbow_up)
        worst_a = max(worst_a, float(np.linalg.norm(arm0.fk_batch(np.c_[q1, q2])[:, -1] - T, axis=1).max()))
        worst_h = max(worst_h, float(np.linalg.norm(arm0.fk_batch(qh)[:, -1] - T, axis=1).max()))
    return worst_h, worst_a


def _trap_escape(n_seeds=20):
    sc = scenario.load()["field"]
    trap = scenario.field("trap")
    st = scenario.start("trap")
    plain = core.plan_gradient(trap, st, step=sc["step"], goal_tol=sc["goal_tol"])
    ok = sum(core.plan_gradient(trap, st, step=sc["step"], goal_tol=sc["goal_tol"], escape=True,
                                seed=k).status.name == "reached" for k in range(n_seeds))
    return plain.status.name, ok, n_seeds


@claims("p001")
def claims_p001(quick=False):
    """The claims of paper 001's text and tables, with the numbers of this run."""
    t2 = _t2()
    sm, scan = t2["summary"], t2["scan"]
    sw = _sweep()
    d = sw["default"]
    one, it = np.asarray(d["one"]), np.asarray(d["iterated"])
    pe = np.asarray(_paper_ik())
    f = scenario.field()
    sc = scenario.load()
    n_turn = sum(r["literal_turn"] for r in scan["rows"])
    sp = _spline_checks()
    hh, ha = _halfangle_vs_acos()
    plain, n_ok, n_seeds = _trap_escape(6 if quick else 20)
    xs = np.linspace(*sc["field"]["domain"][:2], 121)
    ys = np.linspace(*sc["field"]["domain"][2:], 121)
    U = f.grid(xs, ys)[0]
    iy, ix = np.unravel_index(np.argmin(U), U.shape)
    at_goal = bool(np.hypot(xs[ix] - sc["field"]["goal"][0], ys[iy] - sc["field"]["goal"][1]) < 1.5)
    # plain descent from a grid of starts (outside the obstacles): a second
    # minimum would catch some of them
    g = np.linspace(*sc["field"]["domain"][:2], 11)
    starts = [(x, y) for x in g for y in g if f.clearance(np.array([x, y])) > 1.0]
    n_starts = len(starts)
    n_reach = sum(core.plan_gradient(f, s0, step=sc["field"]["step"], goal_tol=sc["field"]["goal_tol"])
                  .status.name == "reached" for s0 in starts)
    ratio = one / pe
    in_mag = bool((ratio > 1 / 3).all() and (ratio < 3).all())
    out = [
        Claim("the potential field gives a collision-free path from (0, 0) to the goal (100, 100)",
              "collision-free path (figs. 5, 6)",
              f"{sm['path'].status.name} in {len(sm['path'].path)} points, closest obstacle {sm['clearance']:.2f}",
              "holds" if sm["path"].status.name == "reached" and sm["clearance"] > 0 else "does not hold",
              "" if sm["path"].status.name == "reached" else "the planner did not reach the goal"),
        Claim("the path bends round the obstacles (fig. 6)", "visibly leaves the start-goal diagonal",
              f"up to {sm['max_offset']:.1f} from the diagonal, {sm['side']} (eta {f.eta:g}, rho0 {f.rho0:g})",
              "holds" if sm["max_offset"] > sc["table2_scan"]["min_offset"] else "does not hold",
              "" if sm["max_offset"] > sc["table2_scan"]["min_offset"] else "the path stays near the diagonal"),
        Claim("table 2: path nodes (2, 2) ... (5, 5), (6, 4), (7, 4) ... (10, 4)",
              "(5, 5) -> (6, 4), then y = 4",
              f"as printed: {n_turn} of {len(scan['rows'])} gain pairs turn that way; x and y swapped: every paper "
              f"node within {sm['fit_swapped']:.2f} of our path",
              "partly",
              "the printed turn cannot come out of this field (the nearer obstacles push harder in -x than in -y "
              "at (5, 5)); only the swapped reading matches, and our nodes are 1 apart, not on a grid"),
        Claim("table 1: size of the one-update Jacobian IK errors at the intermediate and final nodes",
              f"{pe.min():.4f}-{pe.max():.4f}",
              f"{one.min():.4f}-{one.max():.4f} at node spacing {d['spacing']:.2f}",
              "holds" if in_mag else "partly",
              f"the error grows like spacing^{sw['slope']:.2f} and the spacing is our choice"
              + ("" if in_mag else "; some errors differ from the paper's by more than a factor 3")),
        Claim("table 1: order of the four errors", "yerr2 > yerr1 > xerr1 > xerr2",
              " > ".join(n for _, n in sorted(zip(one, ["xerr1", "yerr1", "xerr2", "yerr2"]), reverse=True)),
              "holds" if list(np.argsort(-one)) == list(np.argsort(-pe)) else "partly",
              "" if list(np.argsort(-one)) == list(np.argsort(-pe)) else "our arm and nodes are our choice"),
        Claim("iterating the Jacobian IK with a low tolerance increases the accuracy",
              "stated in the conclusion, no number",
              f"largest error {it.max():.1e} after iterating (tol {sc['ik_tracking']['tol']:g}) vs {one.max():.4f}",
              "holds" if it.max() < 1e-8 else "does not hold",
              "" if it.max() < 1e-8 else "the iteration did not converge"),
        Claim("the half-angle formula avoids the inaccuracy of arccos", "stated, no number",
              f"round-trip end-effector error within 1e-8 of full reach: half-angle {hh:.1e}, "
              f"law of cosines {ha:.1e}",
              "holds" if hh < ha else "does not hold", "" if hh < ha else "acos was as accurate here"),
        Claim("the spline is continuous in position, velocity and acceleration at the via node",
              "continuity (figs. 2, 3)",
              "jumps at t1: " + ", ".join(f"{v:.1e}" for v in sp["jumps"]),
              "holds" if max(sp["jumps"]) < 1e-9 else "does not hold",
              "" if max(sp["jumps"]) < 1e-9 else "a derivative jumps at the via node"),
        Claim("the joint velocity does not exceed the specified limit", f"v_max (ours {sp['v_max']:g} rad/s)",
              f"peak joint speed {sp['vpeak']:.6f} rad/s at node spacing {sp['ts']:.4f} s",
              "holds" if sp["vpeak"] <= sp["v_max"] * (1 + 1e-9) else "does not hold",
              "" if sp["vpeak"] <= sp["v_max"] * (1 + 1e-9) else "the peak exceeds the limit"),
        Claim("the goal is the single global minimum of the potential", "stated",
              f"grid minimum at ({xs[ix]:.0f}, {ys[iy]:.0f}); descent from {n_starts} starts on a grid: "
              f"{n_reach} reach the goal",
              "holds" if at_goal and n_reach == n_starts else ("partly" if at_goal else "does not hold"),
              "" if at_goal and n_reach == n_starts else
              (f"{n_starts - n_reach} starts end elsewhere" if at_goal else "the grid minimum is elsewhere")),
        Claim("a random walk avoids the local-minimum problem", "suggested in the conclusion, not run",
              f"trap field: plain descent {plain}; with random walks {n_ok} of {n_seeds} seeds reach the goal",
              "holds" if n_ok == n_seeds else ("partly" if n_ok else "does not hold"),
              "" if n_ok == n_seeds else f"{n_seeds - n_ok} seeds still fail within the walk budget"),
    ]
    notes = ("The paper has no timing or speed numbers; its 'fast' is not tested. Gains, arm, spline inputs and "
             "node spacing are our choices (data/p001/scenario.yaml).")
    return out, notes
