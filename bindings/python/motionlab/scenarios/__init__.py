"""The papers' scenarios as data, loaded from the files in ``data/``.

This module holds the loader every paper uses (:func:`data_dir`,
:func:`load_yaml`); each paper's own scenario module lives in its package,
``motionlab/papers/pNNN/scenario.py``, and is shown here as ``pNNN``
(found by scanning ``motionlab.papers``), so adding a paper needs no edit
here.

>>> import motionlab as ml
>>> sc = ml.scenarios.p001.load()
>>> sc["field"]["goal"]
[100.0, 100.0]
>>> ml.scenarios.p003.__name__
'motionlab.papers.p003.scenario'
"""
from __future__ import annotations

import copy
import functools
from pathlib import Path

import yaml

_HERE = Path(__file__).resolve().parent.parent  # the motionlab package folder


def data_dir() -> Path:
    """Folder holding the scenario files (installed copy first, then the checkout)."""
    for cand in (_HERE / "data", _HERE.parents[2] / "data"):
        if cand.is_dir():
            return cand
    raise FileNotFoundError("motionlab data folder not found (expected next to the package or in the checkout)")


@functools.lru_cache(maxsize=None)
def _load_cached(relpath: str) -> dict:
    with open(data_dir() / relpath, encoding="utf-8") as fh:
        return yaml.safe_load(fh)


def load_yaml(relpath: str) -> dict:
    """A fresh copy of a scenario file's contents (callers may modify it).

    >>> import motionlab as ml
    >>> sorted(ml.scenarios.load_yaml("p004/examples.yaml"))
    ['example1', 'example2']
    """
    if not isinstance(relpath, str) or not relpath or "\0" in relpath:
        raise ValueError(f"relpath: expected a file name inside the data folder, got {relpath!r}")
    root = data_dir().resolve()
    path = (root / relpath).resolve()
    if root not in path.parents or not path.is_file():
        raise ValueError(f"relpath: no scenario file {relpath!r} in {root}")
    return copy.deepcopy(_load_cached(relpath))


__all__ = ["load_yaml", "data_dir"]


def __getattr__(name: str):
    # ``scenarios.pNNN``: the scenario module of paper NNN's package.
    from .. import papers

    mod = papers.view("scenario", name) if not name.startswith("_") else None
    if mod is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    globals()[name] = mod  # found once; later lookups are plain attributes
    return mod


def __dir__():
    from .. import papers

    return sorted(set(globals()) | set(papers.views("scenario")))
