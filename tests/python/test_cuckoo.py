"""COA, MCOA and EMCOA through the Python bindings: the motion coefficient
of eq. 5-6, native vs Python-callable costs bit for bit, bounds, options,
errors naming their argument, and success on 10-D test functions."""
import math

import numpy as np
import pytest

import motionlab as ml

VARIANTS = [ml.COA, ml.MCOA, ml.EMCOA]


def test_motion_coefficient_formula():
    mc = ml.emcoa_motion_coefficient
    assert (mc(0.5, 1.0, True), mc(0.5, 1.0, False)) == (0.5, 4.0)
    for U in np.linspace(0, 1, 11):
        for b in (0.6, 1.0, 1.7, 2.0):
            base = abs(1 - U / b)
            assert mc(U, b, True) == pytest.approx(base**b, rel=1e-14)
            big = math.inf if base == 0 else base ** (-b - 1)
            assert mc(U, b, False) == pytest.approx(min(big, 10.0), rel=1e-14)
            assert mc(U, b, False, cap=1e6) == pytest.approx(min(big, 1e6), rel=1e-14)
    for args, name in [((1.5, 1.0, True), "U"), ((np.nan, 1.0, True), "U"), ((0.5, -1.0, True), "b"),
                       ((0.5, 1.0, True, 0.0), "cap")]:
        with pytest.raises(ValueError, match=f"^{name}"):
            mc(*args)


@pytest.mark.parametrize("cls", VARIANTS)
def test_native_and_python_costs_agree_bit_for_bit(cls):
    opt = cls([-3] * 5, [3] * 5, max_iterations=25)
    native = opt.run(ml.Sphere(5), seed=6)

    # The same sums in the same order as the C++ loop (only + and *, so the
    # result is exactly the same double on any machine).
    def ordered(X):
        s = np.zeros(len(X))
        for i in range(X.shape[1]):
            s = s + X[:, i] * X[:, i]
        return s

    py = opt.run(ordered, seed=6)
    assert py.best_cost == native.best_cost
    assert np.array_equal(py.history, native.history)
    assert np.array_equal(py.best, native.best)
    assert np.array_equal(py.mc_history, native.mc_history)
    assert py.evaluations == native.evaluations and py.iterations == native.iterations
    one = opt.run(lambda x: float(ordered(x[None, :])[0]), seed=6, vectorized=False)
    assert np.array_equal(one.history, native.history)
    assert not np.array_equal(opt.run(ml.Sphere(5), seed=7).history, native.history)
    assert np.array_equal(opt.run(ml.Sphere(5)).history, opt.run(ml.Sphere(5), seed=0).history)


@pytest.mark.parametrize("cls", VARIANTS)
def test_bounds_are_respected_and_evaluations_counted(cls):
    lower, upper = np.array([1.0, -2.0, 0.0]), np.array([2.0, -1.0, 0.25])
    seen = []

    def cost(X):
        seen.append(X.copy())
        return -X.sum(axis=1)  # pushes against the upper bound

    r = cls(lower, upper, max_iterations=30).run(cost, seed=1)
    allX = np.vstack(seen)
    assert np.all(allX >= lower) and np.all(allX <= upper)
    assert len(allX) == r.evaluations
    assert r.history.shape == (r.iterations + 1,)
    assert np.all(np.diff(r.history) <= 0)
    assert r.best_cost == pytest.approx(-upper.sum(), abs=0.05)


def test_success_10d_native():
    # The C++ tests cover 30 seeds; here a quicker check of the same thresholds.
    for cls in VARIANTS:
        opt = cls([-5.12] * 10, [5.12] * 10)
        assert sum(opt.run(ml.Sphere(10), seed=s).best_cost < 0.15 for s in range(10)) >= 9
        assert sum(opt.run(ml.Rastrigin(10), seed=s).best_cost < 60 for s in range(10)) >= 9


def test_variant_defaults_and_options():
    assert ml.COA([0], [1]).options["motion_coefficient"] == 2.0
    assert "sigma" not in ml.COA([0], [1]).options
    m = ml.MCOA([0], [1], population=10, sigma=0.2, motion_coefficient=0.5).options
    assert (m["population"], m["sigma"], m["motion_coefficient"], m["max_population"]) == (10, 0.2, 0.5, 20)
    e = ml.EMCOA([0, 0], [1, 1], b=1.5, mc_cap=4.0)
    assert (e.options["b"], e.options["mc_cap"]) == (1.5, 4.0)
    r = e.run(ml.Sphere(2), seed=3)
    assert np.all((r.mc_history > 0) & (r.mc_history <= 4.0))
    assert ml.MCOA([0], [1], max_iterations=4, variance_tol=0).run(ml.Sphere(1)).mc_history.tolist() == [0.8] * 4
    assert repr(ml.EMCOA([0, 0], [1, 1])) == "EMCOA(dim=2, population=14, max_iterations=100)"
    r = ml.EMCOA([-5] * 3, [5] * 3, target_cost=1.0).run(ml.Sphere(3))
    assert r.status == ml.CuckooStatus.target_reached and r.best_cost <= 1.0
    assert "CuckooResult(status=target_reached" in repr(r)


def test_validation():
    bad = [
        (lambda: ml.EMCOA([0, 1], [1, 0]), "lower"),
        (lambda: ml.EMCOA([0, np.inf], [1, 1]), "lower"),
        (lambda: ml.EMCOA([], []), "lower"),
        (lambda: ml.MCOA([0, 0], [1, 1, 1]), "upper"),
        (lambda: ml.MCOA([0], [1], population=1), "population"),
        (lambda: ml.MCOA([0], [1], min_eggs=5, max_eggs=4), "max_eggs"),
        (lambda: ml.MCOA([0], [1], alpha=-1), "alpha"),
        (lambda: ml.MCOA([0], [1], sigma=np.nan), "sigma"),
        (lambda: ml.MCOA([0], [1], b=1.0), "b"),  # only EMCOA has b
        (lambda: ml.COA([0], [1], sigma=0.1), "sigma"),  # COA has no mutation
        (lambda: ml.EMCOA([0], [1], motion_coefficient=0.8), "motion_coefficient"),
        (lambda: ml.EMCOA([0], [1], b=0), "b"),
        (lambda: ml.EMCOA([0], [1], clusters=0), "clusters"),
        (lambda: ml.EMCOA([0], [1], max_iterations=-2), "max_iterations"),
        (lambda: ml.EMCOA([0], [1], max_iter=10), "max_iter"),
        (lambda: ml.EMCOA([0], [1]).run(ml.Sphere(2)), "cost"),
        (lambda: ml.EMCOA([0], [1]).run(lambda X: np.zeros(2)), "cost"),
        (lambda: ml.EMCOA([0], [1]).run(lambda X: np.full(len(X), np.nan)), "cost"),
        (lambda: ml.EMCOA([0], [1]).run(42), "cost"),
        (lambda: ml.EMCOA([0], [1]).run(ml.Sphere(1), seed=-3), "seed"),
    ]
    for fn, name in bad:
        with pytest.raises(ValueError, match=f"^{name}"):
            fn()

    def boom(X):
        raise ZeroDivisionError

    with pytest.raises(ZeroDivisionError):
        ml.COA([0], [1]).run(boom)


@pytest.mark.parametrize(
    "kw, arg",
    [({"population": 10 ** 9}, "population"),  # used to end in MemoryError (std::bad_alloc)
     ({"max_population": 10 ** 7}, "max_population"),
     ({"population": 10 ** 5, "max_eggs": 1000}, "max_eggs")],
)
def test_allocation_bounds_are_argument_errors(kw, arg):
    with pytest.raises(ValueError, match=f"^{arg}:"):
        ml.MCOA([0], [1], **kw)


def test_eq3_immigration_hand_example():
    # box [0, 10], mc * u = 0.4: x = 4 is 4 from the nearer face -> 4 + 0.4 * 4 * (1 - 4)
    assert ml.cuckoo_immigrate(4, 1, 0, 10, 0.8, 0.5) == pytest.approx(-0.8)
    assert ml.cuckoo_immigrate(4, 1, 0, 10, 0.8, 0.5, "direct") == pytest.approx(2.8)
    assert ml.cuckoo_immigrate(8.5, 9.5, 0, 10, 0.8, 0.5, immigration="eq3") == pytest.approx(9.1)
    assert ml.cuckoo_immigrate(10, 3, 0, 10, 2.0, 1.0) == 10.0  # on a face: no move
    with pytest.raises(ValueError, match="^immigration"):
        ml.cuckoo_immigrate(1, 2, 0, 3, 0.5, 0.5, "paper")
    with pytest.raises(ValueError, match="^u"):
        ml.cuckoo_immigrate(1, 2, 0, 3, 0.5, 1.5)
    for cls in (ml.COA, ml.MCOA, ml.EMCOA):
        assert cls([0], [1]).options["immigration"] == "direct"
        assert cls([0], [1], immigration="eq3").options["immigration"] == "eq3"
        with pytest.raises(ValueError, match="^immigration"):
            cls([0], [1], immigration="sideways")


def test_a_run_that_uses_its_budget_reports_completed():
    # The normal end of a run without a stopping test is "completed", not a
    # failure-sounding "max_iterations" (issue 20).
    r = ml.EMCOA([-5.12] * 3, [5.12] * 3, max_iterations=5, population=8).run(ml.Rastrigin(3), seed=2)
    assert r.status == ml.CuckooStatus.completed and r.status.name == "completed" and r.iterations == 5
    assert "status=completed" in repr(r)
    assert not hasattr(ml.CuckooStatus, "max_iterations")
