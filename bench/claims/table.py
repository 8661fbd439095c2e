"""The verdict table of checked claims: as a DataFrame, as Markdown and as JSON."""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from pathlib import Path

import pandas as pd

from bench.claims.run import CaseResult, check_file
from bench.claims.schema import DEFAULT_FILE

COLUMNS = ("claim", "plant", "gains", "source", "source says", "metric", "test", "N", "effect [interval]",
           "adjusted p", "verdict", "expected", "matches", "reason")
SHOWN = ("claim", "plant", "gains", "source says", "metric", "N", "effect [interval]", "adjusted p",
         "verdict", "expected", "matches")
"""The columns of the Markdown table (source and reason are given per claim below it)."""


def _num(x: float) -> str:
    if x is None:
        return "-"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    return f"{x:.3g}"


def effect_text(r: CaseResult) -> str:
    """The deciding cell's effect with its interval and unit (``-`` when skipped, ``never`` when
    no member of the cell has the time at all)."""
    c = r.shown
    if c is None:
        return "-"
    if c.n == 0:
        return "never" if "never" in c.note or not r.cells else "undefined"
    unit = "share" if r.claim.test == "share" else r.claim.unit
    if r.claim.deterministic or c.low == c.high:
        return f"{_num(c.effect)} {unit}"
    return f"{_num(c.effect)} [{_num(c.low)}, {_num(c.high)}] {unit}"


def shown_p(p_adjusted: dict | None, verdict: str) -> float | None:
    """The adjusted p of the verdict's kind (the smallest one for ``inconclusive``)."""
    if not p_adjusted:
        return None
    return p_adjusted[verdict] if verdict in p_adjusted else min(p_adjusted.values())


def _says(text: str, width: int = 90) -> str:
    return text if len(text) <= width else text[: width - 1].rstrip() + "…"


def verdict_table(results: list[CaseResult], short: bool = True) -> pd.DataFrame:
    """One row per claim and case: what the source says, the effect, adjusted p, verdict, expected."""
    return _frame(records(results), short)


def _frame(items: list[dict], short: bool = True) -> pd.DataFrame:
    rows = [{
        "claim": i["claim"], "plant": i["plant"], "gains": i["gains"], "source": i["source"],
        "source says": _says(i["sentence"]) if short else i["sentence"], "metric": i["metric"],
        "test": i["test"], "N": i.get("members", "-"), "effect [interval]": i["effect_text"],
        "adjusted p": ("-" if i["p_adjusted"] is None or i["test"] == "inequality"
                       else _num(float(shown_p(i["p_adjusted"], i["verdict"])))),
        "verdict": i["verdict"], "expected": i["expected"], "matches": "yes" if i["matches"] else "NO",
        "reason": i["reason"],
    } for i in items]
    return pd.DataFrame(rows, columns=list(COLUMNS))


def _md_row(values) -> str:
    return "| " + " | ".join(str(v).replace("|", "\\|").replace("\n", " ") for v in values) + " |"


def markdown_table(frame: pd.DataFrame) -> str:
    """A DataFrame as a GitHub Markdown table."""
    lines = [_md_row(frame.columns), _md_row(["---"] * len(frame.columns))]
    lines += [_md_row(row) for row in frame.itertuples(index=False)]
    return "\n".join(lines)


def verdict_markdown(results: list[CaseResult], title: str = "Claims") -> str:
    """The verdict table and, per case, every cell that was judged (Markdown)."""
    frame = verdict_table(results)[list(SHOWN)]
    out = [f"# {title}", "", "N is the number of population members (vehicle x scenario; seeds are averaged "
           "within a member). Verdicts and the Holm correction over each claim's own cases: "
           "docs/claims.md.", "", markdown_table(frame), "", "## Claims and cells", ""]
    seen = set()
    for r in results:
        if r.claim.id not in seen:
            seen.add(r.claim.id)
            out += [f"### {r.claim.id}", "", f"> {r.claim.sentence}", "", f"Source: {r.claim.source}. "
                    f"Metric {r.claim.signal}.{r.claim.index} [{r.claim.unit}], "
                    f"{r.claim.direction} is better; "
                    f"test {r.claim.test}, alpha {r.claim.alpha:g}, min_effect {r.claim.min_effect:g}.", ""]
        out.append(f"- **{r.plant} / gains={r.gains}: {r.verdict}** (expected {r.expected}), "
                   f"N = {r.members} members. {r.reason}")
        if r.ranking:
            out.append(f"  - {r.ranking}")
        for c in r.cells:
            p = ", ".join(f"p({k}) = {_num(v)}" for k, v in c.p.items())
            note = f"; {c.note}" if c.note else ""
            out.append(f"  - {c.label}: {_num(c.effect)} [{_num(c.low)}, {_num(c.high)}], N = {c.n}, "
                       f"{c.verdict(r.claim.alpha)} alone ({p}){note}")
        if r.figure:
            out.append(f"  - critical-difference diagram: `{r.figure}`")
    return "\n".join(out) + "\n"


def records(results: list[CaseResult]) -> list[dict]:
    """Every case with its cells as plain data (non-finite numbers as strings), as in ``claims.json``."""
    def num(x):
        return None if x is None else (x if math.isfinite(x) else str(x))

    def nums(d):
        return None if d is None else {k: num(v) for k, v in d.items()}

    items = []
    for r in results:
        items.append({
            "claim": r.claim.id, "plant": r.plant, "gains": r.gains, "source": r.claim.source,
            "sentence": r.claim.sentence, "metric": f"{r.claim.signal}.{r.claim.index}", "unit": r.claim.unit,
            "test": r.claim.test, "alpha": r.claim.alpha, "min_effect": r.claim.min_effect,
            "members": r.members, "p": nums(r.p), "p_adjusted": nums(r.p_adjusted), "verdict": r.verdict,
            "expected": r.expected, "matches": r.matches, "reason": r.reason, "figure": r.figure,
            "ranking": r.ranking, "configurations": r.configs, "effect_text": effect_text(r),
            "cells": [{"label": c.label, "effect": num(c.effect), "low": num(c.low), "high": num(c.high),
                       "n": c.n, "p": nums(c.p), "note": c.note} for c in r.cells],
        })
    return items


def verdict_json(results: list[CaseResult]) -> str:
    """:func:`records` as JSON text (the ``claims.json`` file)."""
    return json.dumps(records(results), indent=1)


def stored_table(path: str | Path) -> tuple[pd.DataFrame, str]:
    """The verdict table of a stored ``claims.json`` (nothing is simulated), as a DataFrame and Markdown.

    For reports: ``stored_table("results/reference/claims/claims.json")``.
    """
    frame = _frame(json.loads(Path(path).read_text(encoding="utf-8")))
    return frame, markdown_table(frame[list(SHOWN)])


def claims_table(files: Sequence[str | Path] | None = None, fast: bool = False,
                 out: Path | None = None, jobs: int | None = None) -> tuple[pd.DataFrame, str]:
    """Check claims files and return the verdict table as a DataFrame and as a Markdown table.

    For reports (e.g. the ``table2`` report).  ``files`` defaults to
    ``conf/claims/qu2025.yaml``; ``out`` is the folder for diagrams and the run cache;
    ``jobs`` the worker processes (default: the usable cores; the verdicts do not depend on it).
    """
    results: list[CaseResult] = []
    for path in files or [DEFAULT_FILE]:
        results += check_file(path, fast=fast, out=out, jobs=jobs)
    frame = verdict_table(results)
    return frame, markdown_table(frame[list(SHOWN)])
