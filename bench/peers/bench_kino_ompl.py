"""Peer benchmark (optional): kinodynamic planning on paper 004 example 2
(``ml.scenarios.p004.example(2)``: 2R arm among three circles), OMPL's
control-based RRT (``ompl.control.RRT``, Python wheels, 2.x API) beside our
basic (Euler) and complementarity RRTs (``ml.KinoRRT``), 50 seeds each.

Same problem for OMPL: state (q, v) in the example's box; the state
propagator is ``ml.propagate(..., method="euler")`` with h = 0.01 (plain
Euler, the code of our basic RRT), a motion that touches a circle is thrown
away (as our basic RRT does); every control is applied for Delta t = 2 s
(20 propagation steps of 0.1 s, min = max duration); the goal region is ours
(|q - q_goal| <= 0.05 and |v - v_goal| <= 0.1, isSatisfied overridden);
velocities are stored scaled by 0.5 so that OMPL's Euclidean metric is our
weighted one (weight 0.25 on v^2); goal bias 0.05. OMPL checks the goal at
the end of every 0.1 s step (intermediate states on), ours every 0.01 s.

Two OMPL input sets: (a) its own, uniform controls in [-u_max, u_max]^2;
(b) ours (the PD pull, +-u_max e_i, one uniform control), encoded as a third
control coordinate that picks the law uniformly. OMPL's RRT applies one
sampled control per extension (its SimpleDirectedControlSampler has k = 1,
and the 2.x Python bindings expose no constructor to raise k); ours tries
each of its 6 inputs and keeps the one ending nearest the random state. OMPL gets a wall-clock limit per run
(5 s; 2 s with --quick); ours a node budget (1000 nodes, 20 000 samples).
Seeds: ours seed = 0..49; OMPL's global RNG is seeded once (ou.RNG.setSeed)
and the runs draw from it in turn. Agreement: the OMPL-side propagation of a
2 s control, composed of 20 steps through the OMPL wrapper, equals one call
of ml.propagate (1e-12), and the goal test is the same predicate.

    python bench/peers/bench_kino_ompl.py [--quick]
"""
import os
import sys
import time

import numpy as np

import _common as C
import motionlab as ml

W = 0.5      # velocity scale in OMPL's state: |dx|^2 = |dq|^2 + 0.25 |dv|^2
STEP = 0.1   # OMPL propagation step, s
SEEDS = 50


class Problem:
    def __init__(self):
        ex = ml.scenarios.p004.example(2)
        self.ex = ex
        self.robot = ex["robot"]
        self.opts = ml.scenarios.p004.planner_options(ex)
        self.h, self.u_max, self.dt = ex["h"], ex["u_max"], ex["dt"]
        self.goal = np.asarray(ex["goal"], float)
        self.Kp, self.Kd = ex["Kp"], ex["Kd"]

    def in_goal(self, x):
        g = self.goal
        return (np.hypot(x[0] - g[0], x[1] - g[1]) <= self.opts["goal_tol"]
                and np.hypot(x[2] - g[2], x[3] - g[3]) <= self.opts["goal_vel_tol"])

    def law(self, c):
        """Keyword arguments of ml.propagate for control c (2 or 3 values)."""
        if len(c) == 2:
            return {"u": [c[0], c[1]]}
        k = min(5, int(c[2]))
        if k == 0:
            return {"q_goal": self.goal[:2], "Kp": self.Kp, "Kd": self.Kd}
        if k <= 4:
            u = np.zeros(2)
            u[(k - 1) // 2] = self.u_max * (1 if k % 2 else -1)
            return {"u": u}
        return {"u": [c[0], c[1]]}

    def euler(self, x, c, duration):
        return ml.propagate(self.robot, x[:2], x[2:], duration=duration, h=self.h, method="euler", **self.law(c))


def ompl_setup(ob, oc, pb, ours_inputs):
    space = ob.RealVectorStateSpace(4)
    b = ob.RealVectorBounds(4)
    lo, hi = np.array(pb.ex["lower"], float), np.array(pb.ex["upper"], float)
    lo[2:] *= W
    hi[2:] *= W
    for i in range(4):
        b.setLow(i, float(lo[i]))
        b.setHigh(i, float(hi[i]))
    space.setBounds(b)
    cs = oc.RealVectorControlSpace(space, 3 if ours_inputs else 2)
    cb = ob.RealVectorBounds(3 if ours_inputs else 2)
    cb.setLow(-pb.u_max)
    cb.setHigh(pb.u_max)
    if ours_inputs:
        cb.setLow(2, 0.0)
        cb.setHigh(2, 6.0)
    cs.setBounds(cb)
    ss = oc.SimpleSetup(cs)
    dim_c = 3 if ours_inputs else 2
    calls = [0.0]

    def prop(start, control, duration, result):
        calls[0] += duration / pb.dt
        x = np.array([start[0], start[1], start[2] / W, start[3] / W])
        p = pb.euler(x, [control[i] for i in range(dim_c)], duration)
        if p.collision:  # thrown away: an invalid state ends the motion
            for i in range(4):
                result[i] = float("nan")
            return
        result[0], result[1] = float(p.q[-1, 0]), float(p.q[-1, 1])
        result[2], result[3] = float(W * p.v[-1, 0]), float(W * p.v[-1, 1])

    def valid(s):
        # Collisions are found by the propagator (NaN state). The box only
        # bounds the sampling, as in ours: leaving it is not a failure.
        return bool(np.isfinite(s[0]))

    ss.setStatePropagator(prop)
    ss.setStateValidityChecker(valid)
    si = ss.getSpaceInformation()
    steps = int(round(pb.dt / STEP))
    si.setPropagationStepSize(STEP)
    si.setMinMaxControlDuration(steps, steps)

    class Goal(ob.GoalState):
        def isSatisfied(self, s, *rest):
            return bool(pb.in_goal([s[0], s[1], s[2] / W, s[3] / W]))

    goal = Goal(si)
    g = space.allocState()
    for i in range(4):
        g[i] = float(pb.goal[i] * (1 if i < 2 else W))
    goal.setState(g)
    goal.setThreshold(pb.opts["goal_tol"])
    start = space.allocState()
    for i in range(4):
        start[i] = float(pb.ex["start"][i] * (1 if i < 2 else W))
    ss.setStartState(start)
    ss.setGoal(goal)
    planner = oc.RRT(si)
    planner.setIntermediateStates(True)
    planner.setGoalBias(0.05)
    ss.setPlanner(planner)
    ss.setup()
    return ss, prop, space, calls


def run(quick=False):
    res = C.result("kinodynamic", "paper 004 example 2: OMPL control RRT vs our basic and complementarity RRTs")
    C.header(res)
    ob, oc, ou = C.optional("ompl.base"), C.optional("ompl.control"), C.optional("ompl.util")
    if None in (ob, oc, ou):
        return C.skip(res, "ompl (Python wheels) is not installed: bash tools/bench_setup.sh")
    res["versions"] = {"ompl": C.version(C.optional("ompl"))}
    ou.setLogLevel(ou.LOG_NONE)
    ou.RNG.setSeed(1)
    pb = Problem()
    seeds = range(8 if quick else SEEDS)
    limit = 2.0 if quick else 5.0

    # Agreement: 20 wrapper steps of 0.1 s == one 2 s propagation.
    ss, prop, space, _ = ompl_setup(ob, oc, pb, False)
    x0 = np.array(pb.ex["start"], float)
    c = next(c for c in ([0.8, -0.6], [-0.8, 0.6], [0.3, 0.3], [-0.3, -0.3], [0.0, 0.0])
             if not pb.euler(x0, c, pb.dt).collision)
    a, b = space.allocState(), space.allocState()
    for i in range(4):
        a[i] = float(x0[i] * (1 if i < 2 else W))
    for _ in range(int(round(pb.dt / STEP))):
        prop(a, c, STEP, b)
        for i in range(4):
            a[i] = b[i]
    p = pb.euler(x0, c, pb.dt)
    ref = np.r_[p.q[-1], W * p.v[-1]]
    diff = float(np.max(np.abs(np.array([a[i] for i in range(4)]) - ref)))
    C.agree(res, f"OMPL wrapper, control {c}: 20 steps of 0.1 s vs one 2 s ml.propagate (max |dx|)", diff, 1e-12)

    def ours(prop_name):
        def go(seed):
            r = ml.KinoRRT(pb.robot, pb.ex["start"], pb.goal, propagation=prop_name, lower=pb.ex["lower"],
                           upper=pb.ex["upper"], seed=seed, **pb.opts).plan()
            ok = r.status.name == "reached"
            if ok:  # the same goal predicate, on our end state
                ok = pb.in_goal(r.path[-1])
            return ok, r.propagations
        return go

    def peer(ours_inputs):
        def go(seed):
            s, _, _, calls = ompl_setup(ob, oc, pb, ours_inputs)
            s.solve(limit)
            ok = bool(s.haveExactSolutionPath())
            if ok:
                st = s.getSolutionPath().getStates()[-1]
                ok = pb.in_goal([st[0], st[1], st[2] / W, st[3] / W])
            return ok, calls[0]
        return go

    tools = {"motionlab KinoRRT basic (Euler)": ours("euler"),
             "motionlab KinoRRT complementarity": ours("complementarity"),
             "OMPL control RRT, uniform controls": peer(False),
             "OMPL control RRT, our input set": peer(True)}
    names = list(tools)
    out = {n: {"ok": [], "time": [], "props": []} for n in names}
    for s in seeds:
        k = s % len(names)
        for n in names[k:] + names[:k]:
            t0 = time.perf_counter()
            ok, props = tools[n](s)
            out[n]["time"].append(time.perf_counter() - t0)
            out[n]["ok"].append(ok)
            out[n]["props"].append(props)
    case = f"example 2, {len(seeds)} seeds"
    for n in names:
        ok = np.array(out[n]["ok"])
        t = np.array(out[n]["time"])
        C.row(res, case, n, t[ok] if ok.any() else None,
              success=f"{ok.sum()}/{len(ok)}", median_time_all_runs=C.fmt_time(C.median(t)),
              median_propagations=f"{np.median(out[n]['props']):.0f}")
    C.ratios(res, baseline_tool_prefix="motionlab KinoRRT basic")
    C.note(res, "median = median wall time of the successful runs; ratio against our basic (Euler) RRT. "
                f"OMPL's failures run to the {limit:g} s limit. OMPL's propagator and goal test are Python "
                "callbacks (one ml.propagate per 0.1 s step), so part of its time is call overhead.")
    C.note(res, "propagations: inputs applied for 2 s (accepted or not); OMPL's 0.1 s steps / 20.")
    return res


def main():
    C.cli(run)
    # ompl's nanobind module reports (harmless) leaked objects at interpreter
    # exit; leave without the final garbage collection so the output stays clean.
    sys.stdout.flush()
    os._exit(0)


if __name__ == "__main__":
    sys.exit(main())
