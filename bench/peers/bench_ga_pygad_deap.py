"""Peer benchmark (optional): our GA (``ml.GA``) against pygad and DEAP on
two problems, with the same population, generations and operators as far as
the libraries allow, 30 seeds each.

1. 10-D Rastrigin on [-5.12, 5.12]^10, real coding: population 50,
   100 generations, tournament of 2, BLX-0.5 crossover with probability 0.9,
   Gaussian mutation (sigma = 0.1 x range, probability 1/10 per gene),
   clipped to the box, one elite.
2. One simple-GABTP step of the 7-dof arm of paper 000 (case 7dof static II,
   arm A at its start pose): binary coding, 5 bits per joint (sign + 4
   magnitude bits, increments of dq_max / 15 with dq_max = 1 degree), cost
   1/f = 1 + error + 0.05 (1 - R / R_max) at q + dq (eq. 4, the inverse of
   ``ml.fugatp_fitness``), population 30, 25 generations, tournament of 2,
   single-point crossover with probability 0.9 cutting between any two bits,
   bit-flip mutation with probability 1/35 per bit, one elite.

All three see the same numpy cost function: ours one batch per generation,
pygad batched too (fitness_batch_size = population), DEAP one individual at
a time (its model). pygad takes the crossover and mutation as user
functions written here (it has no BLX-alpha or plain bit flip built in);
DEAP uses its own cxBlend / mutGaussian / cxOnePoint / mutFlipBit and
selTournament in an elitist loop written here (eaSimple has no elitism).
A row "motionlab (native)" uses our C++ Rastrigin. Agreement: the cost
functions match ours (ml.Rastrigin, ml.fugatp_fitness, GA.decode) to 1e-12;
every tool's evaluation count is measured by counting calls. Skips a peer
that is missing.

    python bench/peers/bench_ga_pygad_deap.py [--quick]
"""
import random
import sys
import time

import numpy as np

import _common as C
import motionlab as ml

# ---------------------------------------------------------------- problems


def rastrigin(X):
    X = np.atleast_2d(X)
    return 10.0 * X.shape[1] + np.sum(X * X - 10.0 * np.cos(2 * np.pi * X), axis=1)


class StepProblem:
    """One GA step of arm A, 7dof static II, from its start pose."""

    bits = 5

    def __init__(self):
        case = ml.scenarios.p000.case("7dof", "static", "II")
        self.arm = case.cell.arm_a
        self.q = np.asarray(case.start_a, float)
        self.goal = np.asarray(case.goal_a, float)
        self.n = self.arm.n if isinstance(self.arm.n, int) else len(self.q)
        self.dq_max = np.deg2rad(1.0)
        self.inc = self.dq_max / (2 ** (self.bits - 1) - 1)
        self.L = np.asarray(self.arm.lengths, float)
        self.base = np.asarray(self.arm.base, float)
        self.base_angle = float(self.arm.base_angle)
        self.reach = float(self.L.sum())
        w = 2 ** np.arange(self.bits - 2, -1, -1)
        self.weights = w.astype(float)

    def decode(self, B):
        """Sign + magnitude per joint (first bit 1 = negative), as ml.GA.binary."""
        B = np.atleast_2d(B).reshape(-1, self.n, self.bits)
        mag = B[:, :, 1:] @ self.weights
        return np.where(B[:, :, 0] == 1, -mag, mag) * self.inc

    def cost_dq(self, DQ):
        th = self.base_angle + np.cumsum(self.q + np.atleast_2d(DQ), axis=1)
        tip = self.base + np.c_[np.cos(th) @ self.L, np.sin(th) @ self.L]
        err = np.linalg.norm(tip - self.goal, axis=1)
        return 1.0 + err + 0.05 * (1.0 - np.linalg.norm(tip - self.base, axis=1) / self.reach)

    def cost_bits(self, B):
        return self.cost_dq(self.decode(B))


class Counter:
    def __init__(self, f):
        self.f, self.n = f, 0

    def __call__(self, X):
        X = np.atleast_2d(X)
        self.n += len(X)
        return self.f(X)


# -------------------------------------------------------------- the tools


def ours_real(cost, dim, lo, hi, P, G):
    ga = ml.GA.real(np.full(dim, lo), np.full(dim, hi), population=P, generations=G, selection="tournament",
                    tournament_size=2, crossover="blend", blend_alpha=0.5, crossover_prob=0.9,
                    mutation_prob=1.0 / dim, mutation_sigma=0.1, elites=1)
    return lambda seed: float(ga.run(cost, seed=seed).best_cost)


def ours_binary(cost, n, bits, scale, P, G):
    ga = ml.GA.binary(n, bits, np.full(n, scale), population=P, generations=G, selection="tournament",
                      tournament_size=2, crossover="single_point", cut_at_substring=False, crossover_prob=0.9,
                      mutation_prob=1.0 / (n * bits), elites=1)
    return lambda seed: float(ga.run(cost, seed=seed).best_cost)


def pygad_run(pygad, cost, kind, dim, P, G, lo=0.0, hi=1.0):
    """pygad maximises: fitness = -cost. Operators are passed as functions."""
    state = {}

    def fitness(ga, sols, idx):
        return list(-cost(np.asarray(sols, float)))

    def blx(parents, size, ga):
        rng = state["rng"]
        out = np.empty(size)
        for i in range(size[0]):
            a, b = parents[i % len(parents)], parents[(i + 1) % len(parents)]
            if rng.random() < 0.9:
                d = np.abs(a - b)
                out[i] = rng.uniform(np.minimum(a, b) - 0.5 * d, np.maximum(a, b) + 0.5 * d)
            else:
                out[i] = a
        return np.clip(out, lo, hi)

    def gauss(off, ga):
        rng = state["rng"]
        m = rng.random(off.shape) < 1.0 / dim
        off = off + m * rng.normal(0.0, 0.1 * (hi - lo), off.shape)
        return np.clip(off, lo, hi)

    def one_point(parents, size, ga):
        rng = state["rng"]
        out = np.empty(size, dtype=parents.dtype)
        for i in range(size[0]):
            a, b = parents[i % len(parents)], parents[(i + 1) % len(parents)]
            if rng.random() < 0.9:
                c = rng.integers(1, size[1])
                out[i] = np.r_[a[:c], b[c:]]
            else:
                out[i] = a
        return out

    def flip(off, ga):
        rng = state["rng"]
        m = rng.random(off.shape) < 1.0 / dim
        return np.where(m, 1 - off, off)

    def go(seed):
        state["rng"] = np.random.default_rng(seed)
        common = dict(num_generations=G, num_parents_mating=P, fitness_func=fitness, fitness_batch_size=P,
                      sol_per_pop=P, num_genes=dim, parent_selection_type="tournament", K_tournament=2,
                      keep_elitism=1, keep_parents=0, random_seed=seed, suppress_warnings=True)
        if kind == "real":
            ga = pygad.GA(init_range_low=lo, init_range_high=hi, crossover_type=blx, mutation_type=gauss,
                          gene_type=float, **common)
        else:
            ga = pygad.GA(gene_space=[0, 1], gene_type=int, crossover_type=one_point, mutation_type=flip,
                          **common)
        ga.run()
        sol, fit, _ = ga.best_solution(pop_fitness=ga.last_generation_fitness)
        return float(-fit)
    return go


def deap_run(base, creator, tools, cost, kind, dim, P, G, lo=0.0, hi=1.0):
    if not hasattr(creator, "MLFitnessMin"):
        creator.create("MLFitnessMin", base.Fitness, weights=(-1.0,))
        creator.create("MLIndividual", list, fitness=creator.MLFitnessMin)
    Ind = creator.MLIndividual

    def evaluate(pop):
        for ind in pop:  # DEAP's model: one individual per call
            ind.fitness.values = (float(cost(np.asarray(ind, float))[0]),)

    def go(seed):
        random.seed(seed)
        if kind == "real":
            pop = [Ind(random.uniform(lo, hi) for _ in range(dim)) for _ in range(P)]
        else:
            pop = [Ind(random.randint(0, 1) for _ in range(dim)) for _ in range(P)]
        evaluate(pop)
        for _ in range(G):
            elite = [tools.selBest(pop, 1)[0]]
            kids = [Ind(x) for x in tools.selTournament(pop, P - 1, tournsize=2)]
            for a, b in zip(kids[::2], kids[1::2]):
                if random.random() < 0.9:
                    if kind == "real":
                        tools.cxBlend(a, b, alpha=0.5)
                    else:
                        tools.cxOnePoint(a, b)
            for k in kids:
                if kind == "real":
                    tools.mutGaussian(k, mu=0.0, sigma=0.1 * (hi - lo), indpb=1.0 / dim)
                    k[:] = [min(hi, max(lo, v)) for v in k]
                else:
                    tools.mutFlipBit(k, indpb=1.0 / dim)
            evaluate(kids)  # every child, as ours and pygad do
            pop = elite + kids
        return float(min(ind.fitness.values[0] for ind in pop))
    return go


# ----------------------------------------------------------------- running


def compare(res, case, tools_, seeds):
    names = list(tools_)
    out = {n: {"cost": [], "time": []} for n in names}
    evals = {}
    for s in seeds:
        k = s % len(names)
        for n in names[k:] + names[:k]:
            fn, counter = tools_[n]
            before = counter.n if counter else 0
            t0 = time.perf_counter()
            c = fn(s)
            out[n]["time"].append(time.perf_counter() - t0)
            out[n]["cost"].append(c)
            if counter:
                evals.setdefault(n, []).append(counter.n - before)
    for n in names:
        cs = out[n]["cost"]
        q1, q3 = C.iqr(cs)
        C.row(res, case, n, out[n]["time"], evaluations=str(int(np.median(evals[n]))) if n in evals else "native",
              median_cost=f"{C.median(cs):.4g}", IQR=f"{q1:.4g} – {q3:.4g}", best=f"{min(cs):.4g}")


def run(quick=False):
    res = C.result("ga", "genetic algorithms: motionlab GA vs pygad and DEAP (Rastrigin 10-D, one GABTP step)")
    C.header(res)
    pygad = C.optional("pygad")
    deap_base, creator, dtools = C.optional("deap.base"), C.optional("deap.creator"), C.optional("deap.tools")
    have_deap = None not in (deap_base, creator, dtools)
    if pygad is None and not have_deap:
        return C.skip(res, "neither pygad nor DEAP is installed: bash tools/bench_setup.sh")
    if pygad is None:
        C.note(res, "pygad is not installed: its rows are skipped")
    else:
        res["versions"]["pygad"] = C.version(pygad)
    if not have_deap:
        C.note(res, "DEAP is not installed: its rows are skipped")
    else:
        res["versions"]["deap"] = C.version(C.optional("deap"))
    seeds = range(5 if quick else 30)

    # Agreement of the cost functions.
    rng = np.random.default_rng(5)
    X = rng.uniform(-5.12, 5.12, (100, 10))
    C.agree(res, "numpy Rastrigin vs ml.Rastrigin(10), 100 points (max |diff|)",
            float(np.max(np.abs(rastrigin(X) - np.asarray(ml.Rastrigin(10)(X))))), 1e-12)
    sp = StepProblem()
    B = rng.integers(0, 2, (100, sp.n * sp.bits))
    gab = ml.GA.binary(sp.n, sp.bits, np.full(sp.n, sp.inc))
    dec = max(float(np.max(np.abs(sp.decode(b)[0] - gab.decode(b)))) for b in B)
    C.agree(res, "numpy decoding vs ml.GA.decode, 100 chromosomes (max |diff|)", dec, 1e-15)
    DQ = sp.decode(B)
    ref = np.array([1.0 / ml.fugatp_fitness(sp.arm, sp.q + d, sp.goal, lambda_ext=0.05) for d in DQ])
    C.agree(res, "step cost vs 1 / ml.fugatp_fitness, 100 increments (max |diff|)",
            float(np.max(np.abs(sp.cost_bits(B) - ref))), 1e-12)

    # 1. Rastrigin.
    P, G = (50, 20) if quick else (50, 100)
    dim, lo, hi = 10, -5.12, 5.12
    cnt = {k: Counter(rastrigin) for k in ("ours", "pygad", "deap")}
    tl = {"motionlab GA (native Rastrigin)": (ours_real(ml.Rastrigin(10), dim, lo, hi, P, G), None),
          "motionlab GA (numpy cost)": (ours_real(cnt["ours"], dim, lo, hi, P, G), cnt["ours"])}
    if pygad is not None:
        tl["pygad"] = (pygad_run(pygad, cnt["pygad"], "real", dim, P, G, lo, hi), cnt["pygad"])
    if have_deap:
        tl["DEAP"] = (deap_run(deap_base, creator, dtools, cnt["deap"], "real", dim, P, G, lo, hi), cnt["deap"])
    compare(res, f"Rastrigin 10-D, {P} x {G}", tl, seeds)

    # 2. One GABTP step.
    P, G = 30, 25
    nb = sp.n * sp.bits
    cnt = {k: Counter(sp.cost_bits) for k in ("pygad", "deap")}
    ours_cnt = Counter(sp.cost_dq)  # ours decodes itself and passes dq
    tl = {"motionlab GA (numpy cost)": (ours_binary(ours_cnt, sp.n, sp.bits, sp.inc, P, G), ours_cnt)}
    if pygad is not None:
        tl["pygad"] = (pygad_run(pygad, cnt["pygad"], "binary", nb, P, G), cnt["pygad"])
    if have_deap:
        tl["DEAP"] = (deap_run(deap_base, creator, dtools, cnt["deap"], "binary", nb, P, G), cnt["deap"])
    compare(res, f"GABTP step 7-dof, {P} x {G}, 35 bits", tl, seeds)
    C.ratios(res, baseline_tool_prefix="motionlab GA (numpy")
    C.note(res, "ratio = time per run / ours with the same numpy cost. Evaluations: median per run, counted; "
                "ours = population + generations x (population - 1).")
    C.note(res, "Rastrigin's optimum is 0 at the origin. The step's cost has a floor of 1 plus the distance "
                "the tip cannot close within 1 degree per joint.")
    return res


def main():
    return C.cli(run)


if __name__ == "__main__":
    sys.exit(main())
