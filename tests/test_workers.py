"""The joblib launcher's workers, started while a sweep is checked (bench/workers.py)."""

from __future__ import annotations

import os

import pytest
from omegaconf import OmegaConf

from bench.workers import JOBLIB_LAUNCHER, joblib_options, start_joblib_workers


def launcher(**kw):
    base = {"_target_": JOBLIB_LAUNCHER, "n_jobs": 2, "backend": None, "prefer": "processes", "require": None,
            "verbose": 0, "timeout": None, "pre_dispatch": "2*n_jobs", "batch_size": "auto",
            "temp_folder": None, "max_nbytes": None, "mmap_mode": "r"}
    return OmegaConf.create({**base, **kw})


def test_options_are_the_launchers_own():
    """As Hydra's joblib launcher calls Parallel: loky, integer-valued strings made integers."""
    opts = joblib_options(launcher(pre_dispatch="4", max_nbytes="1000"))
    assert opts["backend"] == "loky" and "_target_" not in opts
    assert opts["pre_dispatch"] == 4 and opts["max_nbytes"] == 1000 and opts["batch_size"] == "auto"
    assert opts["n_jobs"] == 2 and opts["mmap_mode"] == "r"


@pytest.mark.parametrize("cfg", [
    OmegaConf.create({"_target_": "hydra._internal.core_plugins.basic_launcher.BasicLauncher"}),
    launcher(n_jobs=1),
    None,
], ids=["basic", "one-worker", "none"])
def test_nothing_starts_for_jobs_run_in_this_process(cfg):
    assert joblib_options(cfg) is None
    assert start_joblib_workers(cfg, 16) is None


def test_nothing_starts_for_a_single_job():
    assert start_joblib_workers(launcher(), 1) is None


def test_minus_one_means_a_worker_per_core():
    opts = joblib_options(launcher(n_jobs=-1))
    assert (opts is None) == ((os.cpu_count() or 1) == 1)


@pytest.mark.slow  # starts two worker processes that import depthbench (about 7 s of CPU)
def test_the_launcher_gets_the_started_workers():
    """A Parallel call with the launcher's options gets the pool started beforehand (joblib reuses it)."""
    from joblib import Parallel, delayed

    cfg = launcher()
    thread = start_joblib_workers(cfg, 4)
    thread.join()
    assert len(thread.pids) == 2  # both warm-up tasks ran (on one worker or two)
    used = Parallel(**joblib_options(cfg))(delayed(os.getpid)() for _ in range(8))
    assert set(used) & set(thread.pids)  # a new pool would have new processes
