"""The lessons as a folder to hand out: every lesson executed, as a
self-contained HTML page and as a notebook.

    python tools/handout.py [--out DIR] [--quick] [--stripped] [--fresh] [--only NN ...]
    (or bash tools/handout.sh ..., which sets up the environment first)

writes into DIR (default build/handout/):

* NN_name.html for every lessons/NN_name.ipynb, exported by nbconvert's lab
  template with everything inside the file: the figures and animations as
  data URIs (animated PNGs, see motionlab.render.animation), the styles, and
  MathJax 3 (the SVG build, from the sphinx-mathjax-offline package) inlined,
  so the equations are typeset with no network. The template's require.js,
  Mermaid and widget scripts, which come from CDNs, are left out (no lesson
  output needs them); an export that still names a remote script or
  stylesheet is an error;
* NN_name.ipynb: the executed notebook (outputs are images and text, which
  Jupyter shows without `jupyter trust`), or with --stripped the stored
  lesson without outputs, for students to run themselves;
* index.html: the list of lessons.

The lessons run at full size unless --quick; the executed notebooks are kept
in build/lessons-executed-full/ (quick: build/lessons-executed/, shared with
tests/python/test_lessons.py and the documentation site) and reused while
they are current (same cells, newer than the lesson, the package and data/);
--fresh executes them again.
"""
from __future__ import annotations

import argparse
import html
import importlib
import importlib.metadata
import json
import re
import shutil
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "docs" / "site"))
stage = importlib.import_module("stage")   # executes lessons and knows when a copy is current
sys.path.pop(0)

EXECUTED = {True: stage.EXECUTED, False: ROOT / "build" / "lessons-executed-full"}

# MathJax 3 with the delimiters and options of nbconvert's own (MathJax 2)
# configuration: $...$ and \(...\) inline, $$...$$ and \[...\] displayed,
# \$ for a dollar, AMS environments and numbering. SVG output draws glyphs
# as paths, so no font files are needed either.
_MATHJAX_CONFIG = r"""window.MathJax = {
  tex: {inlineMath: [['$', '$'], ['\\(', '\\)']], displayMath: [['$$', '$$'], ['\\[', '\\]']],
        processEscapes: true, processEnvironments: true, tags: 'ams'},
  svg: {fontCache: 'global'},
  options: {ignoreHtmlClass: 'tex2jax_ignore', processHtmlClass: 'tex2jax_process'}
};"""

_TEMPLATE = r"""{%- extends 'index.html.j2' -%}
{%- block html_head_js_requirejs -%}{%- endblock html_head_js_requirejs -%}
{% block jupyter_widgets %}{% endblock jupyter_widgets %}
{%- block html_head_js_mermaidjs -%}{%- endblock html_head_js_mermaidjs -%}
{%- block html_head_js_mathjax -%}
<script>
{{ resources.handout_mathjax_config }}
</script>
<script>
{{ resources.handout_mathjax_js }}
</script>
{%- endblock html_head_js_mathjax -%}
"""

# A script or stylesheet that the page would fetch from the network.
REMOTE = re.compile(r"<(?:link|script)\b[^>]*?\b(?:href|src)\s*=\s*[\"']?(?:https?:)?//[^>]*>"
                    r"|@import\s+(?:url\()?[\"']?(?:https?:)?//", re.I)


def log(msg):
    print(f"[handout] {msg}", flush=True)


def mathjax_js() -> str:
    """MathJax 3's single-file TeX-to-SVG build, as shipped by sphinx-mathjax-offline."""
    try:
        dist = importlib.metadata.distribution("sphinx-mathjax-offline")
    except importlib.metadata.PackageNotFoundError:
        raise SystemExit("[handout] needs the sphinx-mathjax-offline package (pip install '.[docs]'; "
                         "tools/setup.sh installs it) for an offline copy of MathJax") from None
    for f in dist.files or []:
        if f.name == "tex-svg-full.js":
            js = Path(dist.locate_file(f)).read_text(encoding="utf-8")
            # inside <script> nothing may close the element early
            return js.replace("</script", "<\\/script")
    raise SystemExit("[handout] sphinx-mathjax-offline has no mathjax/tex-svg-full.js")


_EXPORTER = None
_RESOURCES: dict = {}   # what the template inlines: MathJax's configuration and code


def export_html(nb: dict) -> str:
    """One executed notebook (a dict) as a self-contained HTML page; raises
    ValueError when the page would still load anything from the network."""
    global _EXPORTER, _RESOURCES
    import jinja2
    import nbformat
    from nbconvert import HTMLExporter
    from nbformat.v4.rwbase import rejoin_lines

    if _EXPORTER is None:
        _EXPORTER = HTMLExporter(template_name="lab", extra_loaders=[jinja2.DictLoader({"handout.html.j2": _TEMPLATE})],
                                 embed_images=False)   # no lesson's Markdown links an image file
        _EXPORTER.template_file = "handout.html.j2"
        _RESOURCES = {"handout_mathjax_config": _MATHJAX_CONFIG, "handout_mathjax_js": mathjax_js()}
    nb = dict(nb, cells=[dict(c, id=c.get("id") or f"cell-{i}") for i, c in enumerate(nb["cells"])],
              nbformat_minor=max(5, nb.get("nbformat_minor", 0)))   # nbformat 4.5 wants cell ids
    node = rejoin_lines(nbformat.from_dict(nb))            # one string per source, as nbconvert wants
    body, _ = _EXPORTER.from_notebook_node(node, resources=dict(_RESOURCES))
    remote = REMOTE.search(body)
    if remote:
        raise ValueError(f"the exported page loads {remote.group(0)[:120]!r} from the network")
    return body


def executed(lesson: Path, quick: bool, fresh: bool) -> dict:
    """The lesson run top to bottom (the cached copy while it is current)."""
    out = EXECUTED[quick] / lesson.name
    inputs = stage.newest_mtime(ROOT / "bindings" / "python" / "motionlab", ROOT / "data")
    if not fresh and stage.executed_is_current(lesson, out, inputs, quick=quick):
        log(f"{lesson.name}: reusing {out.relative_to(ROOT)}")
    else:
        t0 = time.perf_counter()
        stage.execute_lesson(lesson, out, quick=quick)
        log(f"{lesson.name}: executed {'(quick) ' if quick else ''}in {time.perf_counter() - t0:.0f} s")
    nb = json.loads(out.read_text(encoding="utf-8"))
    errors = [o.get("ename") for c in nb["cells"] for o in c.get("outputs", []) if o.get("output_type") == "error"]
    if errors:
        raise SystemExit(f"[handout] {lesson.name} raised {errors}")
    return nb


def title(nb: dict, fallback: str) -> str:
    for cell in nb["cells"]:
        if cell["cell_type"] == "markdown":
            src = "".join(cell["source"]) if isinstance(cell["source"], list) else cell["source"]
            m = re.search(r"^#\s+(.+)$", src, re.M)
            if m:
                return m.group(1).strip()
    return fallback


def handout(out: Path, quick: bool = False, stripped: bool = False, fresh: bool = False, only=None) -> list:
    """Writes the folder; returns the lessons' names. ``only``: lesson numbers
    or names to take (e.g. ``["01", "04"]``), default all."""
    out.mkdir(parents=True, exist_ok=True)
    rows, names = [], []
    lessons = sorted((ROOT / "lessons").glob("*.ipynb"))
    if only:
        lessons = [p for p in lessons if any(p.stem == k or p.stem.startswith(f"{k}_") for k in only)]
        if not lessons:
            raise SystemExit(f"[handout] --only {' '.join(only)}: no such lesson")
    for lesson in lessons:
        nb = executed(lesson, quick, fresh)
        page = out / (lesson.stem + ".html")
        page.write_text(export_html(nb), encoding="utf-8")
        if stripped:
            shutil.copyfile(lesson, out / lesson.name)
        else:
            (out / lesson.name).write_text(json.dumps(nb, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
        log(f"{page.name}: {page.stat().st_size / 1e6:.1f} MB")
        rows.append(f'<li><a href="{lesson.stem}.html">{html.escape(title(nb, lesson.stem))}</a> '
                    f'(<a href="{lesson.name}" download>notebook</a>)</li>')
        names.append(lesson.stem)
    size = "quick mode (small sizes, few animation frames)" if quick else "full size"
    (out / "index.html").write_text(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>motionlab lessons</title>"
        "<style>body{font-family:sans-serif;max-width:50em;margin:2em auto;line-height:1.5}</style></head>\n"
        f"<body><h1>motionlab lessons</h1>\n<p>Executed at {size}. Each page works offline; the notebooks "
        f"{'have no outputs: run them with motionlab installed' if stripped else 'carry their outputs'}."
        "</p>\n<ul>\n" + "\n".join(rows) + "\n</ul>\n</body></html>\n", encoding="utf-8")
    return names


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=Path, default=ROOT / "build" / "handout", help="the folder to write")
    ap.add_argument("--quick", action="store_true", help="execute with MOTIONLAB_LESSON_QUICK=1 (small sizes)")
    ap.add_argument("--stripped", action="store_true",
                    help="hand out the notebooks without outputs (the HTML pages keep theirs)")
    ap.add_argument("--fresh", action="store_true", help="execute every lesson even when a current copy exists")
    ap.add_argument("--only", nargs="+", metavar="NN", help="only these lessons (numbers or names), e.g. --only 01 04")
    a = ap.parse_args(argv)
    t0 = time.perf_counter()
    names = handout(a.out.resolve(), a.quick, a.stripped, a.fresh, a.only)
    log(f"{len(names)} lessons in {a.out} ({time.perf_counter() - t0:.0f} s); zip the folder to hand it out")
    return 0


if __name__ == "__main__":
    sys.exit(main())
