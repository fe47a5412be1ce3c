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
import shutil
import socket
import struct
import subprocess
import sys
import tempfile
import threading
import time
import urllib.request
from pathlib import Path

import pytest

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
CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"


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

class _WebSocket:
    """The client side of RFC 6455, just enough for the DevTools protocol:
    masked text frames out, (possibly fragmented) frames in."""

    def __init__(self, url, timeout=30):
        m = re.match(r"ws://([^/:]+):(\d+)(/.*)", url)
        self.sock = socket.create_connection((m.group(1), int(m.group(2))), timeout=timeout)
        key = base64.b64encode(os.urandom(16)).decode()
        self.sock.sendall((f"GET {m.group(3)} HTTP/1.1\r\nHost: {m.group(1)}:{m.group(2)}\r\n"
                           f"Upgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Key: {key}\r\n"
                           "Sec-WebSocket-Version: 13\r\n\r\n").encode())
        head = b""
        while b"\r\n\r\n" not in head:
            chunk = self.sock.recv(1)
            if not chunk:
                raise ConnectionError("the DevTools socket closed during the handshake")
            head += chunk
        assert head.startswith(b"HTTP/1.1 101"), head

    def _read(self, n):
        buf = b""
        while len(buf) < n:
            chunk = self.sock.recv(n - len(buf))
            if not chunk:
                raise ConnectionError("the DevTools socket closed")
            buf += chunk
        return buf

    def send(self, text):
        data = text.encode()
        n = len(data)
        head = bytes([0x81]) + (bytes([0x80 | n]) if n < 126 else
                                bytes([0x80 | 126]) + struct.pack(">H", n) if n < 1 << 16 else
                                bytes([0x80 | 127]) + struct.pack(">Q", n))
        mask = os.urandom(4)
        self.sock.sendall(head + mask + bytes(b ^ mask[i % 4] for i, b in enumerate(data)))

    def recv(self):
        parts = []
        while True:
            b0, b1 = self._read(2)
            n = b1 & 0x7F
            if n == 126:
                n = struct.unpack(">H", self._read(2))[0]
            elif n == 127:
                n = struct.unpack(">Q", self._read(8))[0]
            payload = self._read(n)
            op = b0 & 0x0F
            if op == 0x8:
                raise ConnectionError("the DevTools socket closed")
            if op in (0x9, 0xA):        # ping / pong: nothing the protocol needs
                continue
            parts.append(payload)
            if b0 & 0x80:
                return b"".join(parts).decode()


class _Page:
    """One Chromium tab driven over the DevTools protocol."""

    def __init__(self, ws_url):
        self.ws = _WebSocket(ws_url)
        self.next_id = 0
        self.events = []

    def call(self, method, **params):
        self.next_id += 1
        my = self.next_id
        self.ws.send(json.dumps({"id": my, "method": method, "params": params}))
        while True:
            msg = json.loads(self.ws.recv())
            if msg.get("id") == my:
                if "error" in msg:
                    raise RuntimeError(f"{method}: {msg['error']}")
                return msg.get("result", {})
            if "method" in msg:
                self.events.append(msg)

    def wait_event(self, name, timeout):
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            if any(e["method"] == name for e in self.events):
                return True
            self.ws.sock.settimeout(max(0.1, end - time.monotonic()))
            try:
                msg = json.loads(self.ws.recv())
            except socket.timeout:
                break
            finally:
                self.ws.sock.settimeout(30)
            if "method" in msg:
                self.events.append(msg)
        return any(e["method"] == name for e in self.events)

    def js(self, expr):
        r = self.call("Runtime.evaluate", expression=expr, returnByValue=True, awaitPromise=True)
        if "exceptionDetails" in r:
            raise RuntimeError(f"{expr}: {r['exceptionDetails']}")
        return r["result"].get("value")

    def problems(self):
        """Console errors, uncaught exceptions and failed requests seen so far."""
        out = []
        for e in self.events:
            p = e.get("params", {})
            if e["method"] == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
                out.append("console: " + " ".join(str(a.get("value", a.get("description"))) for a in p["args"]))
            elif e["method"] == "Runtime.exceptionThrown":
                d = p["exceptionDetails"]
                out.append("exception: " + d.get("exception", {}).get("description", d.get("text", "")))
            elif e["method"] == "Log.entryAdded" and p["entry"]["level"] == "error":
                out.append(f"log: {p['entry']['text']} {p['entry'].get('url', '')}")
            elif e["method"] == "Network.loadingFailed" and not p.get("canceled"):
                out.append(f"request failed: {p.get('errorText')}")
        return out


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
    if not os.access(CHROMIUM, os.X_OK):
        _skip("no chromium (tools/setup.sh installs Debian's chromium)")
    profile = tempfile.mkdtemp(prefix="motionlab-chromium-")
    proc = subprocess.Popen(
        [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--disable-extensions", "--mute-audio", f"--user-data-dir={profile}",
         "--remote-debugging-port=0", "--remote-debugging-address=127.0.0.1", "--window-size=1280,900",
         "about:blank"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        port_file = Path(profile) / "DevToolsActivePort"
        end = time.monotonic() + 60
        while not (port_file.is_file() and port_file.read_text().strip()):
            assert proc.poll() is None, f"chromium exited with {proc.returncode}"
            assert time.monotonic() < end, "chromium did not open its DevTools port in 60 s"
            time.sleep(0.1)
        port = int(port_file.read_text().split()[0])
        yield port
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
        shutil.rmtree(profile, ignore_errors=True)


def _open(port, url):
    """A fresh tab on url, loaded, with the protocol's event domains on from the start."""
    req = urllib.request.Request(f"http://127.0.0.1:{port}/json/new?about:blank", method="PUT")
    with urllib.request.urlopen(req, timeout=30) as r:
        target = json.load(r)
    page = _Page(target["webSocketDebuggerUrl"])
    for domain in ("Page", "Runtime", "Log", "Network"):
        page.call(f"{domain}.enable")
    page.call("Page.navigate", url=url)
    assert page.wait_event("Page.loadEventFired", 60), f"{url} did not finish loading in 60 s"
    # Images below the fold may be lazy: make every one load before judging it.
    page.js("""Promise.all([...document.images].map(i => { i.loading = 'eager';
               return i.complete ? 0 : new Promise(r => { i.onload = i.onerror = r; }); }))""")
    return page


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
