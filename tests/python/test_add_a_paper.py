"""docs/adding_a_paper.md, followed once: a scratch paper p999 with one tiny
figure, a claims table, one sweep task, one exercise and a scenario is
written as a package ``motionlab/papers/p999/`` into a scratch folder put on
``sys.path`` (the way a paper shipped on its own joins ``motionlab.papers``;
the real papers are found by the same scan of that package's folders). The
figure command lists and draws it, the sweep runner runs its task (in a
worker process too), the exercise registry checks its exercise, and no file
of the package changes.

Everything runs in subprocesses, so the scratch paper never enters this test
process's registries.
"""
import hashlib
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PKG = ROOT / "bindings" / "python" / "motionlab"

FILES = {
    "__init__.py": '''
        """Paper 999: a scratch paper for the recipe test.

        >>> from motionlab import papers
        >>> papers.info("p999").lessons
        ('99',)
        """
        TITLE = "A scratch paper (recipe test)"
        LESSONS = ("99",)
        FIGURE_COST = 0
        ''',
    "scenario.py": '''
        """The scratch paper's data (a real paper reads data/p999/ with motionlab.scenarios.load_yaml)."""


        def segment():
            """The segment its figure draws.

            >>> segment()
            [[0.0, 0.0], [1.0, 2.0]]
            """
            return [[0.0, 0.0], [1.0, 2.0]]
        ''',
    "figures.py": '''
        """The scratch paper's figure and claims."""
        from motionlab.figures import Claim, claims, item, shared

        from . import scenario, tasks


        def _sweep(quick):
            import motionlab.experiments as ex

            return ex.run(tasks.square, ex.grid(x=[1.0, 2.0, 3.0]), seeds=1, progress=False)


        @item("p999", "fig", 1, "tiny", "a straight segment")
        def fig01_tiny(quick=False):
            from motionlab import render

            fig = render.Figure(width=96, height=72)
            ax = fig.axes(xlim=(0, 1), ylim=(0, 2), title="tiny")
            ax.line(scenario.segment(), color="C0")
            return fig, "one segment"


        @claims("p999")
        def claims_p999(quick=False):
            df = shared(("p999", "sweep", quick), lambda: _sweep(quick))
            return [Claim("the square of 3", "9", f"{df['y'].iloc[-1]:g}", "holds")]
        ''',
    "tasks.py": '''
        """The scratch paper's sweep task.

        >>> square(3.0)["y"]
        9.0
        """
        __all__ = ["square"]


        def square(x, seed=0):
            """x squared (plus the seed, so that seeds differ)."""
            return {"y": x * x + seed}
        ''',
    "exercises.py": '''
        """Lesson 99's exercise."""
        from motionlab.exercises._registry import exercise, num


        @exercise("99.1", "What is 2 + 2? Answer one number.", "Count.", expects="one number")
        def _ex99_1(answer):
            n = num(answer, "one number")
            return (n == 4, "right." if n == 4 else f"{n:g} is not 2 + 2.")
        ''',
}

CHECKS = '''
import motionlab as ml
import motionlab.experiments as ex
import motionlab.figures as mf
from motionlab import papers

assert papers.names()[-1] == "p999", papers.names()
assert [i.name for i in mf.items("p999")] == ["p999_fig01_tiny", "p999_claims"]
assert ml.figures.p999.fig01_tiny(quick=True)[1] == "one segment"
assert ml.scenarios.p999.segment()[1] == [1.0, 2.0]
assert "p999_square" in ex.tasks() and ex.p999_square is ml.figures.p999.tasks.square
df = ex.run(ex.p999_square, ex.grid(x=[1.0, 2.0]), seeds=2, progress=False)
assert df["y"].tolist() == [1.0, 2.0, 4.0, 5.0], df
pool = ex.run(ex.p999_square, ex.grid(x=[1.0, 2.0]), seeds=2, progress=False, n_workers=1)
assert pool["y"].tolist() == df["y"].tolist() and pool.attrs["executor"].startswith("process pool")
assert "99" in ml.exercises.lessons() and ml.exercises.paper("99") == "p999"
assert ml.exercises.check("99.1", 4).correct
fb = ml.exercises.check("99.1", 5)
assert not fb.correct and "not 2 + 2" in fb.message
assert ml.exercises.check("01.1", (190.0, 51.96)).correct      # the real papers are still there
print("recipe ok")
'''


def _tree_digest(root: Path) -> str:
    h = hashlib.sha256()
    for f in sorted(root.rglob("*")):
        if f.is_file() and "__pycache__" not in f.parts:
            h.update(str(f.relative_to(root)).encode() + b"\0" + f.read_bytes())
    return h.hexdigest()


@pytest.fixture
def scratch(tmp_path):
    paper = tmp_path / "site" / "motionlab" / "papers" / "p999"   # no motionlab/__init__.py: an extension
    paper.mkdir(parents=True)
    for name, text in FILES.items():
        (paper / name).write_text(textwrap.dedent(text).lstrip(), encoding="utf-8")
    env = dict(os.environ, MPLBACKEND="Agg",
               PYTHONPATH=os.pathsep.join([str(ROOT / "bindings" / "python"), str(tmp_path / "site")]))
    env.pop("MOTIONLAB_WORKERS", None)
    return tmp_path, env


def test_a_new_paper_is_found_without_editing_the_package(scratch):
    tmp, env = scratch
    before = _tree_digest(PKG)
    r = subprocess.run([sys.executable, "-c", CHECKS], cwd=tmp, env=env, capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "recipe ok" in r.stdout

    out = tmp / "out"
    r = subprocess.run([sys.executable, "-m", "motionlab.figures", "--out", str(out), "--quick", "--paper", "p999",
                        "--format", "png", "--no-progress", "--jobs", "1"],
                       cwd=tmp, env=env, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    assert sorted(p.name for p in out.iterdir()) == ["index.html", "p999_claims.csv", "p999_fig01_tiny.png",
                                                     "report.md"]
    assert (out / "p999_fig01_tiny.png").read_bytes()[:4] == b"\x89PNG"
    md = (out / "report.md").read_text(encoding="utf-8")
    assert "## p999: A scratch paper (recipe test)" in md          # the title its __init__ declares
    assert "| the square of 3 | 9 | 9 | holds |" in md               # the claim, from the task's sweep
    assert _tree_digest(PKG) == before, "adding a paper changed a file of the package"
