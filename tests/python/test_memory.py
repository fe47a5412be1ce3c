"""Repeated calls of the fast entry points do not grow the resident set.

Each entry point runs in a fresh interpreter: a warm-up (first-call
allocations, caches, pymalloc arenas), then the resident set size (psutil),
then 10^5 calls (the field grid: a 10 x 10 mesh per call), a garbage
collection, and the resident set again. The growth must
stay under 5 MB. A control that keeps 100 bytes per call alive shows that
the measurement sees a leak of that size.

Run with ``pytest -s`` to see the growth per entry point (it is also stored
as a ``record_property`` of each test, e.g. in a JUnit XML report).
"""
import json
import os
import subprocess
import sys
import textwrap
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
LIMIT_MB = 5.0
N = 100_000

SETUP = """
import numpy as np
import motionlab as ml
arm = ml.PlanarArm([60.0, 60.0], base=(100.0, 0.0))
field = ml.PotentialField(goal=[100, 100], obstacles=[[30, 10], [30, 50], [50, 10]])
fs = ml.fuzzy_correction_unit()
M = np.array([[2.0, 1.0], [1.0, 2.0]]); q = np.array([-5.0, -6.0])
"""

# name -> (extra setup, one call, number of calls)
ENTRY_POINTS = {
    "ik_jacobian": ("", "ml.ik_jacobian(arm, [150.0, 60.0], [0.5, 0.5])", N),
    "ik_halfangle": ("", "ml.ik_halfangle(60.0, 60.0, [50.0, 60.0])", N),
    "ik_halfangle_batch": ("T = np.random.default_rng(1).uniform(-100, 100, (16, 2))",
                           "ml.ik_halfangle(60.0, 60.0, T)", N),
    "fuzzy_evaluate_dict": ("x = {'side': -1.0, 'apf': 0.3, 'error': 0.5}", "fs.evaluate(x)", N),
    "fuzzy_evaluate_array": ("x = np.array([1.0, 0.8, 0.5])", "fs.evaluate(x, defuzzifier='centroid')", N),
    "fuzzy_evaluate_batch": ("X = np.random.default_rng(1).uniform(0, 1, (8, 3))", "fs.evaluate(X)", N),
    "lcp_lemke": ("", "ml.lcp_lemke(M, q)", N),
    "lcp_pgs": ("", "ml.lcp_pgs(M, q)", N),
    "complementarity_step": ("robot = ml.PointRobot(polygons=[[(-1, -1), (0, -1), (0, 1), (-1, 1)]])",
                             "ml.complementarity_step(robot, (0.05, 0.0), (-1.0, 0.0))", N),
    "fugatp_correction": ("cell = ml.TwoArmCell.paper(3)",
                          "ml.fugatp_correction(cell.arm_a, [0.3, -0.1, -0.1], (1.9, -0.5), 2.0, "
                          "cell.arm_b, [0, 0, 0])", N),
    "field_force": ("p = np.array([10.0, 20.0])", "field.force(p)", N),
    "field_potential": ("p = np.array([10.0, 20.0])", "field.potential(p)", N),
    "field_grid_10x10": ("xs = np.linspace(0, 100, 10)", "field.grid(xs, xs)", N),
}
CONTROL = ("keep = []", "keep.append(bytearray(100))", N)

CHILD = """
import gc, json, psutil
{setup}
{extra}
proc = psutil.Process()
for _ in range(2000):
    {call}
gc.collect()
before = proc.memory_info().rss
for _ in range({n}):
    {call}
gc.collect()
after = proc.memory_info().rss
print(json.dumps({{"growth_mb": (after - before) / 2**20, "rss_mb": after / 2**20}}))
"""


def _measure(spec):
    extra, call, n = spec
    code = CHILD.format(setup=SETUP, extra=extra, call=call, n=n)
    env = dict(os.environ, PYTHONPATH=str(ROOT / "bindings" / "python"))
    r = subprocess.run([sys.executable, "-c", textwrap.dedent(code)], env=env, capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stderr[-3000:]
    return json.loads(r.stdout.strip().splitlines()[-1])


@pytest.fixture(scope="module")
def growth():
    names = list(ENTRY_POINTS) + ["control"]
    specs = [ENTRY_POINTS[k] for k in ENTRY_POINTS] + [CONTROL]
    with ThreadPoolExecutor(2) as ex:  # the machine is shared: two children at a time
        res = dict(zip(names, ex.map(_measure, specs)))
    print("\nresident set growth per entry point (MB):")
    for k in names:
        n = (ENTRY_POINTS.get(k) or CONTROL)[2]
        print(f"  {k:24s} {res[k]['growth_mb']:7.3f} MB over {n} calls (rss {res[k]['rss_mb']:.1f} MB)")
    return res


@pytest.mark.parametrize("name", list(ENTRY_POINTS))
def test_repeated_calls_do_not_grow_the_resident_set(growth, name, record_property):
    g = growth[name]["growth_mb"]
    record_property("rss_growth_mb", round(g, 3))
    assert g <= LIMIT_MB, f"{name}: resident set grew by {g:.2f} MB over {ENTRY_POINTS[name][2]} calls"


def test_the_measurement_sees_a_leak(growth):
    # 10^5 kept bytearrays of 100 bytes are about 15 MB with their headers.
    assert growth["control"]["growth_mb"] > LIMIT_MB
