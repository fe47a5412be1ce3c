#!/usr/bin/env bash
# Runs every benchmark and prints its numbers beside the papers' and the
# targets. Benchmarks measure; they never fail on speed.
#   bash tools/bench.sh [--quick]         # ours (C++ and Python), then each peer benchmark
#                                         # (--quick: peers small)
#   bash tools/bench.sh --peers           # peers only: install them (tools/bench_setup.sh),
#                                         # run bench/peers/run_all.py, write bench/results.md
#   bash tools/bench.sh --peers --quick   # the same as a fast smoke run (prints, writes nothing)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
peers=0
extra=()
for a in "$@"; do
  case "$a" in
    --peers) peers=1 ;;
    --quick) extra+=(--quick) ;;
    *) echo "usage: bash tools/bench.sh [--peers [--quick]]" >&2; exit 2 ;;
  esac
done
bash tools/setup.sh >/dev/null
if [ "$peers" = 1 ]; then
  bash tools/bench_setup.sh
  exec "$here/.venv/bin/python" bench/peers/run_all.py "${extra[@]}"
fi
for b in build/bench/bench_*; do
  [ -x "$b" ] || continue
  echo "== $(basename "$b")"
  "$b"
done
for p in bench/bench_*.py; do
  echo "== $(basename "$p")"
  "$here/.venv/bin/python" "$p"
done
for p in bench/peers/bench_*.py; do  # each skips with a line when its library is missing
  echo "== $(basename "$p")"
  "$here/.venv/bin/python" "$p" "${extra[@]}"
done
