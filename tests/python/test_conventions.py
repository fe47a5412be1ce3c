"""Python conventions shared by every entry point (docs/api.md, "Conventions
that hold everywhere"):

- ``seed`` is an int in [0, 2**64), a numpy.random.Generator (one draw
  ``int(gen.integers(0, 2**63))``, which advances the generator) or a
  numpy.random.SeedSequence (``seq.generate_state(1, numpy.uint64)[0]``);
  bools, floats and negative numbers are errors naming ``seed``;
- the iteration budget is spelled ``max_iterations``; ``max_iter`` is a
  deprecated alias for one release (DeprecationWarning, same result).
"""
import warnings

import numpy as np
import pytest

import motionlab as ml
from motionlab.papers.p003 import runner as p003
from test_determinism import digest


def _scene():
    return ml.scenarios.p003.scenario("C")


def _rrt(seed):
    ex = ml.scenarios.p004.example(2)
    kw = dict(max_nodes=15, **ml.scenarios.p004.rrt_options(ex, dt=0.5))
    return ml.KinoRRT(ex["robot"], ex["start"], ex["goal"], seed=seed, **kw).plan()


def _lidar(seed):
    sc = _scene()
    return ml.Lidar(noise_sigma=0.02, seed=seed).scan(sc.world, (*sc.start, 0.0))


def _lidar_reset(seed):
    sc = _scene()
    lid = ml.Lidar(noise_sigma=0.02)
    lid.reset(seed)
    return lid.scan(sc.world, (*sc.start, 0.0))


def _trap():
    return ml.PotentialField([100, 100], [[50, 45], [45, 50]])


# One case per public entry point that takes a seed; each uses its seed once.
SEEDED = {
    "GA.run": lambda s: ml.GA.real([-2] * 2, [2] * 2, generations=4).run(ml.Rastrigin(2), seed=s),
    "GA(seed=)": lambda s: ml.GA.real([-2] * 2, [2] * 2, generations=4, seed=s).run(ml.Rastrigin(2)),
    "COA.run": lambda s: ml.COA([-5] * 2, [5] * 2, max_iterations=4).run(ml.Rastrigin(2), seed=s),
    "MCOA.run": lambda s: ml.MCOA([-5] * 2, [5] * 2, max_iterations=4).run(ml.Rastrigin(2), seed=s),
    "EMCOA.run": lambda s: ml.EMCOA([-5] * 2, [5] * 2, max_iterations=4).run(ml.Rastrigin(2), seed=s),
    "EMCOA(seed=)": lambda s: ml.EMCOA([-5] * 2, [5] * 2, max_iterations=4, seed=s).run(ml.Rastrigin(2)),
    "plan_gradient": lambda s: ml.plan_gradient(_trap(), [0, 0], escape=True, seed=s, max_iterations=800),
    "plan_arm_trajectory": lambda s: ml.plan_arm_trajectory(ml.PlanarArm([60.0, 60.0], base=(100.0, 0.0)), _trap(),
                                                            [0, 0], escape=True, seed=s, max_iterations=800),
    "plan_fugatp": lambda s: ml.plan_fugatp(ml.scenarios.p000.case("3dof", "static", "I").cell,
                                            ml.scenarios.p000.case("3dof", "static", "I"), seed=s, max_segments=8),
    "Lidar": _lidar,
    "Lidar.reset": _lidar_reset,
    "navigate": lambda s: ml.navigate(_scene().world, _scene().map, _scene().start, _scene().goal, planner="emcoa",
                                      seed=s, max_time=4.0),
    "KinoRRT": _rrt,
    "p003.plan_global": lambda s: p003.plan_global("two_walls", "emcoa", s, max_iterations=4),
}


def _rule_generator(state):
    return int(np.random.default_rng(state).integers(0, 2**63))


def _rule_sequence(entropy):
    return int(np.random.SeedSequence(entropy).generate_state(1, np.uint64)[0])


@pytest.mark.parametrize("name", sorted(SEEDED))
def test_generator_and_seed_sequence_follow_the_rule(name):
    run = SEEDED[name]
    assert digest(run(np.random.default_rng(7))) == digest(run(_rule_generator(7)))
    assert digest(run(np.random.SeedSequence(12345))) == digest(run(_rule_sequence(12345)))


def test_same_generator_state_same_result_and_the_generator_advances():
    run = SEEDED["EMCOA.run"]
    g1, g2 = np.random.default_rng(99), np.random.default_rng(99)
    assert digest(run(g1)) == digest(run(g2))
    assert g1.bit_generator.state == g2.bit_generator.state
    assert g1.bit_generator.state != np.random.default_rng(99).bit_generator.state  # one draw was taken
    # The next run from the same generator gets the generator's next draw.
    g3 = np.random.default_rng(99)
    first, second = int(g3.integers(0, 2**63)), int(g3.integers(0, 2**63))
    assert digest(run(g1)) == digest(run(second)) != digest(run(first))


def test_seed_sequence_is_not_changed_and_spans_64_bits():
    seq = np.random.SeedSequence(2026)
    run = SEEDED["GA.run"]
    assert digest(run(seq)) == digest(run(seq))
    big = _rule_sequence(2026)
    assert big == ml._core._seed(seq)
    # Any uint64 is a valid seed, above 2**63 too.
    assert ml._core._seed(2**64 - 1) == 2**64 - 1
    assert ml._core._seed(np.uint64(2**63 + 5)) == 2**63 + 5
    with pytest.raises(ValueError, match=r"^seed: must be below 2\*\*64"):
        ml._core._seed(2**64)


BAD_SEEDS = [True, np.bool_(False), 1.5, 2.0, np.float64(3.0), -1, np.int64(-4), "3", [1]]


@pytest.mark.parametrize("bad", BAD_SEEDS, ids=repr)
@pytest.mark.parametrize("name", sorted(SEEDED))
def test_bad_seed_is_an_error_naming_seed(name, bad):
    with pytest.raises(ValueError, match=r"^seed: "):
        SEEDED[name](bad)


# ---- max_iterations, and its deprecated spelling max_iter --------------------
ITERATIONS = {
    "ik_jacobian": lambda **kw: ml.ik_jacobian(ml.PlanarArm([1.0, 1.0]), (1.2, 0.7), (0.3, 0.3), tol=1e-14,
                                               damping=0.0, **kw),
    "plan_gradient": lambda **kw: ml.plan_gradient(_trap(), [0, 0], escape=True, seed=1, **kw),
    "plan_arm_trajectory": lambda **kw: ml.plan_arm_trajectory(ml.PlanarArm([60.0, 60.0], base=(100.0, 0.0)),
                                                               _trap(), [0, 0], escape=True, seed=1, **kw),
    "lcp_pgs": lambda **kw: ml.lcp_pgs([[2.0, 1.0], [1.0, 2.0]], [-5.0, -6.0], tol=1e-15, **kw),
}


@pytest.mark.parametrize("name", sorted(ITERATIONS))
def test_max_iter_is_a_deprecated_alias(name):
    run = ITERATIONS[name]
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # the current spelling warns about nothing
        new = run(max_iterations=3)
        default = run()
    with pytest.warns(DeprecationWarning, match="max_iter is deprecated.*max_iterations"):
        old = run(max_iter=3)
    assert digest(old) == digest(new)
    assert digest(new) != digest(default)  # the budget was really applied


@pytest.mark.parametrize("name", sorted(ITERATIONS))
def test_bad_max_iterations_names_it(name):
    with pytest.raises(ValueError, match=r"^max_iterations: "):
        ITERATIONS[name](max_iterations=-1)


def test_max_iter_appears_only_as_the_keyword_only_alias():
    import re
    seen = []
    for name in dir(ml._core):
        doc = getattr(getattr(ml._core, name), "__doc__", None) or ""
        for line in doc.splitlines()[:2]:  # pybind11 puts the signature first
            if re.search(r"\bmax_iter\b", line):
                seen.append(name)
                assert re.search(r"\*, max_iter: object = None(, \*\*kwargs)?\)", line), (name, line)
                assert re.search(r"\bmax_iterations: [^=,]+ = \d+", line), (name, line)
    assert sorted(seen) == sorted(ITERATIONS)
