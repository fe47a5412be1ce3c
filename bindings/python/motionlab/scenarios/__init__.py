"""The papers' scenarios as data, loaded from the files in ``data/``.

One namespace per paper: ``p001`` is defined here; the other papers live in
their own modules of this package (``p000.py``, ``p003.py``, ``p004.py``) and
are imported automatically, so adding a paper needs no edit here.

>>> import motionlab as ml
>>> sc = ml.scenarios.p001.load()
>>> sc["field"]["goal"]
[100.0, 100.0]
>>> f = ml.scenarios.p001.field()      # the PotentialField of paper table 3
>>> f.goal.tolist()
[100.0, 100.0]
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


class _P001:
    """Paper 001: two-link planar arm, potential field, IK and cubic splines."""

    file = "p001/scenario.yaml"

    def load(self) -> dict:
        return load_yaml(self.file)

    def field(self, name: str = "field", **overrides):
        """``PotentialField`` of a named field scenario (``"field"`` = paper table 3, or ``"trap"``)."""
        from .. import _core

        sc = self.load()
        if not isinstance(name, str) or name not in ("field", "trap"):
            raise ValueError(f"name: unknown p001 field scenario {name!r} (use 'field' or 'trap')")
        base = sc["field"]
        spec = dict(base)
        spec.update(sc[name])
        params = {k: spec[k] for k in ("zeta", "d", "eta", "rho0")}
        params.update(overrides)
        return _core.PotentialField(spec["goal"], spec["obstacles"], **params)

    def start(self, name: str = "field"):
        import numpy as np

        if not isinstance(name, str) or name not in ("field", "trap"):
            raise ValueError(f"name: unknown p001 field scenario {name!r} (use 'field' or 'trap')")
        sc = self.load()
        return np.asarray(sc[name]["start"], dtype=float)

    def arm(self):
        """The two-link arm that follows the path (our choice: base (100, 0), L1 = L2 = 60)."""
        from .. import _core

        a = self.load()["arm"]
        return _core.PlanarArm(a["lengths"], base=tuple(a["base"]), base_angle=a["base_angle"])


p001 = _P001()

__all__ = ["p001", "load_yaml", "data_dir"]


def _import_papers():
    import importlib
    import pkgutil

    for info in pkgutil.iter_modules(__path__):
        if len(info.name) == 4 and info.name[0] == "p" and info.name[1:].isdigit():
            globals()[info.name] = importlib.import_module(f"{__name__}.{info.name}")
            __all__.append(info.name)


_import_papers()
