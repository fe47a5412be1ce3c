"""Every stochastic entry point repeats itself bit for bit across processes.

Each case below runs a small problem with a seed and reduces the whole
result to a SHA-256 digest (arrays by dtype, shape and raw bytes, floats by
``float.hex``, statuses by name; wall-clock fields are left out). Two fresh
interpreters compute every digest for two seeds; the digests for one seed
must agree between the processes and differ between the seeds. A last test
lists every public callable that takes a ``seed`` and fails if one of them
has no case here.
"""
import hashlib
import importlib
import inspect
import json
import os
import pkgutil
import re
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest

import motionlab as ml
from motionlab.papers.p003 import runner as p003

ROOT = Path(__file__).resolve().parents[2]
SEEDS = (3, 11)

# Result fields that measure the machine, not the algorithm.
# "seed" is left out too: a result that merely echoes its seed must not pass
# the different-seeds test on that alone.
IGNORED = {"cpu", "cpu_time", "planning_time", "seconds", "s_per_segment", "wall_time", "elapsed", "seed"}


def digest(obj) -> str:
    h = hashlib.sha256()
    _feed(h, obj, 0)
    return h.hexdigest()


def _feed(h, obj, depth):
    if depth > 6:
        raise RuntimeError("result nested too deeply to digest")
    if obj is None or isinstance(obj, (bool, int, str)):
        h.update(repr(obj).encode())
    elif isinstance(obj, float):
        h.update(obj.hex().encode())
    elif isinstance(obj, np.ndarray):
        h.update(f"{obj.dtype.str}{obj.shape}".encode())
        h.update(np.ascontiguousarray(obj).tobytes())
    elif isinstance(obj, np.generic):
        _feed(h, obj.item(), depth)
    elif isinstance(obj, (list, tuple)):
        h.update(f"[{len(obj)}".encode())
        for x in obj:
            _feed(h, x, depth + 1)
    elif isinstance(obj, dict):
        for k in sorted((k for k in obj if k not in IGNORED), key=str):
            h.update(str(k).encode())
            _feed(h, obj[k], depth + 1)
    elif hasattr(obj, "name") and hasattr(obj, "value") and type(obj).__module__.startswith("motionlab"):
        h.update(f"enum:{obj.name}".encode())  # a py::enum_ status
    else:
        names = [n for n in dir(obj) if not n.startswith("_") and n not in IGNORED]
        h.update(type(obj).__name__.encode())
        for n in names:
            v = getattr(obj, n)
            if callable(v):
                continue
            h.update(n.encode())
            _feed(h, v, depth + 1)


# ---- the cases: name -> function(seed) returning the full result --------------


def _ga_binary(seed):
    return ml.GA.binary(4, 8, 0.02, generations=15).run(ml.Rastrigin(4), seed=seed)


def _ga_real(seed):
    return ml.GA.real([-2] * 3, [2] * 3, generations=15).run(ml.Rastrigin(3), seed=seed)


def _ga_seed_option(seed):
    return ml.GA.real([-2] * 3, [2] * 3, generations=10, seed=seed).run(ml.Sphere(3))


def _ga_python_cost(seed):
    return ml.GA.real([-2] * 2, [2] * 2, generations=8).run(lambda X: (X**2).sum(axis=1), seed=seed)


def _cuckoo(cls):
    def run(seed):
        return getattr(ml, cls)([-5] * 3, [5] * 3, max_iterations=8).run(ml.Rastrigin(3), seed=seed)
    return run


def _cuckoo_seed_option(seed):
    return ml.EMCOA([-5] * 2, [5] * 2, max_iterations=5, seed=seed).run(ml.Sphere(2))


def _plan_gradient(seed):
    # A goal behind a close pair of obstacles: descent stalls, the seeded
    # random walks get it out.
    f = ml.PotentialField(goal=[100, 100], obstacles=[[50, 45], [45, 50]])
    return ml.plan_gradient(f, [0, 0], escape=True, seed=seed, max_iterations=3000)


def _plan_arm_trajectory(seed):
    arm = ml.PlanarArm([60.0, 60.0], base=(100.0, 0.0))
    f = ml.PotentialField(goal=[100, 100], obstacles=[[50, 45], [45, 50]])
    return ml.plan_arm_trajectory(arm, f, [0, 0], escape=True, seed=seed, max_iterations=3000)


def _plan_fugatp(seed):
    case = ml.scenarios.p000.case("3dof", "static", "I")
    return ml.plan_fugatp(case.cell, case, seed=seed, max_segments=40)


def _lidar(seed):
    sc = ml.scenarios.p003.scenario("C")
    lid = ml.Lidar(noise_sigma=0.02, seed=seed)
    first = lid.scan(sc.world, (*sc.start, 0.0))
    second = lid.scan(sc.world, (*sc.start, 0.5))
    lid.reset(seed + 1000)
    return [first, second, lid.scan(sc.world, (*sc.start, 0.0))]


def _navigate(seed):
    sc = ml.scenarios.p003.scenario("C")
    return ml.navigate(sc.world, sc.map, sc.start, sc.goal, planner="emcoa", seed=seed,
                       lidar=ml.Lidar(noise_sigma=0.02, seed=seed), max_time=20.0)


def _kino_rrt(propagation):
    def run(seed):
        ex = ml.scenarios.p004.example(2)
        kw = dict(max_nodes=25, **ml.scenarios.p004.rrt_options(ex, dt=0.5))
        kw["propagation"] = propagation
        return ml.KinoRRT(ex["robot"], ex["start"], ex["goal"], seed=seed, **kw).plan()
    return run


def _plan_global(method):
    def run(seed):
        over = {"astar": {}, "astar_length": {}, "ga": {"generations": 6}}.get(method, {"max_iterations": 6})
        return p003.plan_global("two_walls", method, seed, **over)
    return run


def _run_once(seed):
    return p003.run_once("u_shape", "coa", seed)


def _experiment_task(name, **kw):
    def run(seed):
        import motionlab.experiments as ex
        return getattr(ex, name)(seed=seed, **kw)
    return run


CASES = {
    "GA.binary.run": _ga_binary,
    "GA.real.run": _ga_real,
    "GA(seed=).run": _ga_seed_option,
    "GA.run(python cost)": _ga_python_cost,
    "COA.run": _cuckoo("COA"),
    "MCOA.run": _cuckoo("MCOA"),
    "EMCOA.run": _cuckoo("EMCOA"),
    "EMCOA(seed=).run": _cuckoo_seed_option,
    "plan_gradient(escape)": _plan_gradient,
    "plan_arm_trajectory(escape)": _plan_arm_trajectory,
    "plan_fugatp": _plan_fugatp,
    "Lidar(noise).scan/reset": _lidar,
    "navigate(emcoa, noisy lidar)": _navigate,
    "KinoRRT(complementarity).plan": _kino_rrt("complementarity"),
    "KinoRRT(euler).plan": _kino_rrt("euler"),
    **{f"p003.plan_global({m})": _plan_global(m) for m in p003.METHODS},
    "p003.run_once": _run_once,
    "experiments.p003_global_plan": _experiment_task("p003_global_plan", scenario="two_walls",
                                                     algorithm="emcoa", max_iterations=6),
    "experiments.p000_fugatp_case": _experiment_task("p000_fugatp_case", dof="3dof", kind="static",
                                                     case="I", max_segments=40),
    "experiments.p004_rrt": _experiment_task("p004_rrt", example=2, dt=0.5, budget=25),
}

# The public callables (module.qualname) each case exercises with its seed.
COVERS = {
    "GA.run": ["GA.binary.run", "GA.real.run", "GA(seed=).run", "GA.run(python cost)"],
    "COA.run": ["COA.run"],
    "MCOA.run": ["MCOA.run"],
    "EMCOA.run": ["EMCOA.run", "EMCOA(seed=).run"],
    "plan_gradient": ["plan_gradient(escape)"],
    "plan_arm_trajectory": ["plan_arm_trajectory(escape)"],
    "plan_fugatp": ["plan_fugatp"],
    "Lidar.__init__": ["Lidar(noise).scan/reset"],
    "Lidar.reset": ["Lidar(noise).scan/reset"],
    "navigate": ["navigate(emcoa, noisy lidar)"],
    "KinoRRT.__init__": ["KinoRRT(complementarity).plan", "KinoRRT(euler).plan"],
    "p003.plan_global": [f"p003.plan_global({m})" for m in p003.METHODS],
    "p003.run_once": ["p003.run_once"],
    **{f"experiments.{t}": [f"experiments.{t}"]
       for t in ("p003_global_plan", "p000_fugatp_case", "p004_rrt")},
}
# Callables with a `seed` that are not stochastic entry points.
NOT_STOCHASTIC = {
    "p003.GlobalPlanResult": "a result record that stores the seed it was run with",
    "p003.GlobalPlanResult.__init__": "the same record's constructor",
}


def _child():
    """Runs in the subprocess: prints {case: [digest(seed) for seed in SEEDS]}."""
    out = {}
    for name, fn in CASES.items():
        out[name] = [digest(fn(s)) for s in SEEDS]
    print(json.dumps(out))


def _run_child():
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(ROOT / "bindings" / "python"), str(Path(__file__).parent)]))
    env.pop("PYTHONHASHSEED", None)  # each interpreter picks its own hash seed
    r = subprocess.run([sys.executable, "-c", "import test_determinism as t; t._child()"], env=env,
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-3000:]
    return json.loads(r.stdout.strip().splitlines()[-1])


@pytest.fixture(scope="module")
def two_processes():
    with ThreadPoolExecutor(2) as ex:
        return list(ex.map(lambda _: _run_child(), range(2)))


@pytest.mark.parametrize("case", list(CASES))
def test_same_seed_same_bits_across_processes(two_processes, case):
    a, b = two_processes
    assert a[case] == b[case], f"{case}: seeds {SEEDS} gave different results in two processes"


# A* takes a seed only to share plan_global's signature: the seed must not matter.
SEED_IGNORED = {"p003.plan_global(astar)", "p003.plan_global(astar_length)"}


@pytest.mark.parametrize("case", list(CASES))
def test_different_seeds_differ(two_processes, case):
    h1, h2 = two_processes[0][case]
    if case in SEED_IGNORED:
        assert h1 == h2, f"{case}: deterministic, yet seeds {SEEDS} gave different results"
    else:
        assert h1 != h2, f"{case}: seeds {SEEDS} gave the same result"


def test_digest_sees_every_bit():
    # The digest is only a valid witness if one changed bit changes it.
    x = np.linspace(0, 1, 5)
    y = x.copy()
    y[2] = np.nextafter(y[2], 2.0)
    assert digest(x) != digest(y) and digest(x) == digest(x.copy())
    assert digest(0.1) != digest(np.nextafter(0.1, 1.0))
    assert digest([x, 1]) != digest([x, 2])


def _has_seed(obj) -> bool:
    try:
        return "seed" in inspect.signature(obj).parameters
    except (TypeError, ValueError):  # pybind11: the signature is the docstring's first line(s)
        head = (getattr(obj, "__doc__", "") or "").split(")")[0]
        return bool(re.search(r"\bseed\s*:", head))


def _public_seeded_callables():
    mods = {"": ml}
    for pkg in (ml, ml.scenarios, ml.figures):
        for info in pkgutil.iter_modules(pkg.__path__):
            if info.name.startswith("_") or info.name == "__main__":
                continue
            full = f"{pkg.__name__}.{info.name}"
            mods[full.removeprefix("motionlab.")] = importlib.import_module(full)
    found = set()
    for prefix, mod in mods.items():
        for name, obj in vars(mod).items():
            if name.startswith("_") or (inspect.ismodule(obj)):
                continue
            owner = getattr(obj, "__module__", "") or ""
            if not owner.startswith("motionlab"):
                continue
            q = f"{prefix}.{name}" if prefix else name
            if inspect.isclass(obj):
                if _has_seed(obj):
                    found.add(q)
                for an, a in vars(obj).items():
                    if (an.startswith("_") and an != "__init__") or not callable(a):
                        continue
                    if _has_seed(a):
                        found.add(f"{q}.{an}")
            elif callable(obj) and _has_seed(obj):
                found.add(q)
    return found


def test_every_seeded_callable_is_covered():
    found = _public_seeded_callables()
    # Names exported at the top level and defined in a submodule appear once per place.
    assert "GA.run" in found and "navigate" in found  # the scan itself works
    missing = sorted(q for q in found if q not in COVERS and q not in NOT_STOCHASTIC)
    assert not missing, f"public callables taking a seed without a determinism case: {missing}"
    for q, cases in COVERS.items():
        assert all(c in CASES for c in cases), q
