"""The package has no import cycle: every module imports, and the graph of
imports between the package's own modules, read from the source of each
module (module level and inside functions alike), is acyclic.

An edge A -> B means that A's source names B in an ``import`` statement:
``import motionlab.x``, ``from . import x`` (x a module: the edge goes to
it), ``from .x import name`` (to x), ``from . import name`` (name not a
module: to the package). A package's ``__init__`` is the package. Finding
papers by scanning (``importlib`` with a computed name) is not an import
statement and runs only once the generic modules are whole.
"""
import ast
import importlib
import importlib.machinery
import pkgutil
from pathlib import Path

import pytest

import motionlab as ml

PKG = Path(ml.__file__).resolve().parent


def module_files(root: Path, package: str, extensions: bool = True) -> dict:
    """{dotted name: file} of every module under ``root`` (the folder of
    ``package``): its Python files and (``extensions``) compiled extensions."""
    out = {}
    for f in sorted(root.rglob("*")):
        if f.suffix == ".py":
            parts = list(f.relative_to(root).with_suffix("").parts)
        elif extensions and any(f.name.endswith(s) for s in importlib.machinery.EXTENSION_SUFFIXES):
            parts = list(f.relative_to(root).parent.parts) + [f.name.split(".")[0]]
        else:
            continue
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join([package] + parts)] = f
    return out


def import_graph(root: Path, package: str) -> dict:
    """{module: set of the package's modules its source imports}."""
    files = module_files(root, package)
    graph = {m: set() for m in files}
    for mod, f in files.items():
        here = mod if f.name == "__init__.py" else mod.rpartition(".")[0]
        if f.suffix != ".py":
            continue  # an extension module: its imports are not read here
        for node in ast.walk(ast.parse(f.read_text(encoding="utf-8"), str(f))):
            targets = []
            if isinstance(node, ast.Import):
                for a in node.names:
                    name = a.name
                    while name and name not in files:  # import a.b.c where c is no module: a.b
                        name = name.rpartition(".")[0]
                    targets.append(name)
            elif isinstance(node, ast.ImportFrom):
                if node.level:
                    base = here.split(".")
                    base = base[:len(base) - (node.level - 1)]
                    base = ".".join(base + ([node.module] if node.module else []))
                else:
                    base = node.module or ""
                for a in node.names:
                    sub = f"{base}.{a.name}"
                    targets.append(sub if sub in files else base)
            graph[mod].update(t for t in targets if t in files and t != mod)
    return graph


def find_cycle(graph: dict):
    """One cycle of ``graph`` as a list of modules (first == last), or None."""
    state = {}  # 1: on the current path, 2: done
    path = []

    def visit(m):
        state[m] = 1
        path.append(m)
        for n in sorted(graph.get(m, ())):
            if state.get(n) == 1:
                return path[path.index(n):] + [n]
            if n not in state:
                c = visit(n)
                if c:
                    return c
        path.pop()
        state[m] = 2
        return None

    for m in sorted(graph):
        if m not in state:
            c = visit(m)
            if c:
                return c
    return None


def test_every_module_imports():
    names = [i.name for i in pkgutil.walk_packages(ml.__path__, prefix="motionlab.")
             if not i.name.endswith("__main__")]
    assert len(names) > 20
    for n in names:
        importlib.import_module(n)
    # the walk and the source files name the same modules
    assert set(names) | {"motionlab"} == {m for m in module_files(PKG, "motionlab", extensions=False)
                                          if not m.endswith("__main__")} | {"motionlab._core"}


def test_package_import_graph_is_acyclic():
    g = import_graph(PKG, "motionlab")
    # the graph is read, not empty: a few edges that must be there
    assert "motionlab.experiments" in g["motionlab.papers.p003.tasks"]
    assert "motionlab.papers.p003.runner" in g["motionlab.papers.p003.tasks"]
    assert "motionlab.figures" in g["motionlab.papers.p001.figures"]
    assert "motionlab.papers" in g["motionlab.experiments"]          # tasks() scans the papers
    cycle = find_cycle(g)
    assert cycle is None, "import cycle: " + " -> ".join(cycle)


def test_no_paper_named_in_the_generic_modules():
    """The generic machinery finds papers by scanning: no module outside
    motionlab/papers imports one by name."""
    g = import_graph(PKG, "motionlab")
    bad = {m: sorted(t for t in ts if t.startswith("motionlab.papers.")) for m, ts in g.items()
           if not m.startswith("motionlab.papers")}
    assert not {m: t for m, t in bad.items() if t}


@pytest.mark.parametrize("files, cycle", [
    # the shape of the old cycle: a sweep module importing a paper's runner, which imports the sweeps back
    ({"__init__.py": "", "sweeps.py": "def f():\n    from . import runner\n",
      "runner.py": "from .sweeps import f\n"}, ["pkg.runner", "pkg.sweeps", "pkg.runner"]),
    ({"__init__.py": "", "a.py": "import pkg.b\n", "b.py": "from pkg import c\n", "c.py": "from .a import x\n"},
     ["pkg.a", "pkg.b", "pkg.c", "pkg.a"]),
    ({"__init__.py": "from . import a\n", "a.py": "from . import helper\n", "helper.py": "x = 1\n"}, None),
])
def test_the_detector_finds_a_cycle(tmp_path, files, cycle):
    for name, text in files.items():
        (tmp_path / name).write_text(text, encoding="utf-8")
    assert find_cycle(import_graph(tmp_path, "pkg")) == cycle
