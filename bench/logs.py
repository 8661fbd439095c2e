"""Log storage of the closed loop and the selection of logged signals.

Logs are preallocated time-major, ``(signal, instant, run)``, and written in
place by the step kernels and the plug-ins; the ``(B, n)`` arrays a
:class:`~bench.trajectory.Trajectory` holds are transposed views of that store
(Fortran-ordered), so nothing is copied.  ``simulate(log=...)`` selects the
signals (:data:`LOG_PRESETS` or a list of names), ``log_every`` decimates and
``log_dtype`` (one of :data:`LOG_DTYPES`) may halve the memory.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

__all__ = ["LOG_DTYPES", "LOG_PRESETS", "METRIC_SIGNALS", "Logs", "select_signals"]

METRIC_SIGNALS = ("z", "z_ref", "theta", "theta_ref", "delta_s", "z_e_hat", "theta_e_hat")
"""The signals :func:`bench.metrics.compute_metrics` reads (``log="metrics"``)."""

LOG_PRESETS = {"all": None, "metrics": METRIC_SIGNALS, "none": ()}
"""Named signal selections for ``simulate(log=...)`` (``None`` = every signal)."""

LOG_DTYPES = (np.dtype(np.float64), np.dtype(np.float32))
"""The storage types ``simulate(log_dtype=...)`` accepts (the types the compiled kernels write)."""


def select_signals(log, available: Sequence[str]) -> list[str]:
    """Resolve ``simulate(log=...)`` to logged names, in the canonical order of ``available``.

    Raises
    ------
    ValueError
        For an unknown preset or signal name (the message lists the valid ones).
    """
    if log is None:
        return list(available)
    if isinstance(log, str):
        if log not in LOG_PRESETS:
            raise ValueError(
                f"unknown log preset {log!r}; valid ones are {sorted(LOG_PRESETS)} "
                "or a sequence of signal names"
            )
        wanted = LOG_PRESETS[log]
        if wanted is None:
            return list(available)
    else:
        wanted = list(log)
    unknown = sorted({str(n) for n in wanted} - set(available))
    if unknown:
        raise ValueError(f"cannot log unknown signals {unknown}; valid ones are {list(available)}")
    wanted = set(wanted)
    return [n for n in available if n in wanted]


class Logs:
    """The logs of a block of runs: time-major rows of one store, written in place.

    ``store`` has shape ``(n_signals, n_log, b)`` (a view of the batch's
    store); row ``j``, ``store[:, j, :]``, receives instant ``j`` of every
    signal, contiguous over the runs, straight from the kernels and the
    plug-ins.  ``spare`` is a row of the store's dtype the kernels get at
    instants that are not logged (they write nothing to it).
    """

    def __init__(self, store: np.ndarray, names: Sequence[str]) -> None:
        self.store = store
        self.slot = {name: i for i, name in enumerate(names)}
        self.spare = np.empty((1, store.shape[2]), dtype=store.dtype)

    def slots(self, names: Sequence[str]) -> np.ndarray:
        """Rows of ``names`` in the store (-1 for a signal that is not logged)."""
        return np.array([self.slot.get(n, -1) for n in names], dtype=np.int64)

    def row(self, j: int) -> np.ndarray:
        """The store's row of logged instant ``j``, shape ``(n_signals, b)``."""
        return self.store[:, j, :]

    def finish(self, j_end: int) -> None:
        """Instants never reached (every run failed before them) become NaN."""
        self.store[:, j_end:, :] = np.nan
