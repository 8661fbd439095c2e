"""Worker processes of Hydra's joblib launcher, started while a sweep is being checked.

A joblib worker is a fresh interpreter: before its first job it imports
depthbench, Hydra, pandas and the plug-ins and loads the compiled kernels
from numba's cache, about 3 s on the project's 2-core machine, while the
sweep's own process waits.  :func:`start_joblib_workers` starts the workers
of joblib's reusable process pool (loky) in a background thread and has each
one do those imports, while depthbench's sweeper composes and checks the
remaining jobs.  The launcher's ``Parallel`` call then gets the same pool
(joblib reuses its executor when the worker count and options are the same),
so the first jobs start at once.  Nothing about the jobs changes: they are
the launcher's, run as before (``tests/test_scale.py`` compares the metrics
of the basic and joblib launchers bit for bit).

The sweeper starts the workers only after the first job's check, which has
loaded (and on a fresh install compiled) the kernels: the workers then read a
warm numba cache and never compile or write it at the same time.
"""

from __future__ import annotations

import os
import threading
from typing import Any

JOBLIB_LAUNCHER = "hydra_plugins.hydra_joblib_launcher.joblib_launcher.JoblibLauncher"
"""The ``_target_`` of Hydra's joblib launcher (``hydra/launcher=joblib``)."""


def import_depthbench() -> int:
    """In a worker: the imports a depthbench job needs, and the cached kernels; returns the worker's pid."""
    from bench import app  # noqa: F401  (the task function's module, with Hydra and pandas)
    from bench.plugin_configs import store_plugin_configs
    from plants.backend import compiled_kernels

    store_plugin_configs()  # the registered plug-ins (and their compiled steps)
    compiled_kernels()
    return os.getpid()


def joblib_options(launcher: Any) -> dict[str, Any] | None:
    """The ``joblib.Parallel`` options Hydra's joblib launcher will use, or ``None`` for another launcher.

    ``None`` too when the launcher runs the jobs in this process (one worker).
    """
    from omegaconf import DictConfig, OmegaConf

    if not isinstance(launcher, DictConfig) or launcher.get("_target_") != JOBLIB_LAUNCHER:
        return None
    from hydra_plugins.hydra_joblib_launcher._core import process_joblib_cfg

    options = {k: v for k, v in OmegaConf.to_container(launcher, resolve=True).items() if k != "_target_"}
    options["backend"] = "loky"  # as the launcher sets it
    process_joblib_cfg(options)
    n_jobs = options.get("n_jobs")
    if n_jobs is None or n_jobs == 1 or (n_jobs < 0 and (os.cpu_count() or 1) + 1 + n_jobs <= 1):
        return None
    return options


class WorkerStart(threading.Thread):
    """The background start of the workers: after :meth:`join`, :attr:`pids` lists the workers that
    imported depthbench (empty when the start failed; the launcher then starts its own)."""

    def __init__(self, options: dict[str, Any], n_workers: int) -> None:
        super().__init__(name="depthbench-joblib-workers", daemon=True)
        self.options, self.n_workers = options, n_workers
        self.pids: list[int] = []

    def run(self) -> None:
        from joblib import Parallel, delayed

        try:
            self.pids = Parallel(**self.options)(delayed(import_depthbench)() for _ in range(self.n_workers))
        except Exception:  # noqa: BLE001  (an optimisation only: the launcher reports real failures)
            self.pids = []


def start_joblib_workers(launcher: Any, n_jobs_to_run: int) -> WorkerStart | None:
    """Start the joblib launcher's workers in the background (see the module docstring).

    Parameters
    ----------
    launcher : DictConfig
        The sweep's ``hydra.launcher`` node.
    n_jobs_to_run : int
        How many jobs the sweep launches; with fewer than two, nothing is started.

    Returns
    -------
    WorkerStart or None
        The thread starting them (join it before the launcher runs), or ``None``
        when the launcher is not joblib with several workers.
    """
    options = joblib_options(launcher)
    if options is None or n_jobs_to_run < 2:
        return None
    from joblib import effective_n_jobs

    thread = WorkerStart(options, min(effective_n_jobs(options["n_jobs"]), n_jobs_to_run))
    thread.start()
    return thread
