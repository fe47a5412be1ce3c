#!/usr/bin/env bash
# Regenerates every figure and table of the papers into figures/out/ and
# writes the report (figures/out/index.html, report.md). Installs and builds
# whatever is missing first.
#   bash tools/figures.sh [--quick] [--paper p001]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
bash tools/setup.sh
exec "$here/.venv/bin/python" -m motionlab.figures --out figures/out "$@"
