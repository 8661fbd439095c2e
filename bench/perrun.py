"""Per-run hyper-parameters: a scalar for the whole batch or one value per run.

Every tunable hyper-parameter of a plug-in (the names in its ``tunable``
class variable) accepts a number or an array of shape ``(B,)``, so that a
population of candidate gains runs as one batch (:mod:`bench.tune`).  Run
``i`` of a batch with an array parameter equals, bit for bit, the run alone
with the scalar ``value[i]``; :func:`bench.checks.per_run.check_per_run_params`
tests it.  Two rules make that hold:

* a scalar stays a Python float and an array stays an array, and ``step``
  uses the same elementwise numpy operations on both (``+ - * /``, ``sqrt``
  and comparisons are correctly rounded, so scalar and array operands give
  the same bits);
* gains derived in ``reset`` through a library function (``expm1``,
  ``expm``) are computed one run at a time with the same function as the
  scalar case (:func:`elementwise`), never with a different vectorised
  implementation.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

Value = float | np.ndarray
"""A validated hyper-parameter: a float, or a float64 array of shape ``(B,)``."""


def per_run(owner: str, name: str, value: Any, batch: int, *, minimum: float = 0.0,
            inclusive: bool = False) -> Value:
    """Validate a hyper-parameter given as a number or one number per run.

    Parameters
    ----------
    owner : str
        The plug-in, for the error message (e.g. ``"pd controller"``).
    name : str
        The parameter's name, for the error message.
    value : float or array_like
        A number, or an array of shape ``(batch,)``.
    batch : int
        Number of runs ``B``.
    minimum : float, default 0.0
        Lower bound of the valid range.
    inclusive : bool, default False
        Whether ``minimum`` itself is valid (``kd >= 0``) or not (``kp > 0``).

    Returns
    -------
    float or ndarray
        A float for a scalar, else a fresh float64 array of shape ``(batch,)``.

    Raises
    ------
    ValueError
        Naming the parameter: not a number, wrong shape, not finite or out of range.
    """
    try:
        arr = np.array(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{owner}: {name} must be a number or an array of shape ({batch},), "
                         f"got {value!r}") from None
    if arr.ndim != 0 and arr.shape != (batch,):
        raise ValueError(f"{owner}: {name} must be a number or an array of shape ({batch},) "
                         f"(one value per run), got an array of shape {arr.shape}")
    bad = ~np.isfinite(arr) | ((arr < minimum) if inclusive else (arr <= minimum))
    if np.any(bad):
        wanted = ("a positive finite number" if minimum == 0 and not inclusive
                  else f"a finite number {'>=' if inclusive else '>'} {minimum:g}")
        first = int(np.flatnonzero(bad)[0]) if arr.ndim else 0
        shown = repr(value) if arr.ndim == 0 else f"{float(arr[first])!r} (run {first})"
        raise ValueError(f"{owner}: {name} must be {wanted}, got {shown}")
    return float(arr) if arr.ndim == 0 else arr


def elementwise(fn: Callable[..., float], *values: Value) -> Value:
    """``fn`` applied to scalars, or run by run when any argument is an array.

    Used for gains derived in ``reset`` with a library function, so that an
    array run gets exactly the scalar run's bits.
    """
    if all(np.ndim(v) == 0 for v in values):
        return fn(*(float(v) for v in values))
    n = max(np.size(v) for v in values)
    columns = [np.broadcast_to(np.asarray(v, dtype=float), (n,)) for v in values]
    return np.array([fn(*(float(c[i]) for c in columns)) for i in range(n)])


def radians(owner: str, name: str, value: Any, batch: int) -> Value:
    """An optional positive angle in degrees as radians: ``inf`` for ``None``."""
    if value is None:
        return math.inf
    deg = per_run(owner, name, value, batch)
    return elementwise(math.radians, deg)


def saturate(x: Value, limit: Value) -> Value:
    """``np.clip(x, -limit, limit)``, bit for bit (NaN kept), at a fraction of its cost per call.

    ``np.clip`` dispatches through several Python layers; on the few-run
    arrays of a plug-in's ``step`` that costs about three times the two
    ufuncs it amounts to (``np.minimum(np.maximum(x, -limit), limit)``,
    numpy's own definition of clip).  ``limit`` is positive (a scalar, ``inf``
    or one value per run).
    """
    return np.minimum(np.maximum(x, -limit), limit)


def columns(*values: Value) -> np.ndarray:
    """Coefficients as the rows of one C-contiguous float64 array ``(len(values), W)`` for a compiled step.

    ``W`` is 1 when every value is a scalar, else the length ``B`` of the per-run ones (a scalar
    is repeated along its row).  The values are copied unchanged, so a kernel that reads column
    ``b`` (or 0 when ``W`` is 1) computes with the same bits as numpy broadcasting them.
    """
    width = max(np.size(v) for v in values)
    return np.stack([np.broadcast_to(np.asarray(v, dtype=np.float64).reshape(-1), (width,)) for v in values])
