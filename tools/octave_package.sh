#!/usr/bin/env bash
# Writes the Octave package dist/motionlab-VERSION.tar.gz (VERSION is the
# project() version of CMakeLists.txt), in Octave's package layout:
#   DESCRIPTION, COPYING (LICENSE), INDEX (the ml_* functions by module),
#   inst/ (the ml_*.m wrappers and the Ml*.m handle classes), src/Makefile +
#   the core and gateway sources.
# `pkg install` runs the Makefile, which compiles the MEX with mkoctfile; with
# MOTIONLAB_PREFIX set it links an installed core instead (see the Makefile).
#   bash tools/octave_package.sh            # -> dist/motionlab-VERSION.tar.gz
#   bash tools/octave_package.sh OUTDIR     # -> OUTDIR/motionlab-VERSION.tar.gz
# Prints the path of the tarball. Nothing is compiled here.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-$here/dist}"
oct="$here/bindings/octave"
fail() { printf '[octave-package] FAILED: %s\n' "$*" >&2; exit 1; }

version="$(sed -n 's/^project(motionlab VERSION \([0-9][0-9.]*\).*/\1/p' "$here/CMakeLists.txt")"
[ -n "$version" ] || fail "no 'project(motionlab VERSION x.y.z' line in CMakeLists.txt"
# The date of the last commit (today outside a checkout) keeps the tarball
# the same for the same sources.
date="$(git -C "$here" log -1 --format=%cs 2>/dev/null || date -u +%F)"

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
name="motionlab-$version"
pk="$tmp/$name"
mkdir -p "$pk/inst" "$pk/src/mex" "$pk/src/core/include/motionlab" "$pk/src/core/src" "$pk/src/core/render"

sed -e "s/@VERSION@/$version/" -e "s/@DATE@/$date/" "$oct/package/DESCRIPTION.in" >"$pk/DESCRIPTION"
cp "$here/LICENSE" "$pk/COPYING"
cp "$oct"/inst/ml_*.m "$oct"/inst/Ml*.m "$pk/inst/"
cp "$oct/package/Makefile" "$pk/src/Makefile"
# The MEX links the core and the offscreen renderer (mod_render.cpp: the
# ml_plot_* figures); the Makefile leaves the renderer out where libpng is
# missing, as the CMake build does without MOTIONLAB_RENDERER.
cp "$oct"/mex/* "$pk/src/mex/"
cp "$here"/core/include/motionlab/*.hpp "$pk/src/core/include/motionlab/"
cp "$here"/core/src/*.cpp "$here"/core/src/*.hpp "$pk/src/core/src/"
cp "$here"/core/render/*.cpp "$here"/core/render/*.hpp "$pk/src/core/render/"

# INDEX: each wrapper goes under the module of the gateway command it calls
# (the mod_<module>.cpp that registers it), so a new wrapper needs no entry
# here; only the titles of the modules are listed.
declare -A title=(
  [kinematics]="Planar arms" [ik]="Inverse kinematics" [spline]="Splines and timing"
  [field]="Potential fields" [line_field]="Line-obstacle fields" [contour]="Contours"
  [cspace]="Configuration space" [pipeline]="Arm trajectory pipeline (paper 001)"
  [fuzzy]="Fuzzy systems" [fugatp]="Two-arm fuzzy-GA planner (paper 000)"
  [cuckoo]="Optimisation: GA, COA, MCOA, EMCOA" [grid]="Occupancy grid maps"
  [astar]="Grid search" [pathcost]="Via-point path cost (paper 003)"
  [mobile]="Mobile base, LiDAR and navigation (paper 003)" [geometry]="Geometry"
  [lcp]="Linear complementarity" [timestep]="Complementarity time stepping (paper 004)"
  [rrt]="Kinodynamic planning (paper 004)" [render]="Figures (motionlab's renderer)"
  [objects]="Objects that live (handle classes)")
# Wrappers written in Octave alone (no gateway command of their own).
declare -A module_of=([ml_p000_case]=fugatp)
declare -A members=()
order=(kinematics ik spline field line_field contour cspace pipeline fuzzy fugatp cuckoo
       grid astar pathcost mobile geometry lcp timestep rrt render objects)
for f in "$oct"/inst/ml_*.m; do
  fn="$(basename "$f" .m)"
  mod="${module_of[$fn]:-}"
  if [ -z "$mod" ]; then
    cmd="$(grep -o "motionlab_mex('[a-z0-9_]*'" "$f" | head -n 1 | sed "s/motionlab_mex('//; s/'//")"
    [ -n "$cmd" ] || fail "$fn calls no motionlab_mex command; give it a module in module_of"
    src="$(grep -l "MOTIONLAB_MEX_COMMAND(\"$cmd\"," "$oct"/mex/mod_*.cpp | head -n 1)"
    [ -n "$src" ] || fail "$fn: no mex/mod_*.cpp registers the command '$cmd'"
    mod="$(basename "$src" .cpp)"; mod="${mod#mod_}"
  fi
  [ -n "${title[$mod]:-}" ] || fail "module '$mod' (of $fn) has no INDEX title in tools/octave_package.sh"
  members[$mod]="${members[$mod]:-} $fn"
done
# The handle classes (inst/Ml*.m) have a category of their own.
for f in "$oct"/inst/Ml*.m; do members[objects]="${members[objects]:-} $(basename "$f" .m)"; done
{
  echo "motionlab >> Motion planning of manipulators and mobile robots"
  for mod in "${order[@]}"; do
    [ -n "${members[$mod]:-}" ] || continue
    echo "${title[$mod]}"
    echo "${members[$mod]}"
  done
} >"$pk/INDEX"
for mod in "${!members[@]}"; do
  case " ${order[*]} " in *" $mod "*) ;; *) fail "module '$mod' is missing from the INDEX order" ;; esac
done

mkdir -p "$out"
tarball="$out/$name.tar.gz"
# Sorted names, one owner and the commit date make the same bytes each time.
tar -C "$tmp" --sort=name --owner=0 --group=0 --numeric-owner --mtime="$date 00:00Z" \
    -cf - "$name" | gzip -n >"$tarball"
echo "$tarball"
