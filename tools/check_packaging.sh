#!/usr/bin/env bash
# Checks that `pip install .` builds and installs a working package (wheel
# built by scikit-build-core from the same CMakeLists), outside the checkout:
# in a clean virtual environment that gets only the wheel and its declared
# dependencies, it runs the README's Python and sweep examples, the figure
# command of one paper (--quick), lesson 04's sweep cell and the whole of
# lesson 00 through nbclient. A module the
# package imports but does not declare fails here.
#   bash tools/check_packaging.sh
# MOTIONLAB_PYTHON: the interpreter that builds the wheel (default .venv's).
# MOTIONLAB_PACKAGING_PAPER: the paper whose figures are drawn (default p000).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
PY="${MOTIONLAB_PYTHON:-$here/.venv/bin/python}"
paper="${MOTIONLAB_PACKAGING_PAPER:-p000}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
say() { printf '[packaging] %s\n' "$*"; }
t0=$SECONDS
# The binary wheel of tools/wheel.sh (built through ccache from build/'s
# objects, then repaired by auditwheel so that it carries NLopt, libpng and
# FreeType), installed with its runtime dependencies into a clean virtual
# environment: no compiler and no -dev package is needed there.
MOTIONLAB_PYTHON="$PY" bash "$here/tools/wheel.sh" "$tmp/wheels"
whl=("$tmp"/wheels/motionlab-*manylinux*.whl)
[ -f "${whl[0]}" ] || { say "FAILED: tools/wheel.sh wrote no manylinux wheel"; exit 1; }
python3 -m venv "$tmp/venv"
t=$SECONDS
"$tmp/venv/bin/python" -m pip install -q "${whl[0]}"
say "installed $(basename "${whl[0]}") with its dependencies in $((SECONDS - t)) s"
# The extension finds the libraries the wheel carries, not the system's.
core_so="$("$tmp/venv/bin/python" -c 'import motionlab._core as c; print(c.__file__)')"
for lib in libnlopt libpng libfreetype; do
  where="$(ldd "$core_so" | awk -v l="$lib" 'index($1, l) == 1 {print $3}')"
  case "$where" in
    */motionlab.libs/*) ;;
    *) say "FAILED: $lib resolves to '$where', not to the wheel's motionlab.libs"; exit 1 ;;
  esac
done
say "the extension links the wheel's own NLopt, libpng and FreeType (motionlab.libs)"
say "wheel built and installed with its dependencies ($((SECONDS - t0)) s)"
mkdir "$tmp/run"
cd "$tmp/run"
export MPLBACKEND=Agg
VPY="$tmp/venv/bin/python"
"$VPY" - <<'PY'
import numpy as np
import motionlab as ml
assert "site-packages" in ml.__file__, ml.__file__
arm = ml.PlanarArm([1.0, 1.0])
assert np.allclose(arm.fk([0.0, 0.0])[-1], [2.0, 0.0])
sc = ml.scenarios.p001.load()
assert sc["field"]["goal"] == [100.0, 100.0]
from pathlib import Path
pkg = Path(ml.__file__).parent
assert (pkg / "py.typed").exists() and (pkg / "_core.pyi").exists(), "stubs or py.typed not in the wheel"
from importlib.metadata import distribution
assert any(f.name == "LICENSE" for f in distribution("motionlab").files), "LICENSE not in the wheel"
print("[packaging] installed motionlab", ml.__version__, "works from", ml.__file__)
PY

# The README's examples, as written (the same blocks tests/python/test_readme.py runs).
t=$SECONDS
"$VPY" - "$here/README.md" <<'PY'
import re, subprocess, sys
readme = open(sys.argv[1], encoding="utf-8").read()
blocks = re.findall(r"```python\n(.*?)```", readme, flags=re.S)
first, sweep = blocks[0], next(b for b in blocks if "motionlab.experiments" in b)
for name, code in [("Python", first), ("sweep", sweep)]:
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, f"README {name} example failed:\n{r.stderr}"
    assert r.stdout.strip(), f"README {name} example printed nothing"
    print(f"[packaging] README {name} example:", " | ".join(r.stdout.splitlines()[:3]))
PY
say "README Python and sweep examples ran ($((SECONDS - t)) s)"

t=$SECONDS
"$VPY" -m motionlab.figures --out "$tmp/run/figures" --paper "$paper" --quick --no-progress >"$tmp/figures.log" \
  || { cat "$tmp/figures.log"; say "FAILED: python -m motionlab.figures --paper $paper --quick"; exit 1; }
n_png=$(find "$tmp/run/figures" -name '*.png' | wc -l)
[ "$n_png" -gt 0 ] && [ -s "$tmp/run/figures/report.md" ] \
  || { cat "$tmp/figures.log"; say "FAILED: the figure command wrote no figures or report"; exit 1; }
say "figure command for $paper (--quick): $n_png PNG files and the report ($((SECONDS - t)) s)"

# A lesson cell's worth of calls: lesson 04's sweep cell as stored, after a
# stand-in for the lesson's set-up cell (no Jupyter here: show() writes a file).
t=$SECONDS
"$VPY" - "$here/lessons/04_mobile_evolutionary.ipynb" <<'PY'
import json, sys
import matplotlib.figure
import numpy as np
import motionlab as ml
nb = json.load(open(sys.argv[1], encoding="utf-8"))
cell = next("".join(c["source"]) for c in nb["cells"]
            if c["cell_type"] == "code" and "import motionlab.experiments" in "".join(c["source"]))
shown = []
def show(fig):
    path = f"lesson_fig{len(shown)}.png"
    fig.savefig(path) if isinstance(fig, matplotlib.figure.Figure) else fig.save_png(path)
    shown.append(path)
scope = dict(np=np, matplotlib=matplotlib, ml=ml, QUICK=True, show=show)
exec(compile(cell, "lesson 04, sweep cell", "exec"), scope)
assert shown and len(scope["df"]) > 0, "the lesson cell drew nothing"
print(f"[packaging] lesson 04 sweep cell: {len(scope['df'])} runs, {len(shown)} figure")
PY
say "lesson 04 sweep cell ran ($((SECONDS - t)) s)"

# A whole lesson executed with nbclient, its kernel this environment's
# interpreter: what a student's Jupyter does after `pip install .`
# (nbclient/ipykernel are what the `lessons` extra's Jupyter runs on).
t=$SECONDS
"$VPY" -m pip install -q nbclient nbformat ipykernel
cp "$here/lessons/00_getting_started.ipynb" "$tmp/run/"
PATH="$tmp/venv/bin:$PATH" MOTIONLAB_LESSON_QUICK=1 "$VPY" - "$tmp/run/00_getting_started.ipynb" <<'PY'
import sys
import nbclient, nbformat
nb = nbformat.read(sys.argv[1], as_version=4)
nbclient.NotebookClient(nb, timeout=600, kernel_name="python3",
                        resources={"metadata": {"path": "."}}).execute()
errors = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", []) if o.get("output_type") == "error"]
assert not errors, errors
n = sum(c.cell_type == "code" for c in nb.cells)
images = sum("image/png" in o.get("data", {}) for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", []))
assert images > 0, "the lesson showed no figure"
print(f"[packaging] lesson 00 executed with nbclient: {n} code cells, {images} figures")
PY
say "lesson 00 ran with nbclient ($((SECONDS - t)) s); total $((SECONDS - t0)) s"
