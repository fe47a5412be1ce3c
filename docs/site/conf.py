"""Sphinx configuration of the motionlab documentation site.

Built by ``bash tools/docs.sh``: docs/site/stage.py first lays the sources out
in build/docs/src (these pages, the notes in docs/, the executed lessons, one
page per Octave wrapper, the figure report), then ``sphinx-build -c docs/site``
turns them into build/docs/html with warnings as errors. The site needs no
network: MathJax is served from the site itself (sphinx-mathjax-offline) and
myst-nb's widget scripts, which would come from a CDN, are switched off.
"""
import os
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
# The checkout's package, as everywhere in the project (PYTHONPATH wins).
sys.path.insert(0, str(ROOT / "bindings" / "python"))

project = "motionlab"
author = "the motionlab authors"
import motionlab  # noqa: E402

release = version = motionlab.__version__
copyright = "motionlab authors, MIT licence"

extensions = [
    "myst_nb",                  # Markdown (MyST) pages and executed notebooks
    "sphinx.ext.autodoc",
    "sphinx.ext.napoleon",      # the docstrings are numpydoc-style
    "sphinx-mathjax-offline",   # MathJax 3 copied into _static: no CDN
]
exclude_patterns = ["_build", "**.ipynb_checkpoints"]
root_doc = "index"

# The lessons arrive executed (stage.py reuses the notebooks that
# tests/python/test_lessons.py ran, or runs them itself): never again here.
nb_execution_mode = "off"
nb_ipywidgets_js = {}           # no require.js / widget manager from a CDN
nb_merge_streams = True
myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence", "html_image"]
myst_heading_anchors = 3

autodoc_default_options = {"members": True, "undoc-members": True, "member-order": "bysource"}
autodoc_docstring_signature = True   # pybind11 puts the signature on the docstring's first line
autodoc_typehints = "signature"
autodoc_class_signature = "separated"
napoleon_numpy_docstring = True
napoleon_google_docstring = False
napoleon_use_rtype = False

html_theme = "furo"
html_title = f"motionlab {release}"
html_static_path = ["_static"]
html_css_files = ["animation-icons.css"]   # see stage.py: the lessons' animations without a CDN
html_favicon = "_static/favicon.svg"
html_show_sourcelink = False
html_last_updated_fmt = None

# MOTIONLAB_DOCS_NITPICKY=1 also reports every unresolved cross-reference.
nitpicky = os.environ.get("MOTIONLAB_DOCS_NITPICKY") == "1"

# myst-nb warns when a notebook's headings skip a level (a lesson's "###"
# right under its title); the lessons are written for Jupyter, where that is
# fine, so the site takes their headings as they are.
suppress_warnings = ["myst.header"]

# In the docstrings `|x|` is an absolute value or a norm, never a reST
# substitution: escape the bars, except inside ``literals``, doctests and
# literal blocks, where reST shows text as written.
_LITERAL = re.compile(r"(``.+?``)")


def _escape_bars(app, what, name, obj, options, lines):
    out, mode, indent, pending = [], None, 0, False
    for ln in lines:
        s, ind = ln.strip(), len(ln) - len(ln.lstrip())
        if mode == "doctest":
            mode = mode if s else None
            out.append(ln)
            continue
        if mode == "literal":
            if not s or ind > indent:
                out.append(ln)
                continue
            mode = None
        if pending and s:
            pending = False
            if ind > indent:
                mode = "literal"
                out.append(ln)
                continue
        if s.startswith(">>>"):
            mode = "doctest"
            out.append(ln)
            continue
        if s.endswith("::"):
            pending, indent = True, ind
        out.append("".join(p if p.startswith("``") else p.replace("|", r"\|") for p in _LITERAL.split(ln)))
    lines[:] = out


_OVERLOAD = re.compile(r"^(\d+)\. (\w+\(.*\).*)$")


def _literal_overloads(app, what, name, obj, options, lines):
    # pybind11 lists an overloaded function's signatures as "1. f(a, *, out=None) -> R";
    # shown as code, their `*` is not read as emphasis.
    if not any(ln.strip() == "Overloaded function." for ln in lines):
        return
    lines[:] = [_OVERLOAD.sub(lambda m: f"{m.group(1)}. ``{m.group(2)}``", ln) for ln in lines]


def setup(app):
    app.connect("autodoc-process-docstring", _literal_overloads)
    app.connect("autodoc-process-docstring", _escape_bars)
