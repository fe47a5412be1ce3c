"""The lessons as a teacher hands them out (tools/handout.py) work offline.

The folder is written once, in quick mode, from the notebooks that
tests/python/test_lessons.py executed (build/lessons-executed/, reused while
current; a lesson without a current copy is executed here the same way).
Each page is then checked as text (no remote script or stylesheet, the
animations are animated PNGs in data URIs) and in headless Chromium with the
network cut off: the equations are typeset by the inlined MathJax (no raw
TeX left in the text), every image, the animations included, has loaded, and
there is no console error, uncaught exception or failed request. The
notebooks written beside the pages show their outputs untrusted: no output
is HTML with a script or JavaScript. MOTIONLAB_HANDOUT_SCREENSHOTS=DIR saves
a screenshot of the first displayed equation and of the first animation of
each page. Without Chromium the browser part skips.
"""
import base64
import importlib.util
import json
import os
import re
import time
from pathlib import Path

import pytest

import _cdp   # the DevTools client, shared with test_docs_site.py

ROOT = Path(__file__).resolve().parents[2]
LESSONS = sorted((ROOT / "lessons").glob("*.ipynb"))
# The lessons that animate something (lesson 01 §6, 03's dynamic case, 04 §7).
ANIMATED = {"01_two_link_arm", "03_fuzzy_ga_planner", "04_mobile_evolutionary"}


def _load_handout():
    spec = importlib.util.spec_from_file_location("motionlab_handout", ROOT / "tools" / "handout.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    for m in ("nbformat", "nbclient", "nbconvert"):
        pytest.importorskip(m)
    handout = _load_handout()
    out = tmp_path_factory.mktemp("handout")
    t0 = time.perf_counter()
    names = handout.handout(out, quick=True)
    assert names == [p.stem for p in LESSONS]
    print(f"handout folder written in {time.perf_counter() - t0:.1f} s")
    return out


def _data_images(html):
    """The bytes of every <img> data URI of a page, with its MIME type."""
    return [(m.group(1), base64.b64decode(m.group(2)))
            for m in re.finditer(r"<img\b[^>]*?src=\"data:(image/[a-z+]+);base64,([A-Za-z0-9+/=\s]+)\"", html)]


def _is_apng(data):
    # An animated PNG has its animation control chunk before the first image data.
    return data.startswith(b"\x89PNG") and 0 < data.find(b"acTL") < data.find(b"IDAT")


@pytest.mark.parametrize("lesson", LESSONS, ids=[p.stem for p in LESSONS])
def test_page_is_self_contained(folder, lesson):
    page = folder / f"{lesson.stem}.html"
    html = page.read_text(encoding="utf-8")
    remote = re.findall(r"<(?:link|script)\b[^>]*?\b(?:href|src)\s*=[^>]*>", html, re.I)
    assert not remote, f"{page.name} loads {remote[:3]}"       # everything is inline
    assert "window.MathJax" in html                           # MathJax inlined, configured
    apng = [d for mime, d in _data_images(html) if mime == "image/png" and _is_apng(d)]
    if lesson.stem in ANIMATED:
        assert apng, f"{page.name}: no animated PNG"
        assert all(len(d) < 2e6 for d in apng)
    assert "to_jshtml" not in html and "animation.js" not in html.lower()


def test_an_output_that_loads_from_a_cdn_is_refused():
    pytest.importorskip("nbconvert")
    handout = _load_handout()
    cell = {"cell_type": "code", "id": "c", "metadata": {}, "execution_count": 1, "source": "x",
            "outputs": [{"output_type": "display_data", "metadata": {},
                         "data": {"text/html": '<link rel="stylesheet" href="https://cdn.example.org/fa.css">'}}]}
    nb = {"cells": [cell], "metadata": {}, "nbformat": 4, "nbformat_minor": 5}
    with pytest.raises(ValueError, match="cdn.example.org"):
        handout.export_html(nb)
    cell["outputs"][0]["data"] = {"text/plain": "fine"}
    assert "cdn.example.org" not in handout.export_html(nb)


@pytest.mark.parametrize("lesson", LESSONS, ids=[p.stem for p in LESSONS])
def test_notebook_outputs_need_no_trust(folder, lesson):
    nb = json.loads((folder / lesson.name).read_text(encoding="utf-8"))
    assert nb["metadata"]["motionlab"]["quick"] is True
    for cell in nb["cells"]:
        for out in cell.get("outputs", []):
            data = out.get("data", {})
            assert "application/javascript" not in data, cell.get("id")
            html = "".join(data.get("text/html", ""))
            assert "<script" not in html.lower(), (cell.get("id"), html[:200])


@pytest.fixture(scope="module")
def browser():
    if not _cdp.available():
        pytest.skip("no chromium (tools/setup.sh installs Debian's chromium)")
    with _cdp.chromium() as port:
        yield port


# The visible text of the Markdown cells, without code and typeset math:
# what is left of TeX there was not typeset.
_MARKDOWN_TEXT = """[...document.querySelectorAll('.jp-MarkdownOutput')].map(e => {
    const c = e.cloneNode(true);
    c.querySelectorAll('code, pre, mjx-container, mjx-assistive-mml').forEach(x => x.remove());
    return c.textContent; }).join('\\n')"""


@pytest.mark.parametrize("lesson", LESSONS, ids=[p.stem for p in LESSONS])
def test_page_offline_in_a_browser(folder, browser, lesson):
    url = (folder / f"{lesson.stem}.html").as_uri()
    page = _cdp.open_page(browser, url, offline=True)
    try:
        # MathJax typesets after load; its startup promise resolves when it is done.
        n_math = page.js("MathJax.startup.promise.then(() => document.querySelectorAll('mjx-container').length)")
        src = "".join("".join(c["source"]) for c in json.loads(lesson.read_text(encoding="utf-8"))["cells"]
                      if c["cell_type"] == "markdown")
        if "$" in src:
            assert n_math > 0, f"{lesson.stem}: no typeset equation"
        assert page.js("document.querySelectorAll('mjx-merror, [data-mjx-error]').length") == 0, \
            f"{lesson.stem}: MathJax reported a TeX error"
        text = page.js(_MARKDOWN_TEXT)
        raw = re.findall(r"\$\$|\$[^$\n]{1,40}\$|\\(?:frac|begin|sum|mathbf|alpha|theta|varphi)\b", text)
        assert not raw, f"{lesson.stem}: untypeset TeX in the text: {raw[:5]}"
        imgs = page.js("[...document.images].map(i => [i.src.slice(0, 22), i.complete, i.naturalWidth])")
        broken = [s for s, done, w in imgs if not (done and w > 0)]
        assert not broken, f"{lesson.stem}: images that did not load: {broken}"
        html = (folder / f"{lesson.stem}.html").read_text(encoding="utf-8")
        n_anim = sum(_is_apng(d) for mime, d in _data_images(html) if mime == "image/png")
        shown = page.js("""[...document.images].filter(i => i.src.startsWith('data:image/png')
                           && i.naturalWidth > 0).length""")
        assert shown == len([1 for mime, _ in _data_images(html) if mime == "image/png"])
        assert (n_anim > 0) == (lesson.stem in ANIMATED)
        shots = os.environ.get("MOTIONLAB_HANDOUT_SCREENSHOTS")
        if shots:
            _screenshots(page, Path(shots), lesson.stem, html)
        time.sleep(0.3)            # late console messages still count
        page.wait_event("never", 0.1)
        assert not page.problems(), f"{lesson.stem}: {page.problems()}"
    finally:
        page.ws.sock.close()


def _screenshots(page, shots, stem, html):
    shots.mkdir(parents=True, exist_ok=True)
    box = """(sel => { const e = document.querySelector(sel); if (!e) return null;
              e.scrollIntoView({block: 'center'}); const b = e.getBoundingClientRect();
              return [b.left + window.scrollX, b.top + window.scrollY, b.width, b.height]; })"""
    targets = [("equation", "mjx-container[display='true']")]
    # the first animated image: its index among the page's images
    k = next((i for i, (_, d) in enumerate(_data_images(html)) if _is_apng(d)), None)
    if k is not None:
        page.js(f"document.images[{k}].id = 'first-animation'")
        targets.append(("animation", "#first-animation"))
    for name, sel in targets:
        b = page.js(f"{box}({json.dumps(sel)})")
        if b:
            pad = 24
            clip = dict(x=max(0, b[0] - pad), y=max(0, b[1] - pad), width=b[2] + 2 * pad, height=b[3] + 2 * pad)
            _cdp.screenshot(page, shots / f"{stem}-{name}.png", clip=clip)
