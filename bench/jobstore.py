"""Job folders that are either finished or plainly not: staging, atomic publishing, resume keys.

A job writes its files into a hidden staging folder inside its job folder
(``.staging-<pid>-<random>``).  When every file is written, :func:`publish`
moves them into the job folder one by one (``os.replace``, atomic per file)
and writes the completion marker :data:`MARKER` last.  A job folder without
the marker is not a finished run, whatever else it holds: a job that failed
before publishing, or was killed at any point, leaves none.  The sweep
aggregation (:func:`bench.callbacks.collect`) reads only folders with a
marker.

The marker holds the job's key: a hash of its resolved configuration (less
the keys that only say where results go or whether to recompute, see
:data:`KEY_EXCLUDES`) and of the code version (:func:`code_version`).
Rerunning a sweep into the same folder skips the jobs whose marker says
``ok`` with the same key, reruns failed, unfinished or changed ones, and
``force=true`` recomputes all.  A failure is never cached: its marker says
``error`` (so that the sweep table lists it) and it is rerun next time.
"""

from __future__ import annotations

import contextlib
import datetime
import functools
import hashlib
import json
import os
import secrets
import shutil
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from omegaconf import DictConfig, OmegaConf

from bench.results import versions, write_text

MARKER = "done.json"
"""The completion marker, written last into a finished job folder."""

STAGING_PREFIX = ".staging-"
"""Name prefix of the hidden folders a job writes into before publishing."""

KEY_EXCLUDES = ("hydra", "results_dir", "force", "verbose")
"""Top-level keys left out of a job's key: where results go, whether to recompute, what the console shows."""

SOURCE_PACKAGES = ("bench", "plants", "guidance", "controllers", "estimators", "conf", "hydra_plugins")
"""The folders whose source files make up :func:`source_hash`."""


@functools.cache
def source_hash() -> str:
    """SHA-256 of depthbench's source and config files (``*.py``, ``*.yaml``, ``*.csv``), in path order."""
    root = Path(__file__).resolve().parents[1]
    digest = hashlib.sha256()
    for package in SOURCE_PACKAGES:
        for path in sorted((root / package).rglob("*")):
            if path.suffix in (".py", ".yaml", ".csv") and "__pycache__" not in path.parts:
                digest.update(str(path.relative_to(root)).encode())
                digest.update(path.read_bytes())
    return digest.hexdigest()


def code_version() -> dict[str, Any]:
    """The code a result came from: package version, git commit and dirty flag, source hash.

    The source hash makes the key change with any edit, committed or not
    (the dirty flag alone would not tell two uncommitted edits apart).
    """
    v = versions()
    return {"depthbench": v.get("depthbench"), "git_commit": v.get("git_commit"),
            "git_dirty": v.get("git_dirty"), "source_hash": source_hash()}


def job_key(cfg: DictConfig) -> str:
    """The job's key: SHA-256 of its resolved configuration (less :data:`KEY_EXCLUDES`) and code."""
    values = OmegaConf.to_container(cfg, resolve=False)
    assert isinstance(values, dict)
    kept = OmegaConf.create({k: v for k, v in values.items() if k not in KEY_EXCLUDES})
    try:
        resolved = OmegaConf.to_container(kept, resolve=True)
    except Exception:  # an interpolation into what was left out (e.g. hydra): hash it as written
        resolved = OmegaConf.to_container(kept, resolve=False)
    text = json.dumps({"config": resolved, "code": code_version()}, sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()


def read_marker(folder: Path) -> dict[str, Any] | None:
    """The completion marker of a job folder, or ``None`` when it has none (or an unreadable one)."""
    try:
        marker = json.loads((Path(folder) / MARKER).read_text())
    except (OSError, ValueError):
        return None
    return marker if isinstance(marker, dict) else None


def is_finished(folder: Path, key: str) -> bool:
    """Whether ``folder`` holds a successful result of the job with this key."""
    marker = read_marker(folder)
    return marker is not None and marker.get("status") == "ok" and marker.get("key") == key


def withdraw(folder: Path) -> None:
    """Make ``folder`` plainly unfinished before a job (re)runs in it.

    Removes the marker first, then the files it lists and any staging folder
    left by a killed job; Hydra's own files (``.hydra/``, the log) stay.
    """
    folder = Path(folder)
    marker = read_marker(folder)
    with contextlib.suppress(FileNotFoundError):
        (folder / MARKER).unlink()
    for name in (marker or {}).get("files", []):
        with contextlib.suppress(FileNotFoundError, IsADirectoryError):
            (folder / Path(name).name).unlink()
    for stale in folder.glob(f"{STAGING_PREFIX}*"):
        shutil.rmtree(stale, ignore_errors=True)


@contextlib.contextmanager
def staging(folder: Path) -> Iterator[Path]:
    """A fresh hidden staging folder inside ``folder``, removed on exit (published or not)."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    tmp = folder / f"{STAGING_PREFIX}{os.getpid()}-{secrets.token_hex(4)}"
    tmp.mkdir()
    try:
        yield tmp
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def publish(tmp: Path, folder: Path, key: str, status: str, label: str) -> list[str]:
    """Move every file of ``tmp`` into ``folder``, then write the marker; return the file names.

    ``status`` is ``ok`` or ``error`` (a failed job's status rows are
    published too, so that the sweep table lists the failure; it is never
    taken from the cache).
    """
    names = sorted(p.name for p in Path(tmp).iterdir() if p.is_file())
    for name in names:
        os.replace(Path(tmp) / name, Path(folder) / name)
    marker = {"status": status, "key": key, "job": label, "files": names,
              "finished": datetime.datetime.now().astimezone().isoformat(), "code": code_version()}
    write_text(Path(folder) / MARKER, json.dumps(marker, indent=2) + "\n")
    return names


JOBS_FILE = "jobs.json"
"""The list of a sweep's jobs, written into the sweep folder by depthbench's sweeper."""


def sweep_jobs(sweep_dir: Path) -> set[str] | None:
    """Folder names of the jobs listed in the sweep's :data:`JOBS_FILE` (``None`` without one)."""
    try:
        jobs = json.loads((Path(sweep_dir) / JOBS_FILE).read_text())
    except (OSError, ValueError):
        return None
    return {str(j["num"]) for j in jobs}


def is_published(job: Path) -> bool:
    """Whether ``job`` is a finished job folder (a readable marker, ok or error) that belongs to its
    sweep: when the sweep folder lists its jobs, a folder left from an earlier, larger sweep does not."""
    if read_marker(job) is None:
        return False
    listed = sweep_jobs(Path(job).parent)
    return listed is None or Path(job).name in listed


def finished_jobs(sweep_dir: Path) -> list[Path]:
    """The published job folders (:func:`is_published`) directly below ``sweep_dir``."""
    return [p.parent for p in Path(sweep_dir).glob(f"*/{MARKER}") if is_published(p.parent)]
