"""Numerical faults in some runs are recorded per run and leave every other run and job untouched."""

from __future__ import annotations

import errno
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from _faulty import FaultyPD
from _support import cli, depthbench, depthbench_exit
from hydra.test_utils.test_utils import SweepTaskFunction

import bench
from bench.app import task
from bench.jobstore import LOCK_FILE, MARKER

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
    run.overrides = [*overrides, *SHORT, "seeds=5", "plot=false", "report_figures=false"]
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


# -- the fault suite: kill, Ctrl-C, concurrent sweeps, damaged files, full disk, read-only folder ----
# (docs/errors.md, "Faults"); the sweeps run the real command in a subprocess unless noted

FAST = ["scenario.duration=20", "scenario.final_window=10", "disturbance=none", "plot=false",
        "report_figures=false"]


def sweep_args(folder: Path, seeds: str = "40", guidance: str = "los,alos,ilos,proposed") -> list[str]:
    return ["-m", f"guidance={guidance}", f"seeds={seeds}", "verbose=1", *FAST,
            f"hydra.sweep.dir={folder}"]


def start(args: list[str], cwd: Path) -> subprocess.Popen:
    """``python -m bench *args`` started in the background, with Ctrl-C (SIGINT) as on a terminal.

    A process started with SIGINT ignored (a background job of a non-interactive shell, ``cmd &``)
    passes the ignoring on to its children, and Python keeps it: the command would never see the
    test's Ctrl-C.  A handled signal is reset to the default in a new program, so this process
    handles it while the command starts.
    """
    env = dict(os.environ, HYDRA_FULL_ERROR="0")
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        return subprocess.Popen([sys.executable, "-m", "bench", *args], cwd=cwd, env=env, text=True,
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    finally:
        signal.signal(signal.SIGINT, previous)


def wait_for(path: Path, proc: subprocess.Popen, timeout: float = 240) -> None:
    """Wait until ``path`` exists (the subprocess still running)."""
    end = time.monotonic() + timeout
    while not path.exists():
        assert proc.poll() is None, proc.communicate()
        assert time.monotonic() < end, f"{path} never appeared"
        time.sleep(0.1)


def error_lines(stderr: str) -> list[str]:
    return [line for line in stderr.splitlines() if line.startswith("depthbench:")]


def published(folder: Path) -> dict[str, str]:
    """Job folder name -> marker status, for every job folder with a marker."""
    return {p.parent.name: json.loads(p.read_text())["status"] for p in sorted(folder.glob(f"*/{MARKER}"))}


@pytest.mark.usefixtures("restore_logging")
@pytest.mark.filterwarnings("ignore::UserWarning")  # the trim note of REMUS 100
def test_a_killed_sweep_resumes_with_nothing_half_published(tmp_path, capsys):
    """The sweep killed is the real command; the resume runs in this process."""
    folder = tmp_path / "sweep"
    proc = start(sweep_args(folder), tmp_path)
    wait_for(folder / "0" / MARKER, proc)
    proc.kill()  # SIGKILL: no handler runs
    proc.communicate()  # its end, and its pipes closed
    done = published(folder)
    assert set(done.values()) == {"ok"} and len(done) < 4
    rerun = depthbench(sweep_args(folder), capsys)  # the lock died with the process
    assert f"cached result in {folder / '0'}" in rerun
    assert published(folder) == {str(i): "ok" for i in range(4)}
    assert not list(folder.glob("*/.staging-*"))
    assert len(pd.read_csv(folder / "sweep_table.csv")) == 4


@pytest.mark.slow
def test_ctrl_c_prints_one_line_how_to_resume_and_exits_130(tmp_path):
    folder = tmp_path / "sweep"
    proc = start(sweep_args(folder), tmp_path)
    wait_for(folder / "0" / MARKER, proc)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err
    assert error_lines(err) == [
        f"depthbench: interrupted (Ctrl-C): the finished jobs are kept in {folder}, the unfinished ones left "
        f"nothing; resume with the same command and hydra.sweep.dir={folder} (finished jobs are skipped)"]
    assert "Traceback" not in err
    assert not list(folder.glob("*/.staging-*"))
    for job in folder.glob("[0-9]*"):  # every job folder: published whole, or no result file at all
        files = {p.name for p in job.iterdir() if p.is_file()} - {"app.log"}
        assert MARKER in files or not files, (job.name, files)
    rerun = cli(sweep_args(folder), tmp_path)
    assert f"cached result in {folder / '0'}" in rerun.stdout
    assert published(folder) == {str(i): "ok" for i in range(4)}


def test_ctrl_c_in_a_single_run_leaves_no_run_folder(tmp_path):
    proc = start(["seeds=400", f"results_dir={tmp_path / 'r'}"], tmp_path)
    wait_for(tmp_path / "r" / "runs", proc)
    runs = tmp_path / "r" / "runs"
    end = time.monotonic() + 120
    while not list(runs.glob("*/.staging-*")) and time.monotonic() < end:  # the job is running
        assert proc.poll() is None, ("the run ended before the Ctrl-C", proc.communicate())
        time.sleep(0.05)
    assert proc.poll() is None, ("the run ended before the Ctrl-C", proc.communicate())
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, (out[-2000:], err[-2000:])
    assert error_lines(err) == ["depthbench: interrupted (Ctrl-C): nothing of this run was published (its "
                                "folder is removed); run the command again to start it over"]
    assert list(runs.iterdir()) == []


def test_a_second_sweep_into_a_folder_in_use_is_refused(tmp_path, capsys):
    """The folder's lock is held (here by this test, as by a running sweep; an flock belongs to its open
    file, so the command in this same process is refused too): refused in one line."""
    from filelock import FileLock

    folder = tmp_path / "sweep"
    folder.mkdir()
    with FileLock(folder / LOCK_FILE, timeout=0):
        code, err = depthbench_exit(sweep_args(folder, seeds="2"), capsys)
    assert code == 2
    assert error_lines(err) == [
        f"depthbench: error: hydra.sweep.dir={folder}: {folder} is in use by another sweep (it holds "
        f"{LOCK_FILE}); wait for it to finish or give another hydra.sweep.dir"]
    assert sorted(p.name for p in folder.iterdir()) == [LOCK_FILE]


@pytest.mark.slow
def test_two_sweeps_at_once_one_is_refused(tmp_path):
    folder = tmp_path / "sweep"
    first = start(sweep_args(folder), tmp_path)
    wait_for(folder / "jobs.json", first)
    second = cli(sweep_args(folder), tmp_path, check=False)
    assert second.returncode == 2 and "is in use by another sweep" in second.stderr
    first.communicate(timeout=300)
    assert first.returncode == 0 and published(folder) == {str(i): "ok" for i in range(4)}


@pytest.mark.slow
def test_another_sweep_definition_is_refused_unless_forced(tmp_path):
    folder = tmp_path / "sweep"
    cli(sweep_args(folder, seeds="2", guidance="los,alos"), tmp_path)
    before = {p: p.read_bytes() for p in folder.rglob("*") if p.is_file()}
    other = cli(sweep_args(folder, seeds="2", guidance="ilos"), tmp_path, check=False)
    assert other.returncode == 2
    assert error_lines(other.stderr) == [
        f"depthbench: error: hydra.sweep.dir={folder} holds the jobs of another sweep (2 jobs in its "
        f"jobs.json, job 0: guidance=los seeds=2 verbose=1 {' '.join(FAST).replace('false', 'False')}); "
        "give another folder, or force=true to replace them"]
    assert {p: p.read_bytes() for p in folder.rglob("*") if p.is_file()} == before  # nothing written
    forced = cli([*sweep_args(folder, seeds="2", guidance="ilos"), "force=true"], tmp_path)
    assert f"report: {folder / 'report' / 'report.md'}" in forced.stdout
    table = pd.read_csv(folder / "sweep_table.csv")
    assert table["guidance"].tolist() == ["ilos"]  # only this sweep's job, not the earlier ones


@pytest.mark.parametrize("damage, reason", [
    pytest.param("marker", "its done.json marker is unreadable", marks=pytest.mark.slow),
    ("truncate", "its file metrics.parquet is damaged (size or SHA-256 differs from the marker's)"),
    pytest.param("remove", "its file metrics.parquet is missing", marks=pytest.mark.slow),
])
@pytest.mark.usefixtures("restore_logging")
def test_a_damaged_job_is_recomputed_and_the_resume_says_why(tmp_path, damage, reason, capsys):
    """(In this process: the command's resume logic; the killed sweep above runs the real command.)"""
    folder = tmp_path / "sweep"
    args = sweep_args(folder, seeds="2", guidance="los,alos")
    depthbench(args, capsys)
    job = folder / "0"
    if damage == "marker":
        (job / MARKER).write_text('{"status": "ok", "key": ')
    elif damage == "truncate":
        data = (job / "metrics.parquet").read_bytes()
        (job / "metrics.parquet").write_bytes(data[: len(data) // 2])
    else:
        (job / "metrics.parquet").unlink()
    rerun = depthbench(args, capsys)
    assert f"recomputing the result in {job}: {reason}" in rerun
    assert f"cached result in {folder / '1'}" in rerun
    assert len(pd.read_parquet(job / "metrics.parquet")) > 0 and published(folder) == {"0": "ok", "1": "ok"}


@pytest.mark.slow
def test_the_resume_says_when_the_configuration_changed(tmp_path):
    """A job folder reused by the same sweep definition but a changed config file (here: its marker's
    recorded configuration hash differs) is recomputed with the reason."""
    folder = tmp_path / "sweep"
    args = sweep_args(folder, seeds="2", guidance="los")
    cli(args, tmp_path)
    marker = json.loads((folder / "0" / MARKER).read_text())
    marker.update(key="0" * 64, config="1" * 64)
    (folder / "0" / MARKER).write_text(json.dumps(marker))
    assert "recomputing the result in" in (out := cli(args, tmp_path).stdout)
    assert ": the configuration changed" in out


@pytest.mark.slow
def test_labels_are_unique_for_repeated_and_excluded_values(tmp_path):
    cases = ((["seeds=2,3"], ["seeds=2", "seeds=3"]),
             (["guidance.tf=6,6", "seeds=2"], ["guidance.tf=6#0", "guidance.tf=6#1"]))
    for n, (sweep, expected) in enumerate(cases):
        folder = tmp_path / f"sweep{n}"
        cli(["-m", *sweep, "scenario.duration=20", "scenario.final_window=10", "disturbance=none",
             "plot=false", "report_figures=false", f"hydra.sweep.dir={folder}"], tmp_path)
        table = pd.read_csv(folder / "sweep_table.csv")
        suffixes = [j.split(",")[-1] if "#" not in j else "guidance.tf=6#" + j.split("#")[1]
                    for j in table.job]
        assert suffixes == expected
        assert table["ok"].tolist() == (["2/2", "3/3"] if sweep[0] == "seeds=2,3" else ["2/2", "2/2"])


@pytest.fixture
def small_disk(tmp_path):
    """A 200 KiB tmpfs (needs root and mount); skipped where it cannot be made."""
    mount = tmp_path / "disk"
    mount.mkdir()
    made = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=200k", "tmpfs", str(mount)],
                          capture_output=True, check=False) if shutil.which("mount") else None
    if made is None or made.returncode != 0:
        pytest.skip("cannot mount a small tmpfs here (not root?)")
    yield mount
    subprocess.run(["umount", str(mount)], check=False)


@pytest.mark.slow
def test_a_full_disk_ends_in_one_line_and_leaves_no_half_published_job(tmp_path, small_disk):
    folder = small_disk / "sweep"
    proc = cli([*sweep_args(folder, seeds="2"), "save_trajectory=true"], tmp_path, check=False)
    assert proc.returncode == 2, proc.stderr[-2000:]
    lines = error_lines(proc.stderr)
    assert len(lines) == 1 and "No space left on device" in lines[0], proc.stderr
    assert "Traceback" not in proc.stderr
    assert not list(folder.glob("*/.staging-*"))
    for job in folder.glob("[0-9]*"):
        files = {p.name for p in job.iterdir() if p.is_file()} - {"app.log"}
        assert MARKER in files or not files, (job.name, files)


@pytest.mark.usefixtures("restore_logging")
def test_a_full_disk_while_recording_a_failure_logs_one_line(tmp_path, monkeypatch, capsys):
    """A write wrapper: every parquet write fails with ENOSPC (the job's, then its failure record's)."""
    def full(*_args, **_kwargs):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(pd.DataFrame, "to_parquet", full)
    folder = tmp_path / "sweep"
    code, err = depthbench_exit(sweep_args(folder, seeds="2", guidance="los"), capsys)
    assert code == 2
    label = f"disturbance=none,guidance=los,{FAST[0]},{FAST[1]}"
    assert error_lines(err) == [
        f"depthbench: error: job {label}: its failure could not be recorded: No space left on device"]
    log = (folder / "0" / "app.log").read_text()
    assert "its failure could not be recorded: No space left on device; it is rerun next time" in log
    assert published(folder) == {} and not list(folder.glob("*/.staging-*"))


@pytest.fixture
def read_only(tmp_path):
    """A folder this process cannot write: a read-only tmpfs as root, else mode 0555."""
    folder = tmp_path / "ro"
    folder.mkdir()
    if os.geteuid() != 0:
        folder.chmod(0o555)
        yield folder
        folder.chmod(0o755)
        return
    made = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k,ro", "tmpfs", str(folder)],
                          capture_output=True, check=False) if shutil.which("mount") else None
    if made is None or made.returncode != 0:
        pytest.skip("root, and no read-only tmpfs can be mounted here")
    yield folder
    subprocess.run(["umount", str(folder)], check=False)


@pytest.mark.parametrize("key", ["results_dir", pytest.param("hydra.sweep.dir", marks=pytest.mark.slow)])
def test_a_read_only_folder_is_refused_before_anything_runs(read_only, key, capsys):
    args = ([f"results_dir={read_only}", "seeds=1"] if key == "results_dir"
            else sweep_args(read_only / "sweep", seeds="1", guidance="los"))
    code, err = depthbench_exit(args, capsys)
    assert code == 2
    target = read_only if key == "results_dir" else read_only / "sweep"
    assert error_lines(err) == [f"depthbench: error: {key}={target}: cannot write in {read_only} "
                                        "(" + ("Read-only file system" if os.geteuid() == 0 else
                                               "Permission denied") + "); choose a folder you can write to"]
