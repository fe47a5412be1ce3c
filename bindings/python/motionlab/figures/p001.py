"""Paper 001 (two-link planar arm): figures 3-7 and tables 1-3.

Every function takes ``quick`` (smaller grids and images, for the tests) and
returns a figure (plus notes for the report) or a :class:`Table`.

>>> from motionlab.figures import p001
>>> t = p001.table03_scenario()
>>> t.rows[0][:3]
['obstacle 1', 30.0, 10.0]
"""
from __future__ import annotations

import numpy as np

from .. import _core as core
from .. import scenarios
from . import Table, item

# Display cap for the potential: the repulsive part is unbounded at a point
# obstacle, so pictures clip it (the values themselves are not changed).
U_CAP = 4000.0


def _size(quick):
    return (512, 384) if quick else (1024, 768)


def _field_setup():
    sc = scenarios.p001.load()["field"]
    f = scenarios.p001.field()
    start = np.asarray(sc["start"], float)
    path = core.plan_gradient(f, start, step=sc["step"], goal_tol=sc["goal_tol"])
    return sc, f, start, path


def _grid(f, sc, n):
    x0, x1, y0, y1 = sc["domain"]
    xs = np.linspace(x0, x1, n)
    ys = np.linspace(y0, y1, n)
    U, Fx, Fy = f.grid(xs, ys)
    return xs, ys, U, Fx, Fy


def _mark_scene(ax, sc, path=None):
    obs = np.asarray(sc["obstacles"], float)
    if path is not None:
        ax.line(path.path, color="C3", width=2.5, label=f"path ({path.status.name}, {len(path.path)} points)")
    ax.markers(obs, color="k", size=11, shape="x", label="obstacles")
    ax.markers(np.asarray([sc["start"]]), color="C2", size=11, shape="o", label="start")
    ax.markers(np.asarray([sc["goal"]]), color="C1", size=14, shape="*", label="goal")


# --------------------------------------------------------------------- fig 3
@item("p001", "fig", 3, "spline_profiles",
      "Joint position, velocity, acceleration and jerk of the two-cubic, three-node trajectory "
      "(blue, red, green, magenta) over time.")
def fig03_spline_profiles(quick=False):
    # matplotlib's object API draws with Agg without touching pyplot's global
    # backend, so a notebook's inline plotting is left as it was.
    from matplotlib.figure import Figure

    s = scenarios.p001.load()["spline"]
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
    sc, f, start, path = _field_setup()
    P = path.path
    mid = P[len(P) // 2]
    return np.vstack([P[0], mid, P[-1]]), path


@item("p001", "fig", 4, "arm_poses",
      "The arm at its start, intermediate and final positions, elbow-up and elbow-down solutions.")
def fig04_arm_poses(quick=False):
    arm = scenarios.p001.arm()
    targets, _ = _ik_targets()
    L1, L2 = arm.lengths
    s = core.ik_halfangle(L1, L2, targets, base=tuple(arm.base), base_angle=arm.base_angle)
    w, h = _size(quick)
    from .. import render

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
    ax.legend(loc="upper left")
    notes = (f"Arm of our choice (the paper gives no link lengths): L1 = L2 = {L1:g}, base at "
             f"({arm.base[0]:g}, {arm.base[1]:g}). Targets: the path's start, middle point "
             f"({targets[1, 0]:.2f}, {targets[1, 1]:.2f}) and end.")
    return fig, notes


# --------------------------------------------------------------------- fig 5
@item("p001", "fig", 5, "potential_mesh",
      "3-D mesh of the potential with the obstacles, the start, the goal and the end effector's path.")
def fig05_potential_mesh(quick=False):
    from .. import render

    sc, f, start, path = _field_setup()
    xs, ys, U, _, _ = _grid(f, sc, 41 if quick else 121)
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
    # Mark each obstacle on top of its (grid-sampled, clipped) peak.
    ix = np.abs(xs[None, :] - obs[:, :1]).argmin(axis=1)
    iy = np.abs(ys[None, :] - obs[:, 1:2]).argmin(axis=1)
    ax.markers(np.c_[obs, Z[iy, ix]], color="k", size=10, shape="x", label="obstacles")
    g = np.asarray(sc["goal"], float)
    ax.markers(np.asarray([[start[0], start[1], min(f.potential(start), U_CAP)]]), color="C2", size=11,
               label="start")
    ax.markers(np.asarray([[g[0], g[1], 0.0]]), color="C1", size=14, shape="*", label="goal")
    ax.legend(loc="upper right")
    return fig, f"Gains are our choice: zeta={f.zeta:g}, d={f.d:g}, eta={f.eta:g}, rho0={f.rho0:g}."


# --------------------------------------------------------------------- fig 6
def contour_figure(quick=False, width=None, height=None):
    """Fig. 6 composition, shared by the figure runner and the render benchmark."""
    from .. import render

    sc, f, start, path = _field_setup()
    xs, ys, U, _, _ = _grid(f, sc, 61 if quick else 241)
    w, h = _size(quick)
    fig = render.Figure(width=width or w, height=height or h)
    x0, x1, y0, y1 = sc["domain"]
    ax = fig.axes(rect=(0.08, 0.09, 0.74, 0.82), xlim=(x0, x1), ylim=(y0, y1),
                  title="Equipotential lines and the collision-free path", xlabel="x", ylabel="y",
                  equal_aspect=True)
    levels = np.linspace(50.0, U_CAP, 30)
    ax.contour(xs, ys, np.minimum(U, U_CAP), levels=levels, colormap="viridis", width=1.2, vmin=0, vmax=U_CAP)
    _mark_scene(ax, sc, path)
    ax.legend(loc="lower right")
    ax.colorbar(colormap="viridis", vmin=0.0, vmax=U_CAP, label="U")
    return fig, path


@item("p001", "fig", 6, "potential_contour",
      "Contour plot of the potential: obstacle peaks, the goal's global minimum and the collision-free path.")
def fig06_potential_contour(quick=False):
    fig, path = contour_figure(quick)
    return fig, (f"Gradient descent with step 1 and goal tolerance 1 (our choices): status "
                 f"{path.status.name}, {len(path.path)} points, {path.iterations} iterations.")


# --------------------------------------------------------------------- fig 7
@item("p001", "fig", 7, "force_quiver",
      "Quiver plot of the force field (the negative gradient) with the obstacles.")
def fig07_force_quiver(quick=False):
    from .. import render

    sc, f, start, path = _field_setup()
    n = 17 if quick else 31
    xs, ys, U, Fx, Fy = _grid(f, sc, n)
    X, Y = np.meshgrid(xs, ys)
    P = np.c_[X.ravel(), Y.ravel()]
    V = np.c_[Fx.ravel(), Fy.ravel()]
    mag = np.linalg.norm(V, axis=1)
    ok = np.isfinite(mag) & (mag > 0)
    # Arrows show direction at a common length; the magnitude spans orders of
    # magnitude near the obstacles and would hide the rest of the field.
    V = np.where(ok[:, None], V / np.where(ok, mag, 1.0)[:, None], 0.0)
    spacing = xs[1] - xs[0]
    w, h = _size(quick)
    fig = render.Figure(width=w, height=h)
    x0, x1, y0, y1 = sc["domain"]
    ax = fig.axes(rect=(0.08, 0.09, 0.84, 0.82), xlim=(x0, x1), ylim=(y0, y1),
                  title="Force field F = -grad U (unit arrows)", xlabel="x", ylabel="y", equal_aspect=True)
    ax.quiver(P[ok], V[ok], color="C0", scale=0.8 * spacing, width=1.2, head=0.35)
    _mark_scene(ax, sc, None)
    ax.legend(loc="lower right")
    return fig, "Arrows have a common length and show the force's direction; the force grows without bound at a point obstacle."


# ------------------------------------------------------------------ tables
@item("p001", "table", 1, "ik_errors",
      "Position errors of the Jacobian IK at the intermediate and final nodes: "
      "xerr1 0.0190, yerr1 0.0432, xerr2 0.0107, yerr2 0.0664.")
def table01_ik_errors(quick=False):
    sc = scenarios.p001.load()
    arm = scenarios.p001.arm()
    _, path = _ik_targets()
    P = path.path
    mid = len(P) // 2
    L1, L2 = arm.lengths
    elbow = sc["ik_tracking"]["elbow"]
    s0 = core.ik_halfangle(L1, L2, P[0], base=tuple(arm.base), base_angle=arm.base_angle)
    q_start = s0.elbow_up if elbow == "up" else s0.elbow_down
    tol = sc["ik_tracking"]["tol"]
    rows = []
    for label, kw in (("one Jacobian update per node", dict(max_iter=1, damping=0.0, tol=tol)),
                      (f"iterated to tol {tol:g}", dict(max_iter=200, tol=tol))):
        q = np.array(q_start, float)
        errs = {}
        for k in range(1, len(P)):
            r = core.ik_jacobian(arm, P[k], q, **kw)
            q = np.asarray(r.q)
            if k in (mid, len(P) - 1):
                e = np.abs(arm.end_effector(q) - P[k])
                errs[k] = e
        rows.append([label, errs[mid][0], errs[mid][1], errs[len(P) - 1][0], errs[len(P) - 1][1]])
    pe = sc["paper_ik_errors"]
    paper = {"columns": ["xerr1", "yerr1", "xerr2", "yerr2"],
             "rows": [[pe["xerr1"], pe["yerr1"], pe["xerr2"], pe["yerr2"]]]}
    notes = (f"The end effector tracks the field path point by point (points 1 unit apart), elbow {elbow}. The paper "
             "does not say where its nodes or arm are; ours are our choices, so only the order of "
             "magnitude of the one-update errors is comparable. Iterating removes the error to the tolerance.")
    return Table(["method", "xerr1", "yerr1", "xerr2", "yerr2"], rows, paper, notes)


@item("p001", "table", 2, "path_nodes",
      "A subset of the path nodes from the potential field: x 2..10, y 2, 3, 4, 5, 4, 4, 4, 4, 4.")
def table02_path_nodes(quick=False):
    sc = scenarios.p001.load()
    _, _, _, path = _field_setup()
    P = path.path[1:10]
    pn = sc["paper_path_nodes"]
    rows = [[k + 1, P[k, 0], P[k, 1], pn["x"][k], pn["y"][k]] for k in range(len(P))]
    notes = ("Our first nodes beside the paper's. The paper's gains and step are unknown, so the numbers "
             "are not expected to agree. (30, 10) and (30, 50) lie 14.1 from the start-goal diagonal, just "
             "inside our rho0 = 15, and push with at most 2 % of the attraction, so our path bends by about "
             "a degree and looks straight; the paper's path leaves the diagonal after (5, 5), a sign of "
             "a stronger or wider repulsion.")
    return Table(["node", "x (ours)", "y (ours)", "x (paper)", "y (paper)"], rows, None, notes)


@item("p001", "table", 3, "scenario",
      "Trial obstacle positions (30, 10), (30, 50), (50, 10); start (0, 0), goal (100, 100).")
def table03_scenario(quick=False):
    sc = scenarios.p001.load()["field"]
    rows = [[f"obstacle {i + 1}", float(x), float(y)] for i, (x, y) in enumerate(sc["obstacles"])]
    rows.append(["start", float(sc["start"][0]), float(sc["start"][1])])
    rows.append(["goal", float(sc["goal"][0]), float(sc["goal"][1])])
    paper = {"columns": ["x", "y"], "rows": [[30, 10], [30, 50], [50, 10], [0, 0], [100, 100]]}
    return Table(["what", "x", "y"], rows, paper, "Identical to the paper (this is its input).")
