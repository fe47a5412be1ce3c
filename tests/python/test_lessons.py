"""Every lesson notebook runs top to bottom, and is stored without outputs."""
import json
import os
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
# The executed notebooks are kept for the documentation site, which shows
# them instead of running every lesson a second time (docs/site/stage.py
# reuses a copy while its cells match the lesson and it is newer than the code).
EXECUTED = ROOT / "build" / "lessons-executed"
NOTEBOOKS = sorted((ROOT / "lessons").glob("*.ipynb"))


DRIVE_EXPLORERS = "import motionlab.explore as _mx\nprint('\\n'.join(_mx._drive_all()))"
# The lessons with an interactive explorer (issue 20 asks one per lesson).
LESSONS_WITH_EXPLORERS = ("01_", "02_", "03_", "04_", "05_")


def test_there_are_lessons():
    assert any(nb.name.startswith("01_") for nb in NOTEBOOKS)


@pytest.mark.parametrize("nb_path", NOTEBOOKS, ids=[p.name for p in NOTEBOOKS])
def test_outputs_are_stripped(nb_path):
    nb = json.loads(nb_path.read_text())
    for cell in nb["cells"]:
        if cell["cell_type"] == "code":
            assert not cell.get("outputs"), f"{nb_path.name} has stored outputs"
            assert cell.get("execution_count") is None


@pytest.mark.parametrize("nb_path", NOTEBOOKS, ids=[p.name for p in NOTEBOOKS])
def test_lesson_executes(nb_path, monkeypatch):
    nbformat = pytest.importorskip("nbformat")
    nbclient = pytest.importorskip("nbclient")
    # The kernel must import this checkout's motionlab with this interpreter.
    monkeypatch.setenv("PATH", str(Path(sys.executable).parent) + os.pathsep + os.environ.get("PATH", ""))
    monkeypatch.setenv("PYTHONPATH", str(ROOT / "bindings" / "python"))
    monkeypatch.setenv("MPLBACKEND", "Agg")
    monkeypatch.setenv("MOTIONLAB_LESSON_QUICK", "1")
    nb = nbformat.read(str(nb_path), as_version=4)
    # A last cell, for the test only, moves every control of the lesson's
    # explorers (motionlab.explore) and reports whether the picture changed.
    nb.cells.append(nbformat.v4.new_code_cell(DRIVE_EXPLORERS))
    client = nbclient.NotebookClient(nb, timeout=600, kernel_name="python3",
                                     resources={"metadata": {"path": str(nb_path.parent)}})
    client.execute()
    errors = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])
              if o.get("output_type") == "error"]
    assert not errors
    drive = nb.cells.pop()
    lines = "".join(o.get("text", "") for o in drive.outputs if o.get("output_type") == "stream").split("\n")
    moved = [ln for ln in lines if ": " in ln]
    assert not [ln for ln in moved if ln.endswith("UNCHANGED")], moved
    if nb_path.name.startswith(LESSONS_WITH_EXPLORERS):
        assert moved, f"{nb_path.name}: no explorer control was found to move"
    nb.metadata["motionlab"] = {"quick": True}
    EXECUTED.mkdir(parents=True, exist_ok=True)
    tmp = EXECUTED / (nb_path.name + ".tmp")
    nbformat.write(nb, str(tmp))
    tmp.replace(EXECUTED / nb_path.name)   # never a half-written notebook for the site
