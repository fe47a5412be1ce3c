"""The core's option tables are the one hand-kept place of every option's
name, default and range (core/include/motionlab/option_table.hpp). These
tests hold everything else to them: the generated docs/options.md, the
defaults quoted in the Octave help, docs/api.md's rows (which point to the
generated page instead of repeating defaults), and the errors, which must be
the same text in Python and Octave for a bad value of every option.
"""
import math
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

import motionlab as ml
from motionlab import _core

ROOT = Path(__file__).resolve().parents[2]

def _load_option_docs():
    import importlib.util
    spec = importlib.util.spec_from_file_location("option_docs", ROOT / "tools" / "option_docs.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


option_docs = _load_option_docs()

TABLES = _core._option_tables()

# The front ends of each table: a Python call taking the options, the Octave
# call they are appended to as name/value pairs ("{}" marks the place), the
# Octave wrapper whose help quotes the defaults, and the _core.pyi function
# (or "Class.__init__") whose keyword defaults must be the table's (None when
# the stub takes **options).
FRONT_ENDS = {
    # cuckoo.hpp
    "COA": (lambda **kw: ml.COA([0, 0], [1, 1], **kw), "ml_coa('sphere', [0 0], [1 1]{})", "ml_coa", None),
    "MCOA": (lambda **kw: ml.MCOA([0, 0], [1, 1], **kw), "ml_mcoa('sphere', [0 0], [1 1]{})", "ml_mcoa", None),
    "EMCOA": (lambda **kw: ml.EMCOA([0, 0], [1, 1], **kw), "ml_emcoa('sphere', [0 0], [1 1]{})", "ml_emcoa", None),

    # evolution.hpp, fugatp.hpp, navigate.hpp
    "GA.real": (lambda **kw: ml.GA.real([0, 0], [1, 1], **kw), "ml_ga('sphere', [0 0], [1 1]{})", "ml_ga", None),
    "GA.binary": (lambda **kw: ml.GA.binary(2, 5, 1.0, **kw), None, None, None),
    "plan_fugatp": (lambda **kw: (lambda c: ml.plan_fugatp(c.cell, c, **{"max_segments": 1, **kw}))(
                        ml.scenarios.p000.case("3dof", "static", "I")),
                    "ml_plan_fugatp(ml_p000_case('3dof', 'static', 'I').cell, ml_p000_case('3dof', 'static', 'I'), "
                    "'max_segments', 1{})", "ml_plan_fugatp", "plan_fugatp"),
    "navigate": (lambda **kw: ml.navigate(ml.GridMap(np.zeros((40, 100), bool), 0.05),
                                          ml.GridMap(np.zeros((40, 100), bool), 0.05), (0.5, 1.0), (4.5, 1.0), **kw),
                 "ml_navigate(ml_grid_map(false(40, 100), 0.05), ml_grid_map(false(40, 100), 0.05), [0.5 1], [4.5 1]{})",
                 "ml_navigate", "navigate"),
    "lcp_lemke": (lambda **kw: ml.lcp_lemke([[2, 1], [1, 2]], [-5, -6], **kw), "ml_lcp_lemke([2 1; 1 2], [-5; -6]{})",
                  None, "lcp_lemke"),  # one option: the help quotes too few defaults for the check
    "lcp_pgs": (lambda **kw: ml.lcp_pgs([[2, 1], [1, 2]], [-5, -6], **kw), "ml_lcp_pgs([2 1; 1 2], [-5; -6]{})",
                "ml_lcp_pgs", "lcp_pgs"),


    # ik.hpp, field.hpp, line_field.hpp, pipeline.hpp, spline.hpp
    "ik_jacobian": (lambda **kw: ml.ik_jacobian(ml.PlanarArm([1.0, 1.0]), (1.0, 1.0), (0.3, 0.3), **kw),
                    "ml_ik_jacobian(ml_planar_arm([1 1]), [1 1], [0.3 0.3]{})", None, "ik_jacobian"),
    "PotentialField": (lambda **kw: ml.PotentialField((100, 100), [(30, 10)], **kw),
                       "ml_potential_field([100 100], [30 10]{})", "ml_potential_field", "PotentialField.__init__"),
    "plan_gradient": (lambda **kw: ml.plan_gradient(ml.PotentialField((5, 0), []), (0, 0), **kw),
                      "ml_plan_gradient(ml_potential_field([5 0], []), [0 0]{})", "ml_plan_gradient", "plan_gradient"),
    "plan_arm_trajectory": (lambda **kw: ml.plan_arm_trajectory(ml.PlanarArm([1.0, 1.0]), ml.PotentialField((1.5, 0), []),
                                                                (1.0, 1.0), **kw),
                            "ml_plan_arm_trajectory(ml_planar_arm([1 1]), ml_potential_field([1.5 0], []), [1 1]{})",
                            "ml_plan_arm_trajectory", "plan_arm_trajectory"),
    "LineObstacleField": (lambda **kw: ml.LineObstacleField([(3, 7, 7, 3)], (10, 10), **kw),
                          "ml_line_obstacle_field([3 7 7 3], [10 10]{})", "ml_line_obstacle_field",
                          "LineObstacleField.__init__"),
    "time_optimal_spline": (lambda **kw: ml.time_optimal_spline([0.0, 2.0], 1.0, 100.0, 1000.0, **kw),
                            "ml_time_optimal_spline([0 2], 1, 100, 1000{})", "ml_time_optimal_spline",
                            "time_optimal_spline"),
    # kinematics.hpp, cspace.hpp
    "cspace_map": (lambda **kw: ml.cspace_map(ml.PlanarArm([1.0, 1.0]), [(1.2, -0.2, 1.2, 0.4)], **kw),
                   "ml_cspace_map(ml_planar_arm([1 1]), [1.2 -0.2 1.2 0.4], []{})", None, "cspace_map"),
    "cspace_potential": (lambda **kw: ml.cspace_potential(ml.PlanarArm([1.0, 1.0]), ml.LineObstacleField([], (1, 1)),
                                                          **kw),
                         "ml_cspace_potential(ml_planar_arm([1 1]), ml_line_obstacle_field([], [1 1]){})", None,
                         "cspace_potential"),
    "fitness_space": (lambda **kw: ml.fitness_space(ml.PlanarArm([1.0, 1.0]), ml.LineObstacleField([], (1, 1)),
                                                    (1.7, 0.5), **kw),
                      "ml_fitness_space(ml_planar_arm([1 1]), ml_line_obstacle_field([], [1 1]), [1.7 0.5]{})", None,
                      "fitness_space"),


    # astar.hpp, rrt.hpp, timestep.hpp, contact.hpp, mobile.hpp
    "astar": (lambda **kw: ml.astar(ml.GridMap([[False] * 4] * 4, 1.0), (0.5, 0.5), (3.5, 0.5), **kw),
              "ml_astar(ml_grid_map(false(4), 1), [0.5 0.5], [3.5 0.5]{})", "ml_astar", "astar"),
    "KinoRRT": (lambda **kw: ml.KinoRRT(ml.PointRobot(), (0, 0, 0, 0), (1, 0, 0, 0), **kw),
                "ml_kino_rrt(ml_point_robot({{}}, []), [0 0 0 0], [1 0 0 0]{})", "ml_kino_rrt", "KinoRRT.__init__"),
    "level_expansion": (lambda **kw: ml.level_expansion(ml.PointRobot(), (0, 0, 0, 0), (1, 0, 0, 0), **kw),
                        "ml_level_expansion(ml_point_robot({{}}, []), [0 0 0 0], [1 0 0 0]{})",
                        "ml_level_expansion", "level_expansion"),
    "complementarity_step": (lambda **kw: ml.complementarity_step(ml.PointRobot(), (0, 0), (0, 0), **kw),
                             "ml_complementarity_step(ml_point_robot({{}}, []), [0 0], [0 0]{})",
                             "ml_complementarity_step", "complementarity_step"),
    "propagate": (lambda **kw: ml.propagate(ml.PointRobot(), (0, 0), (0, 0), **kw),
                  "ml_propagate(ml_point_robot({{}}, []), [0 0], [0 0]{})", "ml_propagate", "propagate"),
    # (its names m1 ... I2 hold digits and capitals, which the help-quote pattern does not read)
    "TwoLinkDynamics": (lambda **kw: ml.TwoLinkDynamics(**kw), "ml_two_link_dynamics([]{})",
                        None, "TwoLinkDynamics.__init__"),
    "Mecanum": (lambda **kw: ml.Mecanum(**kw), "ml_mecanum('r', 0.0475{})", "ml_mecanum", "Mecanum.__init__"),
    "follow_path": (lambda **kw: ml.follow_path([[0, 0], [1, 0]], **kw), "ml_follow_path([0 0; 1 0]{})",
                    "ml_follow_path", "follow_path"),
    "Lidar": (lambda **kw: ml.Lidar(**kw), "ml_lidar('seed', 0{})", "ml_lidar", "Lidar.__init__"),

}


def test_every_table_has_front_ends():
    assert set(TABLES) == set(FRONT_ENDS)


def test_options_page_is_generated_from_the_tables():
    page = (ROOT / "docs" / "options.md").read_text(encoding="utf-8")
    assert page == option_docs.render(TABLES), "docs/options.md is stale: run python tools/option_docs.py"


def test_defaults_of_the_table_are_the_structs():
    # The table reads defaults from the options struct, so a constructed
    # optimiser reports them back (unset optionals resolved).
    for owner, (make, *_) in FRONT_ENDS.items():
        made = make()
        if not hasattr(made, "options"):
            continue  # a function's result: its keyword defaults are held to the stub instead
        opts = made.options
        for row in TABLES[owner]:
            if row["refused"] or row["optional"]:
                continue
            want = row["default"].strip("'")
            got = opts[row["name"]]
            assert (str(got).lower() if isinstance(got, bool) else
                    got if isinstance(got, str) else float(got)) == \
                (want if isinstance(got, (str, bool)) else float(want)), (owner, row["name"])


def _octave_help(wrapper):
    text = (ROOT / "bindings" / "octave" / "inst" / f"{wrapper}.m").read_text(encoding="utf-8")
    return "\n".join(line[1:] for line in text.splitlines() if line.startswith("%") and not line.startswith("%!"))


@pytest.mark.parametrize("owner", sorted(FRONT_ENDS))
def test_octave_help_quotes_the_table_defaults(owner):
    """Every "'name' value" (or "'name', value") the help quotes for an
    option of the table is its default."""
    if FRONT_ENDS[owner][2] is None:
        pytest.skip("no Octave wrapper quotes these defaults")
    help_text = _octave_help(FRONT_ENDS[owner][2]).split("Example")[0]  # examples choose their own values
    rows = {r["name"]: r for r in TABLES[owner] if not r["refused"]}
    quoted = re.findall(r"'([a-z_]+)',?\s+('[a-z0-9_]+'|-?Inf|-?[0-9][0-9.e+-]*(?:\*[a-z_]+)?)", help_text)
    checked = 0
    for name, value in quoted:
        if name not in rows:
            continue
        want = rows[name]["default"].replace(" ", "")
        try:  # a number may be spelled otherwise (2e4 for 20000)
            same = float(value) == float(want)
        except ValueError:
            same = value.lower() == want.lower()
        assert same, f"{owner} help quotes {name} {value}, the table says {want}"
        checked += 1
    assert checked >= 3


def _stub_defaults(qualname):
    import ast
    tree = ast.parse((ROOT / "bindings" / "python" / "motionlab" / "_core.pyi").read_text(encoding="utf-8"))
    scope, name = (qualname.split(".") + [None])[:2] if "." in qualname else (None, qualname)
    body = tree.body
    if scope is not None:
        body = next(n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == scope).body
    fns = [n for n in body if isinstance(n, ast.FunctionDef) and n.name == name]
    assert fns, f"{qualname} is not in _core.pyi"
    out = {}
    for fn in fns:  # every overload
        args = fn.args
        pos = args.posonlyargs + args.args
        for a, d in zip(pos[len(pos) - len(args.defaults):], args.defaults):
            out[a.arg] = d
        for a, d in zip(args.kwonlyargs, args.kw_defaults):
            if d is not None:
                out[a.arg] = d
    return out


@pytest.mark.parametrize("owner", sorted(FRONT_ENDS))
def test_stub_defaults_are_the_tables(owner):
    import ast
    qualname = FRONT_ENDS[owner][3]
    if qualname is None:
        pytest.skip("the stub takes **options")
    defaults = _stub_defaults(qualname)
    checked = 0
    for row in TABLES[owner]:
        if row["refused"] or row["name"] not in defaults:
            continue
        node = defaults[row["name"]]
        if row["optional"]:
            assert isinstance(node, ast.Constant) and node.value is None, (owner, row["name"])
        else:
            text = ast.unparse(node)
            want = row["default"]
            if row["kind"] == "choice":
                assert ast.literal_eval(node) == want.strip("'"), (owner, row["name"], text, want)
            elif row["kind"] == "boolean":
                assert text == want.capitalize(), (owner, row["name"], text, want)
            else:
                got = float(text.replace("math.inf", "inf").replace("float('inf')", "inf"))
                assert got == float(want), (owner, row["name"], text, want)
        checked += 1
    assert checked >= 1


def test_api_rows_point_to_the_generated_page():
    doc = (ROOT / "docs" / "api.md").read_text(encoding="utf-8")
    for owner in TABLES:
        rows = [line for line in doc.splitlines()
                if line.startswith("| ") and f"`{owner}(" in line.split(" | ")[0]]
        assert rows, owner
        for row in rows:
            assert "options.md" in row, f"{owner}: its api.md row should point to docs/options.md"
            # no hand-copied default: an option name followed by "(<number>)"
            names = [r["name"] for r in TABLES[owner]]
            assert not re.search(r"`(" + "|".join(names) + r")`[^|]{0,12}\(-?[0-9]", row), row


def _bad_values(row):
    """Values a user gets wrong for this option, one per kind of mistake."""
    kind, lo, hi = row["kind"], row["lo"], row["hi"]
    if kind == "integer":
        out = [("2.5", 2.5)]
        if not math.isinf(lo):
            out.append((str(int(lo) - 1), int(lo) - 1))
        if not math.isinf(hi):
            out.append((str(int(hi) + 1), int(hi) + 1))
        return out
    if kind == "real":
        out = [("NaN", float("nan")), ("'x'", "x")]
        if not math.isinf(lo):
            out.append((repr(lo - 1), lo - 1))
            if row["lo_open"]:
                out.append((repr(lo), lo))
        return out
    if kind == "seed":
        # A float is no seed in Python (the seed rule of docs/api.md), while
        # Octave's integers are doubles: only a negative one is worded alike.
        return [("-1", -1)]
    if kind == "choice":
        return [("'nope'", "nope")]
    return [("2", 2)]


def _cases():
    out = []
    for owner, rows in TABLES.items():
        for row in rows:
            if row["refused"]:
                out.append((owner, row["name"], "1", 1))
                continue
            out += [(owner, row["name"], oct_v, py_v) for oct_v, py_v in _bad_values(row)]
        out.append((owner, "no_such_option", "1", 1))
    return out


CASES = _cases()


def test_cases_cover_every_option():
    names = {(o, n) for o, n, _, _ in CASES}
    assert names == {(o, r["name"]) for o, rows in TABLES.items() for r in rows} | \
        {(o, "no_such_option") for o in TABLES}
    assert len(CASES) > 60


def test_octave_errors_equal_python_for_every_option(tmp_path):
    octave = shutil.which("octave-cli")
    mex = ROOT / "build" / "octave"
    if octave is None or not (mex / "motionlab_mex.mex").exists():
        pytest.skip("octave-cli or the built MEX file is not available")
    want = []
    for owner, name, _, py_v in CASES:
        with pytest.raises((ValueError, TypeError)) as e:
            FRONT_ENDS[owner][0](**{name: py_v})
        if e.type is TypeError:  # an unknown keyword of a fixed signature: Python's own error
            assert name == "no_such_option", str(e.value)
            want.append(f"{name}: unknown {owner} option (known: ")
            continue
        want.append(str(e.value))
        assert str(e.value).startswith(name + ": "), str(e.value)
    # A table without an Octave front end (Octave call None) is checked in Python only.
    both = [(c, w) for c, w in zip(CASES, want) if FRONT_ENDS[c[0]][1] is not None]
    lines = [f"addpath('{ROOT / 'bindings' / 'octave' / 'inst'}'); addpath('{mex}');"]
    for (owner, name, oct_v, _), _w in both:
        call = FRONT_ENDS[owner][1].format(f", '{name}', {oct_v}")
        lines.append(f"try, {call}; printf('NO ERROR\\n'); catch e, printf('%s|%s\\n', e.identifier, e.message); end")
    script = tmp_path / "options.m"
    script.write_text("\n".join(lines) + "\n")
    out = subprocess.run([octave, "--no-gui", "-q", str(script)], capture_output=True, text=True, timeout=300)
    got = [line for line in out.stdout.splitlines() if line.startswith("motionlab:") or line == "NO ERROR"]
    assert len(got) == len(both), out.stdout + out.stderr
    for ((owner, name, oct_v, _), w), g in zip(both, got):
        same = g.startswith("motionlab:invalidArgument|" + w) if w.endswith("(known: ") else \
            g == "motionlab:invalidArgument|" + w
        assert same, f"{owner} {name}={oct_v}: Octave said {g!r}, Python {w!r}"
