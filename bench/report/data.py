"""Reading stored results: the jobs of run and sweep folders, and the rows of a report.

A *job* is a folder holding ``metrics.parquet`` (written by ``bench/app.py``).
A report's rows are its jobs, identified by the method (guidance, controller)
plus whatever else varies between the jobs: other config-group choices (plant,
disturbance, ``gains``, ...) and swept parameters (``guidance.tf=6``).  These
are read from each job's ``.hydra/overrides.yaml``, ``.hydra/hydra.yaml`` and
``config_resolved.yaml``; nothing is simulated.
"""

from __future__ import annotations

import dataclasses
import json
from collections.abc import Sequence
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import yaml

from bench.jobstore import MARKER, is_published, job_order
from bench.yamldata import load_data

METHOD_KEYS = ("guidance", "controller")
"""Row columns every report has."""
GROUP_ORDER = ("plant", "estimator", "disturbance", "sensors", "scenario", "gains")
"""Config groups that become row columns when they vary, in this order, before swept parameters."""
IGNORED_OVERRIDES = ("results_dir", "plot", "report_figures", "save_trajectory", "hydra.")
"""Override keys that never identify a row."""
REPORT_DIR = "report"
"""The default output folder's name, inside the (first) results folder; never read as results."""

FORMATS = ("png", "pdf")
"""Figure formats written by default (PNG at 300 dpi; PDF with vector lines and rasterised bands)."""



class NoResults(ValueError):
    """A folder holds no stored job results."""


@dataclasses.dataclass
class Job:
    """One job's stored results and what produced them."""

    path: Path
    metrics: pd.DataFrame
    config: dict[str, Any]
    choices: dict[str, str]
    overrides: dict[str, str]
    meta: dict[str, Any]
    versions: dict[str, Any]

    def param(self, dotted: str) -> Any:
        """A value of the resolved configuration by dotted key (``None`` when absent)."""
        node: Any = self.config
        for part in dotted.split("."):
            if not isinstance(node, dict) or part not in node:
                return None
            node = node[part]
        return node


def _read_yaml(path: Path) -> Any:
    return load_data(path.read_text()) if path.exists() else None


def _read_json(path: Path) -> dict[str, Any]:
    return json.loads(path.read_text()) if path.exists() else {}


def load_job(path: Path) -> Job:
    """Read one job folder; an unreadable file is :class:`NoResults` naming the folder."""
    try:
        return _load_job(path)
    except (OSError, ValueError, yaml.YAMLError) as exc:
        first = (str(exc).strip().splitlines() or [""])[0]
        raise NoResults(f"{path}: cannot read its stored results ({type(exc).__name__}: {first})") from exc


def _load_job(path: Path) -> Job:
    hydra = _read_yaml(path / ".hydra" / "hydra.yaml") or {}
    choices = {k: str(v) for k, v in (hydra.get("hydra", {}).get("runtime", {}).get("choices", {})
                                      or {}).items() if not k.startswith("hydra/") and v is not None}
    overrides = {}
    for item in _read_yaml(path / ".hydra" / "overrides.yaml") or []:
        key, _, value = str(item).partition("=")
        key = key.lstrip("+~")
        if not key.startswith(IGNORED_OVERRIDES):
            overrides[key] = value
    return Job(path=path, metrics=pd.read_parquet(path / "metrics.parquet"),
               config=_read_yaml(path / "config_resolved.yaml") or {}, choices=choices,
               overrides=overrides, meta=_read_json(path / "meta.json"),
               versions=_read_json(path / "versions.json"))


def find_jobs(folders: Sequence[str | Path]) -> list[Path]:
    """Every job folder (holding ``metrics.parquet``) at or below ``folders``, in sweep order."""
    found: list[Path] = []
    for folder in map(Path, folders):
        if not folder.is_dir():
            raise NoResults(f"{folder} is not a folder")
        jobs = sorted((p.parent for p in folder.rglob("metrics.parquet")
                       if _is_finished_job(p.parent, folder)), key=job_order)
        if not jobs:
            raise NoResults(f"no results in {folder}: no finished job (metrics.parquet with its "
                            f"{MARKER} marker) at or below it (give a run or sweep folder written by "
                            "depthbench)")
        found.extend(j for j in jobs if j not in found)
    return found


def _is_finished_job(job: Path, folder: Path) -> bool:
    """Whether ``job`` is a published job folder of its sweep (:func:`bench.jobstore.is_published`)
    and neither it nor a folder between it and ``folder`` is hidden (staging folders) or a report."""
    parts = job.relative_to(folder).parts
    return REPORT_DIR not in parts and not any(s.startswith(".") for s in parts) and is_published(job)


def load_jobs(folders: Sequence[str | Path]) -> list[Job]:
    """Read every job at or below ``folders`` (see :func:`find_jobs`)."""
    return [load_job(p) for p in find_jobs(folders)]


def _value(job: Job, key: str) -> str:
    """A row column's value for ``job``: a group choice, a method label, or a swept parameter.

    The registered name (``proposed``) is preferred to the run's label
    (``proposed[tf=6]``), whose parameters a swept column shows on its own.
    """
    if key in job.choices:
        return job.choices[key]
    if key in METHOD_KEYS or key in ("plant", "estimator", "scenario"):
        labels = job.metrics[key].replace("", np.nan).dropna() if key in job.metrics else []
        if len(labels):
            return str(labels.iloc[0]).split("[")[0]
    if key in job.overrides:
        return job.overrides[key]
    value = job.param(key)
    return "" if value is None else _fmt_param(value)


def _fmt_param(value: Any) -> str:
    if isinstance(value, float) and value.is_integer():
        return str(int(value))
    return str(value)


def row_keys(jobs: Sequence[Job]) -> list[str]:
    """The columns that tell the jobs apart: the method, then groups and parameters that vary.

    A candidate column is dropped when the others already separate the jobs as
    well (``+table2=row1_...`` only restates guidance, controller and
    disturbance).
    """
    groups = [g for g in GROUP_ORDER if g not in METHOD_KEYS]
    swept = [k for job in jobs for k in job.overrides if "." in k]
    other = [k for job in jobs for k in (*job.choices, *job.overrides) if "." not in k]
    candidates: list[str] = []
    for key in (*groups, *swept, *other):
        if key not in candidates and key not in METHOD_KEYS:
            candidates.append(key)
    values = {k: [_value(j, k) for j in jobs] for k in (*METHOD_KEYS, *candidates)}
    keys = list(METHOD_KEYS) + [k for k in candidates if len(set(values[k])) > 1]

    def distinct(cols: list[str]) -> int:
        return len({tuple(values[c][i] for c in cols) for i in range(len(jobs))})

    full = distinct(keys)
    for key in reversed(keys[len(METHOD_KEYS):]):
        trial = [k for k in keys if k != key]
        if distinct(trial) == full:
            keys = trial
    return keys


def load_paper_values() -> dict[str, Any]:
    """The values the paper reports (``bench/report/paper_values.yaml``)."""
    return load_data(resources.files("bench.report").joinpath("paper_values.yaml").read_text())


def paper_match(job: Job, paper: dict[str, Any]) -> str:
    """The label of the paper row ``job`` reproduces the conditions of (``""`` for none)."""
    for row in paper["rows"]:
        match = row["match"]
        if any(_value(job, k) != str(match[k]) for k in ("guidance", "controller", "disturbance")):
            continue
        params = match.get("params", {})
        if all(_close(job.param(k), v) for k, v in params.items()):
            return row["label"]
    return ""


def _close(a: Any, b: Any) -> bool:
    try:
        return bool(np.isclose(float(a), float(b)))
    except (TypeError, ValueError):
        return False


def results_table(jobs: Sequence[Job]) -> tuple[pd.DataFrame, list[str]]:
    """All jobs' long metric tables with the row columns added; and the row columns' names.

    Extra columns: one per row key (the jobs' values as strings), ``row`` (the
    row's number, in sweep order), ``paper`` (the matching paper row's label or
    ``""``).  This is the table every report table is built from, and what a
    report stores as ``results.parquet``.
    """
    keys = row_keys(jobs)
    if "plant" not in keys:  # always stored: the tables group by plant (shown only in `source`)
        keys.insert(len(METHOD_KEYS), "plant")
    paper = load_paper_values()
    frames = []
    for i, job in enumerate(jobs):
        m = job.metrics.copy()
        for key in keys:
            m[f"key:{key}"] = _value(job, key)
        m["row"] = i
        m["paper"] = paper_match(job, paper)
        frames.append(m)
    return pd.concat(frames, ignore_index=True), keys


def keys_of(results: pd.DataFrame) -> list[str]:
    """The row columns of a stored :func:`results_table`."""
    return [c.removeprefix("key:") for c in results.columns if c.startswith("key:")]
