"""Numerical faults in some runs are recorded per run and leave every other run and job untouched."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from _faulty import FaultyPD
from hydra.test_utils.test_utils import SweepTaskFunction

import bench
from bench.app import task

SHORT = ["scenario.duration=20", "scenario.final_window=10", "disturbance.onset=12"]
FAULTS = "nan:1/diverge:2/saturate:3"
FAULTY_RUNS = {1: "non-finite", 2: "pitch", 3: "pitch"}
"""Faulty run -> what its failure message names (NaN state; |pitch| beyond the envelope)."""


def assert_rows_equal(a: pd.DataFrame, b: pd.DataFrame) -> None:
    cols = ["run", "seed", "status", "message", "t_fail", "signal", "metric", "unit", "value", "verdict"]
    pd.testing.assert_frame_equal(a[cols].reset_index(drop=True), b[cols].reset_index(drop=True),
                                  check_exact=True)


def test_faults_in_a_batch_are_recorded_and_the_other_runs_are_unchanged():
    seeds = 6
    clean_traj, clean = bench.run(controller=FaultyPD(), seeds=seeds, overrides=SHORT)
    traj, table = bench.run(controller=FaultyPD(faults=FAULTS), seeds=seeds, overrides=SHORT)
    assert set(clean_traj.status) == {"ok"}
    for run, reason in FAULTY_RUNS.items():
        assert traj.status[run] == "diverged" and np.isfinite(traj.t_fail[run]), run
        assert reason in traj.message[run]
        rows = table[table.run == run]
        assert rows["value"].isna().all() and (rows["verdict"] == "diverged").all()
        assert (rows["t_fail"] == traj.t_fail[run]).all()
    assert traj.t_fail[1] == pytest.approx(3.05)  # NaN from t = 3 s: caught at the next step
    healthy = [r for r in range(seeds) if r not in FAULTY_RUNS]
    assert_rows_equal(table[table.run.isin(healthy)], clean[clean.run.isin(healthy)])
    for run in healthy:
        for key in clean_traj.signals:
            np.testing.assert_array_equal(traj[key][run], clean_traj[key][run], err_msg=key)


def sweep(folder: Path, overrides: list[str]) -> pd.DataFrame:
    """Run a multirun of the real app in this process; return its ``sweep_metrics`` table."""
    run = SweepTaskFunction()
    run.calling_file, run.calling_module = None, "bench.app"
    run.config_path, run.config_name = "pkg://conf", "config"
    run.temp_dir = str(folder)
    run.overrides = [*overrides, *SHORT, "seeds=5", "plot=false"]
    run.task_function = task
    with run:  # the sweep runs on entry; leaving the block deletes the folder
        return pd.read_parquet(folder / "sweep_metrics.parquet")


@pytest.mark.usefixtures("restore_logging", "faulty_controller")
def test_faults_in_a_sweep_are_recorded_and_the_other_jobs_are_unchanged(tmp_path):
    base = ["guidance=proposed,los", "controller=pd", "controller._target_=_faulty.FaultyPD"]
    table = sweep(tmp_path / "faulty", [*base, f"+controller.faults=none,{FAULTS}"])
    clean = sweep(tmp_path / "clean", [*base, "+controller.faults=none"])
    jobs = table["job"].unique().tolist()
    assert len(jobs) == 4 and sum("faults=nan" in j for j in jobs) == 2
    for label in jobs:
        rows = table[table.job == label]
        reference = clean[clean.guidance == rows.guidance.iloc[0]]  # the same guidance, no fault
        assert len(reference) == len(rows) > 0
        if "faults=nan" not in label:  # a clean job of the faulty sweep: as in the clean sweep
            assert_rows_equal(rows, reference)
            continue
        assert_rows_equal(rows[~rows.run.isin(FAULTY_RUNS)], reference[~reference.run.isin(FAULTY_RUNS)])
        runs = rows.drop_duplicates("run").set_index("run")
        for run, reason in FAULTY_RUNS.items():
            assert runs.loc[run, "status"] == "diverged" and np.isfinite(runs.loc[run, "t_fail"])
            assert reason in runs.loc[run, "message"]
