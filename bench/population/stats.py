"""Statistics in the population member's unit: seeds aggregated within a member first.

A member (one vehicle in one scenario) is the unit of replication; its seeds
differ only in sensor noise and are repeated measurements of it
(``docs/populations.md``).  :func:`member_means` reduces a tidy table to one
value per member, method and index, the table paired tests and intervals
should be computed on (N = the number of members).
"""

from __future__ import annotations

from collections.abc import Sequence

import pandas as pd

__all__ = ["MEMBER_KEYS", "member_means"]

MEMBER_KEYS = ("member", "signal", "metric", "unit")
"""The columns that identify one member's value of one index."""


def member_means(table: pd.DataFrame, by: Sequence[str] = ("plant", "guidance", "controller", "estimator"),
                 ) -> pd.DataFrame:
    """One row per group ``by``, member and index: the mean over the member's ok seeds.

    Parameters
    ----------
    table : DataFrame
        A tidy table (:func:`bench.metrics.compute_metrics` or a population's),
        with a ``member`` column (0 for every run outside a population).
    by : sequence of str
        Columns identifying a method (and any other grouping, e.g. ``gains``);
        those absent from ``table`` are ignored.

    Returns
    -------
    DataFrame
        Columns ``by``, ``member``, ``signal``, ``metric``, ``unit``, ``value``
        (mean over the member's seeds whose run status is ``ok``; NaN when none
        is), ``seeds`` (runs of the member) and ``seeds_ok``.
    """
    keys = [k for k in by if k in table.columns] + list(MEMBER_KEYS)
    ok = table["status"] == "ok"
    work = table.assign(_ok=ok, _v=table["value"].where(ok))
    grouped = work.groupby(keys, sort=False, dropna=False)
    out = grouped["_v"].mean().rename("value").to_frame()
    out["seeds"] = grouped["_ok"].size()
    out["seeds_ok"] = grouped["_ok"].sum().astype(int)
    return out.reset_index()
