"""The documentation site (tools/docs.sh -> build/docs/html).

The generator of the Octave pages and the lesson cache are checked directly;
then headless Chromium opens the built site, served from 127.0.0.1, and
checks the index, a lesson and an API page the way a reader sees them: every
image loaded, code blocks present, the lesson's equations typeset by the
site's own MathJax, and no console error, uncaught exception or failed
request. The browser part skips when the site has not been built or is older
than its sources (the test command builds it after the main pytest run and
then runs this file again), or when Chromium is missing; with
MOTIONLAB_DOCS_REQUIRE_SITE=1 (the test command's docs step) those are
failures. MOTIONLAB_DOCS_SCREENSHOTS=DIR also saves a screenshot per page.
"""
import base64
import doctest
import functools
import http.server
import importlib
import importlib.util
import json
import os
import re
import sys
import threading
import time
from pathlib import Path

import pytest

import _cdp   # the DevTools client, shared with test_lessons_offline.py

ROOT = Path(__file__).resolve().parents[2]


def _site_module(name):
    """A script of docs/site, loaded from its file (it is not a package)."""
    sys.path.insert(0, str(ROOT / "docs" / "site"))   # stage.py imports octave_help
    try:
        return importlib.import_module(name)
    finally:
        sys.path.pop(0)


octave_help = _site_module("octave_help")
stage = _site_module("stage")

SITE = ROOT / "build" / "docs" / "html"
INST = ROOT / "bindings" / "octave" / "inst"


def _skip(reason):
    if os.environ.get("MOTIONLAB_DOCS_REQUIRE_SITE") == "1":
        pytest.fail(reason)
    pytest.skip(reason)


# --- the Octave pages -------------------------------------------------------

def test_octave_help_doctest():
    res = doctest.testmod(octave_help)
    assert res.attempted > 0 and res.failed == 0


def test_every_wrapper_gets_a_page_with_its_usage_and_example():
    wrappers = sorted(INST.glob("ml_*.m"))
    pages = octave_help.pages(INST)
    assert set(pages) == {f"{f.stem}.md" for f in wrappers} | {"index.md"}
    for f in wrappers:
        text = f.read_text(encoding="utf-8")
        h = octave_help.parse_help(text, f.stem)
        # The usage block is whole calls: it opens with one, and its parentheses close.
        usage = "\n".join(h.usage)
        assert re.match(rf"([^=]+ = )?{f.stem}\(", usage), (f.stem, usage)
        assert usage.count("(") == usage.count(")"), (f.stem, usage)
        # Every example line is a line of the file's comment block, verbatim.
        comment = [ln.lstrip()[1:].strip() for ln in text.splitlines() if ln.lstrip().startswith("%")]
        for ln in h.example.splitlines():
            assert ln.strip() in comment, (f.stem, ln)
        assert f"[{f.stem}]({f.stem}.md)" in pages["index.md"]
        assert pages[f"{f.stem}.md"].startswith(f"# {f.stem}\n")


def test_see_also_links_only_existing_pages():
    pages = octave_help.pages(INST)
    for name, text in pages.items():
        for target in re.findall(r"\]\((ml_\w+)\.md\)", text):
            assert f"{target}.md" in pages, (name, target)


def test_help_text_that_does_not_open_with_the_name_is_an_error():
    with pytest.raises(ValueError, match="ml_f"):
        octave_help.parse_help("function y = ml_f(x)\n% Doubles x.\n  y = 2 * x;\nend\n", "ml_f")
    with pytest.raises(ValueError, match="ml_f: no help text"):
        octave_help.parse_help("function y = ml_f(x)\n  y = 2 * x;\nend\n", "ml_f")


def test_docstring_bars_are_escaped_outside_literals():
    spec = importlib.util.spec_from_file_location("motionlab_docs_conf", ROOT / "docs" / "site" / "conf.py")
    conf = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(conf)
    lines = ["Stops when |x - goal| < tol (``|F| ~ 0``).", "", ">>> abs(-2)  # |x|", "2", "",
             "The table::", "", "    |a| b", "", "after |y|"]
    conf._escape_bars(None, "function", "f", None, {}, lines)
    assert lines == [r"Stops when \|x - goal\| < tol (``|F| ~ 0``).", "", ">>> abs(-2)  # |x|", "2", "",
                     "The table::", "", "    |a| b", "", r"after \|y\|"]


# --- the lesson cache ---------------------------------------------------------

def _nb(sources, quick=True):
    nb = {"cells": [{"cell_type": "code", "source": s, "metadata": {}, "outputs": [],
                     "execution_count": None} for s in sources],
          "metadata": {"motionlab": {"quick": True}} if quick else {}, "nbformat": 4, "nbformat_minor": 5}
    return json.dumps(nb)


def test_executed_lesson_is_reused_only_while_current(tmp_path):
    lesson, ran = tmp_path / "l.ipynb", tmp_path / "ran.ipynb"
    lesson.write_text(_nb(["x = 1", "x + 1"]))
    t = time.time()
    os.utime(lesson, (t - 100, t - 100))

    def run(sources, age, quick=True):
        ran.write_text(_nb(sources, quick))
        os.utime(ran, (t - age, t - age))
        return stage.executed_is_current(lesson, ran, t - 200)

    assert run(["x = 1", ["x ", "+ 1"]], 50)           # same cells (nbformat stores lines as lists)
    assert not run(["x = 1", "x + 2"], 50)             # a cell changed since the run
    assert not run(["x = 1", "x + 1"], 150)            # the lesson file is newer than the run
    assert not run(["x = 1", "x + 1"], 50, quick=False)   # not known to be a quick-mode run
    assert not stage.executed_is_current(lesson, ran, t - 10)   # the package changed after the run
    assert not stage.executed_is_current(lesson, tmp_path / "missing.ipynb", t - 200)


# --- the built site in a browser ------------------------------------------------

class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


@pytest.fixture(scope="module")
def site_url():
    stamp = SITE / ".built"   # tools/docs.sh writes it after a build without warnings
    if not stamp.is_file():
        _skip("the site is not built: run bash tools/docs.sh (the test command does)")
    sources = stage.newest_mtime(ROOT / "bindings" / "python" / "motionlab", ROOT / "bindings" / "octave" / "inst",
                                 ROOT / "docs", ROOT / "lessons")
    if stamp.stat().st_mtime < sources:
        _skip("the site is older than its sources: rebuild it with bash tools/docs.sh "
                    "(the test command does, then runs this file again)")
    handler = functools.partial(_QuietHandler, directory=str(SITE))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    yield f"http://127.0.0.1:{server.server_address[1]}"
    server.shutdown()
    server.server_close()


@pytest.fixture(scope="module")
def browser():
    if not _cdp.available():
        _skip("no chromium (tools/setup.sh installs Debian's chromium)")
    with _cdp.chromium() as port:
        yield port


_open = _cdp.open_page


def _check(port, url, min_images, min_code, shot_name, math=False):
    page = _open(port, url)
    if math:   # the site's own MathJax (no CDN) typesets the lesson's equations
        end = time.monotonic() + 30
        while time.monotonic() < end and not page.js("document.querySelectorAll('mjx-container').length"):
            time.sleep(0.2)
        assert page.js("document.querySelectorAll('mjx-container').length") > 0, f"{url}: no typeset math"
    imgs = page.js("[...document.images].map(i => [i.currentSrc || i.src, i.complete, i.naturalWidth])")
    broken = [s for s, done, w in imgs if not (done and w > 0)]
    assert not broken, f"{url}: images that did not load: {broken}"
    assert len(imgs) >= min_images, f"{url}: {len(imgs)} images, expected >= {min_images}"
    code = page.js("document.querySelectorAll('div.highlight pre').length")
    assert code >= min_code, f"{url}: {code} code blocks, expected >= {min_code}"
    title = page.js("document.title")
    assert "motionlab" in title, title
    shots = os.environ.get("MOTIONLAB_DOCS_SCREENSHOTS")
    if shots:
        png = page.call("Page.captureScreenshot", format="png")["data"]
        Path(shots).mkdir(parents=True, exist_ok=True)
        (Path(shots) / f"{shot_name}.png").write_bytes(base64.b64decode(png))
    time.sleep(0.5)   # late console messages (scripts run after load) still count
    page.wait_event("never", 0.1)
    assert not page.problems(), f"{url}: {page.problems()}"
    page.ws.sock.close()
    return imgs, code


def test_index_page(site_url, browser):
    _check(browser, f"{site_url}/index.html", min_images=1, min_code=1, shot_name="index")


def test_lesson_page(site_url, browser):
    imgs, _ = _check(browser, f"{site_url}/lessons/01_two_link_arm.html", min_images=3, min_code=10,
                     shot_name="lesson01", math=True)
    # The figures are the notebook's own outputs (myst-nb writes them beside the page).
    assert any("/_images/" in s for s, _, _ in imgs)


def test_api_page(site_url, browser):
    _, code = _check(browser, f"{site_url}/api/core.html", min_images=0, min_code=20, shot_name="api_core")
    # Every public name of motionlab._core has its entry on the page.
    html = (SITE / "api" / "core.html").read_text(encoding="utf-8")
    import motionlab._core as core
    public = [n for n in dir(core) if not n.startswith("_")]
    missing = [n for n in public if f'id="motionlab._core.{n}"' not in html]
    assert not missing, f"api/core.html lacks {missing}"


def test_gallery_page(site_url, browser):
    # Every figure of the report is on the page and loaded.
    report = (ROOT / "build" / "docs" / "src" / "gallery" / "report.md").read_text(encoding="utf-8")
    n_png = len(re.findall(r"!\[[^]]*\]\([^)]+\.png\)", report))
    assert n_png > 0
    imgs, _ = _check(browser, f"{site_url}/gallery/report.html", min_images=n_png, min_code=0,
                     shot_name="gallery")
    assert len(imgs) == n_png
