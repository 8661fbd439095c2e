"""Hydra callbacks: combine a sweep's job results into one table and figure."""

from __future__ import annotations

import json
import shutil
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
from hydra.experimental.callback import Callback
from omegaconf import DictConfig

from bench.console import closing_note
from bench.jobstore import finished_jobs, note_write_error, unlock_sweep
from bench.metrics import headline_table, summarise
from bench.results import atomic_write, write_table, write_text
from bench.trajectory import RunInfo, Trajectory


def collect(sweep_dir: Path) -> pd.DataFrame:
    """Concatenate the ``metrics.parquet`` of every finished job of the sweep in ``sweep_dir``.

    Only job folders with a completion marker count (:mod:`bench.jobstore`:
    a job that failed before publishing or was killed has none), and, when
    the sweep wrote ``jobs.json``, only this sweep's jobs (a folder reused for
    a smaller sweep may hold more).
    """
    return concat_metrics(finished_jobs(sweep_dir))


def concat_metrics(jobs: list[Path]) -> pd.DataFrame:
    """Concatenate the ``metrics.parquet`` of the job folders ``jobs`` (those that have one)."""
    frames = job_metrics(jobs)
    return pd.concat(frames.values(), ignore_index=True) if frames else pd.DataFrame()


def job_metrics(jobs: list[Path]) -> dict[Path, pd.DataFrame]:
    """``{job folder: its metrics.parquet}`` for the job folders ``jobs`` that have one, in order."""
    return {j: pd.read_parquet(j / "metrics.parquet") for j in jobs if (j / "metrics.parquet").exists()}


def write_sweep_metrics(frames: dict[Path, pd.DataFrame], stem: Path) -> pd.DataFrame:
    """Write the jobs' tables concatenated, as ``stem.parquet`` and ``stem.csv``; return the table.

    The CSV of a large sweep is most of the time the sweep's end takes (pandas formats every
    value; 256 000 rows of a population sweep: about 30 s, in one process whatever the
    launcher), and each job has already written the same rows as its own ``metrics.csv``.  When
    every job's table has the same columns and dtypes (so that concatenating them converts
    nothing) and each job's CSV exists, ``stem.csv`` is the first job's CSV followed by the others
    without their header line: the bytes ``to_csv`` of the concatenated table gives, written at
    the speed of a file copy (``tests/test_scale.py`` compares both).  Otherwise it is written by
    ``to_csv``.
    """
    table = pd.concat(frames.values(), ignore_index=True)
    write_table(table, stem, csv=False)
    csvs = [job / "metrics.csv" for job in frames]
    schemas = {tuple(zip(f.columns, map(str, f.dtypes))) for f in frames.values()}
    if len(schemas) == 1 and all(c.is_file() for c in csvs):
        atomic_write(stem.with_suffix(".csv"), lambda path: _join_csv(csvs, path))
    else:
        atomic_write(stem.with_suffix(".csv"), lambda path: table.to_csv(path, index=False))
    return table


def _join_csv(files: list[Path], out: Path) -> None:
    """``out``: the first CSV file whole, then each other one without its header line."""
    with out.open("wb") as sink:
        for i, name in enumerate(files):
            with name.open("rb") as source:
                if i:
                    source.readline()
                shutil.copyfileobj(source, sink, 1 << 20)


def load_preview(job_dir: Path) -> Trajectory | None:
    """Rebuild the seed-0 trajectory a job saved for figures (its run info names the job)."""
    f, m = job_dir / "preview.parquet", job_dir / "meta.json"
    if not (f.exists() and m.exists()):
        return None
    frame, meta = pd.read_parquet(f), json.loads(m.read_text())
    signals = {c: frame[c].to_numpy()[None, :] for c in frame.columns if c not in ("run", "seed", "t")}
    return Trajectory(frame["t"].to_numpy(), signals, np.array([0]), np.array(["ok"]), [""],
                      np.array([np.nan]), RunInfo.from_dict(meta))


class AggregateSweep(Callback):
    """At the end of a multirun, write the sweep tables, ``sweep_figure.png`` and the report.

    Runs in the main process whatever the launcher (Hydra calls
    ``on_multirun_end`` there after every job has finished), and only reads the
    files the jobs wrote, so it works the same with parallel launchers.  The
    report (:func:`bench.report.build_report`) goes to ``<sweep>/report/``.
    """

    def on_multirun_end(self, config: DictConfig, **_kwargs: Any) -> None:
        sweep_dir = Path(config.hydra.sweep.dir)
        try:
            self._aggregate(config, sweep_dir)
        except OSError as exc:  # Hydra turns a callback's exception into a warning: recorded instead
            print(f"sweep {sweep_dir}: {note_write_error('the sweep tables could not be written', exc)}")
        finally:
            unlock_sweep(sweep_dir)  # taken by depthbench's sweeper: the folder is free again

    def _aggregate(self, config: DictConfig, sweep_dir: Path) -> None:
        jobs = finished_jobs(sweep_dir)
        frames = job_metrics(jobs)
        if not any(len(f) for f in frames.values()):
            print(f"no job results found under {sweep_dir}")
            return
        table = write_sweep_metrics(frames, sweep_dir / "sweep_metrics")
        write_table(summarise(table, by=["job"]), sweep_dir / "sweep_summary")
        wide = headline_table(table, by=["job", "plant", "guidance", "controller", "estimator"])
        write_table(wide, sweep_dir / "sweep_table")
        text = wide.to_string(index=False)
        write_text(sweep_dir / "sweep_table.txt", text + "\n")
        verbose = int(config.get("verbose", 0))
        if verbose >= 2:
            print("\ncombined sweep table (mean ± std over seeds, final window):")
            print(text)
        if config.get("plot", True):
            previews = [t for t in map(load_preview, jobs) if t is not None]
            if previews:
                from bench.plotting import plot_runs

                plot_runs(previews, None, sweep_dir / "sweep_figure.png",
                          title=f"sweep {sweep_dir.name}: seed 0 of each job")
        from bench.report import build_report
        from bench.report.data import load_jobs

        stored = load_jobs([sweep_dir])  # read once, for the report and the closing note
        report = build_report(sweep_dir, plots=bool(config.get("report_figures", True)), jobs=stored)
        envelope = (float(config.envelope.max_pitch_deg), float(config.envelope.max_depth_error))
        print("\n" + closing_note(sweep_dir, "sweep", envelope, jobs=stored))
        print(f"report: {report / 'report.md'}")
