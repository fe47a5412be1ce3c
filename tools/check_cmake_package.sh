#!/usr/bin/env bash
# Checks the C++ package: installs the headers, libraries and
# motionlabConfig.cmake from the existing build (build/, or $MOTIONLAB_BUILD_DIR)
# into a throwaway prefix, then configures, builds and runs
# tests/cmake_consumer, a separate project that finds it with
# find_package(motionlab REQUIRED) and links motionlab::core (+ ::render);
# then configures the same project with add_subdirectory() of the sources.
# Nothing of motionlab is compiled again: only the consumer's one file.
#   bash tools/check_cmake_package.sh
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${MOTIONLAB_BUILD_DIR:-$here/build}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
say() { printf '[cmake-package] %s\n' "$*"; }

cmake --install "$build" --prefix "$tmp/prefix" >"$tmp/install.log" \
  || { cat "$tmp/install.log"; exit 1; }
config="$(find "$tmp/prefix" -name motionlabConfig.cmake | head -n 1)"
[ -n "$config" ] || { say "FAILED: no motionlabConfig.cmake under the prefix"; exit 1; }
say "installed $(grep -c '' "$tmp/install.log") files; config ${config#"$tmp/prefix/"}"

launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
gen=()
if command -v ninja >/dev/null; then gen=(-G Ninja); fi
# Only the prefix is given, as a user would; the package registry is off so
# nothing but the installed files can be found.
cmake -S "$here/tests/cmake_consumer" -B "$tmp/consumer" "${gen[@]}" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$tmp/prefix" -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON "${launcher[@]}" \
  >"$tmp/configure.log" 2>&1 || { cat "$tmp/configure.log"; say "FAILED: configure"; exit 1; }
cmake --build "$tmp/consumer" >"$tmp/build.log" 2>&1 || { cat "$tmp/build.log"; say "FAILED: build"; exit 1; }
(cd "$tmp/consumer" && ./consumer) || { say "FAILED: the consumer's checks"; exit 1; }
say "find_package(motionlab) consumer built and ran"
# The other way in: add_subdirectory() of the sources must define only the
# two libraries (the consumer's CMakeLists fails otherwise). Configured only;
# building it would compile the core again.
cmake -S "$here/tests/cmake_consumer" -B "$tmp/subdir" "${gen[@]}" -DMOTIONLAB_SOURCE_DIR="$here" \
  >"$tmp/subdir.log" 2>&1 || { cat "$tmp/subdir.log"; say "FAILED: add_subdirectory(motionlab)"; exit 1; }
say "add_subdirectory(motionlab) defines only motionlab::core and motionlab::render"
