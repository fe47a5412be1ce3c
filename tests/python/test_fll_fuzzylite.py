"""FLL interoperability with fuzzylite (pyfuzzylite, the ``test`` extra).

Two checks, both needing pyfuzzylite and skipped cleanly without it:

* fuzzylite's own Mamdani and hybrid example engines (shipped inside the
  pyfuzzylite package with an ``.fld`` table of inputs and fuzzylite's
  outputs) are read by ``FuzzySystem.from_fll`` and replayed. The examples
  are GPL-3 licensed, so they are read from the installed package at test
  time and never copied into this repository.
* every FLL the project ships or exports is run by pyfuzzylite on the
  golden inputs of the correction unit, and must give our outputs.

Tolerances (why): where we sample as fuzzylite does (same midpoint rule, same
resolution) the two differ only by rounding, and the ``.fld`` tables print 9
decimals, so 1e-6 x (range) is ample. Where we integrate exactly
(piecewise-linear terms, Minimum implication, Maximum aggregation) fuzzylite's
midpoint rule at N cells is off by at most about one cell width where the set
jumps and by O(cell^2) elsewhere: we allow 2 x (range / N).
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np
import pytest

import motionlab as ml

fl = pytest.importorskip(
    "fuzzylite",
    reason="pyfuzzylite is not installed (it is in the 'test' extra: pip install pyfuzzylite)",
)

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = Path(fl.__file__).parent / "examples"
RESOLUTION = 1000  # fuzzylite's default for integral defuzzifiers


def _example_files():
    files = sorted((EXAMPLES / "mamdani").rglob("*.fll")) + sorted((EXAMPLES / "hybrid").rglob("*.fll"))
    return [p for p in files if p.with_suffix(".fld").exists()]


def _read_fld(path: Path):
    lines = [ln.split() for ln in path.read_text().splitlines() if ln.strip() and not ln.startswith("#")]
    return lines[0], np.array([[float(x) for x in row] for row in lines[1:]])


def _tolerance(f: ml.FuzzySystem, fll: str, name: str) -> float:
    """2 cells where our centroid is exact and fuzzylite samples; else 1e-6 of the range."""
    engine = fl.FllImporter().from_string(fll)
    out = engine.output_variable(name)
    width = out.maximum - out.minimum
    d = out.defuzzifier
    if isinstance(d, fl.IntegralDefuzzifier):
        if _exact_centroid(engine, out):
            return 2.0 * width / d.resolution
    return 1e-6 * max(width, 1.0)


def _exact_centroid(engine, out) -> bool:
    pl = (fl.Triangle, fl.Trapezoid, fl.Ramp)
    return (
        isinstance(out.defuzzifier, fl.Centroid)
        and all(type(t) in pl and t.height == 1.0 for t in out.terms)
        and isinstance(out.aggregation, fl.Maximum)
        and all(isinstance(b.implication, fl.Minimum) for b in engine.rule_blocks)
    )


def replay_examples():
    """{(file, output): (largest |ours - fuzzylite|, tolerance)}; asserts each within its tolerance."""
    files = _example_files()
    assert len(files) >= 17, [p.name for p in files]
    refused, worst = {}, {}
    for path in files:
        text = path.read_text()
        try:
            f = ml.FuzzySystem.from_fll(text)
        except ValueError as e:
            refused[str(path.relative_to(EXAMPLES))] = str(e)
            continue
        header, table = _read_fld(path.with_suffix(".fld"))
        ni = len(f.inputs)
        assert header == f.inputs + f.outputs, path
        ours = f.evaluate(table[:, :ni])
        for j, name in enumerate(f.outputs):
            theirs = table[:, ni + j]
            tol = _tolerance(f, text, name)
            both_nan = np.isnan(theirs) & np.isnan(ours[:, j])
            err = np.where(both_nan, 0.0, np.abs(ours[:, j] - theirs))
            worst[(str(path.relative_to(EXAMPLES)), name)] = (float(np.nanmax(err)), tol)
            bad = ~(err <= tol)
            assert not bad.any(), (
                f"{path.name} {name}: {bad.sum()} of {len(theirs)} rows differ by more than {tol:g}; "
                f"first at inputs {table[np.argmax(bad), :ni]}: ours {ours[np.argmax(bad), j]!r}, "
                f"fuzzylite {theirs[np.argmax(bad)]!r}"
            )
    # Nothing of the Mamdani and hybrid examples is refused.
    assert not refused, refused
    return worst


@pytest.mark.skipif(not EXAMPLES.exists(), reason="this pyfuzzylite ships no examples folder")
def test_fuzzylite_examples_replay():
    worst = replay_examples()
    assert len({k[0] for k in worst}) >= 17


def _golden_inputs():
    rows = []
    with open(ROOT / "tests" / "data" / "fuzzy" / "correction_unit_golden.csv") as fh:
        for row in csv.reader(ln for ln in fh if not ln.startswith("#")):
            if row[0] == "side":
                continue
            rows.append([float(x) for x in row[:3]])
    return np.array(rows)


def _fuzzylite_outputs(fll: str, X: np.ndarray) -> np.ndarray:
    engine = fl.FllImporter().from_string(fll)
    out = np.empty((len(X), len(engine.output_variables)))
    for i, x in enumerate(X):  # one row at a time, as a controller would
        for v, value in zip(engine.input_variables, x):
            v.value = float(value)
        engine.process()
        out[i] = [float(np.take(v.value, -1)) for v in engine.output_variables]
    return out


def _shipped_and_exported():
    cu = ml.fuzzy_correction_unit()
    yield "data/p000/correction_unit.fll", (ROOT / "data" / "p000" / "correction_unit.fll").read_text()
    for d in ("centre_of_sets", "centroid"):
        g = ml.fuzzy_correction_unit()
        g.defuzzifier = d
        yield f"correction_unit().to_fll() [{d}]", g.to_fll()
    del cu


@pytest.mark.parametrize("label,fll", list(_shipped_and_exported()), ids=lambda v: v if len(v) < 60 else "fll")
def test_project_fll_runs_the_same_in_fuzzylite(label, fll):
    X = _golden_inputs()
    assert len(X) >= 128
    ours = ml.FuzzySystem.from_fll(fll).evaluate(X)
    theirs = _fuzzylite_outputs(fll, X)
    engine = fl.FllImporter().from_string(fll)
    for j, out in enumerate(engine.output_variables):
        if isinstance(out.defuzzifier, fl.IntegralDefuzzifier):
            tol = 2.0 * (out.maximum - out.minimum) / out.defuzzifier.resolution
        else:
            tol = 1e-12  # the same weighted average of the same numbers
        err = np.abs(ours[:, j] - theirs[:, j])
        assert np.all(err <= tol), f"{label}: max difference {err.max():g} > {tol:g}"


def test_exported_centre_of_sets_reads_back_exactly():
    # The Constant terms carry their shapes in a comment fuzzylite skips.
    f = ml.fuzzy_correction_unit()
    text = f.to_fll()
    assert "Constant -0.25  # motionlab: Triangle -0.5 -0.25 0" in text
    g = ml.FuzzySystem.from_fll(text)
    assert g.to_fll() == text
    assert g.terms("correction") == f.terms("correction")
    engine = fl.FllImporter().from_string(text)
    assert type(engine.output_variable("correction").term("SN")).__name__ == "Constant"
    assert math.isclose(engine.output_variable("correction").term("SN").value, -0.25)


@pytest.mark.skipif(not (EXAMPLES / "terms").exists(), reason="this pyfuzzylite ships no terms examples")
def test_fuzzylite_term_examples_against_live_pyfuzzylite():
    # One engine per term kind. Compared with pyfuzzylite run here (its
    # shipped discrete.fld is off from pyfuzzylite's own output by 7.6e-5),
    # on the .fld inputs; Linear and Function (Takagi-Sugeno only) are refused.
    read = 0
    for path in sorted((EXAMPLES / "terms").glob("*.fll")):
        text = path.read_text()
        try:
            f = ml.FuzzySystem.from_fll(text)
        except ValueError as e:
            assert path.stem in ("linear", "function"), (path.name, str(e))
            assert "'Linear'" in str(e) or "'Function'" in str(e)
            continue
        read += 1
        _, table = _read_fld(path.with_suffix(".fld"))
        ni = len(f.inputs)
        engine = fl.FllImporter().from_string(text)
        for k, v in enumerate(engine.input_variables):
            v.value = table[:, k]
        engine.process()
        ours = f.evaluate(table[:, :ni])
        for j, out in enumerate(engine.output_variables):
            theirs = np.atleast_1d(out.value).astype(float)
            tol = _tolerance(f, text, out.name)
            err = np.where(np.isnan(theirs) & np.isnan(ours[:, j]), 0.0, np.abs(ours[:, j] - theirs))
            assert np.all(err <= tol), f"{path.name} {out.name}: {np.nanmax(err):g} > {tol:g}"
    assert read >= 18
