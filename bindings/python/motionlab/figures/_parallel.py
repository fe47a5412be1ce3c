"""The figure command with the papers run side by side.

A paper's items share their sweeps through :func:`motionlab.figures.shared`,
whose keys all start with the paper, and read nothing of another paper. So
the papers are independent: each runs whole, in item order, in its own
spawned process (a fresh interpreter, a fresh ``shared`` cache, its own GL
context), and every paper computes exactly what the serial run computes.
The parent collects the outputs and writes the report in the serial run's
item order. The seed sweeps inside a paper still use their process pool
(``MOTIONLAB_WORKERS``): while one paper waits for its pool, another
paper's figures fill the other core.

>>> from motionlab.figures import _parallel
>>> _parallel.paper_order(["p001", "p003", "p009", "p004"])
['p004', 'p003', 'p001', 'p009']
"""
from __future__ import annotations

from pathlib import Path
from typing import List

def paper_order(papers) -> List[str]:
    """``papers`` in the order they are started: by the ``FIGURE_COST`` each
    paper's package declares (its measured figure-command time, ``--profile``),
    longest first, so the long ones do not end up running alone at the end;
    a paper that declares none (or is unknown) goes last."""
    from .. import papers as found

    known = set(found.names())
    cost = {p: found.info(p).figure_cost if p in known else 0.0 for p in papers}
    return sorted(papers, key=lambda p: (-cost[p], p))


def _run_paper(paper: str, out: str, quick: bool, formats, dpi) -> list:  # pragma: no cover (a worker)
    """In a worker process: every item of ``paper``, in item order; the outputs
    without their item (its function need not pickle), named instead."""
    from . import _SHARED, items, produce

    _SHARED.clear()
    res = []
    for it in items(paper):
        o = produce(it, Path(out), quick=quick, formats=formats, dpi=dpi)
        res.append((it.name, o.path, o.seconds, o.notes, o.table, o.backend))
    return res


def run(out="figures/out", quick: bool = False, papers=None, progress: bool = True,
        formats=None, dpi=None, jobs: int = 2) -> list:
    """As :func:`motionlab.figures.run` (same files, same report), with up to
    ``jobs`` papers running at once, each in its own process."""
    import concurrent.futures as cf
    import multiprocessing

    from .. import report
    from . import DEFAULT_FORMATS, Output, check_formats, items

    formats = check_formats(formats if formats is not None else DEFAULT_FORMATS)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    todo = [i for i in items() if papers is None or i.paper in papers]
    by_name = {i.name: i for i in todo}
    names = paper_order(dict.fromkeys(i.paper for i in todo))
    bar = None
    if progress:
        try:
            from tqdm.auto import tqdm

            bar = tqdm(total=len(todo), desc="figures", unit="item")
        except ImportError:  # pragma: no cover
            bar = None
    done = {}
    # spawn, not fork: a forked process that has used the GL renderer can hang
    ctx = multiprocessing.get_context("spawn")
    with cf.ProcessPoolExecutor(max_workers=max(1, min(int(jobs), len(names))), mp_context=ctx) as pool:
        futs = {pool.submit(_run_paper, p, str(out), quick, formats, dpi): p for p in names}
        try:
            for f in cf.as_completed(futs):
                rows = f.result()  # an item's exception is raised here, as in the serial run
                for name, path, seconds, notes, table, backend in rows:
                    done[name] = Output(by_name[name], Path(path), seconds, notes, table, backend)
                if bar is not None:
                    bar.update(len(rows))
                    bar.set_postfix_str(futs[f])
        except BaseException:
            for f in futs:
                f.cancel()
            raise
        finally:
            if bar is not None:
                bar.close()
    results = [done[i.name] for i in todo]
    report.write(results, out, quick=quick, formats=formats)
    return results
