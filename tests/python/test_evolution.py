"""Objectives and the generic GA through the Python bindings: benchmark
functions against numpy formulas, native vs Python-callable costs (bit for
bit), the evaluation count, decoding, errors naming their argument."""
import math

import numpy as np
import pytest

import motionlab as ml


def rastrigin_np(X):
    X = np.atleast_2d(X)
    return 10 * X.shape[1] + (X**2 - 10 * np.cos(2 * np.pi * X)).sum(axis=1)


def test_benchmark_functions_match_numpy_formulas():
    rng = np.random.default_rng(0)
    X = rng.uniform(-3, 3, (50, 4))
    np.testing.assert_allclose(ml.Sphere(4)(X), (X**2).sum(axis=1), rtol=1e-14)
    np.testing.assert_allclose(ml.Rastrigin(4)(X), rastrigin_np(X), rtol=1e-12, atol=1e-12)
    rb = (100 * (X[:, 1:] - X[:, :-1] ** 2) ** 2 + (1 - X[:, :-1]) ** 2).sum(axis=1)
    np.testing.assert_allclose(ml.Rosenbrock(4)(X), rb, rtol=1e-13)
    ak = (-20 * np.exp(-0.2 * np.sqrt((X**2).mean(axis=1))) - np.exp(np.cos(2 * np.pi * X).mean(axis=1))
          + 20 + math.e)
    np.testing.assert_allclose(ml.Ackley(4)(X), ak, rtol=1e-12, atol=1e-12)
    for f in (ml.Sphere(3), ml.Rastrigin(3), ml.Rosenbrock(3), ml.Ackley(3)):
        assert isinstance(f, ml.Objective)
        assert abs(f(f.optimum) - f.optimal_cost) < 1e-12
    assert ml.Sphere(2)(np.zeros((0, 2))).shape == (0,)
    assert repr(ml.Rastrigin(7)) == "Rastrigin(dim=7)"


def test_objective_call_errors():
    f = ml.Sphere(3)
    with pytest.raises(ValueError, match="^X"):
        f([1.0, 2.0])
    with pytest.raises(ValueError, match="^X"):
        f(np.ones((4, 2)))
    with pytest.raises(ValueError, match="^X"):
        f([1.0, np.nan, 0.0])
    with pytest.raises(ValueError, match="^dim"):
        ml.Sphere(0)
    with pytest.raises(TypeError):
        ml.Objective()  # abstract: no constructor


def test_evaluation_count_and_history():
    for P, G, E in [(10, 0, 1), (10, 7, 1), (9, 5, 0), (12, 3, 4)]:
        batches = []

        def cost(X):
            batches.append(X.shape)
            return (X**2).sum(axis=1)

        r = ml.GA.real([-1] * 3, [1] * 3, population=P, generations=G, elites=E).run(cost)
        assert r.evaluations == P + G * (P - E)
        assert sum(b[0] for b in batches) == r.evaluations
        # one call per generation: the initial population, then the children
        assert batches == [(P, 3)] + [(P - E, 3)] * G
        assert r.history.shape == (G + 1,) and r.generations == G
    h = ml.GA.binary(3, 6, 0.1, generations=30).run(ml.Rastrigin(3)).history
    assert np.all(np.diff(h) <= 0)  # elitism


@pytest.mark.parametrize("coding", ["binary", "real"])
def test_native_and_python_costs_agree_bit_for_bit(coding):
    if coding == "binary":
        ga = ml.GA.binary(4, 8, 0.02, generations=20, crossover="uniform", selection="roulette")
    else:
        ga = ml.GA.real([-2] * 4, [2] * 4, generations=20, crossover="blend")
    native = ga.run(ml.Sphere(4), seed=8)
    vec = ga.run(lambda X: (X**2).sum(axis=1), seed=8)
    one = ga.run(lambda x: float((x**2).sum()), seed=8, vectorized=False)
    for r in (vec, one):
        assert r.best_cost == native.best_cost
        assert np.array_equal(r.history, native.history)
        assert np.array_equal(r.best, native.best)
        assert r.evaluations == native.evaluations
    assert not np.array_equal(ga.run(ml.Sphere(4), seed=9).history, native.history)
    # seed=None means the seed option
    assert np.array_equal(ga.run(ml.Sphere(4)).history, ga.run(ml.Sphere(4), seed=0).history)


def test_python_success_on_rastrigin_5d():
    # Native path, 30 seeds (the C++ tests state the same threshold).
    ga = ml.GA.real([-5.12] * 5, [5.12] * 5, population=50, generations=100, crossover="uniform")
    f = ml.Rastrigin(5)
    ok = sum(ga.run(f, seed=s).best_cost < 2.0 for s in range(30))
    assert ok >= 27


def test_binary_decode_and_bounds():
    ga = ml.GA.binary(2, 5, [0.5, 2.0])
    assert ga.decode([0, 1, 1, 1, 1, 1, 0, 0, 0, 1]).tolist() == [7.5, -2.0]
    assert ga.upper.tolist() == [7.5, 30.0] and ga.lower.tolist() == [-7.5, -30.0]
    seen = []

    def cost(X):
        seen.append(X.copy())
        return -np.abs(X).sum(axis=1)

    r = ga.run(cost, seed=1)
    allX = np.vstack(seen)
    assert np.all(np.abs(allX) <= ga.upper)
    # every value is a multiple of its scale
    u = allX / np.array([0.5, 2.0])
    assert np.array_equal(u, np.round(u))
    assert r.best_cost <= -30.0  # the corner is found: |x| = bound in both
    with pytest.raises(ValueError, match="^bits"):
        ga.decode([0, 1])
    with pytest.raises(ValueError, match="^bits"):
        ga.decode([0, 2] * 5)
    with pytest.raises(ValueError, match="^bits"):
        ml.GA.real([0], [1]).decode([0, 1])


def test_python_cost_errors_propagate_cleanly():
    ga = ml.GA.real([0, 0], [1, 1], generations=3)

    class Boom(Exception):
        pass

    def boom(X):
        raise Boom("inside the cost")

    with pytest.raises(Boom):
        ga.run(boom)
    with pytest.raises(ValueError, match="^cost"):
        ga.run(lambda X: np.ones(3))  # wrong number of costs
    with pytest.raises(ValueError, match="^cost"):
        ga.run(lambda X: np.full(len(X), np.nan))
    with pytest.raises(ValueError, match="^cost"):
        ga.run(lambda x: "a", vectorized=False)
    with pytest.raises(ValueError, match="^cost"):
        ga.run(lambda x: math.nan, vectorized=False)
    with pytest.raises(ValueError, match="^cost"):
        ga.run("sphere")
    with pytest.raises(ValueError, match="^cost"):
        ga.run(ml.Sphere(3))
    # still usable afterwards, and +inf is a legal (worst) cost
    r = ga.run(lambda X: np.where(X[:, 0] > 0.5, np.inf, X[:, 1]))
    assert r.best_cost < 0.2


def test_options_and_validation():
    ga = ml.GA.real([0, 0], [1, 2], population=12, selection="roulette", crossover="uniform",
                    mutation_prob=0.2, elites=2, seed=5, target_cost=0.5)
    o = ga.options
    assert (o["population"], o["selection"], o["crossover"], o["elites"], o["seed"]) == (
        12, "roulette", "uniform", 2, 5)
    assert ga.coding == "real" and ga.dim == 2 and ga.bits == 0
    assert ml.GA.real([0], [1]).options["crossover"] == "blend"
    assert ml.GA.binary(1, 4, 1.0).options["crossover"] == "single_point"
    r = ga.run(ml.Sphere(2))
    assert r.status == ml.GAStatus.target_reached and r.best_cost <= 0.5
    assert "GAResult(status=target_reached" in repr(r)
    bad = [
        (lambda: ml.GA.real([0, 1], [1, 0]), "lower"),
        (lambda: ml.GA.real([0, np.nan], [1, 1]), "lower"),
        (lambda: ml.GA.real([0, 0], [1]), "upper"),
        (lambda: ml.GA.real([0], [1], population=1), "population"),
        (lambda: ml.GA.real([0], [1], population=2.5), "population"),
        (lambda: ml.GA.real([0], [1], selection="best"), "selection"),
        (lambda: ml.GA.real([0], [1], crossover="two_point"), "crossover"),
        (lambda: ml.GA.real([0], [1], crossover_prob=2), "crossover_prob"),
        (lambda: ml.GA.real([0], [1], mutation_sigma=np.nan), "mutation_sigma"),
        (lambda: ml.GA.real([0], [1], elites=30), "elites"),
        (lambda: ml.GA.real([0], [1], seed=-1), "seed"),
        (lambda: ml.GA.real([0], [1], cut_at_substring=1), "cut_at_substring"),
        (lambda: ml.GA.real([0], [1], popsize=10), "popsize"),
        (lambda: ml.GA.binary(2, 1, 1.0), "bits"),
        (lambda: ml.GA.binary(0, 5, 1.0), "n_vars"),
        (lambda: ml.GA.binary(2, 5, [1.0, -1.0]), "scale"),
        (lambda: ml.GA.binary(2, 5, [1.0, 1.0, 1.0]), "scale"),
        (lambda: ml.GA.binary(2, 5, 1.0, crossover="blend"), "crossover"),
        (lambda: ml.GA.real([0], [1]).run(ml.Sphere(1), seed=1.5), "seed"),
    ]
    for fn, name in bad:
        with pytest.raises(ValueError, match=f"^{name}"):
            fn()


def test_population_bound_is_an_argument_error():
    # 1e9 individuals used to be accepted (and allocated on run)
    with pytest.raises(ValueError, match=r"^population: must lie in \[2, 1000000\]"):
        ml.GA.real([0], [1], population=10 ** 9)


def test_a_run_that_uses_all_generations_reports_completed():
    r = ml.GA.real([-1, -1], [1, 1], population=10, generations=4).run(ml.Sphere(2), seed=1)
    assert r.status == ml.GAStatus.completed and r.status.name == "completed" and r.generations == 4
    assert not hasattr(ml.GAStatus, "max_generations")
