"""Paper 000 (line obstacles and the C-space): figures 1-5.

Each function takes ``quick`` (smaller grids and images, for the tests) and
returns a renderer figure and notes for the report.

>>> from motionlab.papers.p000 import figures_cspace as p000_cspace
>>> [name for name in dir(p000_cspace) if name.startswith("fig")]
['fig01_line_field_surface', 'fig02_arm_cspace', 'fig03_potential_workspace_cspace', 'fig04_fitness_space', 'fig05_cspace_3dof']
"""
from __future__ import annotations

import numpy as np

from ... import _core as core
from . import scenario
from ...figures import item
from ...figures.style import mark_goal

P000 = scenario
DEG = 180.0 / np.pi


def _size(quick):
    return (512, 384) if quick else (1024, 768)


def _figure(quick):
    from ... import render

    w, h = _size(quick)
    return render.Figure(width=w, height=h)


def _draw_segments(ax, segs, label="obstacle", width=4.0):
    for k, s in enumerate(np.asarray(segs, float).reshape(-1, 4)):
        ax.line(s.reshape(2, 2), color="k", width=width, label=label if k == 0 else None)


def _draw_circles(ax, circles, label="obstacle"):
    for k, c in enumerate(np.asarray(circles, float).reshape(-1, 3)):
        ax.circle(c[:2], c[2], fill=(0.35, 0.35, 0.35, 1.0), edge="k", width=1.5,
                  label=label if k == 0 else None)


def _draw_arm(ax, arm, q, color, label=None, style="solid"):
    J = arm.fk(q)
    ax.line(J, color=color, width=3.5, style=style, label=label)
    ax.markers(J[:-1], color=color, size=8, shape="o")
    ax.markers(J[-1:], color=color, size=9, shape="s")


def _cspace_axes(fig, corner, title, width=0.38):
    """Square axes over [-pi, pi)^2 (q1 across, q2 up) with its lower left corner at `corner`."""
    w_px = width * fig.width
    return fig.axes(rect=(corner[0], corner[1], width, w_px / fig.height), xlim="angle",
                    ylim="angle", title=title, xlabel="q1 [rad]", ylabel="q2 [rad]")


def _free(arm, q, segments, circles):
    """True when no link of the arm at q touches an obstacle (drawing helper)."""
    J = arm.fk(q)
    for a, b in zip(J[:-1], J[1:]):
        for s in segments:
            if core.segment_segment_distance(a, b, s[:2], s[2:]).distance <= 0.02:
                return False
        for c in circles:
            if core.point_segment_distance(c[:2], a, b).distance <= c[2] + 0.02:
                return False
    return True


def _ik(sc):
    L1, L2 = sc["arm"].lengths
    return core.ik_halfangle(L1, L2, sc["goal"], base=tuple(sc["arm"].base), base_angle=sc["arm"].base_angle)


# --------------------------------------------------------------------- fig 1
#: Node spacing of fig. 1's grid round the segment and elsewhere, by ``quick``.
RIDGE_H = {True: 0.05, False: 0.025}
COARSE_H = {True: 0.2, False: 0.08}


def line_field_grid(quick=False):
    """Grid axes (xs, ys) of fig. 1: fine (``RIDGE_H``) over the segment's box
    widened by 2 r (the contact zone and a margin), coarse (``COARSE_H``) elsewhere. The renderer splits every
    grid cell along its rising diagonal, so a ridge along a falling diagonal
    (the segment (3, 7)-(7, 3)) crosses every split; a node row on the ridge
    then shows as a row of spikes. With the fine nodes offset by a quarter
    spacing, x + y of the nodes falls half a spacing either side of the
    ridge's x + y, and the two rows nearest the ridge are at one height.

    >>> xs, ys = line_field_grid(quick=True)
    >>> bool(np.all(np.diff(xs) > 0)), round(float(np.diff(xs).min()), 9)
    (True, 0.05)
    """
    sc = P000.cspace_data()["line_field"]
    f = P000.line_field()
    seg = np.asarray(sc["segments"][0], float)
    h, hc = RIDGE_H[quick], COARSE_H[quick]
    c = seg[0] + seg[1]  # the ridge's x + y (the segment (3, 7)-(7, 3) has x + y = 10 all along)
    axes = []
    for lo, hi, a, b in ((sc["domain"][0], sc["domain"][1], seg[0], seg[2]),
                         (sc["domain"][2], sc["domain"][3], seg[1], seg[3])):
        f0, f1 = min(a, b) - 2 * f.r, max(a, b) + 2 * f.r
        k0, k1 = int(np.ceil((f0 - c / 2) / h - 0.25)), int(np.floor((f1 - c / 2) / h - 0.25))
        fine = c / 2 + (np.arange(k0, k1 + 1) + 0.25) * h
        left = np.linspace(lo, fine[0], max(2, int(np.ceil((fine[0] - lo) / hc)) + 1))[:-1]
        right = np.linspace(fine[-1], hi, max(2, int(np.ceil((hi - fine[-1]) / hc)) + 1))[1:]
        axes.append(np.round(np.r_[left, fine, right], 12))
    return axes[0], axes[1]


@item("p000", "fig", 1, "line_field_surface",
      "Surface of the combined field of one line obstacle and a goal: a ridge along the segment "
      "on top of a cone that falls toward the goal.")
def fig01_line_field_surface(quick=False):
    sc = P000.cspace_data()["line_field"]
    f = P000.line_field()
    x0, x1, y0, y1 = sc["domain"]
    xs, ys = line_field_grid(quick)
    n = f"{len(xs)} x {len(ys)}"
    Z = f.grid(xs, ys)
    zmax = float(np.ceil(Z.max()))
    from ... import render

    w, h = _size(quick)
    fig = render.Figure(width=w, height=round(0.84 * h))  # the box beside its legend is wider than tall
    ax = fig.axes3d(rect=(0.0, 0.0, 1.0, 1.0), xlim=(x0, x1), ylim=(y0, y1), zlim=(0.0, zmax),
                    elev=30.0, azim=-130.0, title="P = |x - goal| + Po (one line obstacle)",
                    xlabel="x", ylabel="y", zlabel="P")
    ax.surface(xs, ys, Z, colormap="viridis", vmin=0.0, vmax=zmax, shading=True, wireframe=not quick)
    seg = np.asarray(sc["segments"][0], float)
    t = np.linspace(0.0, 1.0, 30)
    pts = np.outer(1 - t, seg[:2]) + np.outer(t, seg[2:])
    ax.line(np.c_[pts, f.potential(pts) + 0.2], color="r", width=3.0, label="segment (3, 7)-(7, 3)")
    g = np.asarray(sc["goal"], float)
    mark_goal(ax, [g[0], g[1], 0.0], label="goal (10, 10)")
    ax.legend(loc="outside")
    notes = (f"docs/models/p000.md reconstruction of the paper's eq. 1-2 with s = {f.s:g}, r = {f.r:g}, beta = {f.beta:g}, "
             f"m = {f.m:g} (our choices); Po on the segment is beta (s - r) + m r = {f.contact_value:g}, "
             f"P ranges over [0, {Z.max():.2f}] on this {n} grid: {RIDGE_H[quick]:g} apart round the segment "
             f"(nodes placed so the ridge runs midway between two node rows, so no node row jumps onto and off "
             f"it), {COARSE_H[quick]:g} elsewhere.")
    return fig, notes


# --------------------------------------------------------------------- fig 2
@item("p000", "fig", 2, "arm_cspace",
      "(a) A two-link arm beside a static line obstacle; (b) the obstacle mapped into the arm's C-space.")
def fig02_arm_cspace(quick=False):
    sc = P000.cspace2()
    arm, segs = sc["arm"], sc["segments"]
    n = 128 if quick else sc["resolution"]
    q = core.cspace_axis(n)
    M = core.cspace_map(arm, segments=segs, clearance=sc["clearance"], resolution=n)
    ik = _ik(sc)
    fig = _figure(quick)
    x0, x1, y0, y1 = sc["domain"]
    a = fig.axes(rect=(0.07, 0.17, 0.38, 0.38 * fig.width / fig.height), xlim=(x0, x1), ylim=(y0, y1),
                 title="(a) workspace", xlabel="x", ylabel="y", grid=True)
    th = np.linspace(-np.pi, np.pi, 200)
    a.line(np.c_[arm.reach * np.cos(th), arm.reach * np.sin(th)], color="gray", width=1.0, style="dotted",
           label="reach")
    _draw_segments(a, segs)
    _draw_arm(a, arm, ik.elbow_up, "C0", "elbow up")
    _draw_arm(a, arm, ik.elbow_down, "C1", "elbow down", style="dashed")
    mark_goal(a, sc["goal"])
    a.legend()
    b = _cspace_axes(fig, (0.57, 0.17), "(b) C-space obstacle")
    b.heatmap(q, q, np.where(M, 0.2, 0.96), colormap="gray", vmin=0.0, vmax=1.0)
    b.markers(np.array([ik.elbow_up]), color="C0", size=11, shape="o", label="elbow up")
    b.markers(np.array([ik.elbow_down]), color="C1", size=11, shape="s", label="elbow down")
    b.legend()
    notes = (f"Two links of length 1 at the origin (docs/models/p000.md choice). The obstacle is the notes' vertical segment "
             f"moved down to ({segs[0, 0]:g}, {segs[0, 1]:g})-({segs[0, 2]:g}, {segs[0, 3]:g}): the notes' "
             f"{tuple(sc['spec_segment'])} crosses the elbow-down solution for the goal (1.7, 0.5). "
             f"{M.sum()} of {n * n} cells ({100 * M.mean():.1f} %) are forbidden at {n} x {n}, cells sampled at "
             "their centres; dark = forbidden.")
    return fig, notes


# --------------------------------------------------------------------- fig 3
@item("p000", "fig", 3, "potential_workspace_cspace",
      "(a) The potential of the line obstacle in the workspace; (b) the same potential mapped into the "
      "2-dof C-space.")
def fig03_potential_workspace_cspace(quick=False):
    sc = P000.cspace2()
    arm, f = sc["arm"], sc["field"]
    x0, x1, y0, y1 = sc["domain"]
    nw = 121 if quick else 361
    xs, ys = np.linspace(x0, x1, nw), np.linspace(y0, y1, nw)
    W = f.grid(xs, ys, part="repulsive")
    n = 128 if quick else sc["resolution"]
    q = core.cspace_axis(n)
    C = link_potential(arm, f, n, sc["samples_per_link"])
    vmax = f.contact_value
    fig = _figure(quick)
    a = fig.axes(rect=(0.06, 0.17, 0.38, 0.38 * fig.width / fig.height), xlim=(x0, x1), ylim=(y0, y1),
                 title="(a) Po in the workspace", xlabel="x", ylabel="y")
    a.heatmap(xs, ys, W, colormap="viridis", vmin=0.0, vmax=vmax)
    _draw_segments(a, sc["segments"], width=2.0)
    th = np.linspace(-np.pi, np.pi, 200)
    a.line(np.c_[arm.reach * np.cos(th), arm.reach * np.sin(th)], color="gray", width=1.0, style="dotted",
           label="reach")
    a.legend()
    b = _cspace_axes(fig, (0.52, 0.17), "(b) largest Po along the links")
    b.heatmap(q, q, C, colormap="viridis", vmin=0.0, vmax=vmax)
    b.colorbar(colormap="viridis", vmin=0.0, vmax=vmax, label="Po")
    notes = (f"Field s = {f.s:g}, r = {f.r:g}, beta = {f.beta:g}, m = {f.m:g}, scaled to links of length 1 "
             f"(our choice); Po on the segment = {vmax:g}. C-space potential: the largest Po over "
             f"{sc['samples_per_link']} evenly spaced points per link and the points of each link nearest to the "
             f"obstacle (exact for one segment: Po falls with the distance), {n} x {n} cells; "
             f"{100 * np.mean(C > 0):.1f} % of the configurations feel the obstacle.")
    return fig, notes


def _nearest_on_links(A, B, c, d):
    """Candidate points of the links A[k]-B[k] nearest to the segment c-d: the
    link's ends, the feet of c and d on the link, and the crossing point when
    the two cross (else A). The nearest pair of two segments that do not
    cross has an end of one of them, so one candidate is the nearest point."""
    AB = B - A
    L2 = np.maximum(np.einsum("kd,kd->k", AB, AB), 1e-300)

    def foot(p):
        t = np.clip(np.einsum("kd,kd->k", p - A, AB) / L2, 0.0, 1.0)
        return A + t[:, None] * AB

    e = d - c
    den = AB[:, 0] * e[1] - AB[:, 1] * e[0]
    w = c - A
    safe = np.where(np.abs(den) > 1e-300, den, 1.0)
    t = (w[:, 0] * e[1] - w[:, 1] * e[0]) / safe
    u = (w[:, 0] * AB[:, 1] - w[:, 1] * AB[:, 0]) / safe
    cross = (np.abs(den) > 1e-300) & (t >= 0) & (t <= 1) & (u >= 0) & (u <= 1)
    X = np.where(cross[:, None], A + t[:, None] * AB, A)
    return [A, B, foot(c[None]), foot(d[None]), X]


def link_potential(arm, field, n, samples_per_link):
    """The largest Po along the two links over the n x n C-space grid of
    ``cspace_axis`` (indexed [i2, i1]): the core's evenly spaced samples, and
    the points of each link nearest to each segment. The samples alone miss
    the peak where a link crosses the obstacle (Po falls by m per unit of
    distance inside r), which drew rings of constant sample offset in fig. 3(b).

    >>> sc = P000.cspace2()
    >>> C = link_potential(sc["arm"], sc["field"], 32, 4)
    >>> bool(C.max() == sc["field"].contact_value)
    True
    """
    q = core.cspace_axis(n)
    C = np.asarray(core.cspace_potential(arm, field, resolution=n, samples_per_link=samples_per_link))
    Q1, Q2 = np.meshgrid(q, q)  # [i2, i1]
    J = np.asarray(arm.fk_batch(np.c_[Q1.ravel(), Q2.ravel()]))  # (n * n, 3, 2): base, elbow, tip
    best = np.zeros(J.shape[0])
    for s in np.asarray(field.segments, float).reshape(-1, 4):
        c, d = s[:2], s[2:]
        for k in range(J.shape[1] - 1):
            for P in _nearest_on_links(J[:, k], J[:, k + 1], c, d):
                best = np.maximum(best, np.asarray(field.repulsive(P), float))
    return np.maximum(C, best.reshape(n, n))


def fitness_maxima(quick=False):
    """The fitness space of fig. 4, its two highest maxima and their distance
    (in cells, wrapped) to the half-angle IK solutions; computed once per
    figure run (figure 4 and the claims read the same numbers).

    >>> sc, fs, ik, n, top, cells = fitness_maxima(quick=True)
    >>> max(cells(ik.elbow_up), cells(ik.elbow_down)) <= 1.0
    True
    """
    from ...figures import shared

    def compute():
        sc = P000.cspace2()
        n = 128 if quick else sc["resolution"]
        fs = core.fitness_space(sc["arm"], sc["field"], sc["goal"], resolution=n,
                                samples_per_link=sc["samples_per_link"])
        return sc, fs, _ik(sc), n

    sc, fs, ik, n = shared(("p000", "fitness_space", quick), compute)
    top = np.array([m[:2] for m in fs.maxima[:2]])
    h = 2 * np.pi / n

    def cells(sol):
        d = np.abs(np.remainder(top - sol + np.pi, 2 * np.pi) - np.pi) / h
        return float(np.min(np.max(d, axis=1)))

    return sc, fs, ik, n, top, cells


# --------------------------------------------------------------------- fig 4
@item("p000", "fig", 4, "fitness_space",
      "Fitness of the GA over the 2-dof C-space for the goal (1.7, 0.5): two maxima, the two solutions; "
      "the fitness falls near the obstacle.")
def fig04_fitness_space(quick=False):
    sc, fs, ik, n, top, cells = fitness_maxima(quick)
    f = sc["field"]
    fig = _figure(quick)
    ax = _cspace_axes(fig, (0.12, 0.1), "Fitness 1 / (Po + exp|fk(q) - goal|), goal (1.7, 0.5)",
                      width=0.8 * fig.height / fig.width)
    ax.heatmap(fs.q1, fs.q2, fs.F, colormap="viridis", vmin=0.0, vmax=1.0)
    ax.contour(fs.q1, fs.q2, fs.F, levels=[0.3, 0.5, 0.7, 0.9], colormap="gray", width=1.0, vmin=0.0, vmax=1.0)
    # the maxima's crosses first and larger, the IK discs on top: both stay visible where they coincide
    ax.markers(top, color="r", size=24, shape="+", label="two highest maxima")
    ax.markers(np.array([ik.elbow_up, ik.elbow_down]), color="k", size=12, shape="o")
    ax.markers(np.array([ik.elbow_up, ik.elbow_down]), color="w", size=8, shape="o", label="half-angle IK")
    ax.legend()
    ax.colorbar(colormap="viridis", vmin=0.0, vmax=1.0, label="fitness")
    rest = [m[2] for m in fs.maxima[2:]]
    rest_po = [float(fs.Po[i2, i1]) for i1, i2 in fs.maxima_index[2:]]
    notes = (f"{n} x {n} cells, {sc['samples_per_link']} samples per link. Highest maxima at q = "
             f"({top[0, 0]:.4f}, {top[0, 1]:.4f}) and ({top[1, 0]:.4f}, {top[1, 1]:.4f}) rad, fitness "
             f"{fs.maxima[0][2]:.4f} and {fs.maxima[1][2]:.4f}; half-angle IK: elbow up ({ik.elbow_up[0]:.4f}, "
             f"{ik.elbow_up[1]:.4f}), elbow down ({ik.elbow_down[0]:.4f}, {ik.elbow_down[1]:.4f}), "
             f"{cells(ik.elbow_up):.2f} and {cells(ik.elbow_down):.2f} cells away. ")
    if rest:
        notes += (f"{len(rest)} further, weak local maxima (fitness <= {max(rest):.3f}) lie where Po is "
                  f"{min(rest_po):.2f}-{max(rest_po):.2f}, i.e. at the edge of the contact zone "
                  f"(beta (s - r) = {f.beta * (f.s - f.r):.2f}), where the slope of Po jumps from beta to m.")
    return fig, notes


# --------------------------------------------------------------------- fig 5
@item("p000", "fig", 5, "cspace_3dof",
      "(a) A three-link arm with three static obstacles; (b) the three forbidden regions they make in the "
      "3-D C-space.")
def fig05_cspace_3dof(quick=False):
    sc = P000.cspace3()
    arm = sc["arm"]
    n = 32 if quick else sc["resolution"]
    q = core.cspace_axis(n)
    M = core.cspace_map(arm, segments=sc["segments"], circles=sc["circles"], clearance=sc["clearance"],
                        resolution=n)
    fig = _figure(quick)
    x0, x1, y0, y1 = sc["domain"]
    a = fig.axes(rect=(0.06, 0.2, 0.36, 0.36 * fig.width / fig.height), xlim=(x0, x1), ylim=(y0, y1),
                 title="(a) workspace", xlabel="x", ylabel="y", grid=True)
    th = np.linspace(-np.pi, np.pi, 200)
    a.line(np.c_[arm.reach * np.cos(th), arm.reach * np.sin(th)], color="gray", width=1.0, style="dotted",
           label="reach")
    # each obstacle in the colour of its C-space region in (b)
    colours = [(0.85, 0.3, 0.25), (0.25, 0.55, 0.85), (0.3, 0.7, 0.35)]
    nseg = len(sc["segments"])
    for k, s in enumerate(np.asarray(sc["segments"], float).reshape(-1, 4)):
        a.line(s.reshape(2, 2), color=colours[k], width=5.0, label="obstacles" if k == 0 else None)
    for k, c in enumerate(np.asarray(sc["circles"], float).reshape(-1, 3)):
        a.circle(c[:2], c[2], fill=colours[nseg + k] + (1.0,), edge="k", width=1.5)
    poses = [q_ for q_ in ((0.5, 0.2, 0.3), (-0.6, 0.5, 0.6), (2.4, 0.5, 0.4), (0.3, 0.9, 1.2))
             if _free(arm, q_, sc["segments"], sc["circles"])][:3]
    for k, (qq, col) in enumerate(zip(poses, ("C4", "C5", "C7"))):  # colours no region uses
        _draw_arm(a, arm, qq, col, "free poses" if k == 0 else None)
    a.legend()
    b = fig.axes3d(rect=(0.46, 0.0, 0.54, 1.0), xlim=(-np.pi, np.pi), ylim=(-np.pi, np.pi), zlim=(-np.pi, np.pi),
                   elev=25.0, azim=-60.0, title="(b) C-space obstacles", xlabel="q1", ylabel="q2", zlabel="q3")
    parts = [dict(segments=sc["segments"][k:k + 1]) for k in range(len(sc["segments"]))]
    parts += [dict(circles=sc["circles"][k:k + 1]) for k in range(len(sc["circles"]))]
    counts = []
    for col, part in zip(colours, parts):
        Mk = core.cspace_map(arm, clearance=sc["clearance"], resolution=n, **part)
        counts.append(int(Mk.sum()))
        b.voxels(q, q, q, Mk, color=col)
    notes = (f"Links of 0.7 (docs/models/p000.md choice); obstacles (our choice) 1.5 from the base at -70, 0 and 70 "
             f"degrees: a segment of length 0.4 and two circles of radius 0.2. {n}^3 voxels, {int(M.sum())} forbidden "
             f"({100 * M.mean():.1f} %), one colour per obstacle, the same in (a) and (b) ({', '.join(map(str, counts))} voxels); "
             "no configuration touches two obstacles, so the regions are separate.")
    return fig, notes
