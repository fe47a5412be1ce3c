"""``python -m motionlab.figures [--out DIR] [--quick] [--paper pNNN ...] [--format png,svg,pdf] [--dpi N]
[--workers N] [--jobs N] [--profile]``"""
import argparse
import os
import sys
import time

from . import DEFAULT_FORMATS, check_formats, items, run


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m motionlab.figures", description=__doc__)
    ap.add_argument("--out", default="figures/out", help="output folder (default figures/out)")
    ap.add_argument("--quick", action="store_true", help="reduced sizes (what the tests use)")
    from .. import papers

    ap.add_argument("--paper", action="append",
                    help=f"only these papers (repeat the option; found: {', '.join(papers.names())})")
    ap.add_argument("--no-progress", action="store_true")
    ap.add_argument("--workers", type=int, default=None,
                    help="run the papers' seed sweeps in a pool of N processes (sets MOTIONLAB_WORKERS; "
                         "default: MOTIONLAB_WORKERS if set, else one per usable core at full size and 1 with --quick; "
                         "1: in this process)")
    ap.add_argument("--jobs", type=int, default=None,
                    help="run up to N papers at once, each in its own process (default: one per usable core; "
                         "1: one after the other in this process)")
    ap.add_argument("--profile", action="store_true",
                    help="after the run, list the items by time (slowest first) with their share of the total")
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
    for opt in ("workers", "jobs"):
        if getattr(a, opt) is not None and getattr(a, opt) < 1:
            ap.error(f"--{opt}: expected a positive number of processes, got {getattr(a, opt)}")
    # The sweeps give the same rows in a pool as in this process (seeded runs,
    # rows in grid order), so at full size a pool is the default wherever
    # there is more than one core: the seed sweeps are most of the command's
    # time. The quick sweeps are a few runs each, less than starting a pool.
    if a.workers is not None:
        os.environ["MOTIONLAB_WORKERS"] = str(a.workers)
    elif not os.environ.get("MOTIONLAB_WORKERS", "").strip():
        os.environ["MOTIONLAB_WORKERS"] = str(1 if a.quick else usable_cores())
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
    t0 = time.perf_counter()
    jobs = a.jobs if a.jobs is not None else usable_cores()
    papers = {i.paper for i in items() if a.paper is None or i.paper in a.paper}
    if jobs > 1 and len(papers) > 1:
        from . import _parallel
        results = _parallel.run(a.out, quick=a.quick, papers=a.paper, progress=not a.no_progress,
                                formats=formats, dpi=a.dpi, jobs=jobs)
    else:
        jobs = 1
        results = run(a.out, quick=a.quick, papers=a.paper, progress=not a.no_progress, formats=formats, dpi=a.dpi)
    total = time.perf_counter() - t0
    for r in results:
        print(f"{r.path}  ({r.seconds * 1000:.0f} ms{', ' + r.backend if r.backend else ''})")
    print(f"{len(results)} items and the report written to {a.out} in {total:.1f} s "
          f"({jobs} paper(s) at a time, sweeps on {os.environ['MOTIONLAB_WORKERS']} process(es))")
    if a.profile:
        print(profile_text(results, total))
    return 0


def usable_cores() -> int:
    """The cores this process may run on (its affinity mask where the system has one)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover (no sched_getaffinity: macOS, Windows)
        return max(1, os.cpu_count() or 1)


def profile_text(results, total: float) -> str:
    """The items by time, slowest first, each with its share of ``total``
    (the run's wall time; the rest is the report). An item that reads a
    sweep first pays for it, the items after it reuse it (``shared``). With
    papers running at once (``--jobs``) their items overlap in time, so the
    shares add up to more than 100 %.

    >>> from types import SimpleNamespace as NS
    >>> print(profile_text([NS(item=NS(name="a"), seconds=1.0), NS(item=NS(name="b"), seconds=3.0)], 4.0))
    seconds  share  item
        3.0    75%  b
        1.0    25%  a
        4.0   100%  total
    """
    lines = ["seconds  share  item"]
    for r in sorted(results, key=lambda r: -r.seconds):
        lines.append(f"{r.seconds:7.1f}  {100 * r.seconds / total:4.0f}%  {r.item.name}")
    lines.append(f"{total:7.1f}  {100:4.0f}%  total")
    return "\n".join(lines)


if __name__ == "__main__":
    sys.exit(main())
