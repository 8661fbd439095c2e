"""Sweeps that scale out and resume: launchers, atomic job folders, the cache, kill and resume, progress."""

from __future__ import annotations

import io
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from _support import SHORT, cli, depthbench

from bench.callbacks import collect
from bench.jobstore import MARKER, finished_jobs, is_finished, publish, read_marker, staging, withdraw
from bench.results import write_text


def sweep_metrics(folder: Path) -> pd.DataFrame:
    return pd.read_parquet(folder / "sweep_metrics.parquet")


# --------------------------------------------------------------------------------------
# launchers: the same numbers whichever one ran the jobs
# --------------------------------------------------------------------------------------
LAUNCHERS = {
    "joblib": ["hydra/launcher=joblib", "hydra.launcher.n_jobs=2"],
    "submitit_local": ["hydra/launcher=submitit_local"],
}


@pytest.mark.usefixtures("restore_logging")
@pytest.mark.parametrize("launcher", [
    "joblib", pytest.param("submitit_local", marks=pytest.mark.slow)])  # slow: a process per job
def test_launchers_give_bit_identical_metrics(tmp_path, capsys, launcher):
    """Hydra's basic launcher and joblib with 2 worker processes, or submitit's local executor: identical
    tables."""
    args = ["-m", "controller=pd,pid", "seeds=1", *SHORT]
    launchers = {"basic": [], launcher: LAUNCHERS[launcher]}
    tables = {}
    for name, extra in launchers.items():
        folder = tmp_path / name
        out = depthbench([*args, *extra, f"hydra.sweep.dir={folder}"], capsys)
        assert "verdicts (per seed):" in out
        assert name == "basic" or name in (folder / "multirun.yaml").read_text().lower()
        tables[name] = sweep_metrics(folder)
        assert sorted(tables[name]["job"].unique()) == sorted(tables["basic"]["job"].unique())
    for name, table in tables.items():
        pd.testing.assert_frame_equal(table, tables["basic"], check_exact=True, obj=name)
    assert len(tables["basic"]) == 2 * 1 * 16  # jobs x seeds x rows (8 Table 2 indices, 8 transient)


# --------------------------------------------------------------------------------------
# the sweep's tidy table: the jobs' tables concatenated, the CSV joined when nothing converts
# --------------------------------------------------------------------------------------
def _jobs(tmp_path: Path, frames: list[pd.DataFrame]) -> dict[Path, pd.DataFrame]:
    from bench.results import write_table

    out = {}
    for i, frame in enumerate(frames):
        write_table(frame, tmp_path / str(i) / "metrics")
        out[tmp_path / str(i)] = pd.read_parquet(tmp_path / str(i) / "metrics.parquet")
    return out


@pytest.mark.parametrize("second", [
    pd.DataFrame({"run": [2], "value": [0.1 + 0.2], "flag": [True], "note": ['say "x", then y']}),
    # an int column that is float in another job: concatenating converts (1 -> 1.0), so to_csv writes it
    pd.DataFrame({"run": [2.5], "value": [np.nan], "flag": [False], "note": [None]}),
    # other columns: to_csv, with an empty cell where a job has no such column
    pd.DataFrame({"run": [2], "value": [-0.0], "other": ["z"]}),
])
def test_the_sweep_csv_is_to_csv_of_the_concatenated_table(tmp_path, second):
    from bench.callbacks import write_sweep_metrics

    first = pd.DataFrame({"run": [0, 1], "value": [1e-17, 3.0], "flag": [True, False], "note": ["a", "b,c"]})
    frames = _jobs(tmp_path, [first, second])
    table = write_sweep_metrics(frames, tmp_path / "sweep_metrics")
    expected = pd.concat(frames.values(), ignore_index=True)  # the jobs' tables as read back
    assert (tmp_path / "sweep_metrics.csv").read_text() == expected.to_csv(index=False)
    pd.testing.assert_frame_equal(table, expected)
    expected.to_parquet(tmp_path / "expected.parquet", index=False)
    pd.testing.assert_frame_equal(pd.read_parquet(tmp_path / "sweep_metrics.parquet"),
                                  pd.read_parquet(tmp_path / "expected.parquet"))


def test_a_job_without_its_csv_gets_the_sweep_csv_from_to_csv(tmp_path):
    from bench.callbacks import write_sweep_metrics

    frames = _jobs(tmp_path, [pd.DataFrame({"run": [0], "value": [0.5]}), pd.DataFrame({"run": [1],
                                                                                      "value": [2.0]})])
    (tmp_path / "1" / "metrics.csv").unlink()
    write_sweep_metrics(frames, tmp_path / "sweep_metrics")
    assert (tmp_path / "sweep_metrics.csv").read_text() == "run,value\n0,0.5\n1,2.0\n"


# --------------------------------------------------------------------------------------
# job folders: staged, published atomically, marked last
# --------------------------------------------------------------------------------------
def test_a_job_folder_is_finished_only_with_its_marker(tmp_path):
    job = tmp_path / "0"
    with staging(job) as tmp:
        write_text(tmp / "metrics.parquet", "x")
        assert not finished_jobs(tmp_path) and not (job / "metrics.parquet").exists()
        names = publish(tmp, job, key="k1", status="ok", label="a=1")
    assert names == ["metrics.parquet"] and not list(job.glob(".staging-*"))
    assert is_finished(job, "k1") and not is_finished(job, "k2")
    assert finished_jobs(tmp_path) == [job] and read_marker(job)["job"] == "a=1"

    (job / ".staging-99-dead").mkdir()  # what a killed job leaves
    withdraw(job)  # before a rerun: marker first, then its files and stale staging folders
    assert not (job / MARKER).exists() and not (job / "metrics.parquet").exists()
    assert not list(job.iterdir()) and not finished_jobs(tmp_path)

    with pytest.raises(RuntimeError, match="^crash$"), staging(job) as tmp:  # a job that fails while writing
        write_text(tmp / "metrics.parquet", "half")
        raise RuntimeError("crash")
    assert not list(job.iterdir())


def test_an_error_marker_is_listed_but_never_cached(tmp_path):
    job = tmp_path / "0"
    with staging(job) as tmp:
        write_text(tmp / "metrics.parquet", "x")
        publish(tmp, job, key="k", status="error", label="a=1")
    assert finished_jobs(tmp_path) == [job] and not is_finished(job, "k")


def test_collect_reads_only_finished_jobs_of_this_sweep(tmp_path):
    row = pd.DataFrame({"job": ["a"], "value": [1.0]})
    for num, marked in (("0", True), ("1", False), ("2", True)):
        folder = tmp_path / num
        folder.mkdir()
        row.assign(job=num).to_parquet(folder / "metrics.parquet")
        if marked:
            write_text(folder / MARKER, json.dumps({"status": "ok", "key": "k"}))
    assert collect(tmp_path)["job"].tolist() == ["0", "2"]  # 1 has no marker: not a finished run
    write_text(tmp_path / "jobs.json", json.dumps([{"num": 0, "overrides": []}]))
    assert collect(tmp_path)["job"].tolist() == ["0"]  # 2 is from an older, larger sweep


# --------------------------------------------------------------------------------------
# resume: cached jobs skipped, failures rerun, force recomputes
# --------------------------------------------------------------------------------------
@pytest.mark.usefixtures("restore_logging")
def test_force_recomputes_finished_jobs(tmp_path, capsys):
    """(Skipping finished jobs when the same sweep runs again: the kill-and-resume test of
    tests/test_faults.py; the SIGKILL one below is in the slow tier.)"""
    folder = tmp_path / "sweep"
    args = ["-m", "controller=pd,pid", "seeds=1", "verbose=1", *SHORT, f"hydra.sweep.dir={folder}"]
    first = depthbench(args, capsys)
    assert "cached result in" not in first
    markers = {j: (folder / j / MARKER).read_text() for j in ("0", "1")}
    jobs = [pd.read_parquet(folder / j / "metrics.parquet") for j in ("0", "1")]
    pd.testing.assert_frame_equal(sweep_metrics(folder), pd.concat(jobs, ignore_index=True))
    forced = depthbench([*args, "force=true"], capsys)
    assert "cached result in" not in forced and forced.count("\nresults written to") == 2
    assert {j: (folder / j / MARKER).read_text() for j in ("0", "1")} != markers


def test_the_job_key_follows_the_configuration_and_the_code(monkeypatch):
    from bench import jobstore
    from bench.api import compose_config

    key = jobstore.job_key(compose_config(["seeds=2"]))
    assert jobstore.job_key(compose_config(["seeds=2", "results_dir=elsewhere", "force=true"])) == key
    assert jobstore.job_key(compose_config(["seeds=3"])) != key
    assert jobstore.job_key(compose_config(["seeds=2", "guidance.tf=6"])) != key
    monkeypatch.setattr(jobstore, "source_hash", lambda: "edited")  # any edit of the code
    assert jobstore.job_key(compose_config(["seeds=2"])) != key


# --------------------------------------------------------------------------------------
# a sweep killed with SIGKILL resumes with no lost, duplicated or half-written rows
# --------------------------------------------------------------------------------------
KILL_SWEEP = ["-m", "controller=pd,pid,tsmc", "seeds=100", "log=metrics", "plot=false", "verbose=1"]


@pytest.mark.slow
def test_sweep_killed_with_sigkill_resumes_without_lost_or_duplicated_rows(tmp_path):
    folder = tmp_path / "killed"
    command = [sys.executable, "-m", "bench", *KILL_SWEEP, f"hydra.sweep.dir={folder}"]
    proc = subprocess.Popen(command, cwd=tmp_path, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            env=dict(os.environ, HYDRA_FULL_ERROR="0"))
    deadline = time.monotonic() + 240
    while not list((folder / "1").glob(".staging-*")):  # kill while the second job is running
        assert proc.poll() is None and time.monotonic() < deadline, "the sweep ended before the kill"
        time.sleep(0.005)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    done = sorted(j.name for j in finished_jobs(folder))
    print(f"\nkilled while job 1 ran; published: jobs {done}")
    assert done == ["0"] and not (folder / "sweep_metrics.parquet").exists()
    left = sorted(p.name for p in (folder / "1").iterdir())
    print(f"job 1 left: {left}")
    assert MARKER not in left and "metrics.parquet" not in left  # nothing that looks like a result
    assert any(name.startswith(".staging-") for name in left)  # its half-written files are hidden
    before = {j: (folder / j / MARKER).read_text() for j in done}

    resumed = cli([*KILL_SWEEP, f"hydra.sweep.dir={folder}"], tmp_path)
    assert resumed.stdout.count("cached result in") == len(done)
    assert {j: (folder / j / MARKER).read_text() for j in done} == before  # skipped, not redone
    clean = tmp_path / "clean"
    cli([*KILL_SWEEP, f"hydra.sweep.dir={clean}"], tmp_path)
    table, reference = sweep_metrics(folder), sweep_metrics(clean)
    assert not table.duplicated(["job", "run", "signal", "metric"]).any()
    assert len(table) == 3 * 100 * 16  # jobs x seeds x rows per run
    pd.testing.assert_frame_equal(table, reference, check_exact=True)
    assert not list(folder.rglob(".staging-*")) and not list(folder.rglob(".*.tmp"))
    print(f"resumed: {len(done)} cached, {3 - len(done)} rerun; {len(table)} rows, "
          "identical to a clean sweep")


# --------------------------------------------------------------------------------------
# progress: a bar on a terminal only
# --------------------------------------------------------------------------------------
class FakeSweeper:
    def total_jobs(self) -> int:
        return 3


class Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def progress_class():
    from hydra_plugins.depthbench_sweeper import depthbench_sweeper

    return sys.modules[depthbench_sweeper.__name__].JobProgress


def test_progress_bar_counts_published_jobs_on_a_terminal(tmp_path, monkeypatch):
    write_text(tmp_path / "1" / MARKER, "{}")  # from an earlier sweep: not counted
    os.utime(tmp_path / "1" / MARKER, (0, 0))
    terminal = Terminal()
    monkeypatch.setattr(sys, "stderr", terminal)
    progress = progress_class()(tmp_path, FakeSweeper())
    for num in ("0", "2"):
        write_text(tmp_path / num / MARKER, "{}")
    monkeypatch.setattr(progress, "POLL", 0.01)
    with progress:
        time.sleep(0.1)
    assert "2/3" in terminal.getvalue() and "sweep" in terminal.getvalue()


def test_progress_is_silent_when_piped(tmp_path, monkeypatch):
    piped = io.StringIO()
    monkeypatch.setattr(sys, "stderr", piped)
    progress = progress_class()(tmp_path, FakeSweeper())
    for num in ("0", "2"):  # the same published jobs as on the terminal above
        write_text(tmp_path / num / MARKER, "{}")
    monkeypatch.setattr(progress, "POLL", 0.01)
    with progress:
        time.sleep(0.1)
    assert piped.getvalue() == ""


def test_the_slurm_preset_is_submitits_slurm_launcher():
    from hydra import compose, initialize_config_module

    with initialize_config_module(config_module="conf", version_base="1.3"):
        cfg = compose(config_name="config", overrides=["hydra/launcher=slurm"], return_hydra_config=True)
    launcher = cfg.hydra.launcher
    assert launcher._target_ == "hydra_plugins.hydra_submitit_launcher.submitit_launcher.SlurmLauncher"
    assert launcher.cpus_per_task == 1 and launcher.timeout_min == 60
