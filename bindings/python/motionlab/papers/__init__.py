"""One package per paper: ``motionlab.papers.pNNN`` holds everything that is
specific to paper NNN, and the generic machinery finds it here by scanning.

A paper package declares its metadata in its ``__init__`` (``TITLE``, the
heading of its section in the figure report; ``LESSONS``, the lessons whose
exercises it holds; ``FIGURE_COST``, its relative time in the figure
command, used to start the long papers first) and may hold modules with
these roles, found by name:

- ``scenario``: the paper's data, shown as ``motionlab.scenarios.pNNN``;
- ``figures`` or ``figures_<topic>``: figures, tables and the claims table,
  registered with ``motionlab.figures.item`` / ``claims`` on import (shown as
  ``motionlab.figures.pNNN`` / ``pNNN_<topic>``);
- ``tasks``: sweep tasks for ``motionlab.experiments``, the functions named
  in its ``__all__`` (shown as ``motionlab.experiments.pNNN_<name>``);
- ``exercises`` or ``exercises_<topic>``: lesson exercises, registered with
  ``motionlab.exercises.exercise`` on import.

Any other module (a paper's own helpers) is the paper's business. Papers are
found in this folder and in every ``motionlab/papers`` folder on
``sys.path`` that is not part of another copy of the package, so a paper
may also live outside this checkout; see docs/adding_a_paper.md.

>>> from motionlab import papers
>>> papers.names()
['p000', 'p001', 'p003', 'p004']
>>> [m.__name__ for m in papers.modules("p000", "figures")]
['motionlab.papers.p000.figures_cspace', 'motionlab.papers.p000.figures_planner']
>>> papers.paper_of("motionlab.papers.p003.tasks"), papers.info("p003").lessons
('p003', ('04',))
"""
from __future__ import annotations

import dataclasses
import importlib
import os
import pkgutil
import re
import sys
from types import ModuleType
from typing import List, Optional, Tuple

#: The roles a paper's modules may have (see the module notes).
ROLES = ("scenario", "figures", "tasks", "exercises")
#: Roles that a paper may split into several modules, ``<role>_<topic>``.
SPLIT_ROLES = ("figures", "exercises")

_PAPER = re.compile(r"p\d{3}")


@dataclasses.dataclass(frozen=True)
class PaperInfo:
    """What a paper package declares about itself (defaults where it is silent)."""

    name: str
    title: str
    lessons: Tuple[str, ...]
    figure_cost: float


def _search_path() -> list:
    # A folder ``<entry>/motionlab/papers`` on sys.path whose ``motionlab``
    # has no ``__init__.py`` (papers shipped on their own, not a second copy
    # of the package) joins this package, also when it is added after
    # motionlab was imported.
    for entry in sys.path:
        base = os.path.join(entry or os.curdir, "motionlab")
        d = os.path.join(base, "papers")
        if d not in __path__ and os.path.isdir(d) and not os.path.exists(os.path.join(base, "__init__.py")):
            __path__.append(d)
    return list(__path__)


def names() -> List[str]:
    """The papers found, sorted: every subpackage named ``pNNN``.

    >>> from motionlab import papers
    >>> "p001" in papers.names()
    True
    """
    found = {i.name for i in pkgutil.iter_modules(_search_path()) if i.ispkg and _PAPER.fullmatch(i.name)}
    return sorted(found)


def _check(paper) -> str:
    if not isinstance(paper, str) or paper not in names():
        raise ValueError(f"paper: unknown paper {paper!r} (one of {names()})")
    return paper


def package(paper: str) -> ModuleType:
    """The paper's package, imported.

    >>> from motionlab import papers
    >>> papers.package("p004").__name__
    'motionlab.papers.p004'
    """
    mod = sys.modules.get(f"{__name__}.{paper}") if isinstance(paper, str) else None
    return mod if mod is not None else importlib.import_module(f"{__name__}.{_check(paper)}")


def info(paper: str) -> PaperInfo:
    """The metadata the paper's ``__init__`` declares.

    >>> from motionlab import papers
    >>> papers.info("p000").lessons
    ('02', '03')
    """
    pkg = package(paper)
    return PaperInfo(paper, str(getattr(pkg, "TITLE", paper)), tuple(getattr(pkg, "LESSONS", ())),
                     float(getattr(pkg, "FIGURE_COST", 0.0)))


def module_names(paper: str, role: str) -> List[str]:
    """The names (inside the paper package) of the paper's modules with ``role``, sorted.

    >>> from motionlab import papers
    >>> papers.module_names("p000", "exercises")
    ['exercises_cspace', 'exercises_planner']
    """
    if role not in ROLES:
        raise ValueError(f"role: expected one of {ROLES}, got {role!r}")
    pkg = package(paper)
    out = []
    for i in pkgutil.iter_modules(pkg.__path__):
        if i.name == role or (role in SPLIT_ROLES and i.name.startswith(role + "_")):
            out.append(i.name)
    return sorted(out)


def modules(paper: str, role: str) -> List[ModuleType]:
    """The paper's modules with ``role``, imported (importing one registers
    what it defines: figures, exercises).

    >>> from motionlab import papers
    >>> [m.__name__ for m in papers.modules("p004", "tasks")]
    ['motionlab.papers.p004.tasks']
    """
    pkg = package(paper).__name__
    return [importlib.import_module(f"{pkg}.{n}") for n in module_names(paper, role)]


def module(paper: str, role: str, topic: Optional[str] = None) -> Optional[ModuleType]:
    """One module of a paper: ``role`` (or ``role_topic``), imported; None when the paper has none.

    >>> from motionlab import papers
    >>> papers.module("p001", "scenario").__name__
    'motionlab.papers.p001.scenario'
    >>> papers.module("p001", "tasks") is None
    True
    """
    name = role if topic is None else f"{role}_{topic}"
    if name not in module_names(paper, role):
        return None
    return importlib.import_module(f"{package(paper).__name__}.{name}")


def load(role: Optional[str] = None) -> List[str]:
    """Imports the modules of every paper (of one ``role``, or all roles), so
    that everything they register is registered; returns the papers. Cheap
    when they are imported already: the machinery calls it before each use,
    so a paper added later is found too.

    >>> from motionlab import papers
    >>> papers.load("exercises")
    ['p000', 'p001', 'p003', 'p004']
    """
    roles = ROLES if role is None else (role,)
    found = names()
    for p in found:
        for r in roles:
            modules(p, r)
    return found


def paper_of(module_name: str) -> Optional[str]:
    """The paper a module belongs to (from its dotted name), or None.

    >>> from motionlab import papers
    >>> papers.paper_of("motionlab.papers.p000.figures_cspace"), papers.paper_of("motionlab.render")
    ('p000', None)
    """
    parts = str(module_name).split(".")
    if len(parts) > 2 and parts[:2] == __name__.split(".") and _PAPER.fullmatch(parts[2]):
        return parts[2]
    return None


def view(role: str, attr: str) -> Optional[ModuleType]:
    """The module a generic namespace shows as ``attr``: ``pNNN`` is the
    paper's ``role`` module, ``pNNN_<topic>`` its ``role_<topic>`` module
    (``motionlab.scenarios.p003``, ``motionlab.figures.p000_cspace``); None
    when there is no such module.

    >>> from motionlab import papers
    >>> papers.view("figures", "p000_planner").__name__
    'motionlab.papers.p000.figures_planner'
    """
    m = re.fullmatch(r"(p\d{3})(?:_(\w+))?", attr or "")
    if m is None or m.group(1) not in names():
        return None
    return module(m.group(1), role, m.group(2))


def views(role: str) -> List[str]:
    """The names :func:`view` answers for ``role`` (what ``dir()`` of the namespace lists).

    >>> from motionlab import papers
    >>> papers.views("figures")
    ['p000_cspace', 'p000_planner', 'p001', 'p003', 'p004']
    """
    out = []
    for p in names():
        for n in module_names(p, role):
            out.append(p if n == role else f"{p}_{n[len(role) + 1:]}")
    return out

