"""The figure scripts run (at reduced size) through every renderer backend and
produce every figure and table of the papers, plus the report."""
import csv
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import motionlab as ml
import motionlab.figures as mf

ROOT = Path(__file__).resolve().parents[2]

EXPECTED_P001 = [
    "p001_fig03_spline_profiles.png", "p001_fig04_arm_poses.png", "p001_fig05_potential_mesh.png",
    "p001_fig06_potential_contour.png", "p001_fig07_force_quiver.png",
    "p001_fig08_ik_error_vs_spacing.png", "p001_fig09_path_start.png",
    "p001_table01_ik_errors.csv", "p001_table02_path_nodes.csv", "p001_table03_scenario.csv",
    "p001_claims.csv",
]


# Every figure and table of the papers, by paper: figure and table numbers (the slugs are ours).
SPEC05 = {
    "p001": {"fig": {3, 4, 5, 6, 7}, "table": {1, 2, 3}},
    "p000": {"fig": {1, 2, 3, 4, 5, 12, 13, 14}, "table": {3, 5}},
    "p003": {"fig": {6, 7, 8, 9}, "table": {3, 4}},
    "p004": {"fig": {2, 3, 5, 6, 7, 8, 9, 10}, "table": {1}},
}


def test_registry_covers_spec05():
    for paper, kinds in SPEC05.items():
        got = {k: {i.number for i in mf.items(paper) if i.kind == k} for k in ("fig", "table")}
        for kind, numbers in kinds.items():
            assert numbers <= got[kind], (paper, kind, sorted(numbers - got[kind]))


def _check_vector(png, w, h, first_page):
    """The SVG beside a PNG parses as XML at the PNG's size and has text; the
    PDF opens, and (once per run) poppler renders its page at that size."""
    import xml.etree.ElementTree as ET

    root = ET.parse(png.with_suffix(".svg")).getroot()
    assert root.tag.endswith("svg"), png
    ours = not root.get("width", "").endswith("pt")  # matplotlib-drawn figures measure in pt
    if ours:
        assert (root.get("width"), root.get("height")) == (str(w), str(h)), png
        assert any(t.text for t in root.iter("{http://www.w3.org/2000/svg}text")), png
    pdf = png.with_suffix(".pdf")
    assert pdf.read_bytes()[:5] == b"%PDF-", pdf
    if first_page and ours:
        prefix = png.with_name(png.stem + "_pdfpage")
        subprocess.run(["pdftoppm", "-r", "96", "-png", "-singlefile", "-f", "1", "-l", "1", str(pdf), str(prefix)],
                       check=True, timeout=120)
        pw, ph = _png_size(prefix.with_suffix(".png"))
        assert abs(pw - w) <= 1 and abs(ph - h) <= 1, (pdf, pw, ph, w, h)
        prefix.with_suffix(".png").unlink()


def _png_size(path):
    with open(path, "rb") as fh:
        head = fh.read(24)
    assert head[:8] == b"\x89PNG\r\n\x1a\n", f"{path} is not a PNG"
    return int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")


@pytest.mark.parametrize("backend", ["osmesa", "egl"])
def test_figure_script_runs_through_each_backend(tmp_path, backend):
    if backend not in ml.render.backends():
        pytest.fail(f"renderer backend {backend} is not usable on this machine: {ml.render.backends()}")
    env = dict(os.environ, MOTIONLAB_GL_BACKEND=backend, PYTHONPATH=str(ROOT / "bindings" / "python"))
    out = tmp_path / "out"
    subprocess.run([sys.executable, "-m", "motionlab.figures", "--out", str(out), "--quick",
                    "--no-progress"], check=True, env=env, cwd=tmp_path, timeout=900)
    for name in EXPECTED_P001:
        assert (out / name).is_file(), name
    report = (out / "report.md").read_text()
    html = (out / "index.html").read_text()
    for it in mf.items():  # every paper's every item, written and listed in the report
        assert (out / it.filename).is_file(), it.filename
        assert it.filename in report and it.filename in html, it.filename
        if it.kind == "fig":
            w, h = _png_size(out / it.filename)
            assert w >= 256 and h >= 192, (it.filename, w, h)
            _check_vector(out / it.filename, w, h, first_page=backend == "egl")
    for name in EXPECTED_P001:
        if name.endswith(".png"):
            w, h = _png_size(out / name)
            assert (w, h) == (512, 384), (name, w, h)
    # the paper's table 1 values appear beside ours, and the node spacing they depend on is stated
    assert "0.0432" in report and "0.0664" in report
    assert "node spacing" in report
    with open(out / "p001_claims.csv", newline="") as fh:
        claims = list(csv.reader(fh))
    assert claims[0] == mf.CLAIM_COLUMNS and len(claims) > 5
    # GL figures record which backend drew them
    assert backend in report
    # every table the command writes follows the table rules
    problems = {p.name: csv_problems(p) for p in sorted(out.glob("*.csv"))}
    assert not {k: v for k, v in problems.items() if v}, problems



def _number(cell):
    try:
        return float(cell)
    except ValueError:
        return None


def _significant_digits(cell):
    digits = cell.strip().lstrip("+-").replace(".", "").lstrip("0")
    return len(digits.rstrip("0")) if "." not in cell else len(digits)


def csv_problems(path):
    """What breaks the table rules in one CSV the figure command wrote: a
    numeric column without a unit suffix (motionlab.figures.style.UNITS), a
    percentage written as text, a value in exponent notation or with more
    than 6 significant digits (round-off shown as data). The claims tables
    are sentences and are not scanned."""
    from motionlab.figures.style import has_unit

    if path.name.endswith("_claims.csv"):
        return []
    with open(path, newline="", encoding="utf-8") as fh:
        head, *rows = list(csv.reader(fh))
    out = []
    for k, col in enumerate(head):
        cells = [r[k] for r in rows if k < len(r) and r[k].strip() != ""]
        if cells and all(_number(c) is not None for c in cells):
            if not has_unit(col):
                out.append(f"numeric column {col!r} has no unit suffix")
            for c in cells:
                if "e" in c.lower() and c.lower() not in ("nan", "inf", "-inf"):
                    out.append(f"{col}: exponent notation {c!r}")
                elif c.lower() not in ("nan", "inf", "-inf") and _significant_digits(c) > 6:
                    out.append(f"{col}: {c!r} has more than 6 significant digits")
        for c in cells:
            if re.search(r"\d\s*%", c):
                out.append(f"{col}: percentage as text {c!r}")
    return out


def test_csv_problems_flags_each_rule(tmp_path):
    good = tmp_path / "good.csv"
    good.write_text("name,length_m,successes_count,success_fraction,note\n"
                    "a,6.684,3,0.75,text\nb,nan,0,0,\nc,,1,1,10 of 30\n")
    assert csv_problems(good) == []
    bad = tmp_path / "bad.csv"
    bad.write_text("name,length,success,err_m,long_m\na,6.68,90 %,2.26201e-11,0.123456789\n")
    got = csv_problems(bad)
    assert any("'length' has no unit" in g for g in got)
    assert any("percentage" in g for g in got)
    assert any("exponent" in g for g in got)
    assert any("significant" in g for g in got)
    claims = tmp_path / "p9_claims.csv"
    claims.write_text(bad.read_text())
    assert csv_problems(claims) == []


def test_table01_iterated_errors_reach_tolerance():
    t = mf.p001.table01_ik_errors(quick=True)
    one, it, paper_row = t.rows
    assert "node spacing" in one[0] and "node spacing" in it[0]
    assert paper_row[1:] == t.paper["rows"][0]          # the paper's values beside ours
    # the default spacing is chosen so one update leaves errors of the paper's size
    # (0.0107-0.0664): each within a factor 3 of that range
    paper = t.paper["rows"][0]
    assert all(min(paper) / 3 < v < 3 * max(paper) for v in one[1:]), one
    assert all(v < 1e-8 for v in it[1:]), it              # iterating removes it (shown to 1e-6: 0)


def test_default_spacing_gives_the_papers_mean_error():
    sw = mf.p001._sweep()
    assert sw["best"] == pytest.approx(sw["default"]["spacing"])
    assert 1.8 < sw["slope"] < 2.2


def test_one_update_error_grows_like_spacing_squared():
    # A Jacobian step is exact to first order, so the error it leaves is second
    # order in the step: doubling the node spacing multiplies it by about 4.
    e1, h1 = mf.p001.ik_tracking_errors(1.0)
    e2, h2 = mf.p001.ik_tracking_errors(2.0)
    ratio = np.mean(e2) / np.mean(e1)
    assert 0.8 * (h2 / h1) ** 2 < ratio < 1.25 * (h2 / h1) ** 2, ratio


def test_nodes_at_spacing_are_evenly_spaced_on_the_path():
    P = np.array([[0.0, 0.0], [3.0, 0.0], [3.0, 4.0]])      # length 7
    nodes, h = mf.p001.nodes_at_spacing(P, 2.0)
    assert len(nodes) == 5 and h == pytest.approx(7 / 4)
    np.testing.assert_allclose(nodes[[0, -1]], P[[0, -1]])
    np.testing.assert_allclose(nodes[2], [3.0, 0.5])        # arc length 3.5
    with pytest.raises(ValueError, match="spacing"):
        mf.p001.nodes_at_spacing(P, 0.0)


def test_table02_path_starts_at_start_with_unit_steps():
    t = mf.p001.table02_path_nodes(quick=True)
    pts = np.array([[r[1], r[2]] for r in t.rows])
    steps = np.linalg.norm(np.diff(np.vstack([[0.0, 0.0], pts]), axis=0), axis=1)
    np.testing.assert_allclose(steps, 1.0, atol=2e-4)       # positions shown to 1e-4
    # the paper's nodes are kept beside ours, as printed and swapped
    assert [r[3] for r in t.rows] == [2, 3, 4, 5, 6, 7, 8, 9, 10]
    assert [r[6] for r in t.rows] == [2, 3, 4, 5, 6, 7, 8, 9, 10]


def test_default_gains_are_the_best_swapped_fit_of_the_scan():
    scan = mf.p001._gain_scan()
    f = ml.scenarios.p001.field()
    assert (scan["best"]["eta"], scan["best"]["rho0"]) == (f.eta, f.rho0)
    # no gain pair turns from (5, 5) towards (6, 4), the literal reading of table 2
    assert not any(r["literal_turn"] for r in scan["rows"])


def test_p001_claims_use_the_tables_numbers():
    mf._SHARED.clear()
    t1 = mf.p001.table01_ik_errors(quick=True)
    c = mf.p001.claims_p001(quick=True)[0]

    def by(prefix):
        (x,) = [x for x in c if x.claim.startswith(prefix)]
        return x

    one = t1.rows[0][1:]
    assert f"{min(one):.4f}-{max(one):.4f}" in by("table 1: size").ours
    assert by("the path bends round").verdict == "holds"
    assert by("table 2").verdict == "partly"


def test_table03_matches_paper_input(tmp_path):
    t = mf.p001.table03_scenario()
    t.write_csv(tmp_path / "t.csv")
    rows = list(csv.reader(open(tmp_path / "t.csv")))
    assert rows[0] == ["what", "x_lu", "y_lu", "x_paper_lu", "y_paper_lu"]
    got = [[float(r[1]), float(r[2])] for r in rows[1:]]
    assert got == [[30, 10], [30, 50], [50, 10], [0, 0], [100, 100]]
    assert [[float(r[3]), float(r[4])] for r in rows[1:]] == got


def test_contour_figure_shows_path_in_red_region():
    fig, path = mf.p001.contour_figure(quick=True)
    img = fig.render()
    assert img.shape == (384, 512, 3) and img.dtype == np.uint8
    # the path is drawn in C3 (tab:red, #d62728): some pixels must be close to it
    red = np.array([0xD6, 0x27, 0x28])
    close = np.abs(img.astype(int) - red).sum(axis=2) < 60
    assert close.sum() > 200
    # background is white almost everywhere outside the axes (top-left corner)
    assert (img[:10, :10] == 255).all()


def test_claim_verdicts_and_reasons_are_checked():
    assert mf.Claim("x", "1", "1", "holds").row() == ["x", "1", "1", "holds", ""]
    with pytest.raises(ValueError, match="verdict"):
        mf.Claim("x", "1", "2", "mostly", "r")
    with pytest.raises(ValueError, match="reason"):
        mf.Claim("x", "1", "2", "does not hold")


def test_claims_item_writes_csv_and_opens_the_papers_section(tmp_path):
    from motionlab import report

    calls = []

    def sweep():
        calls.append(1)
        return 7.0

    @mf.item("p999", "table", 1, "scratch", "a number")
    def _t(quick=False):
        return mf.Table(["x"], [[mf.shared(("p999", quick), sweep)]])

    @mf.claims("p999")
    def _c(quick=False):
        v = mf.shared(("p999", quick), sweep)
        return [mf.Claim("the number is seven", "7", f"{v:g}", "holds"),
                mf.Claim("the number is eight", "8", f"{v:g}", "does not hold", "it is seven")]

    try:
        its = mf.items("p999")
        assert [i.kind for i in its] == ["table", "claims"] and its[1].filename == "p999_claims.csv"
        mf._SHARED.clear()
        outs = [mf.produce(i, tmp_path, quick=True) for i in its]
        assert calls == [1]                      # one sweep for the table and the claims
        with open(tmp_path / "p999_claims.csv", newline="") as fh:
            rows = list(csv.reader(fh))
        assert rows[0] == mf.CLAIM_COLUMNS and rows[2][3] == "does not hold"
        report.write(outs, tmp_path, quick=True)
        md = (tmp_path / "report.md").read_text()
        assert md.index("Claims of p999") < md.index("Table 1")
        assert "1 holds, 1 does not hold" in md
    finally:
        mf._REGISTRY[:] = [i for i in mf._REGISTRY if i.paper != "p999"]


@pytest.mark.parametrize("n", [41, 121])
def test_fig5_identical_obstacles_peak_alike(n):
    # The three obstacles are identical points, so their drawn peaks must be
    # equal: the grid passes through each of them (U is infinite there, drawn
    # clipped at U_CAP), whatever the node count.
    p1 = mf.p001
    sc, f, _, _ = p1.field_setup()
    obs = np.asarray(sc["obstacles"], float)
    for m in (n, n + 2, 9):
        xs, ys, U, _, _ = p1.field_grid(f, sc, m)
        peaks = p1.obstacle_peaks(xs, ys, np.minimum(U, p1.U_CAP), obs)
        np.testing.assert_allclose(peaks, p1.U_CAP, rtol=1e-12)
        for x, y in obs:
            assert x in xs and y in ys
            assert np.isinf(U[list(ys).index(y), list(xs).index(x)])   # sampled on the point itself
        assert np.all(np.diff(xs) > 0) and np.diff(xs).min() > (xs[-1] - xs[0]) / (m - 1) / 3 - 1e-9


def test_papers_side_by_side_write_what_the_serial_run_writes(tmp_path):
    # the figure command's --jobs path (a spawned process per paper) against the serial run
    from motionlab.figures import _parallel

    serial = mf.run(tmp_path / "serial", quick=True, papers=["p001"], progress=False, formats="png")
    side = _parallel.run(tmp_path / "side", quick=True, papers=["p001"], progress=False, formats="png", jobs=2)
    assert [o.item.name for o in side] == [o.item.name for o in serial] == [i.name for i in mf.items("p001")]
    for o in serial:
        if o.item.kind != "fig":
            assert (tmp_path / "side" / o.path.name).read_bytes() == o.path.read_bytes(), o.path.name
    def listed(d):  # the report's files in their order
        return re.findall(r"p001_\w+\.(?:png|csv)", (tmp_path / d / "report.md").read_text())

    assert listed("side") == listed("serial") and set(listed("side")) == {i.filename for i in mf.items("p001")}
    assert _parallel.paper_order(["p001", "p004"]) == ["p004", "p001"]
