"""The examples in examples/: each NN_name exists as .cpp, .py and .m, the three
print the same lines, and a few printed values are checked against numbers
worked out here by hand.

The C++ forms are the executables of the build (build/examples/NN_name, made
when MOTIONLAB_BUILD_EXAMPLES is on, the default with the tests); the Octave
forms need octave-cli and the MEX gateway of the build (build/octave). Every
example's random numbers come from the core's own generators, so the forms
agree exactly: the lines are compared as text, which is agreement to the
printed precision.
"""
import difflib
import functools
import math
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
BUILD = ROOT / "build"
NAMES = sorted(p.stem for p in EXAMPLES.glob("[0-9][0-9]_*.cpp"))
FORMS = ("cpp", "py", "m")


def test_every_example_has_three_forms_and_points_to_its_lesson_and_note():
    assert len(NAMES) >= 6, NAMES
    assert sorted(p.stem for p in EXAMPLES.glob("[0-9][0-9]_*.py")) == NAMES
    assert sorted(p.stem for p in EXAMPLES.glob("[0-9][0-9]_*.m")) == NAMES
    for name in NAMES:
        for form in FORMS:
            text = (EXAMPLES / f"{name}.{form}").read_text(encoding="utf-8")
            lessons = re.findall(r"lessons/(\d\d_\w+\.ipynb)", text)
            notes = re.findall(r"docs/models/(p\d{3}\.md)", text)
            assert lessons and notes, f"{name}.{form}: the header names no lesson or model note"
            for f in lessons:
                assert (ROOT / "lessons" / f).is_file(), f"{name}.{form}: no lessons/{f}"
            for f in notes:
                assert (ROOT / "docs" / "models" / f).is_file(), f"{name}.{form}: no docs/models/{f}"
            assert len(text.splitlines()) <= 70, f"{name}.{form} is longer than a short example"


def _run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=120, **kw)
    assert r.returncode == 0, f"{cmd[-1]} failed ({r.returncode}):\n{r.stdout}\n{r.stderr}"
    assert r.stdout.strip(), f"{cmd[-1]} printed nothing"
    return r.stdout.splitlines()


@functools.lru_cache(maxsize=None)
def output(name, form):
    if form == "cpp":
        exe = BUILD / "examples" / name
        if not exe.exists():
            pytest.fail(f"{exe} is missing: build with MOTIONLAB_BUILD_EXAMPLES=ON (cmake --build build)")
        return tuple(_run([str(exe)]))
    if form == "py":
        env = dict(os.environ, PYTHONPATH=str(ROOT / "bindings" / "python"))
        return tuple(_run([sys.executable, str(EXAMPLES / f"{name}.py")], env=env, cwd=ROOT))
    octave = shutil.which("octave-cli")
    if octave is None or not (BUILD / "octave" / "motionlab_mex.mex").exists():
        pytest.fail("octave-cli and the MEX gateway are part of the build (tools/setup.sh)")
    code = (f"addpath('{ROOT / 'bindings' / 'octave' / 'inst'}'); addpath('{BUILD / 'octave'}'); "
            f"run('{EXAMPLES / (name + '.m')}');")
    return tuple(_run([octave, "--no-gui", "--no-window-system", "--quiet", "--norc", "--no-history",
                       "--eval", code], cwd=ROOT))


@pytest.mark.parametrize("name", NAMES)
@pytest.mark.parametrize("form", ["py", "m"])
def test_form_prints_the_same_lines_as_cpp(name, form):
    want, got = output(name, "cpp"), output(name, form)
    diff = "\n".join(difflib.unified_diff(want, got, f"{name}.cpp", f"{name}.{form}", lineterm=""))
    assert got == want, diff


def _hand_tipper(service):
    """Centre of sets of 08's tipper, membership worked out here."""
    poor = min(1.0, max(0.0, (4.0 - service) / 4.0))
    fair = max(0.0, min((service - 2.0) / 3.0, (8.0 - service) / 3.0))
    good = min(1.0, max(0.0, (service - 6.0) / 4.0))
    return (5.0 * poor + 15.0 * fair + 25.0 * good) / (poor + fair + good)


def _hand_halfangle(L1, L2, x, y):
    """Both branches of the two-link IK by the law of cosines (not the half-angle form)."""
    c2 = (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    out = []
    for q2 in (-math.acos(c2), math.acos(c2)):
        out.append((math.atan2(y, x) - math.atan2(L2 * math.sin(q2), L1 + L2 * math.cos(q2)), q2))
    return out


def _expected():
    (u1, u2), (d1, d2) = _hand_halfangle(60.0, 60.0, 50.0, 60.0)
    return {
        "01_potential_field": ["two circles: status reached", "trap: status oscillation",
                               "trap + escape: status reached"],
        "02_ik": [f"half-angle elbow up:   q ({u1:.6f}, {u2:.6f})",
                  f"half-angle elbow down: q ({d1:.6f}, {d2:.6f})",
                  "jacobian: status converged", "jacobian equals elbow down: yes",
                  "far target: jacobian status unreachable", "far target: half-angle reachable no",
                  "bad input: L1: must be positive (got -1)", "bad input: tol: must be positive (got -1)"],
        # the spline passes through its knots
        "03_cubic_spline": ["t 1.00 s: q (0.8000, 1.2000)", "t 4.00 s: q (1.0000, -0.3000)"],
        "04_cuckoo": ["EMCOA seed 1: status completed", "MCOA seed 1: status completed"],
        "05_astar": ["length: status reached", "costmap: status reached", "closed wall: status no_path"],
        # z = M^-1 (-q) = (4/3, 7/3); with q = (1, -6): z = (0, 3), w = (4, 0); the mass ends at eps
        # above the floor, at x = vx * 1 s
        "06_lcp_timestep": [f"z ({4 / 3:.4f}, {7 / 3:.4f})", "z (0.0000, 3.0000)",
                            "lemke infeasible: status ray_termination",
                            "drop, complementarity: status ok, steps 100 of 100, end q (0.5000, 0.0100)",
                            "drop, euler: status blocked"],
        "07_rrt": ["complementarity seed 1: status reached", "euler seed 1: status reached"],
        "08_fuzzy": [f"service {s:.1f}: tip {_hand_tipper(s):.4f} (centre of sets)" for s in (1, 3, 5, 7, 9.5)]
                    + ["service 1.0: tip 5.0000 (centre of sets), 5.0000 (centroid)",
                       "correction unit (-1.0, 0.3, 0.5): -0.3611",   # (0.5 * -0.25 + 0.4 * -0.5) / 0.9
                       "bad input: rules: line 1: unknown term 'great' of variable 'service'"],
    }


@pytest.mark.parametrize("name", NAMES)
def test_printed_values_match_hand_computations(name):
    text = "\n".join(output(name, "cpp"))
    expected = _expected()
    assert name in expected, f"add hand-checked lines for {name}"
    for piece in expected[name]:
        assert piece in text, f"{name}: expected {piece!r} in\n{text}"


def test_costmap_and_inflation_never_shorten_the_astar_path():
    # The clearance term is >= 0 and inflation only removes cells, so neither
    # finds a shorter path than the textbook A*, and both keep farther away.
    rows = {}
    for line in output("05_astar", "cpp"):
        m = re.match(r"(.+?): status reached, .* length ([\d.]+) m, cost ([\d.]+), .* min clearance ([\d.]+) m",
                     line)
        if m:
            rows[m.group(1)] = tuple(float(g) for g in m.groups()[1:])
    plain = rows["length"]
    for key in ("costmap", "inflated 0.5 m"):
        length, cost, clearance = rows[key]
        assert length >= plain[0] and cost >= length and clearance > plain[2], (key, rows)
