"""The package metadata is honest: pyproject.toml declares every third-party
module the package and the tests import, and the development requirements
(tools/requirements.txt) and the peer-benchmark list are the same packages as
the extras they stand for. (tools/check_packaging.sh installs the wheel into a
clean environment and runs a sweep, a figure and a lesson cell there.)"""
import ast
import importlib.metadata as md
import re
import sys
from pathlib import Path

import pytest

if sys.version_info < (3, 10):  # sys.stdlib_module_names, importlib.metadata.packages_distributions
    pytest.skip("needs Python 3.10", allow_module_level=True)
ROOT = Path(__file__).resolve().parents[2]
tomllib = pytest.importorskip("tomllib" if sys.version_info >= (3, 11) else "tomli")
PROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
# The package itself and the tests' own modules (helpers, one test importing another).
OWN = {"motionlab"} | {f.stem for f in (ROOT / "tests" / "python").glob("*.py")}


def _name(req):
    """'dask[distributed]>=2' -> 'dask[distributed]'; names normalised as pip does."""
    req = req.split("#")[0].split(";")[0].strip()
    m = re.match(r"([A-Za-z0-9][A-Za-z0-9._-]*)\s*(\[[^\]]*\])?", req)
    assert m, req
    return re.sub(r"[-_.]+", "-", m.group(1)).lower() + (m.group(2) or "").replace(" ", "")


def _lines(path):
    out = [ln.split("#")[0].strip() for ln in path.read_text(encoding="utf-8").splitlines()]
    return [ln for ln in out if ln]


def _extra(name):
    return {_name(r) for r in PROJECT["project"]["optional-dependencies"][name]}


def _imports(files):
    """Top-level third-party module names imported by the files, split into
    module-level imports and imports inside a function."""
    top, lazy = set(), set()
    for f in files:
        tree = ast.parse(f.read_text(encoding="utf-8"))
        nested = {id(n) for fn in ast.walk(tree) if isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef))
                  for n in ast.walk(fn) if n is not fn}
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                mods = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                mods = [node.module]
            else:
                continue
            for m in mods:
                root = m.split(".")[0]
                if root in sys.stdlib_module_names or root in OWN or root == "__future__":
                    continue
                (lazy if id(node) in nested else top).add(root)
    return top, lazy


def _dists(modules):
    """Import names -> the distributions that provide them (installed here)."""
    provider = md.packages_distributions()
    out = {}
    for m in modules:
        assert m in provider, f"{m} is imported but no installed distribution provides it"
        out[m] = {_name(d) for d in provider[m]}
    return out


def _declared_by(dists, declared):
    # dask[distributed] declares 'distributed' (the extra's own package) too.
    base = {d.split("[")[0] for d in declared}
    base |= {"distributed" for d in declared if d == "dask[distributed]"}
    return bool(dists & base)


# The only modules the package may import without declaring them as
# dependencies: optional ones, imported where they are used, each with the
# extra that installs it.
OPTIONAL = {"distributed": "dask",   # experiments.run(client=...) on a Dask cluster
            "ipywidgets": "lessons", "IPython": "lessons"}  # motionlab.explore, in a notebook


def test_runtime_imports_are_dependencies():
    top, lazy = _imports(sorted((ROOT / "bindings" / "python" / "motionlab").rglob("*.py")))
    deps = {_name(r) for r in PROJECT["project"]["dependencies"]}
    for mod, dists in _dists(top | lazy).items():
        if mod in OPTIONAL:
            assert mod in lazy - top, f"{mod} is optional, so it may only be imported inside a function"
            assert _declared_by(dists, _extra(OPTIONAL[mod])), f"{mod}: not in the {OPTIONAL[mod]} extra"
        else:
            assert _declared_by(dists, deps), f"motionlab imports {mod} ({dists}): add it to dependencies"


def test_test_imports_are_in_the_test_extra():
    top, lazy = _imports(sorted((ROOT / "tests" / "python").glob("*.py")))
    declared = {_name(r) for r in PROJECT["project"]["dependencies"]} | _extra("test")
    for mod, dists in _dists(top | lazy).items():
        assert _declared_by(dists, declared), f"the tests import {mod} ({dists}): add it to the test extra"


def test_requirements_txt_is_the_build_requirements_dependencies_and_extras():
    want = {_name(r) for r in PROJECT["build-system"]["requires"]}
    want |= {_name(r) for r in PROJECT["project"]["dependencies"]}
    for e in ("dask", "test", "lessons", "docs", "wheel"):
        want |= _extra(e)
    have = {_name(r) for r in _lines(ROOT / "tools" / "requirements.txt")}
    assert have == want, (f"only in tools/requirements.txt: {sorted(have - want)}; "
                          f"only in pyproject.toml: {sorted(want - have)}")


def test_peers_extra_is_the_peer_benchmark_list():
    have = {_name(r) for r in _lines(ROOT / "bench" / "requirements-peers.txt")}
    assert have == _extra("peers")


def test_license_and_typed_marker_are_shipped():
    assert PROJECT["project"]["license"] == {"text": "MIT"}
    text = (ROOT / "LICENSE").read_text(encoding="utf-8")
    assert text.startswith("MIT License") and "WITHOUT WARRANTY OF ANY KIND" in text
    # PEP 561: without the marker, type checkers ignore the package's stubs.
    assert (ROOT / "bindings" / "python" / "motionlab" / "py.typed").exists()
