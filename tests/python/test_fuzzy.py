"""Fuzzy engine through the Python bindings, checked against hand
computations and an independent dense-sampling Mamdani written in numpy."""
import copy
import math
from pathlib import Path

import numpy as np
import pytest

import motionlab as ml

ROOT = Path(__file__).resolve().parents[2]


# ---- an independent reference: memberships, rules as Python functions, and a
# centroid by dense sampling of the output universe ---------------------------

def ref_membership(kind, p, x):
    x = np.asarray(x, float)
    if kind == "triangle":
        l, c, r = p
        up = np.where(x < c, (x - l) / (c - l if c > l else 1.0), 1.0)
        down = np.where(x > c, (r - x) / (r - c if r > c else 1.0), 1.0)
        return np.where((x < l) | (x > r), 0.0, np.clip(np.minimum(up, down), 0.0, 1.0))
    if kind == "trapezoid":
        a, b, c, d = p
        up = np.where(x < b, (x - a) / (b - a if b > a else 1.0), 1.0)
        down = np.where(x > c, (d - x) / (d - c if d > c else 1.0), 1.0)
        return np.where((x < a) | (x > d), 0.0, np.clip(np.minimum(up, down), 0.0, 1.0))
    if kind == "left_shoulder":
        pk, z = p
        return np.clip((z - x) / (z - pk), 0.0, 1.0)
    if kind == "right_shoulder":
        z, pk = p
        return np.clip((x - z) / (pk - z), 0.0, 1.0)
    raise AssertionError(kind)


UNIT_IN = {
    "side": ((-1, 1), {"left": ("left_shoulder", (-1, 0)), "right": ("right_shoulder", (0, 1))}),
    "apf": ((0, 1), {"zero": ("left_shoulder", (0, 0.05)), "small": ("triangle", (0, 0.2, 0.4)),
                     "med": ("triangle", (0.2, 0.45, 0.7)), "medbig": ("triangle", (0.45, 0.7, 0.9)),
                     "big": ("right_shoulder", (0.7, 1))}),
    "error": ((0, 1), {"zero": ("left_shoulder", (0, 0.02)), "nonzero": ("right_shoulder", (0, 0.02))}),
}
NAMES = ["BN", "MBN", "MN", "SN", "Z", "SP", "MP", "MBP", "BP"]
UNIT_OUT = {n: ("triangle", (c - 0.25, c, c + 0.25)) for n, c in zip(NAMES, np.linspace(-1, 1, 9))}
UNIT_OUT["BN"] = ("left_shoulder", (-1, -0.75))
UNIT_OUT["BP"] = ("right_shoulder", (0.75, 1))
UNIT_RULES = [
    (lambda d: min(d["side"]["left"], d["apf"]["small"]), "SN"),
    (lambda d: min(d["side"]["left"], d["apf"]["med"]), "MN"),
    (lambda d: min(d["side"]["left"], d["apf"]["medbig"]), "MBN"),
    (lambda d: min(d["side"]["left"], d["apf"]["big"]), "BN"),
    (lambda d: min(d["side"]["right"], d["apf"]["small"]), "SP"),
    (lambda d: min(d["side"]["right"], d["apf"]["med"]), "MP"),
    (lambda d: min(d["side"]["right"], d["apf"]["medbig"]), "MBP"),
    (lambda d: min(d["side"]["right"], d["apf"]["big"]), "BP"),
    (lambda d: d["apf"]["zero"], "Z"),
    (lambda d: d["error"]["zero"], "Z"),
]
CENTRE = {"triangle": lambda p: p[1], "trapezoid": lambda p: 0.5 * (p[1] + p[2]),
          "left_shoulder": lambda p: p[0], "right_shoulder": lambda p: p[1]}


def ref_mamdani(inputs, ins, outs, rules, universe, default=0.0, samples=200_000):
    """(centre of sets, sampled centroid, strengths) of one output."""
    deg = {}
    for v, ((lo, hi), terms) in ins.items():
        x = min(max(inputs[v], lo), hi)
        deg[v] = {t: float(ref_membership(k, p, x)) for t, (k, p) in terms.items()}
    strength = {t: 0.0 for t in outs}
    for fn, t in rules:
        strength[t] = max(strength[t], fn(deg))
    total = sum(strength.values())
    if total == 0:
        return default, default, strength
    cos = sum(strength[t] * CENTRE[k](p) for t, (k, p) in outs.items()) / total
    lo, hi = universe
    y = lo + (np.arange(samples) + 0.5) * (hi - lo) / samples
    mu = np.zeros_like(y)
    for t, (k, p) in outs.items():
        if strength[t] > 0:
            mu = np.maximum(mu, np.minimum(strength[t], ref_membership(k, p, y)))
    return cos, float((y * mu).sum() / mu.sum()), strength


def unit_ref(side, apf, error, samples=200_000):
    return ref_mamdani({"side": side, "apf": apf, "error": error}, UNIT_IN, UNIT_OUT, UNIT_RULES, (-1, 1),
                       samples=samples)


# ---- memberships --------------------------------------------------------------

def test_membership_at_breakpoints_and_midpoints():
    f = ml.fuzzy_correction_unit()
    np.testing.assert_allclose(f.membership("apf", "small", [0, 0.1, 0.2, 0.3, 0.4, 0.5]),
                               [0, 0.5, 1, 0.5, 0, 0], atol=1e-15)
    np.testing.assert_allclose(f.membership("apf", "zero", [-1, 0, 0.025, 0.05, 0.3]), [1, 1, 0.5, 0, 0], atol=1e-15)
    np.testing.assert_allclose(f.membership("apf", "big", [0.5, 0.7, 0.85, 1, 3]), [0, 0, 0.5, 1, 1], atol=1e-15)
    np.testing.assert_allclose(f.membership("side", "left", [-2, -1, -0.5, 0, 1]), [1, 1, 0.5, 0, 0], atol=1e-15)
    np.testing.assert_allclose(f.membership("correction", "Z", [-0.25, -0.125, 0, 0.125, 0.25]),
                               [0, 0.5, 1, 0.5, 0], atol=1e-15)
    g = ml.FuzzySystem()
    g.add_input("x", 0, 10)
    g.add_term("x", "tz", "trapezoid", (1, 2, 4, 8))
    g.add_term("x", "v", "triangle", (3, 3, 5))            # vertical left side
    np.testing.assert_allclose(g.membership("x", "tz", [0, 1, 1.5, 2, 3, 4, 6, 8, 9]),
                               [0, 0, 0.5, 1, 1, 1, 0.5, 0, 0], atol=1e-15)
    np.testing.assert_allclose(g.membership("x", "v", [2.99, 3, 4, 5]), [0, 1, 0.5, 0], atol=1e-15)
    assert isinstance(g.membership("x", "v", 4.0), float)
    assert g.membership("x", "v", np.zeros((2, 3))).shape == (2, 3)


def test_membership_agrees_with_reference_everywhere():
    f = ml.fuzzy_correction_unit()
    x = np.linspace(-1.5, 1.5, 3001)
    for v, (_, terms) in UNIT_IN.items():
        for t, (k, p) in terms.items():
            np.testing.assert_allclose(f.membership(v, t, x), ref_membership(k, p, x), atol=1e-14, err_msg=f"{v}.{t}")
    for t, (k, p) in UNIT_OUT.items():
        np.testing.assert_allclose(f.membership("correction", t, x), ref_membership(k, p, x), atol=1e-14)


# ---- the docs/models/p000.md unit -----------------------------------------------------------

# Golden table, computed by hand (see tests/cpp/test_fuzzy.cpp for the steps):
# (side, apf, error) -> centre of sets.
GOLDEN = [
    ((-1.0, 0.3, 0.5), -0.325 / 0.9),      # SN 0.5, MN 0.4
    ((1.0, 0.8, 0.5), 0.85),               # MBP 0.5, BP 1/3
    ((-0.5, 0.45, 0.01), -0.25),           # MN 0.5, Z 0.5
    ((0.25, 0.02, 1.0), 0.025 / 0.7),      # SP 0.1, Z 0.6
    ((-1.0, 0.95, 0.5), -1.0),             # BN alone
    ((0.0, 0.5, 0.5), 0.0),                # nothing fires: default
    ((1.0, 0.0, 0.0), 0.0),                # apf zero 1 and error zero 1: Z
]


@pytest.mark.parametrize("x, want", GOLDEN)
def test_centre_of_sets_hand_computed(x, want):
    f = ml.fuzzy_correction_unit()
    got = f.evaluate(dict(zip(["side", "apf", "error"], x)))["correction"]
    assert got == pytest.approx(want, abs=1e-14)


def test_centroid_hand_computed():
    # (1, 0.8, 0.5): MBP clipped at 1/2 and BP at 1/3: area 29/144, moment 799/5184.
    f = ml.fuzzy_correction_unit()
    assert f.evaluate([1.0, 0.8, 0.5], defuzzifier="centroid")[0] == pytest.approx(799 / 1044, abs=1e-14)
    assert f.fired == {"correction": True}


def test_unit_matches_reference_on_random_inputs():
    f = ml.fuzzy_correction_unit()
    rng = np.random.default_rng(1)
    X = np.column_stack([rng.uniform(-1, 1, 300), rng.uniform(0, 1, 300), rng.uniform(0, 0.05, 300)])
    cos = f.evaluate(X)[:, 0]
    cen = f.evaluate(X, defuzzifier="centroid")[:, 0]
    checked = 0
    for i in range(len(X)):
        rc, rcen, _ = unit_ref(*X[i], samples=100_000)
        assert cos[i] == pytest.approx(rc, abs=1e-12)
        assert cen[i] == pytest.approx(rcen, abs=1e-6), X[i]
        checked += rc != 0
    assert checked > 200


def test_exact_centroid_matches_sampling_on_random_rule_bases():
    rng = np.random.default_rng(2)
    compared = 0
    for base in range(15):
        f = ml.FuzzySystem()
        ins = {}
        for v in ("a", "b"):
            f.add_input(v, 0, 1)
            terms = {}
            for t in range(3):
                c = (t + 0.5) / 3
                p = (c - 0.45, c, c + 0.45)
                f.add_term(v, f"t{t}", "triangle", p)
                terms[f"t{t}"] = ("triangle", p)
            ins[v] = ((0, 1), terms)
        f.add_output("y", -1, 2)
        outs = {}
        for t in range(int(rng.integers(2, 7))):
            x0 = rng.uniform(-1.5, 2.0)
            w = 0.05 + rng.uniform(0, 0.8, 3)
            kind = ["triangle", "trapezoid", "left_shoulder", "right_shoulder"][t % 4]
            p = {"triangle": (x0, x0 + w[0], x0 + w[0] + w[1]),
                 "trapezoid": (x0, x0 + w[0], x0 + w[0] + w[1], x0 + w.sum()),
                 "left_shoulder": (x0, x0 + w[0]), "right_shoulder": (x0, x0 + w[0])}[kind]
            f.add_term("y", f"o{t}", kind, p)
            outs[f"o{t}"] = (kind, p)
        text, rules = [], []
        for _ in range(6):
            ta, tb, to = f"t{rng.integers(3)}", f"t{rng.integers(3)}", f"o{rng.integers(len(outs))}"
            op, neg, w = rng.choice(["and", "or"]), bool(rng.integers(2)), float(rng.choice([1.0, 0.6]))
            text.append(f"if a is {ta} {op} {'not ' if neg else ''}b is {tb} then y is {to}"
                        + ("" if w == 1.0 else f" with {w}"))
            comb = min if op == "and" else max

            def fn(d, ta=ta, tb=tb, comb=comb, neg=neg, w=w):
                db = 1 - d["b"][tb] if neg else d["b"][tb]
                return w * comb(d["a"][ta], db)
            rules.append((fn, to))
        f.add_rules("\n".join(text))
        for x in rng.uniform(0, 1, (8, 2)):
            cos, cen, strength = ref_mamdani({"a": x[0], "b": x[1]}, ins, outs, rules, (-1, 2), samples=100_000)
            if not math.isfinite(cen):  # every active term outside the universe
                continue
            got = f.evaluate(x, defuzzifier="centroid")[0]
            if all(s == 0 for s in strength.values()):
                assert got == 0.0
                continue
            assert got == pytest.approx(cen, abs=1e-6), (base, x, text)
            assert f.evaluate(x)[0] == pytest.approx(cos, abs=1e-12)
            compared += 1
    assert compared > 60


def test_inspection_of_the_last_evaluation():
    f = ml.fuzzy_correction_unit()
    assert f.inputs == ["side", "apf", "error"] and f.outputs == ["correction"]
    assert f.rules[8] == "if apf is zero then correction is Z"
    assert [t[0] for t in f.terms("correction")] == NAMES
    assert f.universe("side") == (-1.0, 1.0)
    f.evaluate({"side": -1, "apf": 0.3, "error": 0.5})
    np.testing.assert_allclose(f.activations, [0.5, 0.4] + [0.0] * 8, atol=1e-15)
    assert f.degrees["apf"]["small"] == pytest.approx(0.5)
    assert f.degrees["apf"]["med"] == pytest.approx(0.4)
    assert f.strengths["correction"]["SN"] == pytest.approx(0.5)
    assert f.fired == {"correction": True}
    assert "rules=10" in repr(f)


def test_inputs_are_clamped_to_the_universe():
    f = ml.FuzzySystem()
    f.add_input("x", 0, 1)
    f.add_term("x", "top", "triangle", (0.5, 1, 1.5))
    f.add_output("y", 0, 1)
    f.add_term("y", "t", "triangle", (0, 0.5, 1))
    f.add_rules("if x is top then y is t")
    f.evaluate({"x": 3.0})
    assert f.degrees["x"]["top"] == 1.0           # read at x = 1, not at 3
    assert f.membership("x", "top", 3.0) == 0.0  # membership() itself does not clamp


def test_batch_single_and_dict_forms_agree():
    f = ml.fuzzy_correction_unit()
    rng = np.random.default_rng(4)
    X = rng.uniform(-1, 1, (40, 3))
    for d in ("centre_of_sets", "centroid"):
        Y = f.evaluate(X, defuzzifier=d)
        assert Y.shape == (40, 1)
        for i in range(40):
            assert f.evaluate(X[i], defuzzifier=d).tolist() == Y[i].tolist()
            assert f.evaluate(dict(zip(f.inputs, X[i])), defuzzifier=d)["correction"] == Y[i, 0]
    assert f.evaluate(np.zeros((0, 3))).shape == (0, 1)
    f.defuzzifier = "centroid"
    assert f.evaluate(X).tolist() == f.evaluate(X, defuzzifier="centroid").tolist()
    g = copy.deepcopy(f)
    assert g.evaluate(X).tolist() == f.evaluate(X).tolist()


# ---- errors ------------------------------------------------------------------------

@pytest.mark.parametrize("text, token", [
    ("if speed is big then correction is Z", "'speed'"),
    ("if apf is huge then correction is Z", "'huge'"),
    ("if apf is big then correction is XL", "'XL'"),
    ("if apf is big correction is Z", "'then'"),
    ("if apf is big ; then correction is Z", "';'"),
    ("if apf is big then correction is Z with 3", "weight"),
])
def test_rule_errors_name_rules(text, token):
    f = ml.fuzzy_correction_unit()
    with pytest.raises(ValueError, match=r"^rules: line 2:") as e:
        f.add_rules("if side is left then correction is SN\n" + text)
    assert token in str(e.value)
    assert len(f.rules) == 10


def test_bad_input_raises_value_error_naming_the_argument():
    f = ml.fuzzy_correction_unit()
    with pytest.raises(ValueError, match=r"^apf"):
        f.evaluate({"side": 0, "apf": float("nan"), "error": 0})
    with pytest.raises(ValueError, match=r"^error"):
        f.evaluate(np.array([[0, 0, 0], [0, 0, np.inf]]))
    with pytest.raises(ValueError, match=r"^side"):
        f.evaluate([np.nan, 0, 0])
    with pytest.raises(ValueError, match=r"^inputs.*missing.*error"):
        f.evaluate({"side": 0, "apf": 0})
    with pytest.raises(ValueError, match=r"^inputs.*unknown.*'speed'"):
        f.evaluate({"side": 0, "apf": 0, "error": 0, "speed": 1})
    with pytest.raises(ValueError, match=r"^inputs"):
        f.evaluate(np.zeros((4, 2)))
    with pytest.raises(ValueError, match=r"^defuzzifier"):
        f.evaluate([0, 0, 0], defuzzifier="middle_of_maximum")
    with pytest.raises(ValueError, match=r"^kind"):
        f.add_term("apf", "huge", "blob", (0, 1))
    with pytest.raises(ValueError, match=r"^params"):
        f.add_term("apf", "huge", "triangle", (0, 1))
    with pytest.raises(ValueError, match=r"^params"):
        f.add_term("apf", "huge", "triangle", (0, np.nan, 1))
    with pytest.raises(ValueError, match=r"^variable"):
        f.add_term("speed", "huge", "triangle", (0, 0.5, 1))
    with pytest.raises(ValueError, match=r"^hi"):
        f.add_input("speed", 1, 0)
    with pytest.raises(ValueError, match=r"^name"):
        f.add_output("side", 0, 1)
    with pytest.raises(ValueError, match=r"^term"):
        f.membership("apf", "huge", 0.5)


# ---- FLL ------------------------------------------------------------------------------

def test_fll_round_trip_is_exact():
    f = ml.fuzzy_correction_unit()
    f.add_rules("if (side is left or side is right) and not apf is zero then correction is Z with 0.25")
    text = f.to_fll()
    g = ml.FuzzySystem.from_fll(text)
    assert g.to_fll() == text
    X = np.random.default_rng(5).uniform(-1.2, 1.2, (2000, 3))
    for d in ("centre_of_sets", "centroid"):
        assert g.evaluate(X, defuzzifier=d).tolist() == f.evaluate(X, defuzzifier=d).tolist()


def test_data_file_is_the_correction_unit():
    text = (ROOT / "data" / "p000" / "correction_unit.fll").read_text()
    g = ml.FuzzySystem.from_fll(text)
    f = ml.fuzzy_correction_unit()
    assert g.to_fll() == f.to_fll()
    X = np.random.default_rng(6).uniform(-1, 1, (500, 3))
    assert g.evaluate(X, defuzzifier="centroid").tolist() == f.evaluate(X, defuzzifier="centroid").tolist()


def test_malformed_fll_names_fll_and_line():
    good = ml.fuzzy_correction_unit().to_fll().splitlines()
    bad = good[:5] + ["  term: left Linear 0 1 2"] + good[6:]
    with pytest.raises(ValueError, match=r"^fll: line 6:.*Linear"):
        ml.FuzzySystem.from_fll("\n".join(bad))
    with pytest.raises(ValueError, match=r"^fll: line 4:.*range"):
        ml.FuzzySystem.from_fll("\n".join(good[:3] + ["  range: 0 zero"] + good[4:]))
    with pytest.raises(ValueError, match=r"^fll: line \d+: rules:.*'sideways'"):
        ml.FuzzySystem.from_fll("\n".join(good + ["  rule: if side is sideways then correction is Z"]))


def test_membership_rejects_nan_naming_x():
    f = ml.fuzzy_correction_unit()
    with pytest.raises(ValueError, match=r"^x"):
        f.membership("apf", "med", [0.1, np.nan])
    with pytest.raises(ValueError, match=r"^x"):
        f.membership("apf", "med", float("inf"))


def test_golden_table_from_the_reference():
    # written once by the numpy reference above at 2e6 samples (not by motionlab)
    rows = np.loadtxt(ROOT / "tests" / "data" / "fuzzy" / "correction_unit_golden.csv", delimiter=",",
                      comments="#", skiprows=5)
    assert rows.shape == (135, 6)
    f = ml.fuzzy_correction_unit()
    np.testing.assert_allclose(f.evaluate(rows[:, :3])[:, 0], rows[:, 3], atol=1e-11)
    np.testing.assert_allclose(f.evaluate(rows[:, :3], defuzzifier="centroid")[:, 0], rows[:, 4], atol=1e-8)
