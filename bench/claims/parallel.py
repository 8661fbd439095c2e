"""Run a claims file's distinct configurations in worker processes before judging.

A claims check needs many independent configurations (a Friedman claim alone:
methods x members).  :func:`prefetch` runs the ones not yet known in a pool of
``jobs`` processes and returns their tables, keyed as the check's memo is, so
that the judging loop then only reads them.  Every configuration is simulated
from its own seeds, so the tables are the same whatever the number of
processes or their order (``tests/test_claims.py`` compares ``jobs=1`` and
``jobs=2``).  A configuration that fails in a worker is left out: the judging
loop runs it again in this process and reports its error there, as without
workers.  Workers are started with ``spawn`` (no state is inherited from this
process: no Hydra singleton, BLAS thread pool or progress-bar thread).
"""

from __future__ import annotations

import multiprocessing
from collections.abc import Callable, Hashable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed

import pandas as pd

from bench.console import progress, quiet_warnings
from bench.simulate import usable_cores


def prefetch(needed: Sequence[tuple[Hashable, tuple]], run: Callable[..., pd.DataFrame],
             jobs: int | None = None,
             extra: Callable[[tuple], tuple] | None = None) -> dict[Hashable, pd.DataFrame]:
    """``{key: run(*args)}`` for every ``(key, args)`` of ``needed``, computed in ``jobs`` processes.

    Parameters
    ----------
    needed
        Distinct configurations: a memo key and the arguments of ``run`` (picklable).
    run
        A module-level function (workers import it by name).
    jobs
        Worker processes (default: the cores this process may use,
        :func:`bench.simulate.usable_cores`); with ``jobs == 1`` or fewer than
        two configurations nothing is computed here (the caller runs them in its
        own process).
    extra
        Further arguments of ``run`` computed in this process from ``args``, each just before its
        configuration is handed to a worker (``run(*args, *extra(args))``): work every worker
        would otherwise repeat for itself, such as composing a configuration whose parts others
        share.

    Returns
    -------
    dict
        The tables of the configurations that ran without error.
    """
    jobs = usable_cores() if jobs is None else jobs
    if jobs < 1:
        raise ValueError(f"jobs must be at least 1, got {jobs}")
    if jobs == 1 or len(needed) < 2:
        return {}
    tables: dict[Hashable, pd.DataFrame] = {}
    context = multiprocessing.get_context("spawn")
    with (ProcessPoolExecutor(min(jobs, len(needed)), mp_context=context, initializer=quiet_warnings) as pool,
          progress(len(needed), "configurations", unit="config") as bar):
        futures = {pool.submit(run, *args, *(extra(args) if extra else ())): key for key, args in needed}
        for future in as_completed(futures):
            if future.exception() is None:
                tables[futures[future]] = future.result()
            bar.update(1)
    return tables
