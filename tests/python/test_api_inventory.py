"""docs/api.md must name every public Python name and every Octave wrapper.

The inventory is written by hand (each row states an argument contract that
was checked against the code), so this test keeps it complete: a new public
function, class, method, enum value, scenario helper or ``ml_*.m`` wrapper
that is not in docs/api.md fails here, and so does a wrapper named in the
document that no longer exists.
"""
import importlib
import inspect
import re
from pathlib import Path

import numpy as np
import pytest

import motionlab as ml
from motionlab import _core

ROOT = Path(__file__).resolve().parents[2]
DOC = (ROOT / "docs" / "api.md").read_text(encoding="utf-8")
WRAPPERS = sorted(p.stem for p in (ROOT / "bindings" / "octave" / "inst").glob("ml_*.m"))

# Dotted identifiers written inside `code spans` of the document.
TOKENS = {t for span in re.findall(r"`([^`]+)`", DOC) for t in re.findall(r"[A-Za-z_][A-Za-z0-9_.]*", span)}
WORDS = {part for t in TOKENS for part in t.split(".")}


def documented(qualified: str) -> bool:
    """`qualified` (e.g. 'PlanarArm.fk', 'scenarios.p003.env') appears as a code token,
    possibly with a prefix such as 'ml.'."""
    return any(t == qualified or t.endswith("." + qualified) for t in TOKENS)


def _public(names):
    return [n for n in names if not n.startswith("_")]


def core_names():
    return _public(n for n in dir(_core) if n != "__version__")


def core_methods():
    """(class, method) for every public method of every public _core class (properties are
    fields of a row, not entries; inherited methods count on the class that defines them)."""
    out = []
    for cname in core_names():
        cls = getattr(_core, cname)
        if not inspect.isclass(cls) or hasattr(cls, "__members__"):
            continue
        for m in _public(dir(cls)) + (["__call__"] if "__call__" in cls.__dict__ else []):
            if isinstance(inspect.getattr_static(cls, m), property):
                continue
            owner = next(k for k in cls.__mro__ if m in k.__dict__)
            if owner.__module__ != cls.__module__ or owner.__name__ not in core_names():
                continue  # pybind11 / object plumbing
            out.append((owner.__name__, m))
    return sorted(set(out))


def enum_values():
    out = []
    for cname in core_names():
        cls = getattr(_core, cname)
        if inspect.isclass(cls) and hasattr(cls, "__members__"):
            out.extend((cname, v) for v in cls.__members__)
    return out


def module_names(modname):
    mod = importlib.import_module(modname)
    out = []
    for n, o in vars(mod).items():
        if n.startswith("_") or inspect.ismodule(o):
            continue
        if (inspect.isfunction(o) or inspect.isclass(o)) and o.__module__ != modname:
            continue  # imported from elsewhere
        if not (inspect.isfunction(o) or inspect.isclass(o) or n.isupper()):
            continue
        out.append(n)
    return out


def _paper_modules():
    """Each paper's scenario module (spelled ``scenarios.pNNN.x``, as users reach it)
    and paper 003's runner (spelled ``p003.x``), found by scanning ``motionlab.papers``."""
    from motionlab import papers

    out = {}
    for p in papers.names():
        m = papers.module(p, "scenario")
        if m is not None:
            out[m.__name__] = f"scenarios.{p}"
    out["motionlab.papers.p003.runner"] = "p003"
    return out


PY_MODULES = {"motionlab.scenarios": "scenarios", **_paper_modules()}


@pytest.mark.parametrize("name", core_names())
def test_core_name_documented(name):
    assert name in WORDS, f"motionlab.{name} is missing from docs/api.md"


@pytest.mark.parametrize("cls,method", core_methods())
def test_core_method_documented(cls, method):
    assert documented(f"{cls}.{method}"), f"{cls}.{method} is missing from docs/api.md"


@pytest.mark.parametrize("enum,value", enum_values())
def test_status_value_documented(enum, value):
    assert value in WORDS, f"{enum}.{value} (a status that can come back) is missing from docs/api.md"


@pytest.mark.parametrize("modname", sorted(PY_MODULES) + ["motionlab.experiments"])
def test_python_module_names_documented(modname):
    if modname == "motionlab.experiments":  # lands with the experiment sweeps
        pytest.importorskip(modname)
    short = PY_MODULES.get(modname, "experiments")
    missing = [n for n in module_names(modname) if not documented(f"{short}.{n}")]
    # paper 003's runner is spelled 'p003.x', never 'scenarios.p003.x'
    assert not missing, f"{modname}: {missing} missing from docs/api.md"


def test_p001_scenario_helpers_documented():
    names = module_names("motionlab.papers.p001.scenario") + ["file"]
    missing = [n for n in names if not documented(f"scenarios.p001.{n}")]
    assert not missing, missing


def test_render_documented():
    if ml.render is None:
        pytest.skip("renderer not built")
    import motionlab.render as mr
    missing = [n for n in mr.__all__ if not documented(f"render.{n}") and n not in ("Figure", "Axes", "Axes3D")]
    for cname in ("Figure", "Axes", "Axes3D"):
        cls = getattr(mr, cname)
        if not documented(cname):
            missing.append(cname)
        for m in _public(dir(cls)):
            if not isinstance(inspect.getattr_static(cls, m), property) and not documented(f"{cname}.{m}"):
                missing.append(f"{cname}.{m}")
    assert not missing, f"renderer names missing from docs/api.md: {missing}"


@pytest.mark.parametrize("wrapper", WRAPPERS)
def test_octave_wrapper_documented(wrapper):
    assert wrapper in WORDS, f"Octave wrapper {wrapper}.m is missing from docs/api.md"


def test_no_stale_octave_wrapper_in_doc():
    named = {w for w in WORDS if w.startswith("ml_") and w != "ml_"}  # "ml_*.m" is the glob
    assert named <= set(WRAPPERS), f"docs/api.md names wrappers that do not exist: {sorted(named - set(WRAPPERS))}"


def test_inventory_counts():
    # The document is not empty boilerplate: it holds one table row or more per module.
    rows = [line for line in DOC.splitlines() if line.startswith("| `")]
    assert len(rows) > 100
    assert len(WRAPPERS) > 70


# ---- the same message in Python and Octave --------------------------------
# Each pair is one invalid call written in both languages; Octave's message must
# be Python's ValueError text (both are the C++ std::invalid_argument) after
# the gateway's shift of element indices to 1-based counting (one_based below,
# the rule of bindings/octave/mex/one_based.hpp and docs/octave.md). One more
# difference is allowed: an element of a cell array argument, written in each
# language's own syntax (Python polygons[0], Octave polygons{1}).
_INDEX_WORDS = r"circle|obstacle|segment|vertex|entry|coordinate|row"


def one_based(message: str) -> str:
    """Python's 0-based message as Octave words it: lengths[1] -> lengths(2),
    M[0, 0] -> M(1, 1), cell (3, 4) -> cell (4, 5), row 0 -> row 1; text in
    single quotes and tokens holding a path separator stay as they are."""
    def span(s):
        while True:
            t = re.sub(r"(?<=[A-Za-z0-9_)\]])\[(\d+(?:, ?\d+)*)\]",
                       lambda m: "(" + ", ".join(str(int(k) + 1) for k in m.group(1).split(",")) + ")", s, count=1)
            if t == s:
                break
            s = t
        s = re.sub(r"\bcell(:?) \((-?\d+), (-?\d+)\)",
                   lambda m: f"cell{m.group(1)} ({int(m.group(2)) + 1}, {int(m.group(3)) + 1})", s)
        return re.sub(rf"\b({_INDEX_WORDS}) (\d+)\b(?!\.\d)", lambda m: f"{m.group(1)} {int(m.group(2)) + 1}", s)
    parts = re.split(r"('[^']*'?|(?:(?<=\s)|^)[^\s']*[/\\][^\s']*(?=\s|$))", message)
    return "".join(p if i % 2 else span(p) for i, p in enumerate(parts))


@pytest.mark.parametrize("python, octave", [
    ("lengths: every link length must be positive (lengths[1] = 0)",
     "lengths: every link length must be positive (lengths(2) = 0)"),
    ("M: needs a positive diagonal (M[0, 0] = 0)", "M: needs a positive diagonal (M(1, 1) = 0)"),
    ("a: a[0][2].x", "a: a(1)(3).x"),
    ("goal: lies in an occupied (or unknown) cell (30, 40) of the searched map",
     "goal: lies in an occupied (or unknown) cell (31, 41) of the searched map"),
    ("start: lies outside the map (cell (-1, 0))", "start: lies outside the map (cell (0, 1))"),
    ("cell: (2, 3) is outside the map", "cell: (3, 4) is outside the map"),
    ("apf: must be finite (row 0 is nan)", "apf: must be finite (row 1 is nan)"),
    ("goal: lies on obstacle segment 1", "goal: lies on obstacle segment 2"),
    ("circles: radius of circle 0 must be positive (got -1)", "circles: radius of circle 1 must be positive (got -1)"),
    # values, shapes, counts and line numbers are not indices
    ("Q: expected shape (3, 2), got (2, 2)", "Q: expected shape (3, 2), got (2, 2)"),
    ("rules: line 2: unknown term", "rules: line 2: unknown term"),
    ("k: must lie in 0..10000 (got 0)", "k: must lie in 0..10000 (got 0)"),
    # quoted text and file paths are the user's own
    ("variant: unknown A* variant 'x[1]' (use 'costmap')", "variant: unknown A* variant 'x[1]' (use 'costmap')"),
    ("resolution: must be positive (in /tmp/run[1]/map.yaml)", "resolution: must be positive (in /tmp/run[1]/map.yaml)"),
])
def test_one_based_rule(python, octave):
    assert one_based(python) == octave


MESSAGE_PAIRS = [
    (lambda: ml.PlanarArm([1.0, 1.0]).fk([0, 0, 0]), "ml_arm_fk(ml_planar_arm([1 1]), [0 0 0])"),
    (lambda: ml.PlanarArm([1.0, -1.0]), "ml_planar_arm([1 -1])"),
    (lambda: ml.ik_jacobian(ml.PlanarArm([1.0, 1.0]), [1, 1], [0, 0], tol=-1.0),
     "ml_ik_jacobian(ml_planar_arm([1 1]), [1 1], [0 0], 'tol', -1)"),
    (lambda: ml.cubic_spline([0, 2, 1], [0, 0.5, 1.2]), "ml_cubic_spline([0 2 1], [0 0.5 1.2]')"),
    (lambda: ml.PotentialField([0, 0], [[0, 0]]), "ml_potential_field([0 0], [0 0])"),
    (lambda: ml.lcp_lemke([[1, 2, 3], [4, 5, 6]], [1, 1]), "ml_lcp_lemke([1 2 3; 4 5 6], [1; 1])"),
    (lambda: ml.lcp_pgs([[2, 1], [1, 2]], [1, 1], omega=2.0), "ml_lcp_pgs([2 1; 1 2], [1; 1], 'omega', 2)"),
    (lambda: ml.astar(ml.GridMap(np.eye(4, dtype=bool), 1.0), [0.5, 0.5], [3.5, 0.5]),
     "ml_astar(ml_grid_map(eye(4) > 0, 1), [0.5 0.5], [3.5 0.5])"),
    (lambda: ml.GridMap.load("/nonexistent/map.yaml"), "ml_grid_map_load('/nonexistent/map.yaml')"),
    (lambda: ml.FuzzySystem.from_fll("hello world"), "ml_fuzzy_from_fll('hello world')"),
    (lambda: ml.fuzzy_correction_unit().evaluate([[0.0, float("nan"), 0.0]]),
     "ml_fuzzy_evaluate(ml_fuzzy_correction_unit(), [0 NaN 0])"),
    (lambda: ml.emcoa_motion_coefficient(2.0, 1.0, True), "ml_emcoa_motion_coefficient(2, 1, true)"),
    (lambda: ml.PointRobot([[[0, 0], [1, 0]]]), "ml_point_robot({[0 0; 1 0]}, [])", ("polygons[0]", "polygons{1}")),
    (lambda: ml.PointRobot(circles=[[0, 0, -1]]), "ml_point_robot({}, [0 0 -1])"),
    (lambda: ml.Mecanum(r=-1.0), "ml_mecanum(-1)"),
    (lambda: ml.two_cubic(0, 0, 0.5, 1.2, 0, 0.0), "ml_two_cubic(0, 0, 0.5, 1.2, 0, 0)"),
    (lambda: ml.LineObstacleField([[0, 0, 1, 1]], [5, 5], s=1.0, r=2.0),
     "ml_line_obstacle_field([0 0 1 1], [5 5], 's', 1, 'r', 2)"),
    (lambda: ml.GridMap(np.zeros((2, 2), bool), -1.0), "ml_grid_map(false(2), -1)"),
    (lambda: ml.GridMap(np.zeros((3, 3), bool), 1.0).inflate(-1.0), "ml_map_inflate(ml_grid_map(false(3), 1), -1)"),
    (lambda: ml.ViaPointCost(ml.GridMap(np.zeros((4, 4), bool), 1.0), [9, 9], [1, 1]),
     "ml_via_point_cost(ml_grid_map(false(4), 1), [9 9], [1 1])"),
    (lambda: ml.time_optimal_spline([[0, 0], [1, 1]], 1.0, 2.0, 10.0, v_start=[5, 0]),
     "ml_time_optimal_spline([0 0; 1 1], 1, 2, 10, 'v_start', [5 0])"),
    (lambda: ml.min_node_spacing(0, 2.0, 0.5, 1.2, 0, 1.0), "ml_min_node_spacing(0, 2, 0.5, 1.2, 0, 1)"),
    (lambda: ml.cspace_map(ml.PlanarArm([1.0, 1.0]), circles=[[0, 0, -1]]),
     "ml_cspace_map(ml_planar_arm([1 1]), [], [0 0 -1])"),
    (lambda: ml.cspace_axis(1), "ml_cspace_axis(1)"),
    (lambda: ml.follow_path([[0, 0], [1, 0]], v_max=-1.0), "ml_follow_path([0 0; 1 0], 'v_max', -1)"),
    (lambda: ml.Lidar(range_min=5.0, range_max=1.0), "ml_lidar('range_min', 5, 'range_max', 1)"),
    (lambda: ml.MCOA([1, 1], [0, 0]), "ml_mcoa('sphere', [1 1], [0 0])"),
    (lambda: ml.GA.real([0, 0], [1, 1], crossover_prob=2.0), "ml_ga('sphere', [0 0], [1 1], 'crossover_prob', 2)"),
    (lambda: ml.propagate(ml.PointRobot(), [0, 0], [0, 0], duration=-1.0),
     "ml_propagate(ml_point_robot({}, []), [0 0], [0 0], 'duration', -1)"),
    (lambda: ml.complementarity_step(ml.PointRobot(), [0, 0], [0, 0], h=0.0),
     "ml_complementarity_step(ml_point_robot({}, []), [0 0], [0 0], 'h', 0)"),
    (lambda: ml.KinoRRT(ml.PointRobot(circles=[[0, 0, 1]]), [0, 0, 0, 0], [3, 3, 0, 0]).plan(),
     "ml_kino_rrt(ml_point_robot({}, [0 0 1]), [0 0 0 0], [3 3 0 0])"),
    (lambda: ml.level_expansion(ml.TwoLinkDynamics(), [0, 0, 0, 0], [1, 1, 0, 0], max_levels=0),
     "ml_level_expansion(ml_two_link_dynamics([]), [0 0 0 0], [1 1 0 0], 'max_levels', 0)"),
    (lambda: ml.fugatp_fitness(ml.PlanarArm([0.7, 0.7, 0.7]), [0, 0], [2.1, 0]),
     "ml_fugatp_fitness(ml_planar_arm([0.7 0.7 0.7]), [0 0], [2.1 0])"),
    (lambda: ml.plan_fugatp(ml.TwoArmCell.paper(3), dict(start_a=[0, 0, 0], goal_a=[5, 0], start_b=[0, 0, 0],
                                                         goal_b=[1.5, 0], mode="static")),
     "c = ml_p000_case('3dof', 'static', 'I'); ml_plan_fugatp(c.cell, setfield(setfield(c, 'start_a', [0 0 0]), 'goal_a', [5 0]))"),
    (lambda: ml.contour_lines([0, 1], [0, 1], np.ones((3, 3)), 0.5), "ml_contour_lines([0 1], [0 1], ones(3), 0.5)"),
    (lambda: ml.segments_intersect([0, 0, 0], [1, 1], [0, 1], [1, 0]), "ml_segments_intersect([0 0 0], [1 1], [0 1], [1 0])"),
    (lambda: ml.point_polygon_distance([0, 0], [[0, 0], [1, 0], [2, 0]]), "ml_point_polygon_distance([0 0], [0 0; 1 0; 2 0])"),
    (lambda: ml.navigate(ml.GridMap(np.zeros((4, 4), bool), 1.0), ml.GridMap(np.zeros((4, 4), bool), 1.0),
                         [0.5, 0.5], [3.5, 3.5], planner="dstar"),
     "ml_navigate(ml_grid_map(false(4), 1), ml_grid_map(false(4), 1), [0.5 0.5], [3.5 3.5], 'planner', 'dstar')"),
    (lambda: ml.plan_arm_trajectory(ml.PlanarArm([60.0, 60.0], base=(100.0, 0.0)), ml.PotentialField([100, 100], []),
                                    [0, 0], n_nodes=1),
     "ml_plan_arm_trajectory(ml_planar_arm([60 60], [100 0]), ml_potential_field([100 100], []), [0 0], 'n_nodes', 1)"),
    (lambda: ml.fitness_space(ml.PlanarArm([1.0, 1.0, 1.0]), ml.LineObstacleField([], [1, 1]), [1, 1]),
     "ml_fitness_space(ml_planar_arm([1 1 1]), ml_line_obstacle_field([], [1 1]), [1 1])"),
    # element indices: name[k], name[i, j], cell (r, c) and index words
    (lambda: ml.lcp_pgs([[0, 1], [1, 2]], [1, 1]), "ml_lcp_pgs([0 1; 1 2], [1; 1])"),
    (lambda: ml.ik_jacobian(ml.PlanarArm([1.0, 1.0]), [1, 1], [0.5, 0.5], lower=[1, 1], upper=[0, 0]),
     "ml_ik_jacobian(ml_planar_arm([1 1]), [1 1], [0.5 0.5], 'lower', [1 1], 'upper', [0 0])"),
    (lambda: ml.LineObstacleField([[0, 0, 1, 1], [2, 2, 3, 3]], [2.5, 2.5]),
     "ml_line_obstacle_field([0 0 1 1; 2 2 3 3], [2.5 2.5])"),
    (lambda: ml.astar(ml.GridMap(np.eye(6, dtype=bool)[::-1].copy(), 1.0), [0.5, 1.5], [4.5, 1.5]),
     "ml_astar(ml_grid_map(flipud(eye(6)) > 0, 1), [0.5 1.5], [4.5 1.5])"),
]


def test_octave_messages_equal_python(tmp_path):
    import shutil
    import subprocess

    octave = shutil.which("octave-cli")
    mex = ROOT / "build" / "octave"
    if octave is None or not (mex / "motionlab_mex.mex").exists():
        pytest.skip("octave-cli or the built MEX file is not available")
    want = []
    for call, _, *index in MESSAGE_PAIRS:
        with pytest.raises(ValueError) as e:
            call()
        want.append(one_based(str(e.value).replace(*index[0]) if index else str(e.value)))
    # The translation is not idle: several of these messages carry indices.
    raw = [str(pytest.raises(ValueError, call).value) for call, *_ in MESSAGE_PAIRS]
    assert sum(one_based(r) != r for r in raw) >= 6
    lines = [f"addpath('{ROOT / 'bindings' / 'octave' / 'inst'}'); addpath('{mex}');"]
    for _, expr, *_ in MESSAGE_PAIRS:
        lines.append(f"try, {expr}; printf('NO ERROR\\n'); catch e, printf('%s|%s\\n', e.identifier, e.message); end")
    script = tmp_path / "messages.m"
    script.write_text("\n".join(lines) + "\n")
    out = subprocess.run([octave, "--no-gui", "-q", str(script)], capture_output=True, text=True, timeout=120)
    got = [line for line in out.stdout.splitlines() if line.startswith("motionlab:") or line == "NO ERROR"]
    assert len(got) == len(MESSAGE_PAIRS), out.stdout + out.stderr
    for (_, expr, *_), w, g in zip(MESSAGE_PAIRS, want, got):
        assert g == "motionlab:invalidArgument|" + w, f"{expr}: Octave said {g!r}, Python {w!r}"
