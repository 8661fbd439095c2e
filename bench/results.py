"""Writing results: tidy tables with their configuration and versions, atomically.

Every file is written to a temporary name in the target folder and moved into
place with :func:`os.replace`, so a crash never leaves a half-written result.
"""

from __future__ import annotations

import contextlib
import functools
import importlib.metadata
import json
import os
import platform
import subprocess
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pandas as pd

PACKAGES = ("depthbench", "numpy", "scipy", "control", "pandas", "hydra-core", "omegaconf",
            "matplotlib", "numba", "pyarrow")


def atomic_write(path: str | Path, write: Callable[[Path], None]) -> Path:
    """Call ``write(tmp_path)`` and move the finished file to ``path``."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(fd)
    try:
        write(Path(tmp))
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp creates 0600; give the usual file mode
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise
    return path


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def write_text(path: str | Path, text: str) -> Path:
    """Atomically write a text file."""
    return atomic_write(path, lambda p: p.write_text(text, encoding="utf-8"))


def write_table(table: pd.DataFrame, stem: str | Path, csv: bool = True) -> list[Path]:
    """Atomically write ``stem.parquet`` and (unless ``csv=False``) ``stem.csv``."""
    stem = Path(stem)
    paths = [atomic_write(stem.with_suffix(".parquet"), lambda p: table.to_parquet(p, index=False))]
    if csv:
        paths.append(atomic_write(stem.with_suffix(".csv"), lambda p: table.to_csv(p, index=False)))
    return paths


@functools.cache
def _versions() -> dict[str, Any]:
    """Package versions, Python, platform and the git commit, looked up once per process."""
    out: dict[str, Any] = {"python": platform.python_version(), "platform": platform.platform()}
    for name in PACKAGES:
        try:
            out[name] = importlib.metadata.version(name)
        except importlib.metadata.PackageNotFoundError:
            out[name] = None
    try:
        commit = subprocess.run(
            ["git", "rev-parse", "HEAD"], cwd=Path(__file__).parent, capture_output=True,
            text=True, timeout=5, check=False,
        )
        dirty = subprocess.run(
            ["git", "status", "--porcelain"], cwd=Path(__file__).parent, capture_output=True,
            text=True, timeout=5, check=False,
        )
        out["git_commit"] = commit.stdout.strip() or None
        out["git_dirty"] = bool(dirty.stdout.strip()) if commit.returncode == 0 else None
    except (OSError, subprocess.SubprocessError):
        out["git_commit"] = None
    return out


def versions() -> dict[str, Any]:
    """Package versions, Python, platform and the git commit of the code (if any)."""
    return dict(_versions())


def write_versions(path: str | Path) -> Path:
    """Atomically write :func:`versions` as JSON."""
    return write_text(path, json.dumps(versions(), indent=2) + "\n")
