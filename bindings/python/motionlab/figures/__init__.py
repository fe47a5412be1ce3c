"""Every figure and table of the papers, regenerated from the core.

Each paper's figure modules live in its package (``motionlab/papers/pNNN/
figures.py`` or ``figures_<topic>.py``) and register their functions with
:func:`item` and :func:`claims` when imported; :func:`items` finds them by
scanning ``motionlab.papers``, so a new paper needs no edit here. They are
also shown here as ``pNNN`` / ``pNNN_<topic>`` (``motionlab.figures.p001``).
:func:`run` produces every item into a folder and writes the report
(``index.html`` and ``report.md``) with the paper's values beside ours.

>>> import motionlab.figures as mf
>>> [i.name for i in mf.items("p001")][:2]
['p001_fig03_spline_profiles', 'p001_fig04_arm_poses']

A paper's claims table (:func:`claims`) lists each quantitative or
comparative claim of the paper with its value, ours and a verdict; it is
written as ``pNNN_claims.csv`` and opens the paper's section of the report.
Items of one run share expensive sweeps through :func:`shared`, so a claim's
"ours" is the very number the paper's table shows.

From a shell: ``python -m motionlab.figures --out figures/out`` (add
``--quick`` for the reduced sizes the test suite uses).
"""
from __future__ import annotations

import csv
import dataclasses
import time
from pathlib import Path
from typing import Callable, List, Optional

import numpy as np


@dataclasses.dataclass
class Table:
    """A table of ours, optionally with the paper's values for comparison."""

    columns: List[str]
    rows: List[list]
    paper: Optional[dict] = None  # {"columns": [...], "rows": [[...]]}
    notes: str = ""

    def write_csv(self, path: Path) -> None:
        with open(path, "w", newline="", encoding="utf-8") as fh:
            w = csv.writer(fh)
            w.writerow(self.columns)
            for r in self.rows:
                w.writerow([_fmt(v) for v in r])


VERDICTS = ("holds", "partly", "does not hold")
CLAIM_COLUMNS = ["claim", "paper", "ours", "verdict", "reason"]


@dataclasses.dataclass
class Claim:
    """One claim of a paper: its value in the paper, ours, and whether it holds.

    >>> Claim("A* path length (m)", "8.13", "5.96", "partly", "our map is smaller").verdict
    'partly'
    """

    claim: str
    paper: str
    ours: str
    verdict: str
    reason: str = ""

    def __post_init__(self):
        if self.verdict not in VERDICTS:
            raise ValueError(f"verdict must be one of {VERDICTS}, got {self.verdict!r}")
        if self.verdict != "holds" and not self.reason:
            raise ValueError(f"reason: a claim that does not fully hold needs a measured reason ({self.claim!r})")

    def row(self) -> list:
        return [self.claim, self.paper, self.ours, self.verdict, self.reason]


def claims_table(claims: List[Claim], notes: str = "") -> Table:
    """The claims as a :class:`Table` with the columns claim, paper, ours, verdict, reason."""
    return Table(list(CLAIM_COLUMNS), [c.row() for c in claims], notes=notes)


@dataclasses.dataclass
class Item:
    paper: str
    kind: str  # "fig" | "table" | "claims"
    number: int
    slug: str
    paper_says: str
    func: Callable

    @property
    def name(self) -> str:
        if self.kind == "claims":
            return f"{self.paper}_claims"
        return f"{self.paper}_{self.kind}{self.number:02d}_{self.slug}"

    @property
    def filename(self) -> str:
        return self.name + (".png" if self.kind == "fig" else ".csv")


@dataclasses.dataclass
class Output:
    item: Item
    path: Path
    seconds: float
    notes: str = ""
    table: Optional[Table] = None
    backend: str = ""


_REGISTRY: List[Item] = []


def item(paper: str, kind: str, number: int, slug: str, paper_says: str):
    """Decorator registering a figure (returns a render.Figure or matplotlib Figure
    and optional notes) or a table (returns a :class:`Table`)."""

    def deco(fn):
        _REGISTRY.append(Item(paper, kind, number, slug, paper_says, fn))
        return fn

    return deco


def claims(paper: str, paper_says: str = "the claims of the paper's text and tables"):
    """Decorator registering a paper's claims table: the function takes ``quick``
    and returns a list of :class:`Claim` (or ``(claims, notes)``). It runs after
    the paper's figures and tables, so it can reuse their sweeps via :func:`shared`."""

    def deco(fn):
        def table(quick=False):
            res = fn(quick=quick)
            notes = ""
            if isinstance(res, tuple):
                res, notes = res
            return claims_table(list(res), notes)

        table.__name__ = fn.__name__
        table.__doc__ = fn.__doc__
        _REGISTRY.append(Item(paper, "claims", 0, "claims", paper_says, table))
        return fn

    return deco


_SHARED: dict = {}


def shared(key, compute: Callable):
    """``compute()`` once per figure run and key: the tables and the claims of a
    paper read one sweep, so every number in the report comes from one run.
    Outside :func:`run` (a lesson calling a table function) the value is cached
    too; :func:`run` starts with an empty cache.

    >>> shared(("doc", 1), lambda: 41 + 1)
    42
    """
    if key not in _SHARED:
        _SHARED[key] = compute()
    return _SHARED[key]


def _fmt(v):
    if isinstance(v, (float, np.floating)):
        return f"{float(v):.6g}"
    return v


def items(paper: Optional[str] = None) -> List[Item]:
    """Registered items, optionally of one paper, in paper/number order."""
    _import_papers()
    out = [i for i in _REGISTRY if paper is None or i.paper == paper]
    order = {"fig": 0, "table": 1, "claims": 2}
    return sorted(out, key=lambda i: (i.paper, order[i.kind], i.number))


def _import_papers():
    """Imports every paper's figure modules (``motionlab.papers``); each
    registers its items on import."""
    from .. import papers

    papers.load("figures")


def __getattr__(name: str):
    # ``figures.pNNN`` / ``figures.pNNN_<topic>``: a paper's figure module.
    from .. import papers

    mod = papers.view("figures", name) if not name.startswith("_") else None
    if mod is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    globals()[name] = mod  # found once; later lookups are plain attributes
    return mod


def __dir__():
    from .. import papers

    return sorted(set(globals()) | set(papers.views("figures")))


#: What the figure command writes for every figure unless told otherwise.
DEFAULT_FORMATS = ("png", "svg", "pdf")


def check_formats(formats) -> tuple:
    """The figure formats as a tuple, checked (png is always written: the report shows it).

    >>> check_formats("svg,png")
    ('png', 'svg')
    """
    if isinstance(formats, str):
        formats = [f.strip() for f in formats.split(",") if f.strip()]
    got = tuple(dict.fromkeys(str(f).lower() for f in formats))
    bad = [f for f in got if f not in DEFAULT_FORMATS]
    if bad or not got:
        raise ValueError(f"formats: expected some of {DEFAULT_FORMATS}, got {list(formats)!r}")
    return ("png",) + tuple(f for f in DEFAULT_FORMATS[1:] if f in got)


def save_figure(fig, path: Path, formats=("png",), dpi=None) -> str:
    """Writes a renderer Figure or a matplotlib Figure to ``path`` (PNG) and,
    for each further format, beside it with that suffix; returns the backend
    that drew the PNG. ``dpi`` sets the PNG resolution (figures are
    width/100 inches wide, so the default is 100)."""
    path = Path(path)
    formats = check_formats(formats)
    if hasattr(fig, "save_png"):
        for fmt in formats:
            fig.save(str(path.with_suffix("." + fmt)), dpi=dpi if fmt == "png" else None)
        return getattr(fig, "backend", "gl")
    for fmt in formats:  # a matplotlib.figure.Figure: Agg for PNG, its own vector backends
        fig.savefig(path.with_suffix("." + fmt), dpi=(dpi or fig.dpi) if fmt == "png" else fig.dpi)
    return "matplotlib-agg"


def produce(it: Item, out: Path, quick: bool = False, formats=("png",), dpi=None) -> Output:
    """Runs one item and writes its file into ``out`` (figures in every
    format of ``formats``)."""
    t0 = time.perf_counter()
    res = it.func(quick=quick)
    notes = ""
    if isinstance(res, tuple):
        res, notes = res
    path = out / it.filename
    table = None
    backend = ""
    if it.kind == "fig":
        backend = save_figure(res, path, formats, dpi)
    else:
        table = res
        res.write_csv(path)
        notes = notes or res.notes
    return Output(it, path, time.perf_counter() - t0, notes, table, backend)


def run(out="figures/out", quick: bool = False, papers=None, progress: bool = True,
        formats=DEFAULT_FORMATS, dpi=None) -> List[Output]:
    """Regenerates every registered item into ``out`` and writes the report.
    Figures are written in each of ``formats`` (PNG, SVG, PDF by default);
    ``dpi`` sets the PNG resolution (100 unless given)."""
    from .. import report

    formats = check_formats(formats)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    _SHARED.clear()
    todo = [i for i in items() if papers is None or i.paper in papers]
    bar = None
    if progress:
        try:
            from tqdm.auto import tqdm

            bar = tqdm(todo, desc="figures", unit="item")
        except ImportError:  # pragma: no cover
            bar = None
    results = []
    for it in bar if bar is not None else todo:
        if bar is not None:
            bar.set_postfix_str(it.name)
        results.append(produce(it, out, quick=quick, formats=formats, dpi=dpi))
    report.write(results, out, quick=quick, formats=formats)
    return results
