"""Two-objective Pareto tools: non-dominated masks, dominance and hypervolume (both objectives minimised).

Pure NumPy, no optimiser: the fronts' tests, the report and the selection rule use them.
"""

from __future__ import annotations

import numpy as np

HV_REFERENCE = (10.0, 10.0)
"""Reference point of the hypervolume: depth AAE 10 cm, slew rate 10 deg/s (docs/tuning.md, fixed before
any run)."""


def dominates(a: np.ndarray, b: np.ndarray) -> bool:
    """True when point ``a`` is no worse than ``b`` in every objective and better in one."""
    return bool(_dominance(np.atleast_2d(a), np.atleast_2d(b))[0, 0])


def nondominated(points: np.ndarray) -> np.ndarray:
    """Boolean mask of the non-dominated rows of ``points`` ``(n, m)``; NaN rows are dominated.

    Of identical rows only the first is kept.
    """
    p = np.asarray(points, float)
    finite = np.all(np.isfinite(p), axis=1)
    keep = finite.copy()
    for i in np.flatnonzero(finite):
        weakly = np.all(p <= p[i], axis=1) & finite
        strictly = weakly & np.any(p < p[i], axis=1)
        earlier_copy = np.all(p[:i] == p[i], axis=1).any()
        keep[i] = not strictly.any() and not earlier_copy
    return keep


def _dominance(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``out[i, j]``: row ``i`` of ``a`` ``(n, m)`` dominates row ``j`` of ``b`` ``(k, m)`` (NaN: never)."""
    a, b = np.asarray(a, float)[:, None, :], np.asarray(b, float)[None, :, :]
    return np.all(a <= b, axis=2) & np.any(a < b, axis=2)


def dominated_by_front(point: np.ndarray, front: np.ndarray) -> int:
    """How many rows of ``front`` dominate ``point``."""
    point = np.asarray(point, float)
    front = np.asarray(front, float).reshape(-1, point.size)
    return int(_dominance(front, point[None, :]).sum())


def hypervolume(points: np.ndarray, reference: tuple[float, float] = HV_REFERENCE) -> float:
    """Area dominated by ``points`` ``(n, 2)`` and bounded by ``reference`` (points beyond it add nothing).

    Sweep in increasing ``f1``: each point that lowers the best ``f2`` so far adds the strip
    ``(ref1 - f1) x (best f2 - f2)``.
    """
    p = np.asarray(points, float).reshape(-1, 2)
    p = p[np.all(np.isfinite(p), axis=1) & np.all(p < np.asarray(reference), axis=1)]
    area, best_f2 = 0.0, float(reference[1])
    for f1, f2 in p[np.lexsort((p[:, 1], p[:, 0]))]:
        if f2 < best_f2:
            area += (reference[0] - f1) * (best_f2 - f2)
            best_f2 = float(f2)
    return float(area)


def coverage(a: np.ndarray, b: np.ndarray) -> float:
    """Share of the rows of ``b`` dominated by at least one row of ``a`` (Zitzler's C(A, B))."""
    b = np.asarray(b, float)
    if len(b) == 0:
        return float("nan")
    a = np.asarray(a, float).reshape(-1, b.shape[1])
    return float(np.mean(_dominance(a, b).any(axis=0)))
