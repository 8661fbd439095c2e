"""Tables for people: methods side by side (:func:`pivot`) and summaries as the command line prints them.

:func:`bench.run` returns a *tidy* metrics table (one row per run, signal and
metric; :func:`bench.compute_metrics`).  That is the right shape to store and
to filter; to compare methods, :func:`pivot` puts them in columns::

    import bench
    _, a = bench.run(guidance="proposed", controller="proposed", seeds=5)
    _, b = bench.run(guidance="alos", controller="adrc", seeds=5)
    bench.pivot(pd.concat([a, b]))       # rows: indices; columns: methods; cells: mean over seeds
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd

from bench.metrics import HEADLINE, TIME_UNITS, summarise

METHOD_COLUMNS = ("guidance", "controller")
"""The tidy table's columns that name a method."""


def _method(frame: pd.DataFrame) -> pd.Series:
    names = [frame[c].astype(str).str.split("[").str[0] for c in METHOD_COLUMNS]
    return names[0] + " + " + names[1]


def pivot(table: pd.DataFrame, stat: str = "mean", columns: Sequence[str] = ("plant",),
          indices: str | Sequence[tuple[str, str]] = "headline") -> pd.DataFrame:
    """Methods side by side: one row per index, one column per method (and plant, when several).

    Parameters
    ----------
    table : pandas.DataFrame
        A tidy metrics table (:func:`bench.run`, :func:`bench.compute_metrics`,
        a sweep's ``sweep_metrics.parquet``), possibly of several methods.
    stat : {"mean", "std", "min", "max", "ok_runs", "runs"}
        Which statistic over the seeds (ok runs) a cell holds.
    columns : sequence of str
        Tidy-table columns that split the methods further when they take more
        than one value (default the plant); e.g. ``("plant", "scenario")``.
    indices : "headline", "all" or sequence of (signal, metric)
        Which rows: the Table 2 indices (default), every index, or a list.

    Returns
    -------
    pandas.DataFrame
        Index ``(signal, metric, unit)``; columns the method labels
        ``guidance + controller`` (a MultiIndex with the varying ``columns``
        first).  A time no ok run met is ``NaN`` here; :func:`bench.summarise`
        calls it "never".
    """
    if stat not in ("mean", "std", "min", "max", "ok_runs", "runs"):
        raise ValueError(f"stat={stat!r}: choose one of mean, std, min, max, ok_runs, runs")
    frame = table.assign(method=_method(table))
    split = [c for c in columns if c in frame and frame[c].nunique() > 1]
    summary = summarise(frame, by=[*split, "method"])
    if indices == "headline":
        wanted = [(s, m) for s, m, _ in HEADLINE]
    elif indices == "all":
        wanted = list(dict.fromkeys(zip(summary["signal"], summary["metric"])))
    else:
        wanted = [tuple(i) for i in indices]
    summary = summary[[(s, m) in set(wanted) for s, m in zip(summary["signal"], summary["metric"])]]
    wide = summary.pivot(index=["signal", "metric", "unit"], columns=[*split, "method"], values=stat)
    order = {k: i for i, k in enumerate(wanted)}
    wide = wide.iloc[sorted(range(len(wide)), key=lambda i: order[wide.index[i][:2]])]
    seen = list(dict.fromkeys(zip(*(summary[c] for c in (*split, "method")))))
    wide = wide[[c[0] for c in seen] if not split else seen]
    wide.columns.name = None
    return wide


def summary_text(summary: pd.DataFrame) -> pd.DataFrame:
    """A :func:`bench.summarise` table with its numbers formatted as the command line prints them.

    Four significant digits; a time no ok run met is ``never`` (as in the
    ``note`` column), any other missing value ``n/a``.
    """
    out = summary.copy()
    timing = out["unit"].isin(TIME_UNITS).to_numpy()
    for col in ("mean", "std", "min", "max"):
        out[col] = [("never" if t else "n/a") if np.isnan(v) else f"{v:.4g}"
                    for v, t in zip(out[col].to_numpy(float), timing)]
    return out
