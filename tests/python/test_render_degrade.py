"""Without a usable OpenGL backend the renderer fails clearly and nothing
else is affected.

MOTIONLAB_OSMESA_LIBRARY and MOTIONLAB_EGL_LIBRARY replace the library
names the renderer opens; pointing both at a file that does not exist
simulates a machine with neither OSMesa nor EGL. Each check runs in a fresh
interpreter (a backend, once loaded, stays loaded for the process).
"""
import json
import os
import subprocess
import sys
import textwrap
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
MISSING = "/nonexistent/motionlab-test/libGL-missing.so"


def _env(**extra):
    env = dict(os.environ, PYTHONPATH=str(ROOT / "bindings" / "python"),
               MOTIONLAB_OSMESA_LIBRARY=MISSING, MOTIONLAB_EGL_LIBRARY=MISSING)
    env.pop("MOTIONLAB_GL_BACKEND", None)
    env.update(extra)
    return env


def _run(code, **extra):
    r = subprocess.run([sys.executable, "-c", textwrap.dedent(code)], env=_env(**extra), capture_output=True,
                       text=True, timeout=120)
    assert r.returncode == 0, r.stderr[-3000:]
    return json.loads(r.stdout.strip().splitlines()[-1])


CHILD = """
import json
import numpy as np
import motionlab as ml
out = {"backends": ml.render.backends()}
try:
    fig = ml.render.Figure(width=64, height=48)
    fig.axes(xlim=(0, 1), ylim=(0, 1)).line([[0, 0], [1, 1]])
    fig.render()
    out["error"] = None
except Exception as e:
    out["error"] = [type(e).__name__, str(e)]
try:
    ml.render.Figure(width=32, height=32).save_png("/tmp/never-written.png")
except Exception as e:
    out["save_error"] = type(e).__name__
# Everything else still works in the same process.
arm = ml.PlanarArm([60.0, 60.0], base=(100.0, 0.0))
r = ml.ik_jacobian(arm, [150.0, 60.0], [0.5, 0.5], tol=1e-10)
out["ik"] = [r.status.name, arm.fk(r.q)[-1].tolist()]
f = ml.PotentialField(goal=[100, 100], obstacles=[[30, 10], [30, 50], [50, 10]])
out["plan_gradient"] = ml.plan_gradient(f, [0, 0]).status.name
e = ml.scenarios.p003.env("u_shape")
out["astar"] = ml.astar(e.map.inflate(0.2), e.start, e.goal).status.name
out["lemke"] = ml.lcp_lemke([[2.0, 1.0], [1.0, 2.0]], [-5.0, -6.0]).z.tolist()
print(json.dumps(out))
"""


def test_no_backend_figure_error_names_both_backends_and_the_fix():
    out = _run(CHILD)
    assert out["backends"] == []
    kind, msg = out["error"]
    assert kind == "RuntimeError"
    low = msg.lower()
    assert "osmesa" in low and "egl" in low
    assert "apt-get install libosmesa6" in msg and "libegl1" in msg  # how to install them
    assert MISSING in msg  # and what was tried
    assert out["save_error"] == "RuntimeError"


def test_no_backend_everything_else_works():
    out = _run(CHILD)
    status, ee = out["ik"]
    assert status == "converged"
    assert abs(ee[0] - 150.0) < 1e-8 and abs(ee[1] - 60.0) < 1e-8
    assert out["plan_gradient"] == "reached"
    assert out["astar"] == "reached"
    assert abs(out["lemke"][0] - 4 / 3) < 1e-12 and abs(out["lemke"][1] - 7 / 3) < 1e-12


def test_forced_backend_missing_names_it():
    out = _run(CHILD, MOTIONLAB_GL_BACKEND="egl")
    kind, msg = out["error"]
    assert kind == "RuntimeError"
    assert "'egl' is not usable" in msg and "apt-get install" in msg


def test_one_backend_missing_falls_back_to_the_other():
    # Only OSMesa is hidden: when EGL works here, figures still render with it.
    env = _env()
    env.pop("MOTIONLAB_EGL_LIBRARY")
    r = subprocess.run([sys.executable, "-c", "import motionlab as ml; print(ml.render.backends())"], env=env,
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert "osmesa" not in r.stdout


def test_figure_command_exits_with_one_line_error(tmp_path):
    r = subprocess.run([sys.executable, "-m", "motionlab.figures", "--out", str(tmp_path / "out"), "--quick",
                        "--no-progress"], env=_env(), capture_output=True, text=True, timeout=120)
    assert r.returncode == 1
    lines = [ln for ln in r.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1, r.stderr
    assert "Traceback" not in r.stderr
    assert lines[0].startswith("python -m motionlab.figures: error:")
    assert "osmesa" in lines[0].lower() and "egl" in lines[0].lower() and "apt-get install" in lines[0]
    assert not (tmp_path / "out").exists() or not any((tmp_path / "out").iterdir())
