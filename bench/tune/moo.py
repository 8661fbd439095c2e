"""Multi-objective tuning: pymoo's NSGA-II on one pair, one population = one batched simulation.

Objectives and constraint: :mod:`bench.tune.objectives`; settings, budget and
restarts: ``docs/tuning.md`` ("Objectives, constraints and budget", fixed
before any run).  Every restart starts from its own seeded Latin hypercube;
none contains the paper set.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable, Sequence

import numpy as np
from scipy.stats import qmc

from bench.tune.objectives import SIGNALS, tuning_scores
from bench.tune.pareto import nondominated
from bench.tune.search import Problem

MOO_POPULATION = 40
"""Candidates per NSGA-II generation."""

MOO_GENERATIONS = 30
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


def _pymoo_problem(problem: Problem, record: list[Evaluated]):
    from pymoo.core.problem import Problem as PymooProblem

    class Vectorised(PymooProblem):
        """One pymoo population is one batched simulation of every candidate on every seed."""

        def __init__(self) -> None:
            super().__init__(n_var=len(problem.boxes), n_obj=2, n_ieq_constr=1, xl=0.0, xu=1.0)

        def _evaluate(self, x, out, *args, **kwargs):
            scores = score_units(problem, x)
            ev = Evaluated(np.array(x, float), scores)
            record.append(ev)
            f = ev.objectives
            out["F"] = np.where(np.isfinite(f), f, 1e6)  # infeasible anyway: the violation ranks them
            out["G"] = ev.violation[:, None]

    return Vectorised()


@dataclasses.dataclass
class Restart:
    """One NSGA-II restart: its seed, final feasible front and every evaluated candidate."""

    seed: int
    front_u: np.ndarray
    front_f: np.ndarray
    evaluated: list[Evaluated]
    sims: int
    wall_seconds: float


def run_restart(problem: Problem, seed: int, population: int = MOO_POPULATION,
                generations: int = MOO_GENERATIONS,
                progress: Callable[[int], None] | None = None) -> Restart:
    """One seeded NSGA-II run of ``population x generations`` candidates on ``problem``."""
    from pymoo.algorithms.moo.nsga2 import NSGA2
    from pymoo.core.callback import Callback
    from pymoo.optimize import minimize

    class Progress(Callback):
        def notify(self, algorithm) -> None:
            if progress is not None:
                progress(algorithm.n_gen)

    start, sims0 = time.perf_counter(), problem.sims
    record: list[Evaluated] = []
    init = qmc.LatinHypercube(d=len(problem.boxes), seed=seed).random(population)
    algorithm = NSGA2(pop_size=population, sampling=init, eliminate_duplicates=True)
    result = minimize(_pymoo_problem(problem, record), algorithm, ("n_gen", generations), seed=seed,
                      callback=Progress(), verbose=False)
    pop_u = np.atleast_2d(result.pop.get("X"))
    pop_f, pop_g = np.atleast_2d(result.pop.get("F")), result.pop.get("G").ravel()
    feasible = pop_g <= 0
    mask = nondominated(np.where(feasible[:, None], pop_f, np.nan))
    return Restart(seed, pop_u[mask], pop_f[mask], record, problem.sims - sims0, time.perf_counter() - start)


def union_front(restarts: Sequence[Restart]) -> tuple[np.ndarray, np.ndarray]:
    """Unit coordinates and objectives of the non-dominated union of the restarts' fronts, by ``f2``."""
    u = np.concatenate([r.front_u for r in restarts if len(r.front_u)] or [np.empty((0, 0))])
    f = np.concatenate([r.front_f for r in restarts if len(r.front_f)] or [np.empty((0, 2))])
    if len(f) == 0:
        return u, f
    mask = nondominated(f)
    order = np.argsort(f[mask][:, 1])
    return u[mask][order], f[mask][order]
