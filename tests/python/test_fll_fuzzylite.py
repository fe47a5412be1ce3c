"""FLL interoperability with fuzzylite (pyfuzzylite, the ``test`` extra).

Two checks, both needing pyfuzzylite and skipped cleanly without it:

* fuzzylite's own Mamdani and hybrid example engines (shipped inside the
  pyfuzzylite package with an ``.fld`` table of inputs and fuzzylite's
  outputs) are read by ``FuzzySystem.from_fll`` and replayed. The examples
  are GPL-3 licensed, so they are read from the installed package at test
  time and never copied into this repository.
* every FLL the project ships or exports is run by pyfuzzylite on the
  golden inputs of the correction unit, and must give our outputs.

pyfuzzylite 8 declares numpy < 2 but runs on numpy 2 (checked with 2.4.6):
install it with ``pip install --no-deps pyfuzzylite==8.0.6``.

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
    reason="pyfuzzylite is not installed (pip install --no-deps pyfuzzylite==8.0.6; see the module note)",
    exc_type=ImportError,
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


_OWN_ENGINE = """Engine: own
InputVariable: x
  enabled: true
  range: 0 2
  lock-range: false
  term: t Triangle 0 1 2
  term: g Gaussian 1 0.3
  term: r Ramp 1 2
  term: b Bell 0.5 0.4 2 0.9
InputVariable: w
  enabled: true
  range: 0 1
  lock-range: true
  term: lo ZShape 0 0.6
  term: hi SShape 0.4 1
OutputVariable: y
  enabled: true
  range: 0 2
  lock-range: false
  aggregation: {aggregation}
  defuzzifier: {defuzzifier}
  default: nan
  lock-previous: false
  term: a Triangle 0 0.5 1
  term: c Cosine 1 0.8
  term: e Sigmoid 1.5 8
  term: k Discrete 0 0 0.5 1 1.2 0.3 2 0
RuleBlock: b
  enabled: true
  conjunction: {conjunction}
  disjunction: {disjunction}
  implication: {implication}
  activation: {activation}
  rule: if x is t and w is lo then y is a
  rule: if x is very g or w is hi then y is c with 0.8
  rule: if x is somewhat r and w is not hi then y is e
  rule: if x is extremely b or x is seldom t then y is k
  rule: if x is any and w is hi then y is very a
"""


@pytest.mark.parametrize(
    "settings",
    [
        dict(activation="General", aggregation="Maximum", defuzzifier="Centroid", conjunction="Minimum",
             disjunction="Maximum", implication="Minimum"),
        dict(activation="First 2 0.3", aggregation="AlgebraicSum", defuzzifier="Bisector 500",
             conjunction="AlgebraicProduct", disjunction="AlgebraicSum", implication="AlgebraicProduct"),
        dict(activation="Last 2 0.1", aggregation="EinsteinSum", defuzzifier="MeanOfMaximum 400",
             conjunction="EinsteinProduct", disjunction="EinsteinSum", implication="Minimum"),
        dict(activation="Highest 2", aggregation="BoundedSum", defuzzifier="SmallestOfMaximum",
             conjunction="HamacherProduct", disjunction="HamacherSum", implication="BoundedDifference"),
        dict(activation="Lowest 3", aggregation="NormalizedSum", defuzzifier="LargestOfMaximum",
             conjunction="NilpotentMinimum", disjunction="NilpotentMaximum", implication="DrasticProduct"),
        dict(activation="Proportional", aggregation="DrasticSum", defuzzifier="Centroid 300",
             conjunction="BoundedDifference", disjunction="BoundedSum", implication="AlgebraicProduct"),
        dict(activation="Threshold >= 0.2", aggregation="UnboundedSum", defuzzifier="Centroid",
             conjunction="DrasticProduct", disjunction="DrasticSum", implication="EinsteinProduct"),
    ],
    ids=lambda s: s["activation"].split()[0],
)
def test_own_engines_match_pyfuzzylite(settings):
    # Our own engine text, exercising hedges, norms, activations and
    # defuzzifiers; pyfuzzylite computes the reference here. Where the same
    # midpoint rule is used on both sides, they agree to rounding; where the
    # maximum-based defuzzifiers meet ties, a sample may land one cell apart.
    text = _OWN_ENGINE.format(**settings)
    f = ml.FuzzySystem.from_fll(text)
    xs, ws = np.meshgrid(np.linspace(0, 2, 41), np.linspace(0, 1, 11))
    X = np.column_stack([xs.ravel(), ws.ravel()])
    engine = fl.FllImporter().from_string(text)
    theirs = _fuzzylite_outputs(text, X)[:, 0]
    ours = f.evaluate(X)[:, 0]
    out = engine.output_variable("y")
    cell = (out.maximum - out.minimum) / out.defuzzifier.resolution
    tol = cell if "Maximum" in settings["defuzzifier"] or "Bisector" in settings["defuzzifier"] else 1e-9
    same_nan = np.isnan(theirs) == np.isnan(ours)
    assert same_nan.all(), X[~same_nan]
    err = np.abs(np.nan_to_num(ours) - np.nan_to_num(theirs))
    assert err.max() <= tol, (settings, err.max(), X[np.argmax(err)])
