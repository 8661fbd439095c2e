"""Multi-objective tuning: pymoo's NSGA-II on one pair, one population = one batched simulation.

Objectives and constraint: :mod:`bench.tune.objectives`; settings, budget and
restarts: ``docs/tuning.md`` ("Objectives, constraints and budget", fixed
before any run).  Every restart starts from its own seeded Latin hypercube;
none contains the paper set.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Sequence

import numpy as np
from scipy.stats import qmc

from bench.tune.objectives import SIGNALS, tuning_scores
from bench.tune.pareto import nondominated
from bench.tune.search import Problem

MOO_POPULATION = 32
"""Candidates per NSGA-II generation."""

MOO_GENERATIONS = 25
"""Generations per restart."""

RESTART_SEEDS = (0, 1, 2)
"""Seeds of the restarts (Latin hypercube and NSGA-II operators)."""

NSGA2_SETTINGS = {"crossover": "SBX (pymoo default: prob 0.9, eta 15)",
                  "mutation": "PM (pymoo default: eta 20)", "eliminate_duplicates": True,
                  "initial_population": "Latin hypercube (scipy.stats.qmc) drawn with the restart's seed; "
                                        "no paper set"}
"""The NSGA-II settings, for the provenance of a front."""


@dataclasses.dataclass
class Evaluated:
    """Every candidate a restart evaluated: unit coordinates, objectives and violation per seed."""

    u: np.ndarray
    scores: np.ndarray

    @property
    def objectives(self) -> np.ndarray:
        """``(n, 2)``: mean ``f1, f2`` over the tuning seeds (NaN when a seed diverged)."""
        return self.scores[:, :, :2].mean(axis=1)

    @property
    def violation(self) -> np.ndarray:
        """``(n,)``: summed constraint violation over the tuning seeds (0 = feasible)."""
        return self.scores[:, :, 2].sum(axis=1)


def score_units(problem: Problem, u: np.ndarray) -> np.ndarray:
    """``(n, n_seeds, 3)`` tuning scores of unit coordinates ``u`` ``(n, n_params)`` (one batched call)."""
    u = np.atleast_2d(np.asarray(u, float))
    scores = problem.run(problem.values(u.T), len(u), tuning_scores, SIGNALS)
    problem.sims += len(u) * len(problem.seeds)
    return scores


def _pymoo_problem(n_var: int):
    from pymoo.core.problem import Problem as PymooProblem

    return PymooProblem(n_var=n_var, n_obj=2, n_ieq_constr=1, xl=0.0, xu=1.0)


@dataclasses.dataclass
class Restart:
    """One NSGA-II restart: its seed, final feasible front and every evaluated candidate."""

    seed: int
    front_u: np.ndarray
    front_f: np.ndarray
    evaluated: list[Evaluated]
    sims: int


def _final_front(algorithm) -> tuple[np.ndarray, np.ndarray]:
    """Unit coordinates and objectives of the feasible non-dominated members of the final population."""
    pop = algorithm.pop
    u, f, g = np.atleast_2d(pop.get("X")), np.atleast_2d(pop.get("F")), pop.get("G").ravel()
    mask = nondominated(np.where((g <= 0)[:, None], f, np.nan))
    return u[mask], f[mask]


def run_restarts(problem: Problem, seeds: Sequence[int] = RESTART_SEEDS, population: int = MOO_POPULATION,
                 generations: int = MOO_GENERATIONS,
                 progress: Callable[[int], None] | None = None) -> list[Restart]:
    """Seeded NSGA-II restarts in lock-step: each generation of every restart is one batched simulation.

    pymoo's ask-and-tell interface: every restart proposes its candidates, all of them run in one
    :func:`bench.simulate.simulate` call (a run never depends on the rest of its batch, so this
    equals running the restarts one after the other), and each restart is told its own scores.
    """
    from pymoo.algorithms.moo.nsga2 import NSGA2
    from pymoo.core.evaluator import Evaluator
    from pymoo.problems.static import StaticProblem

    template = _pymoo_problem(len(problem.boxes))
    algorithms, records = [], []
    for seed in seeds:
        init = qmc.LatinHypercube(d=len(problem.boxes), seed=seed).random(population)
        algorithm = NSGA2(pop_size=population, sampling=init, eliminate_duplicates=True)
        algorithm.setup(template, termination=("n_gen", generations), seed=seed, verbose=False)
        algorithms.append(algorithm)
        records.append([])
    generation = 0
    while all(a.has_next() for a in algorithms):
        pops = [a.ask() for a in algorithms]
        xs = [np.atleast_2d(pop.get("X")) for pop in pops]
        scores = score_units(problem, np.concatenate(xs))
        lo = 0
        for algorithm, pop, x, record in zip(algorithms, pops, xs, records, strict=True):
            ev = Evaluated(np.array(x, float), scores[lo:lo + len(x)])
            lo += len(x)
            record.append(ev)
            f = np.where(np.isfinite(ev.objectives), ev.objectives, 1e6)  # infeasible: the violation ranks
            Evaluator().eval(StaticProblem(template, F=f, G=ev.violation[:, None]), pop)
            algorithm.tell(infills=pop)
        generation += 1
        if progress is not None:
            progress(generation)
    out = []
    for seed, algorithm, record in zip(seeds, algorithms, records, strict=True):
        u, f = _final_front(algorithm)
        out.append(Restart(int(seed), u, f, record, int(sum(len(e.u) for e in record) * len(problem.seeds))))
    return out


def union_front(restarts: Sequence[Restart]) -> tuple[np.ndarray, np.ndarray]:
    """Unit coordinates and objectives of the non-dominated union of the restarts' fronts, by ``f2``."""
    u = np.concatenate([r.front_u for r in restarts if len(r.front_u)] or [np.empty((0, 0))])
    f = np.concatenate([r.front_f for r in restarts if len(r.front_f)] or [np.empty((0, 2))])
    if len(f) == 0:
        return u, f
    mask = nondominated(f)
    order = np.argsort(f[mask][:, 1])
    return u[mask][order], f[mask][order]
