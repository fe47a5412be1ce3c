"""Threads: planners and the renderer run concurrently with the same results
as one after the other, long native calls release the GIL, one FuzzySystem
may be evaluated from several threads, a daemon thread inside a native call
does not crash the interpreter as it exits, and a process forked after
rendering fails clearly (spawned workers render).
"""
import json
import os
import subprocess
import sys
import textwrap
import threading
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest

import motionlab as ml
from motionlab.papers.p003 import runner as p003

sys.path.insert(0, str(Path(__file__).parent))
from test_determinism import digest  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
HAVE_GL = bool(ml.render.backends())


# ---- work items: name -> function() returning something to digest ------------------


def _field_planner():
    f = ml.PotentialField(goal=[100, 100], obstacles=[[50, 45], [45, 50]])
    return ml.plan_gradient(f, [0, 0], escape=True, seed=4, max_iterations=3000)


def _astar():
    e = ml.scenarios.p003.env("u_shape")
    return ml.astar(e.map.inflate(0.2), e.start, e.goal)


def _emcoa_plan_global():
    return p003.plan_global("two_walls", "emcoa", 1, max_iterations=10)


def _fugatp():
    case = ml.scenarios.p000.case("3dof", "static", "I")
    return ml.plan_fugatp(case.cell, case, seed=1, max_segments=60)


def _kino_rrt():
    ex = ml.scenarios.p004.example(2)
    kw = dict(max_nodes=30, **ml.scenarios.p004.rrt_options(ex, dt=0.5))
    return ml.KinoRRT(ex["robot"], ex["start"], ex["goal"], seed=2, **kw).plan()


def _figure(tmpdir):
    def draw():
        fig = ml.render.Figure(width=160, height=120)
        ax = fig.axes(xlim=(0, 10), ylim=(0, 10), title="threads")
        ax.line([[0, 0], [5, 8], [10, 3]], color="C1", width=2.0, label="path")
        ax.polygon([[2, 2], [4, 2], [3, 5]], fill="C2")
        ax.legend()
        path = Path(tmpdir) / f"fig_{threading.get_ident()}_{os.urandom(4).hex()}.png"
        fig.save_png(str(path))
        return [fig.render(), path.read_bytes()]
    return draw


def _work(tmpdir):
    items = {
        "plan_gradient": _field_planner,
        "astar": _astar,
        "plan_global(emcoa)": _emcoa_plan_global,
        "plan_fugatp": _fugatp,
        "KinoRRT.plan": _kino_rrt,
    }
    if HAVE_GL:
        items["figure.save_png"] = _figure(tmpdir)
    return items


def test_four_threads_give_the_sequential_results(tmp_path):
    work = _work(tmp_path)
    expected = {k: digest(fn()) for k, fn in work.items()}
    # Every item three times, interleaved, on four threads.
    jobs = [k for _ in range(3) for k in work]
    with ThreadPoolExecutor(4) as ex:
        got = list(ex.map(lambda k: (k, digest(work[k]())), jobs))
    for k, h in got:
        assert h == expected[k], f"{k}: a concurrent run differs from the sequential one"
    # The digests tell the items apart (a constant digest would pass above).
    assert len(set(expected.values())) == len(expected)


# ---- the GIL is released during long native calls ------------------------------------


def _long_calls():
    f = ml.PotentialField(goal=[100, 100], obstacles=[[30, 10], [30, 50], [50, 10]])
    xs = np.linspace(0, 100, 1200)
    e = ml.scenarios.p003.env("u_shape")
    big = ml.GridMap(np.kron(e.map.occupied, np.ones((4, 4), dtype=bool)), e.map.resolution / 4, origin=e.map.origin)
    fs = ml.fuzzy_correction_unit()
    X = np.random.default_rng(0).uniform(0, 1, (200_000, 3))
    case = ml.scenarios.p000.case("7dof", "static", "I")
    calls = {
        "PotentialField.grid": lambda: f.grid(xs, xs),
        "astar": lambda: ml.astar(big, e.start, e.goal),
        "GridMap.inflate": lambda: big.inflate(0.3),
        "EMCOA.run": lambda: ml.EMCOA([-5] * 10, [5] * 10, max_iterations=300).run(ml.Rastrigin(10), seed=1),
        "FuzzySystem.evaluate(batch)": lambda: fs.evaluate(X),
        "plan_fugatp": lambda: ml.plan_fugatp(case.cell, case, seed=0, max_segments=400),
    }
    if HAVE_GL:
        def render():
            fig = ml.render.Figure(width=640, height=480)
            ax = fig.axes(xlim=(0, 100), ylim=(0, 100))
            ax.line(np.random.default_rng(0).uniform(0, 100, (500, 2)), color="C0")
            return fig.render()
        calls["Figure.render"] = render
    return calls


LONG_CALLS = list(_long_calls())


def _python_ran_during(call, attempts=3):
    """Whether a pure-Python counter thread made progress while `call` ran.

    With a switch interval of 100 s no thread is made to give up the GIL:
    the counter thread can only run while this thread is inside `call` if
    the call released the GIL. The counter thread yields (sleep(0)) every
    100 rounds so that this thread gets the GIL back. No timing is involved:
    only whether the counter moved at all during the call (tried a few
    times, for a busy machine)."""
    import time

    state = {"phase": "before", "seen": 0, "stop": False}

    def counter():
        k = 0
        while not state["stop"]:
            if state["phase"] == "in_call":
                state["seen"] += 1
            k += 1
            if k % 100 == 0:
                time.sleep(0)

    old = sys.getswitchinterval()
    sys.setswitchinterval(100.0)
    t = threading.Thread(target=counter, daemon=True)
    try:
        t.start()
        for _ in range(attempts):
            state["phase"] = "in_call"
            call()
            state["phase"] = "after"
            if state["seen"] > 0:
                break
    finally:
        state["stop"] = True
        sys.setswitchinterval(old)
        t.join()
    return state["seen"] > 0


@pytest.mark.parametrize("name", LONG_CALLS)
def test_long_native_calls_let_python_threads_run(name):
    assert _python_ran_during(_long_calls()[name]), f"{name}: no Python thread ran during the call (GIL held)"


def test_the_gil_probe_detects_a_held_gil():
    # The builtin sum over a long range is one C call that keeps the GIL:
    # the probe must see no progress there, so it can fail.
    assert not _python_ran_during(lambda: sum(range(3_000_000)), attempts=1)


# ---- one FuzzySystem, several threads ------------------------------------------------


def test_one_fuzzy_system_evaluated_from_four_threads():
    fs = ml.fuzzy_correction_unit()
    rng = np.random.default_rng(5)
    batches = [np.column_stack([rng.choice([-1.0, 1.0], 20_000), rng.uniform(0, 1, (20_000, 2))]) for _ in range(8)]
    for d in ("centre_of_sets", "centroid"):
        expected = [fs.evaluate(B, defuzzifier=d) for B in batches]
        # A fresh system per row: the reference cannot share any state.
        rows = [int(i) for i in rng.integers(0, 20_000, 20)]
        for i in rows:
            solo = ml.fuzzy_correction_unit().evaluate(batches[0][i], defuzzifier=d)
            assert np.array_equal(solo, expected[0][i])

        def job(k):
            B = batches[k % len(batches)]
            out = fs.evaluate(B, defuzzifier=d)  # batch form: runs without the GIL
            single = [fs.evaluate(dict(zip(("side", "apf", "error"), B[i])), defuzzifier=d)["correction"]
                      for i in range(0, 2000, 97)]
            return k, out, single

        with ThreadPoolExecutor(4) as ex:
            for k, out, single in ex.map(job, range(32)):
                ref = expected[k % len(batches)]
                assert np.array_equal(out, ref), f"{d}: batch {k} differs when evaluated concurrently"
                assert single == [ref[i, 0] for i in range(0, 2000, 97)]
    # The system's own state still describes its last (single) evaluation.
    x = {"side": 1.0, "apf": 0.8, "error": 0.5}
    v = fs.evaluate(x)["correction"]
    assert v == ml.fuzzy_correction_unit().evaluate(x)["correction"]
    assert fs.fired == {"correction": True}


# ---- a daemon thread inside a native call while the interpreter exits ------------------

DAEMON = """
import threading, time
import numpy as np
import motionlab as ml
from motionlab.papers.p003 import runner as p003
started = threading.Barrier({n} + 1)
def work(k):
    f = ml.PotentialField(goal=[100, 100], obstacles=[[30, 10], [30, 50], [50, 10]])
    P = np.random.default_rng(k).uniform(0, 100, (200_000, 2))
    e = ml.scenarios.p003.env("u_shape")
    m = e.map.inflate(0.2)
    started.wait()
    while True:
        f.potential(P)
        ml.astar(m, e.start, e.goal)
        ml.EMCOA([-5] * 4, [5] * 4, max_iterations=20).run(ml.Sphere(4), seed=k)
for k in range({n}):
    threading.Thread(target=work, args=(k,), daemon=True).start()
started.wait()
time.sleep(0.2)
print("main exits")
"""


def test_daemon_threads_in_native_calls_at_exit():
    # Before the fix, py::gil_scoped_release's destructor met CPython's
    # pthread_exit of a daemon thread at finalization: std::terminate, exit 134.
    env = dict(os.environ, PYTHONPATH=str(ROOT / "bindings" / "python"))
    for attempt in range(3):
        r = subprocess.run([sys.executable, "-c", textwrap.dedent(DAEMON.format(n=4))], env=env,
                           capture_output=True, text=True, timeout=120)
        assert r.returncode == 0 and "terminate" not in r.stderr, (attempt, r.returncode, r.stderr[-2000:])
        assert r.stdout.strip() == "main exits"


# ---- process pools after rendering ------------------------------------------------------

FORK = """
import json, multiprocessing as mp
import motionlab as ml

def draw(_):
    fig = ml.render.Figure(width=32, height=24)
    fig.axes(xlim=(0, 1), ylim=(0, 1)).line([[0, 0], [1, 1]])
    return int(fig.render().sum())

def draw_or_error(k):
    try:
        return ["ok", draw(k)]
    except RuntimeError as e:
        return ["error", str(e)]

def compute(_):
    return ml.lcp_lemke([[2.0, 1.0], [1.0, 2.0]], [-5.0, -6.0]).z.tolist()

if __name__ == "__main__":
    parent = draw(0)
    out = {"parent": parent}
    with mp.get_context("fork").Pool(2) as p:
        out["fork_draw"] = p.map(draw_or_error, range(2))
        out["fork_compute"] = p.map(compute, range(2))
    with mp.get_context("spawn").Pool(2) as p:
        out["spawn_draw"] = p.map(draw, range(2))
    print(json.dumps(out))
"""


@pytest.mark.skipif(not HAVE_GL, reason="no OpenGL backend here")
def test_fork_after_rendering_fails_clearly_and_spawn_works(tmp_path):
    script = tmp_path / "pool.py"
    script.write_text(textwrap.dedent(FORK))
    env = dict(os.environ, PYTHONPATH=str(ROOT / "bindings" / "python"))
    r = subprocess.run([sys.executable, str(script)], env=env, capture_output=True, text=True, timeout=240)
    assert r.returncode == 0, r.stderr[-3000:]
    out = json.loads(r.stdout.strip().splitlines()[-1])
    # A forked child cannot render (Mesa would hang): a clear error, not a hang.
    for kind, msg in out["fork_draw"]:
        assert kind == "error" and "forked" in msg and "spawn" in msg
    # Everything else works in the forked child, and spawned workers render.
    assert len(out["fork_compute"]) == 2
    assert all(abs(a - 4 / 3) < 1e-12 and abs(b - 7 / 3) < 1e-12 for a, b in out["fork_compute"])
    assert out["spawn_draw"] == [out["parent"]] * 2
