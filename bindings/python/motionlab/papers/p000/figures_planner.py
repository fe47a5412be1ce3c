"""Paper 000, the fuzzy-GA planner for two arms: figures 12-14 and tables 3 and 5.

Our planner's times are wall-clock seconds measured here, on this machine,
in C++; the paper's are MATLAB seconds from about 2006. Only the orders of
magnitude compare, and the segment counts (steps of at most dq_max per joint).

>>> from motionlab.papers.p000 import figures_planner as p000_planner
>>> t = p000_planner.table05_dynamic(quick=True)
>>> [(r[0], r[1]) for r in t.rows][:2]
[('7dof dynamic I', 'paper'), ('7dof dynamic I', 'enhanced')]
"""
from __future__ import annotations

import time

import numpy as np

from ... import _core as core
from . import scenario, tasks
from ...figures import Table, claims, item
from ...figures.style import mark_goal, rounded

_P000 = scenario


def _size(quick):
    return (512, 384) if quick else (1024, 768)


def _draw_cell(ax, case, q_a, q_b, color_a="C0", color_b="C1", width=3.0, label=True, style="solid"):
    pa = case.cell.arm_a.fk(q_a)
    pb = case.cell.arm_b.fk(q_b)
    ax.line(pa, color=color_a, width=width, style=style, label="arm A" if label else None)
    ax.line(pb, color=color_b, width=width, style=style, label="arm B" if label else None)
    ax.markers(pa[:-1], color=color_a, size=6, shape="o")
    ax.markers(pb[:-1], color=color_b, size=6, shape="o")


def _limits(case):
    xb = case.cell.arm_b.base[0]
    reach = case.cell.arm_a.reach
    return (-reach - 0.2, xb + 0.3), (-reach - 0.2, reach + 0.2)


def _tip_path(arm, Q):
    return np.array([arm.end_effector(q) for q in Q])


def _plan(case, seed=0, **kw):
    # One run, timed (the figures draw single runs beside the sweep's tables).
    t0 = time.perf_counter()
    r = core.plan_fugatp(case.cell, case, seed=seed, **kw)
    return r, time.perf_counter() - t0


# -------------------------------------------------------------------- fig 12
def _median_seed(df, dof, mode, name, config):
    """The seed whose segment count is the median of the reached runs (the
    representative run), or the first seed when none reached."""
    d = df[(df["dof"] == dof) & (df["kind"] == mode) & (df["case"] == name) & (df["config"] == config)]
    ok = d[d["reached"]].sort_values(["segments", "seed"])
    if not len(ok):
        return int(d["seed"].min())
    return int(ok.iloc[(len(ok) - 1) // 2]["seed"])


@item("p000", "fig", 12, "planner_step",
      "One step of the planner: the arm's current pose, the GA's estimate of the next pose, and the pose "
      "after the fuzzy correction, which moves the links away from the other arm.")
def fig12_planner_step(quick=False):
    from ... import render

    case = _P000.case("3dof", "static", "II")
    seed = _median_seed(sweep(quick), "3dof", "static", "II", "paper")
    r, _ = _plan(case, seed=seed, variant="paper")
    # The segment whose fuzzy correction is largest shows the units at work.
    k = int(np.argmax(np.abs(r.dq_fuzzy_a).sum(axis=1)))
    q = r.q_a[k]
    q_ga = q + r.dq_ga_a[k]
    q_new = r.q_a[k + 1]
    arm = case.cell.arm_a
    P0, Pg, Pn = arm.fk(q), arm.fk(q_ga), arm.fk(q_new)
    pb = case.cell.arm_b.fk(r.q_b[k])
    w, h = _size(quick)
    fig = render.Figure(width=w, height=h)
    # Left: the whole cell (arm B from its base at x = 3.6 to its tip inside the frame).
    ax = fig.axes(rect=(0.06, 0.12, 0.5, 0.76), xlim=(-0.4, 3.9), ylim=(-1.6, 2.3),
                  title=f"3-dof II, paper variant, seed {seed}, segment {k}",
                  xlabel="x", ylabel="y", equal_aspect=True, grid=True)
    ax.line(pb, color="C1", width=4.0, label="arm B (frozen)")
    ax.markers(pb[:-1], color="C1", size=6, shape="o")
    ax.line(P0, color="C0", width=3.0, label="A: current pose")
    ax.line(Pg, color="C3", width=2.0, style="dashed", label="A: GA estimate")
    ax.line(Pn, color="C2", width=2.5, label="A: after fuzzy correction")
    ax.markers(np.asarray([case.goal_a]), color="C0", size=14, shape="*", label="goal of A")
    ax.markers(np.asarray([case.goal_b]), color="C1", size=14, shape="*", label="goal of B (reached)")
    ax.legend()
    # Right: zoom on the links the units corrected; arrows from the GA's joint
    # positions to the corrected ones, each joint's correction in degrees.
    pts = np.vstack([Pg[1:], Pn[1:]])
    cx, cy = pts.mean(axis=0)
    half = max(0.35, 0.6 * float(np.ptp(pts, axis=0).max()))
    ax2 = fig.axes(rect=(0.64, 0.12, 0.34, 0.76), xlim=(cx - half, cx + half), ylim=(cy - half, cy + half),
                   title="zoom", xlabel="x", ylabel="y", equal_aspect=True, grid=True)
    ax2.line(pb, color="C1", width=4.0)
    ax2.line(P0, color="C0", width=2.0)
    ax2.line(Pg, color="C3", width=2.0, style="dashed")
    ax2.line(Pn, color="C2", width=2.5)
    ax2.quiver(Pg[1:], Pn[1:] - Pg[1:], color="k", scale=1.0, width=1.5, head=0.06,
               label="fuzzy correction")
    d = np.degrees
    for j in range(arm.n):  # at each joint: its correction
        x, y = Pn[j]
        ax2.text(float(x), float(y), f"  dq{j + 1} {d(r.dq_fuzzy_a[k][j]):+.1f} deg", size=12, color="C2")
    ax2.legend()
    notes = (f"Paper variant (GA on eq. 4 plus the fuzzy units), 3-dof static case II, seed {seed}: the run "
             f"with the median segment count ({r.segments}) of the reached seeds of table 3; segment {k}, the one "
             f"with the largest fuzzy correction. GA increment {np.round(d(r.dq_ga_a[k]), 2).tolist()} deg, "
             f"fuzzy correction {np.round(d(r.dq_fuzzy_a[k]), 2).tolist()} deg (kappa = 1: joint 1 carries the "
             f"corrections of the distal units too), applied {np.round(d(r.dq_a[k]), 2).tolist()} deg; link-link "
             f"distance after the step {r.min_distance[k]:.3f} (r = {r.r:g}). Arrows: where the correction moves "
             f"the joints of the GA's estimate.")
    return fig, notes


# -------------------------------------------------------------------- fig 13
@item("p000", "fig", 13, "static_case_III",
      "7-dof static case III: the path of arm A around the frozen arm B, and the joint angle profiles.")
def fig13_static_case_III(quick=False):
    from ... import render

    case = _P000.case("7dof", "static", "III")
    r, _ = _plan(case, seed=0)
    w, h = _size(quick)
    fig = render.Figure(width=w, height=h)
    xl, yl = _limits(case)
    ax = fig.axes(rect=(0.06, 0.1, 0.46, 0.8), xlim=xl, ylim=yl, title=f"7-dof static III ({r.status.name}, "
                  f"{r.segments} segments)", xlabel="x", ylabel="y", equal_aspect=True, grid=True)
    n = r.segments
    for j, i in enumerate(np.linspace(0, n, 6 if quick else 9).astype(int)):
        ax.line(case.cell.arm_a.fk(r.q_a[i]), color="C0", width=1.5 if 0 < i < n else 3.0,
                label="arm A (snapshots)" if j == 0 else None)
    ax.line(case.cell.arm_b.fk(r.q_b[0]), color="C1", width=3.0, label="arm B (frozen)")
    ax.line(_tip_path(case.cell.arm_a, r.q_a), color="C3", width=2.0, label="tip path")
    mark_goal(ax, case.goal_a)
    ax.legend()
    tr = r.trajectory(dt=0.05)
    qdeg = np.degrees(tr.q[:, :7])
    ax2 = fig.axes(rect=(0.6, 0.1, 0.37, 0.8), xlim=(0, float(tr.times[-1])),
                   ylim=(float(qdeg.min()) - 5, float(qdeg.max()) + 5), title="joint angles of A (deg)",
                   xlabel="t (s), dt = 0.05 s per segment", ylabel="q", grid=True)
    for j in range(7):
        ax2.line(np.c_[tr.times, qdeg[:, j]], color=f"C{j}", width=2.0, label=f"q{j + 1}")
    ax2.legend(loc="best")
    notes = (f"Seed 0: {r.segments} segments (paper 165), smallest link-link distance {r.min_distance.min():.3f} "
             f"(r = {r.r:g}), final error {r.error_a[-1]:.4f}.")
    return fig, notes


# -------------------------------------------------------------------- fig 14
@item("p000", "fig", 14, "dynamic_case_I",
      "7-dof dynamic case I: both arms move at once and pass each other; snapshots along the motion.")
def fig14_dynamic_case_I(quick=False):
    from ... import render

    case = _P000.case("7dof", "dynamic", "I")
    r, _ = _plan(case, seed=0)
    w, h = _size(quick)
    fig = render.Figure(width=w, height=h)
    xl, yl = (-0.5, 6.3), (-3.0, 3.0)
    n = r.segments
    picks = np.linspace(0, n, 4).astype(int)
    tips_a = _tip_path(case.cell.arm_a, r.q_a)
    tips_b = _tip_path(case.cell.arm_b, r.q_b)
    for j, i in enumerate(picks):
        col, row = j % 2, j // 2
        ax = fig.axes(rect=(0.05 + 0.48 * col, 0.53 - 0.46 * row, 0.42, 0.4), xlim=xl, ylim=yl,
                      title=f"segment {i} of {n}", equal_aspect=True, grid=True)
        if i > 0:  # the tip paths so far
            ax.line(tips_a[: i + 1], color="C0", width=1.0, style="dotted")
            ax.line(tips_b[: i + 1], color="C1", width=1.0, style="dotted")
        _draw_cell(ax, case, r.q_a[i], r.q_b[i], label=(j == 0))
        # goals: black stars (figures/style.py) ringed in their arm's colour
        # (no legend entry: a legend would show two identical black stars)
        mark_goal(ax, case.goal_a, label=None, size=13, halo="C0")
        mark_goal(ax, case.goal_b, label=None, size=13, halo="C1")
        if j == 0:
            ax.legend()
    notes = (f"Seed 0: {r.status.name} after {n} segments (paper 71); smallest link-link distance "
             f"{r.min_distance.min():.3f} (r = {r.r:g}). Stars: the goals, ringed in their arm's colour (A blue, B orange).")
    return fig, notes


# ------------------------------------------------------------------- tables
VARIANTS = ("paper", "enhanced")


def sweep(quick=False):
    """Every case of tables 1, 2 and 4 with both variants (and the paper
    variant without the fuzzy units, the ablation) over seeds 0..29 (0 in
    quick form): one data frame, computed once per figure run so that the
    tables, the claims and lesson 03 read the same runs.

    >>> df = sweep(quick=True)
    >>> sorted(df["config"].unique())
    ['enhanced', 'paper', 'paper, no fuzzy']
    """
    from ...figures import shared

    def compute():
        # The seeds of every case run as one sweep (motionlab.experiments), in
        # a process pool when MOTIONLAB_WORKERS (the figure command's
        # --workers) asks.
        from ... import experiments as ex

        seeds = 1 if quick else 30
        cfgs = [("paper", {"variant": "paper"}), ("enhanced", {"variant": "enhanced"}),
                ("paper, no fuzzy", {"variant": "paper", "fuzzy": False})]
        frames = []
        for label, opts in cfgs:
            g = ex.Grid([dict(dof=dof, kind=mode, case=name, **opts) for dof, mode, name in _P000.cases()])
            d = ex.run(tasks.fugatp_case, g, seeds=seeds, n_workers=ex.default_workers(), progress=False,
                       raise_errors=True)
            d["config"] = label
            frames.append(d)
        import pandas as pd

        out = pd.concat(frames, ignore_index=True)
        out.attrs["seeds"] = seeds
        return out

    return shared(("p000", "sweep", quick), compute)


def case_stats(df, dof, mode, name, config):
    """Reached count, seeds, per-route (share of reached runs, median
    segments over the reached runs of that route), median seconds per
    segment (all runs) and median total seconds (reached runs) of one case."""
    d = df[(df["dof"] == dof) & (df["kind"] == mode) & (df["case"] == name) & (df["config"] == config)]
    ok = d[d["reached"]]
    routes = []
    for route, g in ok.groupby("route"):
        routes.append((route, len(g) / len(ok), int(np.median(g["segments"]))))
    routes.sort(key=lambda t: -t[1])
    return {"reached": int(len(ok)), "seeds": int(len(d)), "routes": routes,
            "median": int(np.median(ok["segments"])) if len(ok) else None,
            "s_per_segment": float(np.median(d["s_per_segment"])),
            "seconds": float(np.median(ok["seconds"])) if len(ok) else float("nan"),
            "min_distance": float(d["min_distance"].min()),
            "max_correction_deg": float(d["max_correction_deg"].max())}


def _segments_text(st):
    if not st["routes"]:
        return "-"
    if len(st["routes"]) == 1:
        return str(st["routes"][0][2])
    # Two ways round B: each mode with its share (a median across both would describe no run).
    return " / ".join(f"{m} ({share:.0%} {route})" for route, share, m in st["routes"])


def _route_cells(st):
    """Major and minor route of the reached runs: name, share, median
    segments; blanks where a route is missing."""
    cells = []
    for k in range(2):
        if k < len(st["routes"]):
            route, share, med = st["routes"][k]
            cells += [route, rounded(share, 2), med]
        else:
            cells += ["", "", ""]
    return cells


def _rows(keys, quick):
    df = sweep(quick)
    seeds = df.attrs["seeds"]
    rows = []
    for dof, mode, name in keys:
        case = _P000.case(dof, mode, name)
        p = case.paper
        for v in VARIANTS:
            st = case_stats(df, dof, mode, name, v)
            # One median only where the reached runs take one route: across
            # two routes it would describe no run (the route columns have each).
            single = st["median"] if len(st["routes"]) == 1 else ""
            rows.append([case.name, v, st["reached"], st["seeds"], rounded(st["reached"] / st["seeds"], 3), single,
                         *_route_cells(st), rounded(st["seconds"], 4), rounded(1e3 * st["s_per_segment"], 3),
                         rounded(st["min_distance"], 3), p["segments"], float(p["seconds"]), p["per_segment"]])
    return rows, seeds, df


_COLUMNS = ["case", "variant", "reached_count", "runs_count", "reached_fraction", "segments_median_count",
            "route_major", "route_major_fraction", "segments_route_major_count", "route_minor",
            "route_minor_fraction", "segments_route_minor_count", "time_total_median_s",
            "time_per_segment_median_ms", "link_distance_min_m", "paper_segments_count", "paper_time_total_s",
            "paper_time_per_segment_s"]
_TIME_NOTE = ("Seeds 0..{n}. Segments: medians over the reached runs only; the reached runs can take two "
              "ways round arm B (told apart by the way A's shoulder turns, cw / ccw): each route's median is "
              "given with its share of the reached runs, and segments_median_count only where all reached runs "
              "took one route. Total time: median of the reached runs; time per segment: median over all runs. Ours are wall-clock seconds of the C++ planner on this machine "
              "(2 shared cores), the paper's MATLAB seconds from about 2006. A segment moves each joint of the "
              "GA step by at most dq_max (3 deg for 3 dof, 1 deg for 7); the paper variant's fuzzy correction "
              "comes on top (up to {corr:.0f} deg on one joint in one segment here). Variant paper: the GA on "
              "eq. 4 alone plus the fuzzy units (kappa = 1, correction gain 4, s = 0.35, docs/models/p000.md); "
              "enhanced: with our additions (GA obstacle term, detour, gate, fade, escape, contact guard).")


def _per_segment_note(df):
    out = []
    for v in VARIANTS:
        d = df[(df["config"] == v) & (df["dof"] == "7dof")]
        st = float(np.median(d[d["kind"] == "static"]["s_per_segment"]))
        dy = float(np.median(d[d["kind"] == "dynamic"]["s_per_segment"]))
        out.append(f"{v} {1e3 * st:.2f} ms static vs {1e3 * dy:.2f} ms dynamic ({dy / st:.1f}x)")
    return ("Time per segment, 7 dof, median: " + "; ".join(out) +
            " (the paper: 0.19-0.20 s in both, as if a dynamic segment cost no more though it plans two arms).")


@item("p000", "table", 3, "static",
      "Static cases (arm B frozen): segments, total time and time per segment; 3-dof I 63/9/0.14, "
      "II 61/17/0.28, III 50/7/0.14; 7-dof I 182/36/0.20, II 177/34/0.19, III 165/31/0.19, IV 199/40/0.20, "
      "V 170/35/0.20.")
def table03_static(quick=False):
    keys = [k for k in _P000.cases() if k[1] == "static"]
    rows, seeds, df = _rows(keys, quick)
    corr = float(df[df["config"] == "paper"]["max_correction_deg"].max())
    notes = _TIME_NOTE.format(n=seeds - 1, corr=corr) + " " + _per_segment_note(df)
    bad = [f"{r[0]} ({r[2]}/{r[3]})" for r in rows if r[1] == "paper" and r[2] < 0.9 * r[3]]
    if bad:
        notes += (" The paper variant misses 90 % in " + ", ".join(bad) + ": the greedy eq. 4 step drives the "
                  "arm over B's links, where the units hold it at the edge of their zone (it would have to go "
                  "round B's free tip, away from its goal first).")
    return Table(_COLUMNS, rows, None, notes)


@item("p000", "table", 5, "dynamic",
      "Dynamic cases (both arms move): segments, total time and time per segment; I 71/14/0.20, "
      "II 128/26/0.20, III 138/27/0.20 (the paper labels the last two rows III and III).")
def table05_dynamic(quick=False):
    keys = [k for k in _P000.cases() if k[1] == "dynamic"]
    rows, seeds, df = _rows(keys, quick)
    corr = float(df[df["config"] == "paper"]["max_correction_deg"].max())
    notes = _TIME_NOTE.format(n=seeds - 1, corr=corr) + " " + _per_segment_note(df)
    # The ratio to the paper's segments, per variant and case, from this run.
    ratios = []
    for dof, mode, name in keys:
        case = _P000.case(dof, mode, name)
        for v in VARIANTS:
            st = case_stats(df, dof, mode, name, v)
            if st["median"] is not None:
                ratios.append((st["median"] / case.paper["segments"], v, case.name))
    if ratios:
        top = max(ratios)
        notes += (f" The largest ratio to the paper's segments is {top[0]:.2f}x ({top[1]}, {top[2]}); "
                  + ", ".join(f"{n.split()[-1]} {v} {x:.2f}x" for x, v, n in ratios) + ".")
    return Table(_COLUMNS, rows, None, notes)


# ------------------------------------------------------------------- claims
def _verdict_segments(st, paper):
    if st["median"] is None:
        return "does not hold", "no seed reached"
    lo, hi = min(m for _, _, m in st["routes"]), max(m for _, _, m in st["routes"])
    ratio_lo, ratio_hi = lo / paper, hi / paper
    ok = st["reached"] >= 0.9 * st["seeds"]
    if ok and max(abs(np.log(ratio_lo)), abs(np.log(ratio_hi))) <= np.log(1.5):
        return "holds", ""
    why = []
    if not ok:
        why.append(f"reached in {st['reached']}/{st['seeds']} seeds")
    if max(ratio_hi, 1 / ratio_lo) > 1.5:
        why.append(f"median {ratio_lo:.2f}-{ratio_hi:.2f}x the paper's" if lo != hi else
                   f"median {ratio_lo:.2f}x the paper's")
    return "partly", "; ".join(why)


@claims("p000")
def claims_p000(quick=False):
    """The claims of paper 000 against the runs of tables 3 and 5 (one sweep)
    and the fitness space of fig. 4.

    >>> rows, notes = claims_p000(quick=True)
    >>> any(c.claim.startswith("fuzzy units avoid") for c in rows)
    True
    """
    from ...figures import Claim
    from .figures_cspace import fitness_maxima

    df = sweep(quick)
    out = []
    for dof, mode, name in _P000.cases():
        case = _P000.case(dof, mode, name)
        p = case.paper["segments"]
        st = case_stats(df, dof, mode, name, "paper")
        en = case_stats(df, dof, mode, name, "enhanced")
        verdict, reason = _verdict_segments(st, p)
        if verdict == "does not hold":
            reason = (f"paper variant: 0/{st['seeds']} reached: the greedy step stalls against the other arm, "
                      f"which the units keep at >= {st['min_distance']:.2f}; enhanced: {en['reached']}/{en['seeds']}, "
                      f"{_segments_text(en)}")
        elif reason:
            reason = "paper variant " + reason + f"; enhanced {en['reached']}/{en['seeds']}, {_segments_text(en)}"
        out.append(Claim(claim=f"{case.name}: trajectory segments", paper=str(p),
                         ours=f"paper variant {st['reached']}/{st['seeds']} reached, {_segments_text(st)}",
                         verdict=verdict, reason=reason))
    # Time per segment: the paper's MATLAB 0.14-0.28 s; ours in C++.
    per = {v: df[df["config"] == v]["s_per_segment"] for v in VARIANTS}
    d7 = df[(df["dof"] == "7dof") & (df["config"] == "paper")]
    st7, dy7 = (float(np.median(d7[d7["kind"] == k]["s_per_segment"])) for k in ("static", "dynamic"))
    out.append(Claim(claim="time per segment", paper="0.14-0.28 s (MATLAB, ca. 2006)",
                     ours=f"paper variant median {1e3 * float(np.median(per['paper'])):.2f} ms, enhanced "
                          f"{1e3 * float(np.median(per['enhanced'])):.2f} ms (C++)",
                     verdict="holds" if float(np.median(per["paper"])) < 0.28 else "does not hold",
                     reason="" if float(np.median(per["paper"])) < 0.28 else "slower than the paper"))
    out.append(Claim(claim="time per segment the same in static and dynamic cases (7 dof)",
                     paper="0.19-0.20 s static, 0.20 s dynamic",
                     ours=f"paper variant {1e3 * st7:.2f} ms static, {1e3 * dy7:.2f} ms dynamic",
                     verdict="holds" if dy7 < 1.25 * st7 else "partly",
                     reason="" if dy7 < 1.25 * st7 else
                     f"a dynamic segment plans two arms and costs {dy7 / st7:.1f}x a static one"))
    # The units are the avoidance: without them the paper variant collides where the arms meet.
    meet, hold = [], []
    for dof, mode, name in _P000.cases():
        off = case_stats(df, dof, mode, name, "paper, no fuzzy")
        on = case_stats(df, dof, mode, name, "paper")
        if off["reached"] == 0:
            meet.append(f"{_P000.case(dof, mode, name).name} {on['reached']}/{on['seeds']} vs 0/{off['seeds']}")
        else:
            hold.append(f"{_P000.case(dof, mode, name).name} ({off['reached']}/{off['seeds']} without units)")
    dmin = min(case_stats(df, *k, "paper")["min_distance"] for k in _P000.cases())
    out.append(Claim(claim="fuzzy units avoid the other arm", paper="the units move the links away; no collision",
                     ours=(f"paper variant, reached with vs without units: " + "; ".join(meet) +
                           f"; with units the link-link distance never fell below {dmin:.3f} (r = 0.1)"),
                     verdict="holds" if dmin > 0.1 else "partly",
                     reason="" if dmin > 0.1 else f"a run with the units came within {dmin:.3f} < r"))
    # Fitness maxima vs the half-angle IK (fig. 4).
    sc, fs, ik, n, top, cells = fitness_maxima(quick)
    cu, cd = cells(ik.elbow_up), cells(ik.elbow_down)
    out.append(Claim(claim="fitness-space maxima are the IK solutions (fig. 4)", paper="two maxima, elbow up and down",
                     ours=f"two highest maxima {cu:.2f} and {cd:.2f} cells from the half-angle IK ({n} x {n} grid)",
                     verdict="holds" if max(cu, cd) <= 1.0 else "partly",
                     reason="" if max(cu, cd) <= 1.0 else "a maximum lies more than one cell from its IK solution"))
    notes = ("Segment claims judge the paper variant (the paper's structure): holds = reached in >= 90 % of the "
             "seeds and every route's median within 1.5x of the paper's. Cases where the runs without units "
             "still reach: " + (", ".join(hold) if hold else "none") + " (there A can pass B on its far side).")
    return out, notes
