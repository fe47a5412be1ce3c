#!/usr/bin/env bash
# Installs what a fresh Debian machine lacks for motionlab, then builds it.
# Idempotent: packages already present are skipped, an existing .venv is reused.
#   bash tools/setup.sh            # apt + venv + build (Python package, Octave MEX, C++ tests)
# Environment: MOTIONLAB_SKIP_APT=1 skips the apt step (no root).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
say() { printf '\033[1m[setup]\033[0m %s\n' "$*"; }
fail() { printf '[setup] FAILED: %s\n' "$*" >&2; exit 1; }

APT_PACKAGES=(build-essential cmake ninja-build pkg-config git ccache
  libeigen3-dev libnlopt-dev libnlopt-cxx-dev
  libosmesa6-dev libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri
  libpng-dev libfreetype-dev fonts-dejavu-core
  libgtest-dev octave liboctave-dev clang-14 libclang-rt-14-dev llvm-14
  librsvg2-bin poppler-utils
  gnuplot-nox fonts-freefont-otf   # Octave's own offscreen plots (octave-cli: figure('visible','off'), print -dpngcairo)
  chromium)   # headless browser check of the documentation site (tests/python/test_docs_site.py)

if [ "${MOTIONLAB_SKIP_APT:-0}" != 1 ]; then
  missing=()
  for p in "${APT_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ! command -v python3 >/dev/null; then missing+=(python3 python3-dev python3-venv); fi
  if [ ${#missing[@]} -gt 0 ]; then
    [ "$(id -u)" = 0 ] || fail "need root to apt-get install: ${missing[*]} (or set MOTIONLAB_SKIP_APT=1)"
    say "apt-get install ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq || fail "apt-get update"
    apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null || fail "apt-get install ${missing[*]}"
  else
    say "apt packages present"
  fi
fi

PY="$here/.venv/bin/python"
if [ ! -x "$PY" ]; then
  say "creating virtual environment .venv"
  if ! python3 -m venv .venv 2>/dev/null; then
    [ "$(id -u)" = 0 ] || fail "python3 -m venv failed; install python3-venv"
    apt-get install -y -qq python3-venv python3-dev >/dev/null || fail "apt-get install python3-venv"
    python3 -m venv .venv || fail "python3 -m venv"
  fi
fi
stamp=.venv/.motionlab-requirements
if ! cmp -s tools/requirements.txt "$stamp"; then
  say "pip install -r tools/requirements.txt"
  "$PY" -m pip install -q --upgrade pip || fail "pip upgrade"
  "$PY" -m pip install -q -r tools/requirements.txt || fail "pip install -r tools/requirements.txt"
  cp tools/requirements.txt "$stamp"
else
  say "Python requirements present"
fi
# pyfuzzylite is the reference of the FLL cross-check (tests/python/test_fll_fuzzylite.py).
# Its metadata pins numpy<2, which pandas and the rest here cannot have, yet it runs on
# numpy 2; so it is installed without its pins (its only dependency, numpy, is present).
if ! "$PY" -c "import fuzzylite" >/dev/null 2>&1; then
  say "pip install --no-deps pyfuzzylite==8.0.6"
  "$PY" -m pip install -q --no-deps pyfuzzylite==8.0.6 || fail "pip install --no-deps pyfuzzylite==8.0.6"
fi

# One CMake build serves everything: the editable install points the package
# at bindings/python and puts the extension there; ctest uses the same tree.
say "building (build/)"
mkdir -p build
# Through ccache when it is there: the wheel of tools/check_packaging.sh compiles
# the same sources with the same flags, and then only links.
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" \
  -DPython_EXECUTABLE="$PY" -DMOTIONLAB_INPLACE=ON >build/configure.log 2>&1 \
  || { cat build/configure.log; fail "cmake configure (log: build/configure.log)"; }
cmake --build build -j"$(nproc)" || fail "cmake --build build"

# Make `import motionlab` work in the venv without a second compile.
site="$("$PY" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')"
echo "$here/bindings/python" > "$site/motionlab-dev.pth"
"$PY" -c "import motionlab; print('[setup] motionlab', motionlab.__version__, 'from', motionlab.__file__)" \
  || fail "import motionlab"
