"""Every public name of the extension carries a docstring with an example,
and every example in the package runs and gives what it shows."""
import doctest
import enum
import inspect

import numpy as np
import pytest

import importlib
import pkgutil

import motionlab as ml
import motionlab.figures
from motionlab import _core


def _public(mod):
    return [(n, getattr(mod, n)) for n in dir(mod) if not n.startswith("_")]


def test_every_public_extension_name_has_an_example():
    missing = []
    for mod in (_core, _core._render):
        for name, obj in _public(mod):
            if inspect.ismodule(obj):
                continue
            if ">>>" not in (getattr(obj, "__doc__", "") or ""):
                missing.append(name)
    assert not missing, f"no >>> example in the docstring of: {missing}"


def _python_modules():
    """Every Python module of the package (found, not listed, so new ones are covered)."""
    mods = [ml]
    for info in pkgutil.walk_packages(ml.__path__, prefix="motionlab."):
        if info.name.split(".")[-1].startswith("_") or info.name.endswith("__main__"):
            continue
        mods.append(importlib.import_module(info.name))
    return mods


PY_MODULES = _python_modules()


@pytest.mark.parametrize("mod", PY_MODULES, ids=[m.__name__ for m in PY_MODULES])
def test_python_module_examples_run(mod):
    res = doctest.testmod(mod, optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    # the figure modules draw the papers' figures; their functions are examples enough
    assert res.attempted > 0 or mod.__name__.startswith("motionlab.figures.") or ".figures" in mod.__name__
    assert res.failed == 0


def test_extension_examples_run():
    finder = doctest.DocTestFinder(recurse=False)
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    ran = 0
    for mod in (_core, _core._render):
        for name, obj in _public(mod):
            if inspect.ismodule(obj):
                continue
            objs = [(name, obj)]
            if inspect.isclass(obj) and not issubclass(obj, enum.Enum):
                objs += [(f"{name}.{m}", v) for m, v in vars(obj).items() if not m.startswith("_")]
            for qual, o in objs:
                for t in finder.find(o, name=qual, globs={"ml": ml, "np": np}):
                    ran += len(t.examples)
                    runner.run(t)
    assert ran > 50
    assert runner.failures == 0
