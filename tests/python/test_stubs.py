"""The hand-kept type stubs of the extension (_core.pyi, render.pyi) agree
with the built module: every public name has a stub; mypy's stubtest finds no
difference in what exists, what is a property, class or enum member; and
every function's and method's signature (parameter names, order, kinds,
defaults, and the class it returns) matches the one pybind11 reports, read
through pybind11-stubgen. stubtest alone cannot see pybind11 signatures:
inspect.signature() fails on them, so stubtest skips them."""
import ast
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from motionlab import _core

ROOT = Path(__file__).resolve().parents[2]
PKG = ROOT / "bindings" / "python" / "motionlab"
STUB = PKG / "_core.pyi"
ALLOWLIST = Path(__file__).with_name("stubtest_allowlist.txt")


def _stub_names():
    tree = ast.parse(STUB.read_text(encoding="utf-8"))
    names = set()
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names.add(node.name)
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names.add(node.target.id)
        elif isinstance(node, ast.Assign):
            names.update(t.id for t in node.targets if isinstance(t, ast.Name))
    return names


def test_every_public_extension_name_has_a_stub():
    public = {n for n in dir(_core) if not n.startswith("_")}
    missing = sorted(public - _stub_names())
    assert not missing, f"not in _core.pyi: {missing}"


def _env():
    # The tree's own package (and its stubs) first, whatever is installed.
    return dict(os.environ, PYTHONPATH=os.pathsep.join([str(ROOT / "bindings" / "python"),
                                                        os.environ.get("PYTHONPATH", "")]))


def _pybind11_artefacts():
    """Allowlist lines for what every pybind11 class has and no stub can
    express (see stubtest_allowlist.txt)."""
    import motionlab.render as render
    lines = []
    for modname, mod in [("motionlab._core", _core), ("motionlab.render", render)]:
        for name in sorted(dir(mod)):
            cls = getattr(mod, name)
            if not isinstance(cls, type) or type(cls).__name__ != "pybind11_type":
                continue
            lines.append(re.escape(f"{modname}.{name}"))
            # A bound constructor is a pybind11 function ('instancemethod');
            # without one the class has the C slot wrapper that only raises.
            if type(cls.__dict__.get("__init__")).__name__ != "instancemethod":
                lines.append(rf"{lines[-1]}\.__init__")
    return lines


def test_stubtest_finds_no_difference(tmp_path):
    pytest.importorskip("mypy")
    allow = tmp_path / "allowlist.txt"
    allow.write_text("\n".join(_pybind11_artefacts()) + "\n", encoding="utf-8")
    r = subprocess.run([sys.executable, "-m", "mypy.stubtest", "motionlab._core", "motionlab.render",
                        "--allowlist", str(ALLOWLIST), "--allowlist", str(allow)],
                       cwd=tmp_path, env=_env(), capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stdout[-6000:] + r.stderr[-2000:]


# ---- signatures, from pybind11-stubgen ---------------------------------------
def _default(node):
    """A default as a comparable value, or None where it is not a literal."""
    if node is None:
        return None
    try:
        value = ast.literal_eval(node)
    except (ValueError, SyntaxError, TypeError):
        return None
    return None if value is Ellipsis else value


def _signature(fn):
    a = fn.args
    pos = a.posonlyargs + a.args
    defaults = [None] * (len(pos) - len(a.defaults)) + list(a.defaults)
    params = [(p.arg, "positional-only" if i < len(a.posonlyargs) else "positional",
               d is not None, _default(d)) for i, (p, d) in enumerate(zip(pos, defaults))]
    if a.vararg:
        params.append(("*", "var-positional", False, None))  # the name of *args is not visible to callers
    params += [(p.arg, "keyword-only", d is not None, _default(d)) for p, d in zip(a.kwonlyargs, a.kw_defaults)]
    if a.kwarg:
        params.append(("**", "var-keyword", False, None))
    return params


def _is_property(fn):
    return any((d.attr if isinstance(d, ast.Attribute) else getattr(d, "id", "")) in ("property", "setter")
               for d in fn.decorator_list)


def _callables(path):
    """'name' / 'Class.method' -> list of (signature, return annotation), one per overload."""
    out = {}

    def walk(body, prefix):
        for n in body:
            if isinstance(n, ast.FunctionDef) and not _is_property(n):
                ret = ast.unparse(n.returns) if n.returns is not None else ""
                out.setdefault(prefix + n.name, []).append((_signature(n), ret))
            elif isinstance(n, ast.ClassDef):
                walk(n.body, prefix + n.name + ".")
    walk(ast.parse(Path(path).read_text(encoding="utf-8")).body, "")
    return out


@pytest.fixture(scope="module")
def generated(tmp_path_factory):
    pytest.importorskip("pybind11_stubgen")
    out = tmp_path_factory.mktemp("stubgen")
    r = subprocess.run([sys.executable, "-m", "pybind11_stubgen", "motionlab._core", "-o", str(out)],
                       cwd=out, env=_env(), capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-3000:]
    return out / "motionlab" / "_core"


def _compare(hand_path, gen_path):
    hand, gen = _callables(hand_path), _callables(gen_path)
    classes = {n.name for n in ast.walk(ast.parse(gen_path.read_text(encoding="utf-8")))
               if isinstance(n, ast.ClassDef)}
    problems = []
    shape = lambda sig: tuple((name, kind, has) for name, kind, has, _ in sig)  # noqa: E731
    for name in sorted(set(hand) & set(gen)):
        h, g = hand[name], gen[name]
        if {shape(s) for s, _ in h} != {shape(s) for s, _ in g}:
            problems.append(f"{name}: stub {[shape(s) for s, _ in h]}\n    runtime {[shape(s) for s, _ in g]}")
            continue
        for hs, hret in h:
            gs, gret = next((s, r) for s, r in g if shape(s) == shape(hs))
            for (pname, _, _, hd), (_, _, _, gd) in zip(hs, gs):
                if hd is not None and gd is not None and hd != gd:
                    problems.append(f"{name}: default of {pname} is {hd!r} in the stub, {gd!r} at run time")
            gret = gret.replace("motionlab._core.", "")
            if gret in classes and gret not in hret:
                problems.append(f"{name}: returns {gret} at run time, the stub says {hret}")
    return problems, len(set(hand) & set(gen))


def test_core_signatures_match_the_extension(generated):
    problems, compared = _compare(STUB, generated / "__init__.pyi")
    assert compared > 100  # the comparison saw the API, not an empty file
    assert not problems, "\n".join(problems)


def test_render_signatures_match_the_extension(generated):
    problems, compared = _compare(PKG / "render.pyi", generated / "_render.pyi")
    assert compared > 10
    assert not problems, "\n".join(problems)
