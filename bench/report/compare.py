"""Two sweeps side by side: ``depthbench-report A B --compare``.

Each folder is read as its own sweep (:func:`bench.report.data.load_jobs`),
and its rows are identified by the columns that tell *its* jobs apart
(:func:`bench.report.data.row_keys`).  A row of A and a row of B *match* when
they agree on every column either sweep uses to tell its rows apart (at least
guidance, controller and plant; a column only one sweep varies is read from
the other sweep's configurations, e.g. its constant ``gains``), and each is
the only such row in its sweep.  For matched rows the
Table 2 indices are paired seed by seed (the same seed index means the same
noise: common random numbers) and the difference ``B - A`` is summarised: its
mean, its standard deviation over the pairs, the number of pairs, and in how
many pairs B is lower (every Table 2 index is better when lower).  Rows
without a match are listed, not dropped silently.

Written into the output folder: ``compare.md`` (the page), ``compare.csv``
(the paired differences) and ``stacked.csv`` (both sweeps' summary tables
with a ``sweep`` column).
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pandas as pd

from bench.metrics import HEADLINE
from bench.report import tables
from bench.report.data import Job, load_jobs, results_table
from bench.report.data import _value as job_value
from bench.results import write_text


def sweep_names(folders: Sequence[Path]) -> list[str]:
    """Short, distinct names for the sweeps: the folder names, or ``A``/``B`` when those coincide."""
    names = [f.name or str(f) for f in folders]
    return names if len(set(names)) == len(names) else [chr(ord("A") + i) for i in range(len(folders))]


def _load(folder: Path) -> tuple[pd.DataFrame, list[str], list[Job]]:
    jobs = load_jobs([folder])
    results, keys = results_table(jobs)
    return results, keys, jobs


def _with_keys(results: pd.DataFrame, jobs: Sequence[Job], keys: Sequence[str]) -> pd.DataFrame:
    """``results`` with a ``key:`` column for each of ``keys`` it lacks (its jobs' values of them)."""
    out = results.copy()
    for key in keys:
        if f"key:{key}" not in out:
            out[f"key:{key}"] = out["row"].map({i: job_value(j, key) for i, j in enumerate(jobs)})
    return out


def paired_differences(a: pd.DataFrame, b: pd.DataFrame, keys: Sequence[str]) -> tuple[pd.DataFrame,
                                                                                          list[str]]:
    """Per matched row and Table 2 index, the seed-paired difference ``B - A`` (see the module docstring).

    Returns the table and the descriptions of the rows that found no unique match.
    """
    cols = [f"key:{k}" for k in keys]
    rows_a = a.drop_duplicates("row").set_index("row")[cols]
    rows_b = b.drop_duplicates("row").set_index("row")[cols]
    ident_a = {r: tuple(v) for r, v in rows_a.iterrows()}
    ident_b = {r: tuple(v) for r, v in rows_b.iterrows()}
    unmatched: list[str] = []
    pairs: list[tuple[int, int, tuple]] = []
    for ra, ident in ident_a.items():
        in_b = [rb for rb, other in ident_b.items() if other == ident]
        in_a = [r for r, other in ident_a.items() if other == ident]
        if len(in_b) == 1 and len(in_a) == 1:
            pairs.append((ra, in_b[0], ident))
        else:
            unmatched.append(f"A row {_describe(keys, ident)}: {len(in_b)} candidate(s) in B")
    matched_b = {rb for _, rb, _ in pairs}
    unmatched += [f"B row {_describe(keys, ident)}: no unique match in A"
                  for rb, ident in ident_b.items() if rb not in matched_b]
    out = []
    for ra, rb, ident in pairs:
        for signal, metric, unit in HEADLINE:
            va = _by_seed(a, ra, signal, metric)
            vb = _by_seed(b, rb, signal, metric)
            both = va.index.intersection(vb.index)
            d = (vb[both] - va[both]).to_numpy(float)
            d = d[np.isfinite(d)]
            out.append({**dict(zip(keys, ident)), "index": f"{signal} {metric} [{unit}]",
                        "A mean": va.mean(), "B mean": vb.mean(),
                        "B - A mean": d.mean() if d.size else np.nan,
                        "B - A std": d.std(ddof=1) if d.size > 1 else np.nan,
                        "pairs": int(d.size), "B lower": int((d < 0).sum())})
    return pd.DataFrame(out), unmatched


def _by_seed(results: pd.DataFrame, row: int, signal: str, metric: str) -> pd.Series:
    sel = results[(results["row"] == row) & (results["signal"] == signal) & (results["metric"] == metric)
                  & (results["status"] == "ok")]
    return sel.groupby("seed")["value"].first()


def _describe(keys: Sequence[str], ident: tuple) -> str:
    return ", ".join(f"{k}={v}" for k, v in zip(keys, ident))


def _markdown(frame: pd.DataFrame) -> str:
    def cell(v) -> str:
        return f"{v:.4g}" if isinstance(v, float) else str(v)

    head = "| " + " | ".join(frame.columns) + " |\n|" + "---|" * len(frame.columns) + "\n"
    return head + "".join("| " + " | ".join(cell(v) for v in row) + " |\n"
                          for row in frame.itertuples(index=False))


def compare_report(folders: Sequence[str | Path], out: str | Path) -> Path:
    """Write the comparison of two sweeps into ``out`` and return the page's path."""
    if len(folders) != 2:
        raise ValueError(f"--compare takes exactly two folders, got {len(folders)}")
    paths = [Path(f) for f in folders]
    names = sweep_names(paths)
    (a, keys_a, jobs_a), (b, keys_b, jobs_b) = _load(paths[0]), _load(paths[1])
    keys = list(dict.fromkeys([*keys_a, *keys_b]))
    diff, unmatched = paired_differences(_with_keys(a, jobs_a, keys), _with_keys(b, jobs_b, keys), keys)
    out = Path(out)
    stacked = pd.concat([tables.to_csv_frame(tables.summary(r), k).assign(sweep=n)
                         for r, k, n in ((a, keys_a, names[0]), (b, keys_b, names[1]))], ignore_index=True)
    stacked = stacked[["sweep", *[c for c in stacked.columns if c != "sweep"]]]
    write_text(out / "stacked.csv", stacked.to_csv(index=False))
    write_text(out / "compare.csv", diff.to_csv(index=False))
    lines = [f"# Comparison: B = {names[1]} against A = {names[0]}", "",
             f"A: `{paths[0]}`; B: `{paths[1]}`. Rows matched on {', '.join(keys)}; each Table 2 index "
             "paired seed by seed (same seed index, same noise); differences B - A over the pairs "
             "(every index is better when lower; 'B lower': pairs where B is lower).", ""]
    lines += [_markdown(diff) if not diff.empty else "No row of A matches a row of B.", ""]
    if unmatched:
        lines += ["## Rows without a unique match", "", *[f"- {u}" for u in unmatched], ""]
    lines += ["Both sweeps' tables, stacked with a `sweep` column: `stacked.csv`; the differences: "
              "`compare.csv`.", ""]
    return write_text(out / "compare.md", "\n".join(lines))
