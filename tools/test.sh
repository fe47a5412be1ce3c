#!/usr/bin/env bash
# Runs every test of motionlab: C++ (GoogleTest) and Octave through ctest,
# the CMake package (install build/ into a scratch prefix and build a tiny
# consumer project with find_package(motionlab)), the same C++ tests again
# under AddressSanitizer + UndefinedBehaviorSanitizer with short libFuzzer
# runs of the loaders (tools/sanitize.sh, build-asan/), then Python (pytest,
# including every lesson notebook, the figure scripts at reduced size, a
# bounded Hypothesis profile and mypy's stubtest of the type stubs), then the
# documentation site (tools/docs.sh, then a headless-Chromium check of it),
# then a packaging check (`pip install .` into a throwaway virtual environment
# that then runs the README examples, a sweep, a figure and a lesson cell).
# Installs and builds whatever is missing first.
#   bash tools/test.sh
# MOTIONLAB_SKIP_SANITIZE=1 / MOTIONLAB_SKIP_PACKAGING=1 skip those steps
# while iterating; CI runs everything.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
bash tools/setup.sh
PY="$here/.venv/bin/python"
status=0

echo "[test] ctest (C++ and Octave)"
ctest --test-dir build --output-on-failure -j"$(nproc)" || status=1

echo "[test] CMake package: install build/ into a scratch prefix, build and run tests/cmake_consumer"
bash tools/check_cmake_package.sh || status=1

# The Octave package: build the tarball, pkg install it into a throwaway Octave
# package prefix (linking build/'s core: only the gateway compiles), pkg load,
# and run every ml_*.m wrapper's %!test/%!error blocks.
echo "[test] Octave package: pkg install into a scratch prefix, every wrapper's %! tests"
bash tools/check_octave_package.sh || status=1

if [ "${MOTIONLAB_SKIP_SANITIZE:-0}" != 1 ]; then
  echo "[test] sanitizers: ASan + UBSan C++ tests and loader fuzzing (build-asan/)"
  bash tools/sanitize.sh || status=1
fi

echo "[test] pytest (Python, lessons, figure scripts)"
"$PY" -m pytest tests/python -q -p no:cacheprovider || status=1

# After pytest: the site shows the lesson notebooks that test_lessons.py just
# executed (build/lessons-executed/) instead of running them again.
echo "[test] docs: build the site (tools/docs.sh, warnings are errors), open it in headless Chromium"
if MOTIONLAB_DOCS_SKIP_SETUP=1 bash tools/docs.sh; then
  MOTIONLAB_DOCS_REQUIRE_SITE=1 "$PY" -m pytest tests/python/test_docs_site.py -q -p no:cacheprovider || status=1
else
  status=1
fi

if [ "${MOTIONLAB_SKIP_PACKAGING:-0}" != 1 ]; then
  echo "[test] packaging: pip install . into a throwaway environment"
  bash tools/check_packaging.sh || status=1
fi

if [ $status -ne 0 ]; then echo "[test] FAILED"; else echo "[test] all passed"; fi
exit $status
