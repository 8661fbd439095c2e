"""What the command line prints: the headline table, the verdicts in words, where the files are.

The default console (``verbose=0``) of a run or a sweep is :func:`closing_note`:
the Table 2 indices (mean over the seeds that stayed in the envelope) one
row per job, with the paper's values where it reports some for the same
conditions; one line per verdict that occurs, saying what it means; and the
output folder with one line per file saying what it holds.  ``verbose=1``
adds each job's full index summary as it finishes, ``verbose=2`` also
Hydra's and depthbench's log lines.

:func:`quiet_warnings` is set by the command-line entry points only (never at
import): each warning once per process, as one line without a source line.
"""

from __future__ import annotations

import contextlib
import sys
import textwrap
import threading
import warnings
from collections.abc import Callable, Iterable, Iterator, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, TypeVar

import numpy as np
import pandas as pd

from bench.metrics import CONVERGED_FRACTION, HEADLINE

if TYPE_CHECKING:
    from bench.report.data import Job

T = TypeVar("T")

GROUP_HEADERS = (("depth [cm]", 3), ("pitch [deg]", 3), ("elevator", 2))
"""The headline table's column groups over :data:`bench.metrics.HEADLINE`."""
WIDTH = 5
"""Width of a number column (3 significant digits: ``0.309``, ``98.4``, ``421``)."""
LINE = 100
"""Prose lines are wrapped at this width; the headline table fits it (method, 8 numbers, verdict)."""
PAPER_LABEL = "  paper, measured"
"""The label of a paper row (what it is: the note under the table)."""


def _method_label(row: pd.Series, keys: Sequence[str]) -> str:
    extra = [f"{k.split('.')[-1]}={row[k]}" for k in keys if k not in ("guidance", "controller", "plant")]
    return f"{row['guidance']} + {row['controller']}" + (f" ({', '.join(extra)})" if extra else "")


def _number(value: float) -> str:
    from bench.report.tables import fmt_number

    return "-" if not np.isfinite(value) else fmt_number(float(value))


def headline_text(table: pd.DataFrame, keys: Sequence[str]) -> str:
    """The compact headline table of a report's :func:`bench.report.tables.summary` table.

    One block per plant, headed by the plant's name over the column groups; one
    line per row: the method (and what else varies), the eight Table 2 indices
    (means, 3 significant digits) and the verdict counts per seed (``diverged k/n``
    counts the seeds left out of the means); a paper row ("paper, measured")
    follows the row whose conditions it reports.  About 80 columns for the
    built-in methods, at most :data:`LINE` with the longest verdicts.
    """
    from bench.report.tables import PAPER_SOURCE, _verdict_cell

    rows, plant = [], ""
    for _, r in table.iterrows():
        paper = r["source"] == PAPER_SOURCE
        plant = plant if paper else str(r.get("_plant", ""))
        numbers = [_number(r[f"{s} {m} mean"]) for s, m, _ in HEADLINE]
        rows.append((plant, PAPER_LABEL if paper else _method_label(r, keys), numbers,
                     "" if paper else _verdict_cell(r)))
    lw = max(len("method"), *(len(label) for _, label, _, _ in rows))
    groups = " ".join(f"{title:^{n * (WIDTH + 1) - 1}}" for title, n in GROUP_HEADERS)
    names = [m for _, m, _ in HEADLINE]
    names[6], names[7] = "IACI", "SDCI"
    columns = f"{'method':<{lw}} " + " ".join(f"{m:>{WIDTH}}" for m in names) + "  verdict (per seed)"
    lines, shown = [], None
    for plant, label, numbers, verdict in rows:
        if plant != shown:
            lines += ([""] if lines else []) + [f"{plant:<{lw}} {groups}".rstrip(), columns]
            shown = plant
        cells = " ".join(f"{v:>{WIDTH}}" for v in numbers)
        lines.append(f"{label:<{lw}} {cells}  {verdict}".rstrip())
    lines.append("(final-window indices, mean over the seeds that stayed in the envelope; IACI in deg s, "
                 "SDCI in deg)")
    return "\n".join(lines)


def verdict_lines(verdicts: Sequence[str], max_pitch_deg: float = 80.0,
                  max_depth_error: float = 50.0) -> list[str]:
    """One line per verdict in ``verdicts`` (in the usual order), saying what it means."""
    band = f"{CONVERGED_FRACTION:.0%} of the step"
    meaning = {
        "converges": f"final-window depth error within {band} at every instant",
        "oscillates": (f"the final-window depth error exceeds {band} and swings about its mean "
                       "(at least two crossings, std above 2 cm): a limit cycle, not noise"),
        "offset": (f"the final-window depth error exceeds {band} but neither settles nor swings "
                   "back: a steady offset or a slow drift"),
        "diverged": (f"the run left the envelope (pitch beyond {max_pitch_deg:g} deg or depth error beyond "
                     f"{max_depth_error:g} m) and was stopped; its indices are left out"),
        "error": "the job failed before or while simulating (error.txt in its folder says why)",
    }
    seen = set(verdicts)
    return [textwrap.fill(f"{v}: {meaning[v]}", LINE, initial_indent="  ", subsequent_indent="      ")
            for v in meaning if v in seen]


RUN_FILES = (
    ("summary", "mean, std, min and max of every index over the seeds"),
    ("metrics", "every run's indices, one row per run, signal and metric (tidy)"),
    ("figure.png", "depth, pitch, elevator and the estimates against time (seed 0)"),
    ("trajectory", "every logged signal of every run (save_trajectory=true)"),
    ("config_resolved.yaml", "the configuration as run (every parameter)"),
    ("meta.json", "the run's description: plant, methods, scenario, step, trim, disturbance"),
    ("versions.json", "package versions and git commit"),
    ("preview.parquet", "seed 0's main signals, for figures"),
    ("bands.parquet", "min, median and max over seeds per instant, for the report's figures"),
    ("replay_convergence", "the replay's sub-step convergence study"),
    ("app.log", "the log"),
)
SWEEP_FILES = (
    ("report/report.md", "the report: Table 2, verdicts, figures, then the setup (report.html: one page)"),
    ("report/table.md", "Table 2 with mean ± std per row (also table.tex, table.csv)"),
    ("sweep_table", "the headline indices of every job, mean ± std"),
    ("sweep_summary", "mean, std, min and max of every index per job"),
    ("sweep_metrics", "every run's indices of every job (tidy)"),
    ("sweep_figure.png", "seed 0 of each job against time"),
    ("jobs.json", "the sweep's jobs and their overrides"),
)


def file_lines(folder: Path, kind: str = "run") -> list[str]:
    """One line per file (or file stem with its formats) present in a run or sweep folder."""
    entries = RUN_FILES if kind == "run" else SWEEP_FILES
    lines = []
    for name, what in entries:
        found = sorted(p.name for p in folder.glob(f"{name}*") if p.is_file()) if "." not in name \
            else [Path(name).name] if (folder / name).is_file() else []
        if found:
            prefix = name.rsplit("/", 1)[0] + "/" if "/" in name else ""
            shown = ", ".join(prefix + f for f in found)
            lines.append(textwrap.fill(f"{shown}: {what}", LINE, initial_indent="  ",
                                       subsequent_indent="      "))
    if kind == "sweep":
        jobs = sorted((p for p in folder.iterdir() if p.is_dir() and p.name.isdigit()),
                      key=lambda p: int(p.name))
        if jobs:
            lines.append(f"  {jobs[0].name}/ ... {jobs[-1].name}/: one folder per job, as a single run's "
                         "(metrics, summary, config_resolved.yaml, ...)")
    return lines


def closing_note(folder: Path, kind: str, envelope: tuple[float, float] = (80.0, 50.0),
                 jobs: Sequence[Job] | None = None) -> str:
    """The default console output of a finished run (``kind="run"``) or sweep (``"sweep"``).

    ``jobs``: the jobs of ``folder`` when the caller has read them already
    (:func:`bench.report.data.load_jobs`); default: read here.
    """
    from bench.report.data import load_jobs, results_table
    from bench.report.tables import PAPER_SOURCE, summary

    results, keys = results_table(list(jobs) if jobs is not None else load_jobs([folder]))
    table = summary(results)
    verdicts = [v for v in results.drop_duplicates(["row", "run"])["verdict"].astype(str)]
    out = [headline_text(table, keys)]
    if (table["source"] == PAPER_SOURCE).any():
        out.append(textwrap.fill(
            "paper rows: what Qu et al. (2025) report from experiments on their own vehicle, for the "
            "conditions of the row above; not a simulation (docs/results.md compares them).", LINE))
    out += ["", "verdicts (per seed):", *verdict_lines(verdicts, *envelope), "",
            f"files in {folder}:", *file_lines(folder, kind)]
    return "\n".join(out)


def _one_line(message, category, filename, lineno, file=None, line=None) -> str:
    return f"{category.__name__}: {message}\n"


def quiet_warnings() -> None:
    """Each warning once per process, as one line (``UserWarning: ...``) without its source line.

    For the command-line entry points only; a library import leaves Python's
    warning settings alone.  ``-W`` options and ``PYTHONWARNINGS`` still win.
    """
    warnings.formatwarning = _one_line
    if not sys.warnoptions:
        warnings.simplefilter("once")


def progress(total: int, desc: str, unit: str = "it", enabled: bool = True, **options):
    """A tqdm bar on an interactive stderr; disabled when not a terminal (CI logs, pipes) or not ``enabled``.

    ``options`` go to ``tqdm`` (``unit_scale=True``, ...).  The bar is removed when it closes.
    """
    from tqdm import tqdm

    return tqdm(total=total, desc=desc, unit=unit, file=sys.stderr, leave=False,
                disable=not (enabled and sys.stderr.isatty()), **options)


def track(items: Iterable[T], desc: str, unit: str = "it", enabled: bool = True) -> Iterator[T]:
    """``items``, one at a time, advancing a :func:`progress` bar (its length from ``len(items)``).

    For loops over claims, members or sweeps: ``for claim in track(claims, "claims"): ...``.
    """
    items = list(items)
    with progress(len(items), desc, unit, enabled) as bar:
        for item in items:
            yield item
            bar.update()


@contextlib.contextmanager
def step_progress(total: int, desc: str, enabled: bool = True) -> Iterator[Callable[[int], None] | None]:
    """A bar over ``total`` run-steps: yields a thread-safe ``tick(n)``, or ``None`` when the bar is off.

    The engine calls it once per chunk of control steps of each block of runs
    (:attr:`bench.loop.Setup.tick`), so the bar costs nothing per step.
    """
    if not (enabled and sys.stderr.isatty()):
        yield None
        return
    lock = threading.Lock()
    with progress(total, desc, "run-step", unit_scale=True) as bar:
        def tick(n: int) -> None:
            with lock:
                bar.update(n)

        yield tick
