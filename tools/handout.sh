#!/usr/bin/env bash
# The lessons as a folder to hand out (default build/handout/; zip it): every
# lesson executed, as one self-contained HTML page (figures, animations and
# MathJax inside the file: it works offline and as a single upload) and as a
# notebook whose outputs Jupyter shows without `jupyter trust`, plus index.html.
#   bash tools/handout.sh                      # full size (executes each lesson once, then reuses it)
#   bash tools/handout.sh --out DIR --quick    # small sizes (reuses the test suite's executed lessons)
#   bash tools/handout.sh --stripped           # notebooks without outputs, for students to run
#   bash tools/handout.sh --fresh              # execute again even when a current copy exists
# Installs and builds whatever is missing first (MOTIONLAB_HANDOUT_SKIP_SETUP=1 skips that).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
if [ "${MOTIONLAB_HANDOUT_SKIP_SETUP:-0}" != 1 ]; then bash tools/setup.sh; fi
export PYTHONPATH="$here/bindings/python${PYTHONPATH:+:$PYTHONPATH}"
exec "$here/.venv/bin/python" tools/handout.py "$@"
