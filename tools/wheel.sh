#!/usr/bin/env bash
# Builds motionlab's binary wheel into dist/ (or the folder given): pip builds
# it with scikit-build-core from the same CMakeLists as build/ (through ccache,
# so after tools/setup.sh the core's objects are reused and only the link
# runs), then `auditwheel repair` copies the shared libraries the extension
# links (NLopt, libpng, FreeType and theirs) into the wheel and gives it the
# manylinux tag this toolchain meets. The result installs with
# `pip install dist/motionlab-*.whl` into any venv of the same Python on a
# Linux of that glibc or newer, with no compiler and no -dev package.
# OpenGL is not bundled: the renderer opens the system's Mesa (libEGL or
# libOSMesa) at run time, as with a source build.
#   bash tools/wheel.sh [OUT_DIR]
# MOTIONLAB_PYTHON: the interpreter to build for (default .venv's).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
PY="${MOTIONLAB_PYTHON:-$here/.venv/bin/python}"
out="$(mkdir -p "${1:-$here/dist}" && cd "${1:-$here/dist}" && pwd)"
say() { printf '[wheel] %s\n' "$*"; }
if [ ! -x "$PY" ] || ! "$PY" -c "import auditwheel, scikit_build_core" >/dev/null 2>&1; then
  say "tools/setup.sh first (the venv with scikit-build-core and auditwheel)"
  bash "$here/tools/setup.sh" >/dev/null
fi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
t0=$SECONDS
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-Ccmake.define.CMAKE_CXX_COMPILER_LAUNCHER=ccache)
  # The same compiler path as build/ (CMake finds c++ there, g++ here, and
  # ccache keys on the compiler's name), so that build/'s objects are hits.
  cxx="$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$here/build/CMakeCache.txt" 2>/dev/null || true)"
  if [ -n "$cxx" ]; then launcher+=("-Ccmake.define.CMAKE_CXX_COMPILER=$cxx"); fi
fi
"$PY" -m pip wheel -q --no-build-isolation --no-deps "${launcher[@]}" \
  -Cbuild-dir="$here/build/wheel" -w "$tmp/raw" "$here"
raw=("$tmp"/raw/motionlab-*.whl)
say "built $(basename "${raw[0]}") ($((SECONDS - t0)) s)"
# auditwheel chooses the most widely installable manylinux tag the wheel's
# symbols allow; PATH gets the venv's bin for its patchelf.
PATH="$(dirname "$PY"):$PATH" "$PY" -m auditwheel repair -w "$tmp/fixed" "${raw[0]}" >"$tmp/repair.log" 2>&1 \
  || { cat "$tmp/repair.log"; say "FAILED: auditwheel repair"; exit 1; }
fixed=("$tmp"/fixed/motionlab-*.whl)
rm -f "$out"/motionlab-*.whl
cp "${fixed[0]}" "$out/"
whl="$out/$(basename "${fixed[0]}")"
bundled="$("$PY" -c 'import sys, zipfile; print(" ".join(sorted(n.split("/")[-1] for n in zipfile.ZipFile(sys.argv[1]).namelist() if "motionlab.libs/" in n and not n.endswith("/"))))' "$whl")"
say "$(basename "$whl"): $(du -k "$whl" | cut -f1) KiB, bundled: $bundled"
say "wrote $whl ($((SECONDS - t0)) s)"
