#!/usr/bin/env bash
# Longer libFuzzer runs of the loader harnesses (fuzz/), on demand.
#   bash tools/fuzz.sh            # 300 s per harness
#   bash tools/fuzz.sh 60 rules   # 60 s, only harnesses whose name contains "rules"
# Builds build-asan/ first when a harness is missing (tools/sanitize.sh's
# configuration). New inputs go to build-asan/fuzz-work/<harness>/corpus
# (seeded from fuzz/corpus/<harness>, kept between runs); crash inputs to
# build-asan/fuzz-work/<harness>/ as crash-*, leak-*, timeout-*, oom-*. The
# repository's corpus is never written: copy a crash input there by hand,
# with a regression test (tests/cpp/test_regressions.cpp).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
seconds="${1:-300}"
filter="${2:-}"
say() { printf '\033[1m[fuzz]\033[0m %s\n' "$*"; }

harnesses=()
for src in fuzz/fuzz_*.cpp; do
  name="$(basename "$src" .cpp)"
  [[ -z "$filter" || "$name" == *"$filter"* ]] && harnesses+=("$name")
done
[ ${#harnesses[@]} -gt 0 ] || { echo "[fuzz] no harness matches '$filter'" >&2; exit 1; }

need_build=0
for h in "${harnesses[@]}"; do [ -x "build-asan/fuzz/$h" ] || need_build=1; done
if [ "$need_build" = 1 ]; then
  [ -f build-asan/build.ninja ] || { say "configuring build-asan/ (tools/sanitize.sh)"; bash tools/sanitize.sh -R '^$' >/dev/null; }
fi
cmake --build build-asan -j"${MOTIONLAB_JOBS:-2}" --target "${harnesses[@]}"

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
sym="$(command -v llvm-symbolizer-14 || command -v llvm-symbolizer || true)"
[ -n "$sym" ] && export ASAN_SYMBOLIZER_PATH="$sym"

status=0
for h in "${harnesses[@]}"; do
  work="build-asan/fuzz-work/$h"
  mkdir -p "$work/corpus"
  cp -n fuzz/corpus/"$h"/* "$work/corpus/" 2>/dev/null || true
  dict=()
  [ -f "fuzz/$h.dict" ] && dict=(-dict="$here/fuzz/$h.dict")
  say "$h: ${seconds} s, corpus $work/corpus"
  ( cd "$work" && "$here/build-asan/fuzz/$h" "${dict[@]}" -max_total_time="$seconds" -timeout=10 \
      -rss_limit_mb=2048 -print_final_stats=1 corpus ) >"$work/log.txt" 2>&1 || status=1
  grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb|ERROR|finding|Done" "$work/log.txt" || true
  ls "$work" | grep -E '^(crash|leak|timeout|oom|slow-unit)-' | sed "s|^|[fuzz] $h: saved |" || true
done
[ "$status" = 0 ] && say "no crashes" || { say "a harness stopped on a finding (see build-asan/fuzz-work/*/log.txt)"; exit 1; }
