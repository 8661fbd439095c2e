"""Selecting a gain set from a frozen tracking-effort front (``gains=tuned``, ``tuned_effort=<deg/s>``).

The rule (docs/tuning.md, fixed before any front was computed): the front
point with the least tracking objective ``f1`` among those whose effort
objective ``f2`` is at most the level ``L``; when no point is that calm, the
least-effort point, with ``level_met: False``.  It reads the tuning
objectives only, never the evaluation.  Fronts are data, read with a
safe loader (:func:`bench.yamldata.load_data`).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import conf
from bench.yamldata import load_data

FRONTS_DIR = Path(conf.__file__).parent / "gains" / "fronts"
"""Where the fronts live, one folder per plant."""

DEFAULT_EFFORT = 3.0
"""Effort level of ``gains=tuned`` (mean elevator slew rate on the tuning set, deg/s)."""

MATCHED_EFFORTS = (1.0, 3.0, 10.0)
"""The effort levels of the matched-effort comparisons (deg/s)."""

F1, F2 = "f1_depth_aae_cm", "f2_slew_deg_s"


def front_path(plant: str, guidance: str, controller: str, root: Path = FRONTS_DIR) -> Path:
    """The file holding the front of one plant and pair."""
    return Path(root) / plant / f"{guidance}-{controller}.yaml"


def load_front(path: Path) -> dict[str, Any]:
    """Read a front document (data only), with a clear error when it is missing or malformed."""
    if not Path(path).is_file():
        raise FileNotFoundError(f"no tracking-effort front {path} (compute it with depthbench-tune --fronts, "
                                "docs/tuning.md)")
    data = load_data(Path(path).read_text(encoding="utf-8"))
    if not isinstance(data, dict) or not {"points", "paper", "provenance"} <= data.keys():
        raise ValueError(f"front {path} must hold the keys 'points', 'paper' and 'provenance'")
    return data


def select(front: dict[str, Any], effort: float = DEFAULT_EFFORT) -> dict[str, Any]:
    """The point of ``front`` the selection rule picks at effort level ``effort`` (deg/s).

    Returns the point (``guidance``, ``controller``, ``tuning``, ``evaluation``) with
    ``index`` (its position on the front, ordered by effort), ``effort_level`` and
    ``level_met``.

    Raises
    ------
    ValueError
        For a front without points or a level that is not a positive number.
    """
    effort = float(effort)
    if not effort > 0:
        raise ValueError(f"tuned_effort must be a positive number of deg/s, got {effort}")
    points = front["points"]
    if not points:
        pair = f"{front.get('guidance')}-{front.get('controller')}"
        raise ValueError(f"the front of {front.get('plant')} {pair} has no feasible point")
    calm = [i for i, p in enumerate(points) if p["tuning"][F2] <= effort]
    if calm:
        i = min(calm, key=lambda k: (points[k]["tuning"][F1], points[k]["tuning"][F2]))
    else:
        i = min(range(len(points)), key=lambda k: points[k]["tuning"][F2])
    return {**points[i], "index": i, "effort_level": effort, "level_met": bool(calm)}
