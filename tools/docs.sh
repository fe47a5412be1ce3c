#!/usr/bin/env bash
# Builds the documentation site into build/docs/html/ (open
# build/docs/html/index.html in a browser; it needs no network): the lessons
# with their outputs, the Python API from the docstrings, one page per Octave
# wrapper from its help text, the notes in docs/ and the model notes, and the
# figure gallery with the report. Sphinx treats every warning as an error.
# Installs and builds whatever is missing first.
#   bash tools/docs.sh            # reuses executed lessons and figures when current
#   bash tools/docs.sh --fresh    # executes every lesson (and redraws the quick figures) again
# The lessons come from build/lessons-executed/ (written by
# tests/python/test_lessons.py) while they match the code, else they are
# executed here in quick mode; the gallery is figures/out/ when
# tools/figures.sh has written it, else a quick PNG figure run
# (docs/site/stage.py says which it took).
# MOTIONLAB_DOCS_SKIP_SETUP=1 skips tools/setup.sh (the test command has run
# it); MOTIONLAB_DOCS_PYTHON=... builds with another interpreter that has the
# docs extra.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
if [ "${MOTIONLAB_DOCS_SKIP_SETUP:-0}" != 1 ]; then bash tools/setup.sh; fi
PY="${MOTIONLAB_DOCS_PYTHON:-$here/.venv/bin/python}"
export PYTHONPATH="$here/bindings/python${PYTHONPATH:+:$PYTHONPATH}"
out=build/docs
start=$SECONDS
"$PY" docs/site/stage.py "$out/src" "$@"
echo "[docs] sphinx-build -W --keep-going ($out/src -> $out/html)"
"$PY" -m sphinx -b html -W --keep-going -q -c docs/site -d "$out/doctrees" "$out/src" "$out/html"
touch "$out/html/.built"   # tests/python/test_docs_site.py checks the site only when it is newer than its sources
echo "[docs] site written to $out/html/index.html in $((SECONDS - start)) s"
