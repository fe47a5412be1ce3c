"""The README's Python and Octave examples run as written."""
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
README = (ROOT / "README.md").read_text(encoding="utf-8")


def _block(lang):
    blocks = re.findall(rf"```{lang}\n(.*?)```", README, flags=re.S)
    assert blocks, f"README has no {lang} example"
    return blocks[0]


def test_python_example_runs(tmp_path):
    env = dict(os.environ, PYTHONPATH=str(ROOT / "bindings" / "python"), MPLBACKEND="Agg")
    r = subprocess.run([sys.executable, "-c", _block("python")], cwd=tmp_path, env=env,
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.split("\n")
    assert lines[0].startswith("converged ")
    assert lines[1] == "unreachable"
    assert lines[2].startswith("reached ")
    assert (tmp_path / "path.png").stat().st_size > 1000
    assert (tmp_path / "path.pdf").read_bytes()[:5] == b"%PDF-"


def test_octave_example_runs():
    octave = shutil.which("octave-cli")
    mex = ROOT / "build" / "octave" / "motionlab_mex.mex"
    if octave is None or not mex.exists():
        pytest.fail("octave-cli and the MEX gateway are part of the build (tools/setup.sh)")
    code = _block("octave") + "\nassert(strcmp(r.status, 'converged')); assert(strcmp(p.status, 'reached'));" \
                              " assert(s.reachable); disp('readme ok');"
    r = subprocess.run([octave, "--no-gui", "--quiet", "--norc", "--no-history", "--eval", code], cwd=ROOT,
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert "converged" in r.stdout and "readme ok" in r.stdout


def test_experiments_example_runs(tmp_path):
    blocks = re.findall(r"```python\n(.*?)```", README, flags=re.S)
    code = next(b for b in blocks if "motionlab.experiments" in b)
    env = dict(os.environ, PYTHONPATH=str(ROOT / "bindings" / "python"), MPLBACKEND="Agg")
    r = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stderr
    table = r.stdout.split("\n")
    assert table[0].split() == ["success", "length"] and table[1].split() == ["b"]
    assert [ln.split()[0] for ln in table[2:5]] == ["0.5", "1.0", "2.0"]
    assert all(0.0 <= float(ln.split()[1]) <= 1.0 for ln in table[2:5])
