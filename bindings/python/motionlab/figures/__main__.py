"""``python -m motionlab.figures [--out DIR] [--quick] [--paper p001 ...]``"""
import argparse
import os
import sys

from . import run


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m motionlab.figures", description=__doc__)
    ap.add_argument("--out", default="figures/out", help="output folder (default figures/out)")
    ap.add_argument("--quick", action="store_true", help="reduced sizes (what the tests use)")
    ap.add_argument("--paper", action="append", help="only these papers (p001, p000, p003, p004)")
    ap.add_argument("--no-progress", action="store_true")
    ap.add_argument("--workers", type=int, default=None,
                    help="run the 30-seed tables in a pool of N processes (sets MOTIONLAB_WORKERS)")
    a = ap.parse_args(argv)
    if a.workers is not None:
        os.environ["MOTIONLAB_WORKERS"] = str(a.workers)
    # Without a usable OpenGL backend no figure can be drawn: say so in one
    # line (the renderer's message names both backends and what to install)
    # before any computation, instead of a traceback from the first figure.
    from .. import render
    try:
        render.Figure(width=8, height=8).render()
    except RuntimeError as e:
        print(f"python -m motionlab.figures: error: {e}", file=sys.stderr)
        return 1
    results = run(a.out, quick=a.quick, papers=a.paper, progress=not a.no_progress)
    for r in results:
        print(f"{r.path}  ({r.seconds * 1000:.0f} ms{', ' + r.backend if r.backend else ''})")
    print(f"{len(results)} items and the report written to {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
