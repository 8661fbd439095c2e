"""Building a report folder from stored results (see :mod:`bench.report`)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import pandas as pd

from bench.report import page, tables
from bench.report.data import FORMATS, REPORT_DIR, Job, keys_of, load_jobs, results_table
from bench.report.html import write_html
from bench.results import write_table, write_text


def render_tables(results: pd.DataFrame, caption: str = "") -> dict[str, str | pd.DataFrame]:
    """The Markdown, LaTeX and CSV forms of a stored results table (``results.parquet``)."""
    return _render(tables.summary(results), keys_of(results), caption)


def _render(table: pd.DataFrame, keys: list[str], caption: str) -> dict[str, str | pd.DataFrame]:
    """The Markdown, LaTeX and CSV forms of a :func:`bench.report.tables.summary` table."""
    return {"md": tables.to_markdown(table, keys), "tex": tables.to_latex(table, keys, caption),
            "csv": tables.to_csv_frame(table, keys)}


def build_report(folder: str | Path | Sequence[str | Path], out: str | Path | None = None,
                 plots: bool = True, command: str | None = None,
                 formats: Sequence[str] = FORMATS, jobs: Sequence[Job] | None = None) -> Path:
    """Write the report of one results folder (or several, combined) and return its folder.

    Parameters
    ----------
    folder : path or sequence of paths
        Run or sweep folders written by ``depthbench``; every job (a folder
        holding ``metrics.parquet``) at or below them is read.
    out : path, optional
        Output folder; default ``<first folder>/report``.
    plots : bool
        Write the figures (off: tables and page only).
    formats : sequence of str
        Figure formats (default PNG and PDF).
    command : str, optional
        What produced the results, for the page (default: the ``depthbench-report`` call).
    jobs : sequence of Job, optional
        The jobs of ``folder`` already read (:func:`bench.report.data.load_jobs`), so that a
        caller that has them does not read them again; default: read here.

    Raises
    ------
    bench.report.NoResults
        When a folder holds no job results.
    """
    folders = [Path(folder)] if isinstance(folder, str | Path) else [Path(f) for f in folder]
    out = Path(out) if out is not None else folders[0] / REPORT_DIR
    jobs = list(jobs) if jobs is not None else load_jobs(folders)
    results, keys = results_table(jobs)
    write_table(results, out / "results", csv=False)
    title = ", ".join(f.name for f in folders)
    table = tables.summary(results)
    rendered = _render(table, keys, caption=f"Results {title}.")
    write_text(out / "table.md", rendered["md"])
    write_text(out / "table.tex", rendered["tex"])
    write_text(out / "table.csv", rendered["csv"].to_csv(index=False))
    written = []
    if plots:  # matplotlib is imported only for figures
        from bench.report import figures

        written = figures.all_figures(results, table, keys, jobs, out, formats)
    command = command or "depthbench-report " + " ".join(str(f) for f in folders)
    write_text(out / "report.md", page.render(f"Report: {title}", command, jobs, rendered["md"],
                                              written, out))
    write_html(out / "report.md")
    return out
