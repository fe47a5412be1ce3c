#!/usr/bin/env bash
# Installs the optional peer libraries of bench/peers/ into the project's
# virtual environment (.venv). The tests never need them; only the peer
# benchmarks do, and each of those skips with a message when its library is
# missing. Each package is installed on its own, so one that fails (no wheel
# for this Python, say) does not stop the others.
#   bash tools/bench_setup.sh
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
say() { printf '\033[1m[bench-setup]\033[0m %s\n' "$*"; }
# MOTIONLAB_PYTHON picks another interpreter (e.g. a worktree using the main .venv).
PY="${MOTIONLAB_PYTHON:-$here/.venv/bin/python}"
if [ ! -x "$PY" ]; then
  say "no .venv yet: running tools/setup.sh first"
  bash tools/setup.sh >/dev/null || { say "tools/setup.sh failed"; exit 1; }
fi
failed=()
err="$(mktemp)"; trap 'rm -f "$err"' EXIT
while read -r pkg; do
  pkg="${pkg%%#*}"; pkg="$(echo "$pkg" | xargs)"
  [ -n "$pkg" ] || continue
  if "$PY" -m pip install -q "$pkg" >/dev/null 2>"$err"; then
    say "ok      $pkg"
  else
    say "FAILED  $pkg ($(tail -n 1 "$err"))"
    failed+=("$pkg")
  fi
done < bench/requirements-peers.txt
if [ ${#failed[@]} -gt 0 ]; then
  say "not installed: ${failed[*]} (their benchmarks will print a skip line)"
fi
exit 0
