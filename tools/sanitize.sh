#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer build of the core, its C++
# tests and the libFuzzer harnesses (fuzz/), in build-asan/, then ctest there
# (the C++ tests and a short fixed-budget run of each harness).
#   bash tools/sanitize.sh            # configure, build, run everything
#   bash tools/sanitize.sh -R grid    # extra arguments go to ctest
# Needs clang++-14 with its runtime (apt: clang-14 libclang-rt-14-dev llvm-14;
# tools/setup.sh installs them). CXX overrides the compiler.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
say() { printf '\033[1m[sanitize]\033[0m %s\n' "$*"; }
fail() { printf '[sanitize] FAILED: %s\n' "$*" >&2; exit 1; }

cxx="${CXX:-clang++-14}"
command -v "$cxx" >/dev/null || fail "$cxx not found (apt-get install clang-14 libclang-rt-14-dev llvm-14)"
jobs="${MOTIONLAB_JOBS:-2}"

say "configuring build-asan/ with $cxx"
mkdir -p build-asan
# Debug keeps Eigen's own index and size assertions on; -O1 comes from the
# sanitizer flags.
cmake -S . -B build-asan -G Ninja -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=Debug \
  -DMOTIONLAB_SANITIZE=ON -DMOTIONLAB_FUZZ=ON -DMOTIONLAB_TESTS=ON -DMOTIONLAB_BENCH=OFF \
  -DMOTIONLAB_PYTHON=OFF -DMOTIONLAB_OCTAVE=OFF -DMOTIONLAB_RENDERER=OFF >build-asan/configure.log 2>&1 \
  || { cat build-asan/configure.log; fail "cmake configure (log: build-asan/configure.log)"; }

say "building (-j$jobs)"
cmake --build build-asan -j"$jobs" || fail "cmake --build build-asan"

# Leaks are findings too; the first report aborts the test that caused it.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
sym="$(command -v llvm-symbolizer-14 || command -v llvm-symbolizer || true)"
[ -n "$sym" ] && export ASAN_SYMBOLIZER_PATH="$sym"

# Two statistical acceptance tests are left out here: each repeats a whole
# planner over many seeds (11 paper cases; 600 RRT plans), ~10 s in the
# release build but several minutes under the sanitizers. The same planners
# are exercised by the other fugatp and rrt tests, which do run here; the
# release build (tools/test.sh) runs these two as well.
exclude='^(FugatpPaperCases\.AllElevenCasesFullAcceptance|RRT\.SuccessRatesComplementarityAtLeastBasic)$'
say "ctest (sanitized C++ tests + short fuzz runs)"
ctest --test-dir build-asan --output-on-failure -j"$jobs" -E "$exclude" "$@" || fail "ctest in build-asan"
say "clean: no sanitizer findings, no fuzzer crashes"
