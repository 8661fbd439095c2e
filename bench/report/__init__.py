"""Table 2-style reports rebuilt from stored results: tables, figures and a report page.

``build_report(folder)`` reads the Parquet results of a run or sweep folder (or
several) and writes, into ``<folder>/report/`` by default:

- ``table.md``, ``table.tex`` (booktabs), ``table.csv``: the paper's Table 2 layout;
- ``results.parquet``: every job's long metric table with the report's row columns;
- figures as PNG and PDF (Fig. 4 and Fig. 3 styles, the differentiator, heat
  maps for a guidance × controller matrix, the seed spread);
- ``report.md``: the page tying them together with the setup, gains and versions.

Nothing is simulated.  The console script is ``depthbench-report``
(:mod:`bench.report.cli`); the sweep callback (``bench.callbacks``) calls
:func:`build_report` at the end of every multirun.
"""

from __future__ import annotations

from typing import Any

__all__ = ["NoResults", "build_report", "render_tables"]


def __getattr__(name: str) -> Any:
    """The package's names, imported on first use: reading results (``bench.report.data``, as the
    console's closing note does) does not import matplotlib with the figure modules."""
    if name in ("build_report", "render_tables"):
        from bench.report import build

        return getattr(build, name)
    if name == "NoResults":
        from bench.report.data import NoResults

        return NoResults
    raise AttributeError(f"module 'bench.report' has no attribute {name!r}")
