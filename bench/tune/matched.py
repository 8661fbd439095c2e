"""Matched-effort comparisons read from the frozen fronts (for reports and the claims ledger).

:func:`matched_effort_table` gives, for one effort level, every pair's
selected set (the rule of :func:`bench.tune.selection.select`: least tuning
depth AAE at a tuning slew rate <= the level) with its evaluation indices
(mean and std over the evaluation seeds 0-9).  :func:`matched_effort_samples`
gives one pair's per-seed evaluation depth AAE and slew rate at a level, the
samples a claim at matched effort tests (seeds aggregated by the caller as it
aggregates any other run).  Both read data only; nothing is simulated.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from bench.tune.objectives import EVAL_COLUMNS
from bench.tune.selection import FRONTS_DIR, front_path, load_front, select

PLANTS = ("remus100", "qu_prototype")
"""The plants with fronts."""


def available_fronts(root: Path = FRONTS_DIR, plants: Sequence[str] = PLANTS) -> list[tuple[str, str, str]]:
    """``(plant, guidance, controller)`` of every front file under ``root``."""
    out = []
    for plant in plants:
        for path in sorted((Path(root) / plant).glob("*.yaml")):
            g, c = path.stem.split("-", 1)
            out.append((plant, g, c))
    return out


def _row(front: dict[str, Any], point: dict[str, Any], effort: float | None) -> dict[str, Any]:
    ev = point["evaluation"]
    row: dict[str, Any] = {"plant": front["plant"], "guidance": front["guidance"],
                           "controller": front["controller"], "effort_level": effort}
    row.update({k: v for k, v in point["tuning"].items()})
    for name in EVAL_COLUMNS:
        row[name] = ev.get(name)
        if f"{name}_std" in ev:
            row[f"{name}_std"] = ev[f"{name}_std"]
    for group in ("guidance", "controller"):
        for k, v in (point.get(group) or {}).items():
            row[f"{group}.{k}"] = v
    return row


def matched_effort_table(effort: float, fronts: Mapping[tuple[str, str, str], dict[str, Any]] | None = None,
                         root: Path = FRONTS_DIR) -> pd.DataFrame:
    """One row per plant and pair: the set selected at ``effort`` (deg/s) and its evaluation indices.

    Columns: ``plant, guidance, controller, effort_level, level_met, front_index``, the tuning
    objectives, the evaluation columns (:data:`bench.tune.objectives.EVAL_COLUMNS`, with ``_std``),
    and the selected parameters (``guidance.<name>``, ``controller.<name>``).
    """
    rows = []
    for front in _fronts(fronts, root).values():
        if not front["points"]:
            continue
        point = select(front, effort)
        rows.append({**_row(front, point, effort), "level_met": point["level_met"],
                     "front_index": point["index"]})
    return pd.DataFrame(rows)


def paper_table(fronts: Mapping[tuple[str, str, str], dict[str, Any]] | None = None,
                root: Path = FRONTS_DIR) -> pd.DataFrame:
    """The paper sets' tuning objectives and evaluation indices, one row per plant and pair."""
    return pd.DataFrame([_row(front, front["paper"], None) for front in _fronts(fronts, root).values()])


def load_fronts(root: Path = FRONTS_DIR) -> dict[tuple[str, str, str], dict[str, Any]]:
    """Every front under ``root``, keyed by ``(plant, guidance, controller)``."""
    return {k: load_front(front_path(*k, root)) for k in available_fronts(root)}


def _fronts(fronts: Mapping[tuple[str, str, str], dict[str, Any]] | None,
            root: Path) -> Mapping[tuple[str, str, str], dict[str, Any]]:
    """``fronts`` as given (already read), or every front under ``root``."""
    return load_fronts(root) if fronts is None else fronts


def matched_effort_samples(plant: str, guidance: str, controller: str, effort: float,
                           root: Path = FRONTS_DIR) -> dict[str, np.ndarray]:
    """Per evaluation seed (0-9) depth AAE (cm) and slew rate (deg/s) of the set selected at ``effort``."""
    point = select(load_front(front_path(plant, guidance, controller, root)), effort)
    ev = point["evaluation"]
    return {"depth_aae_cm": np.array(ev["seeds_depth_aae_cm"], float),
            "slew_deg_s": np.array(ev["seeds_slew_deg_s"], float)}
