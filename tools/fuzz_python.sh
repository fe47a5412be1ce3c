#!/usr/bin/env bash
# Long property-based fuzzing of the whole Python API (Hypothesis profile
# "long": 2000 random examples per entry point, shrinking on), then a summary
# of how many examples each entry point ran and how they ended.
#   bash tools/fuzz_python.sh                 # every entry point
#   bash tools/fuzz_python.sh -k "astar or GridMap"   # extra pytest arguments
# Environment: HYPOTHESIS_PROFILE (default long), MOTIONLAB_FUZZ_EXAMPLES (examples per
# entry point, default 2000), MOTIONLAB_FUZZ_SUMMARY
# (JSON summary file, default build/fuzz_python_summary.json), PY (python).
# Assumes the extension is built (bash tools/setup.sh or cmake --build build).
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
PY="${PY:-$here/.venv/bin/python}"
[ -x "$PY" ] || PY=python3
export HYPOTHESIS_PROFILE="${HYPOTHESIS_PROFILE:-long}"
export MOTIONLAB_FUZZ_SUMMARY="${MOTIONLAB_FUZZ_SUMMARY:-$here/build/fuzz_python_summary.json}"
mkdir -p "$(dirname "$MOTIONLAB_FUZZ_SUMMARY")"
export PYTHONPATH="$here/bindings/python${PYTHONPATH:+:$PYTHONPATH}"

start=$(date +%s)
"$PY" -m pytest tests/python/test_hypothesis_api.py -q -p no:cacheprovider "$@"
status=$?
end=$(date +%s)

"$PY" - "$MOTIONLAB_FUZZ_SUMMARY" "$((end - start))" <<'EOF'
import json, sys
path, seconds = sys.argv[1], int(sys.argv[2])
try:
    d = json.load(open(path))
except OSError:
    sys.exit(f"[fuzz] no summary written to {path}")
per = d["per_entry"]
print(f"\n[fuzz] profile {d['profile']}: {d['total_examples']} examples over {len(per)} entry points "
      f"({d['entries']} defined) in {seconds} s")
kinds = sorted({k for v in per.values() for k in v["outcomes"]})
print(f"{'entry point':42s} {'examples':>8s} " + " ".join(f"{k:>10s}" for k in kinds))
for name, v in per.items():
    print(f"{name:42s} {v['examples']:8d} " + " ".join(f"{v['outcomes'].get(k, 0):10d}" for k in kinds))
tot = {k: sum(v["outcomes"].get(k, 0) for v in per.values()) for k in kinds}
print(f"{'total':42s} {d['total_examples']:8d} " + " ".join(f"{tot[k]:10d}" for k in kinds))
print(f"[fuzz] summary: {path}")
EOF
exit $status
