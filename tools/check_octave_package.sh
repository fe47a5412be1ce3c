#!/usr/bin/env bash
# Checks the Octave package: builds the tarball (tools/octave_package.sh),
# installs it with `pkg install` into a throwaway package prefix and package
# list (the user's Octave packages are neither read nor written), loads it
# with `pkg load motionlab` in a fresh Octave, checks that every ml_*
# wrapper, every Ml* handle class and the MEX come from that prefix, and
# runs the %! test blocks of each; any failure fails the check.
# Nothing is compiled again: build/ (or $MOTIONLAB_BUILD_DIR) is installed
# into build/octave-package/prefix, and the package's Makefile links its
# static core (MOTIONLAB_PREFIX) and the gateway objects build/ compiled from
# the same sources (MOTIONLAB_MEX_OBJECTS). MOTIONLAB_OCTAVE_PACKAGE_COMPILE=1
# makes the Makefile compile the gateway itself (through ccache when it is
# there); a plain `pkg install` compiles the core too.
#   bash tools/check_octave_package.sh
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${MOTIONLAB_BUILD_DIR:-$here/build}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
say() { printf '[octave-package] %s\n' "$*"; }
fail() { say "FAILED: $*"; exit 1; }

# The prefix has a fixed place in the build tree (not under $tmp) so that
# ccache sees the same include paths every run and the gateway's objects
# come from its cache after the first run.
prefix="$build/octave-package/prefix"
rm -rf "$prefix"
cmake --install "$build" --prefix "$prefix" >"$tmp/install.log" 2>&1 \
  || { cat "$tmp/install.log"; fail "cmake --install $build"; }
tarball="$(bash "$here/tools/octave_package.sh" "$tmp/dist")"
say "built $(basename "$tarball") ($(du -k "$tarball" | cut -f1) kB)"

if command -v ccache >/dev/null && [ -z "${CXX:-}" ]; then
  export CXX="ccache $(mkoctfile -p CXX)"
fi
export MOTIONLAB_PREFIX="$prefix"
objdir="$build/CMakeFiles/motionlab_mex.dir/bindings/octave/mex"
if [ "${MOTIONLAB_OCTAVE_PACKAGE_COMPILE:-0}" != 1 ] && [ -d "$objdir" ]; then
  # Only when every gateway source of the package has its object in build/.
  objs=()
  for f in "$here"/bindings/octave/mex/*.cpp; do
    o="$objdir/$(basename "$f").o"
    [ "$o" -nt "$f" ] || { objs=(); break; }
    objs+=("$o")
  done
  if [ ${#objs[@]} -gt 0 ]; then export MOTIONLAB_MEX_OBJECTS="${objs[*]}"; fi
fi
how="gateway compiled"
[ -n "${MOTIONLAB_MEX_OBJECTS:-}" ] && how="gateway objects of build/ linked"
# --no-history: octave writes its history file at exit, and where that
# file's folder does not exist it prints "error: ignoring const
# execution_exception& while preparing to exit".
octave=(octave-cli --no-gui --norc --no-history --quiet)
# Every Octave below sees only the scratch package list and prefix.
setup="pkg('local_list', '$tmp/octave_packages'); pkg('global_list', '$tmp/global_packages');
       pkg('prefix', '$tmp/pkg', '$tmp/pkg');"

start=$(date +%s)
"${octave[@]}" --eval "$setup pkg('install', '-local', '-verbose', '$tarball');" >"$tmp/pkg_install.log" 2>&1 \
  || { tail -n 60 "$tmp/pkg_install.log"; fail "pkg install"; }
say "pkg install ($how, core linked from build/) took $(( $(date +%s) - start )) s"

start=$(date +%s)
cat >"$tmp/run_tests.m" <<EOF
$setup
pkg('load', 'motionlab');
root = '$tmp/pkg';
mex_file = which('motionlab_mex');
if ~strncmp(mex_file, root, numel(root))
  error('motionlab_mex is %s, not from the scratch prefix', mex_file);
end
d = [dir('$here/bindings/octave/inst/ml_*.m'); dir('$here/bindings/octave/inst/Ml*.m')];
names = sort(regexprep({d.name}, '\.m\$', ''));
bad = {}; total = 0;
for k = 1:numel(names)
  f = which(names{k});
  if ~strncmp(f, root, numel(root))
    bad{end+1} = sprintf('%s: not installed by the package (%s)', names{k}, f);
    continue;
  end
  logfile = fullfile('$tmp', [names{k} '.log']);
  fid = fopen(logfile, 'w');
  [n, nmax] = test(names{k}, 'quiet', fid);
  fclose(fid);
  total += nmax;
  if n < nmax
    printf('%s', fileread(logfile));
  end
  if nmax == 0
    bad{end+1} = sprintf('%s: no %%!test or %%!error block', names{k});
  elseif n < nmax
    bad{end+1} = sprintf('%s: %d of %d tests failed', names{k}, nmax - n, nmax);
  end
end
printf('%d wrappers, %d test blocks\n', numel(names), total);
if ~isempty(bad)
  printf('%s\n', bad{:});
  exit(1);
end
EOF
"${octave[@]}" "$tmp/run_tests.m" || fail "the wrappers' %! tests (see above)"
say "pkg load motionlab and every wrapper's %! tests passed in $(( $(date +%s) - start )) s"
