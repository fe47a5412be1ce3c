"""Lay out the sources of the documentation site (run by tools/docs.sh).

    python docs/site/stage.py SRC [--fresh]

writes into SRC (build/docs/src):

* the pages of docs/site (index, api/), the notes docs/*.md and the model
  notes docs/models/*.md, unchanged;
* lessons/: every lessons/*.ipynb with its outputs. The notebooks that
  tests/python/test_lessons.py executed (it writes them to
  build/lessons-executed/) are reused when they are still current: same
  cells as the stored lesson, and newer than the lesson, the package and
  data/. The others are executed here, the same way (quick mode, this
  interpreter's kernel), and written back there for the next build;
* octave/: one page per bindings/octave/inst/ml_*.m (octave_help.py);
* gallery/: the figure report. figures/out/ when the figure command has
  written it, else a quick PNG-only figure run into build/docs/figures-quick/
  (reused while it is newer than the package and data/).

A file is rewritten only when its bytes change, so Sphinx rebuilds only the
pages that did. ``--fresh`` executes every lesson and redraws the quick
figures even when the cached ones are current (figures/out is used as it is).
"""
from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import time
import warnings
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
# octave_help sits beside this script, so it is importable when the script runs.
import octave_help  # noqa: E402

EXECUTED = ROOT / "build" / "lessons-executed"   # shared with tests/python/test_lessons.py
QUICK_FIGURES = ROOT / "build" / "docs" / "figures-quick"
QUICK_NOTE = ("*This page was executed when the site was built, with `MOTIONLAB_LESSON_QUICK=1` "
              "(small sizes: coarse grids, few animation frames). Run the notebook "
              "`lessons/{name}` without it for the full sizes.*")


def log(msg):
    print(f"[docs] {msg}", flush=True)


STAGED: set = set()   # every file this run laid out; stage() removes the rest


def write(path: Path, data) -> bool:
    """Write when the content differs; True when it did."""
    STAGED.add(path)
    data = data.encode("utf-8") if isinstance(data, str) else data
    if path.is_file() and path.read_bytes() == data:
        return False
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(data)
    return True


def newest_mtime(*roots: Path) -> float:
    """The newest modification time of the files under roots (caches
    older than it are stale)."""
    t = 0.0
    for r in roots:
        files = [r] if r.is_file() else (p for p in r.rglob("*") if p.is_file() and "__pycache__" not in p.parts)
        for p in files:
            t = max(t, p.stat().st_mtime)
    return t


def _cells(nb: dict) -> list:
    return [(c["cell_type"], "".join(c["source"]) if isinstance(c["source"], list) else c["source"])
            for c in nb["cells"]]


def executed_is_current(lesson: Path, executed: Path, inputs_mtime: float, quick: bool = True) -> bool:
    """Whether the executed copy shows the current lesson run on the current code
    (in quick mode, or at full size with ``quick=False``)."""
    if not executed.is_file() or executed.stat().st_mtime < max(inputs_mtime, lesson.stat().st_mtime):
        return False
    try:
        ran = json.loads(executed.read_text(encoding="utf-8"))
    except ValueError:
        return False
    return (_cells(ran) == _cells(json.loads(lesson.read_text(encoding="utf-8")))
            and ran.get("metadata", {}).get("motionlab", {}).get("quick") is quick)


def execute_lesson(lesson: Path, out: Path, quick: bool = True) -> None:
    """Run the lesson top to bottom as test_lessons.py does and save it with
    outputs (``quick=False``: at full size, without MOTIONLAB_LESSON_QUICK)."""
    import nbclient
    import nbformat
    env = {"PATH": str(Path(sys.executable).parent) + os.pathsep + os.environ.get("PATH", ""),
           "PYTHONPATH": str(ROOT / "bindings" / "python"), "MPLBACKEND": "Agg",
           "MOTIONLAB_LESSON_QUICK": "1" if quick else "0"}
    saved = {k: os.environ.get(k) for k in env}
    os.environ.update(env)   # the kernel inherits this process's environment
    try:
        with warnings.catch_warnings():   # the stored lessons have no cell ids; stage_lessons adds them
            warnings.filterwarnings("ignore", message="Cell is missing an id field")
            nb = nbformat.read(str(lesson), as_version=4)
        nbclient.NotebookClient(nb, timeout=600, kernel_name="python3",
                                resources={"metadata": {"path": str(lesson.parent)}}).execute()
    finally:
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v
    nb.metadata["motionlab"] = {"quick": quick}
    out.parent.mkdir(parents=True, exist_ok=True)
    nbformat.write(nb, str(out))


# A stylesheet or script that an output would fetch from the network: the
# site must work offline (and the browser check fails on a request that
# does not come back).
_REMOTE = re.compile(r"<(?:link|script)\b[^>]*?\b(?:href|src)\s*=\s*[\"']https?://[^>]*>", re.I)
# matplotlib's to_jshtml links Font Awesome 4 from a CDN for its play
# buttons; docs/site/_static/animation-icons.css draws them instead.
_FONT_AWESOME = re.compile(r"<link\b[^>]*?href=\"https?://[^\"]*font-awesome[^\"]*\.css\"[^>]*>\s*", re.I)


def offline_outputs(nb: dict, name: str) -> None:
    """Drop the animations' Font Awesome link; fail on any other remote resource."""
    for cell in nb["cells"]:
        for out in cell.get("outputs", []):
            data = out.get("data", {})
            if "text/html" not in data:
                continue
            html = data["text/html"]
            html = "".join(html) if isinstance(html, list) else html
            html = _FONT_AWESOME.sub("", html)
            remote = _REMOTE.search(html)
            if remote:
                raise SystemExit(f"[docs] lesson {name}: an output loads {remote.group(0)!r} from the "
                                 "network; the site must work offline")
            data["text/html"] = html


def stage_lessons(src: Path, fresh: bool) -> None:
    lessons = sorted((ROOT / "lessons").glob("*.ipynb"))
    inputs = newest_mtime(ROOT / "bindings" / "python" / "motionlab", ROOT / "data")
    names = []
    for lesson in lessons:
        executed = EXECUTED / lesson.name
        if not fresh and executed_is_current(lesson, executed, inputs):
            log(f"lesson {lesson.name}: reusing the executed notebook in {executed.parent.relative_to(ROOT)}")
        else:
            t0 = time.perf_counter()
            execute_lesson(lesson, executed)
            log(f"lesson {lesson.name}: executed in {time.perf_counter() - t0:.0f} s")
        nb = json.loads(executed.read_text(encoding="utf-8"))
        errors = [o.get("ename") for c in nb["cells"] for o in c.get("outputs", [])
                  if o.get("output_type") == "error"]
        if errors:
            raise SystemExit(f"[docs] lesson {lesson.name} raised {errors}: fix it before building the site")
        offline_outputs(nb, lesson.name)
        # The note goes after the title cell so the page keeps its heading.
        note = {"cell_type": "markdown", "metadata": {}, "source": QUICK_NOTE.format(name=lesson.name)}
        nb["cells"].insert(1, note)
        for i, cell in enumerate(nb["cells"]):   # nbformat 4.5 wants cell ids; old lessons lack them
            cell.setdefault("id", f"cell-{i}")
        nb["nbformat_minor"] = max(5, nb.get("nbformat_minor", 0))
        write(src / "lessons" / lesson.name, json.dumps(nb, indent=1, ensure_ascii=False) + "\n")
        names.append(lesson.stem)
    readme = (ROOT / "lessons" / "README.md").read_text(encoding="utf-8")
    # The README names the notebooks as code; on the site they are pages.
    readme = re.sub(r"`(\d\d_\w+)\.ipynb`", lambda m: f"[{m.group(1)}]({m.group(1)}.ipynb)"
                    if m.group(1) in names else m.group(0), readme)
    toc = "\n".join(names)
    write(src / "lessons" / "index.md", readme + f"\n```{{toctree}}\n:hidden:\n:titlesonly:\n\n{toc}\n```\n")


def figure_dir(fresh: bool) -> Path:
    out = ROOT / "figures" / "out"
    if (out / "report.md").is_file():
        log("gallery: the report in figures/out (written by the figure command)")
        return out
    inputs = newest_mtime(ROOT / "bindings" / "python" / "motionlab", ROOT / "data")
    rep = QUICK_FIGURES / "report.md"
    if not fresh and rep.is_file() and rep.stat().st_mtime >= inputs:
        log(f"gallery: reusing the quick figure run in {QUICK_FIGURES.relative_to(ROOT)}")
        return QUICK_FIGURES
    t0 = time.perf_counter()
    if QUICK_FIGURES.exists():
        shutil.rmtree(QUICK_FIGURES)
    env = dict(os.environ, PYTHONPATH=str(ROOT / "bindings" / "python"))
    subprocess.run([sys.executable, "-m", "motionlab.figures", "--quick", "--format", "png",
                    "--no-progress", "--out", str(QUICK_FIGURES)], check=True, env=env, cwd=ROOT,
                   stdout=subprocess.DEVNULL)
    log(f"gallery: quick figure run (no figures/out) in {time.perf_counter() - t0:.0f} s")
    return QUICK_FIGURES


def stage_gallery(src: Path, fresh: bool) -> str:
    figs = figure_dir(fresh)
    report = (figs / "report.md").read_text(encoding="utf-8")
    dest = src / "gallery"
    # Only what the report links to (images, vector versions, CSV tables).
    for name in sorted(set(re.findall(r"\]\(([^)/]+)\)", report))):
        f = figs / name
        STAGED.add(dest / name)
        if not f.is_file():
            raise SystemExit(f"[docs] the report links {name}, which is not in {figs}")
        if not (dest / name).is_file() or (dest / name).stat().st_mtime < f.stat().st_mtime:
            dest.mkdir(parents=True, exist_ok=True)
            shutil.copy2(f, dest / name)
    write(dest / "report.md", report)
    return report


def teaser(report: str) -> str:
    """The first figure of each paper's section of the report, for the index."""
    picks = []
    for section in re.split(r"^## ", report, flags=re.M)[1:]:
        m = re.search(r"!\[([^]]*)\]\(([^)/]+\.png)\)", section)
        if m:
            picks.append(f'<img src="gallery/{m.group(2)}" alt="{m.group(1)}" width="24%">')
    if not picks:
        raise SystemExit("[docs] the figure report has no PNG figure")
    return ("A figure of each paper, from the [figure gallery](gallery/report.md):\n\n"
            + "\n".join(picks) + "\n")


def stage(src: Path, fresh: bool = False) -> None:
    for f in sorted(HERE.rglob("*")):   # the site's own pages (index.md gets its figures below)
        if f.is_file() and f.suffix in (".md", ".rst") and f != HERE / "index.md":
            write(src / f.relative_to(HERE), f.read_bytes())
    for f in sorted((ROOT / "docs").glob("*.md")):          # api.md, rendering.md, threads.md
        write(src / "notes" / f.name, f.read_bytes())
    models = sorted((ROOT / "docs" / "models").glob("*.md"))
    for f in models:
        write(src / "models" / f.name, f.read_bytes())
    toc = "\n".join(f.stem for f in models)
    write(src / "models" / "index.md",
          "# Model notes\n\nHow motionlab reconstructs each paper: the equations in our own form, "
          "every value the paper does not give with the reason for our choice, and every "
          "departure from the paper with its measured effect. `conventions` holds what the "
          f"papers share.\n\n```{{toctree}}\n:titlesonly:\n:maxdepth: 1\n\n{toc}\n```\n")
    for name, text in octave_help.pages(ROOT / "bindings" / "octave" / "inst").items():
        write(src / "octave" / name, text)
    stage_lessons(src, fresh)
    report = stage_gallery(src, fresh)
    index = (HERE / "index.md").read_text(encoding="utf-8")
    write(src / "index.md", index.replace("% FIGURES\n", teaser(report)))
    for f in sorted(src.rglob("*"), reverse=True):   # a page whose source went away goes too
        if f.is_file() and f not in STAGED:
            f.unlink()


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("src", type=Path, help="the folder to lay the sources out in")
    ap.add_argument("--fresh", action="store_true", help="re-execute the lessons and redraw the quick figures")
    a = ap.parse_args(argv)
    stage(a.src.resolve(), a.fresh)
    return 0


if __name__ == "__main__":
    sys.exit(main())
