"""``python -m motionlab.figures [--out DIR] [--quick] [--paper p001 ...] [--format png,svg,pdf] [--dpi N]``"""
import argparse
import os
import sys

from . import DEFAULT_FORMATS, check_formats, run


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m motionlab.figures", description=__doc__)
    ap.add_argument("--out", default="figures/out", help="output folder (default figures/out)")
    ap.add_argument("--quick", action="store_true", help="reduced sizes (what the tests use)")
    ap.add_argument("--paper", action="append", help="only these papers (p001, p000, p003, p004)")
    ap.add_argument("--no-progress", action="store_true")
    ap.add_argument("--workers", type=int, default=None,
                    help="run the 30-seed tables in a pool of N processes (sets MOTIONLAB_WORKERS)")
    ap.add_argument("--format", default=",".join(DEFAULT_FORMATS),
                    help="figure formats, comma-separated (default png,svg,pdf; png is always written)")
    ap.add_argument("--dpi", type=float, default=None,
                    help="PNG resolution; figures are width/100 inches wide (default 100, e.g. 300 for print)")
    a = ap.parse_args(argv)
    try:
        formats = check_formats(a.format)
    except ValueError as e:
        ap.error(str(e).replace("formats:", "--format:"))
    if a.dpi is not None and not (0 < a.dpi <= 1600):
        ap.error(f"--dpi: expected a resolution between 1 and 1600, got {a.dpi:g}")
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
    if "pdf" in formats:
        import shutil
        if shutil.which("rsvg-convert") is None:
            print("python -m motionlab.figures: error: PDF output needs rsvg-convert "
                  "(apt-get install librsvg2-bin, or --format png,svg)", file=sys.stderr)
            return 1
    results = run(a.out, quick=a.quick, papers=a.paper, progress=not a.no_progress, formats=formats, dpi=a.dpi)
    for r in results:
        print(f"{r.path}  ({r.seconds * 1000:.0f} ms{', ' + r.backend if r.backend else ''})")
    print(f"{len(results)} items and the report written to {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
