#!/usr/bin/env bash
# Checks that `pip install .` builds and installs a working package (wheel
# built by scikit-build-core from the same CMakeLists), outside the checkout.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
# The wheel is built by .venv's pip with build isolation off (its build
# requirements are already there), then installed with its runtime
# dependencies into a clean virtual environment.
"$here/.venv/bin/python" -m pip wheel -q --no-build-isolation --no-deps \
  -Cbuild-dir="$here/build/wheel" -w "$tmp/wheels" "$here"
python3 -m venv "$tmp/venv"
"$tmp/venv/bin/python" -m pip install -q "$tmp"/wheels/motionlab-*.whl
cd "$tmp"
"$tmp/venv/bin/python" - <<'PY'
import numpy as np
import motionlab as ml
assert "site-packages" in ml.__file__, ml.__file__
arm = ml.PlanarArm([1.0, 1.0])
assert np.allclose(arm.fk([0.0, 0.0])[-1], [2.0, 0.0])
sc = ml.scenarios.p001.load()
assert sc["field"]["goal"] == [100.0, 100.0]
print("[packaging] installed motionlab", ml.__version__, "works from", ml.__file__)
PY
