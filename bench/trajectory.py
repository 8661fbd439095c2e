"""The result of a batched simulation: every logged signal plus per-run status."""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np
import pandas as pd

CORE_SIGNALS = (
    "z", "z_ref", "theta", "theta_ref", "delta_s", "delta_cmd", "w", "q",
    "z_meas", "theta_meas", "q_meas", "z_e_hat", "z_e_dot_hat", "theta_e_hat",
    "theta_e_dot_hat", "alpha", "ballast_mass",
)
"""Signals every simulation logs (SI units, radians), each of shape ``(B, n)``.

``delta_s`` is the applied elevator (after saturation and rate limit) held
over ``[t_k, t_k + h)``; ``delta_cmd`` the controller's command; ``alpha`` the
true attack angle ``atan2(w, u)``; ``ballast_mass`` the tank's water (kg).
Plug-in internals follow as ``guidance.<name>``, ``controller.<name>``,
``est_depth.<name>`` and ``est_pitch.<name>``."""

STATUS_OK = "ok"
STATUS_DIVERGED = "diverged"


@dataclasses.dataclass
class Trajectory:
    """Logged closed-loop signals of ``B`` runs, like SciPy's ``OdeResult``.

    Attributes
    ----------
    t : ndarray, shape (n,)
        Logged control instants (s).
    signals : dict of str to ndarray, shape (B, n)
        Logged signals (see :data:`CORE_SIGNALS`); ``NaN`` after a run diverged.
    seeds : ndarray, shape (B,)
        Seed index of each run (common random numbers).
    status : ndarray of str, shape (B,)
        ``"ok"`` or ``"diverged"``.
    message : list of str
        Human-readable reason per run.
    t_fail : ndarray, shape (B,)
        Time of divergence (s), ``NaN`` for runs that stayed sane.
    meta : dict
        Labels and settings (plant, guidance, controller, estimator, scenario,
        ``h``, ``dt``, ``log_every``, ``final_window``, ``duration``).
    """

    t: np.ndarray
    signals: dict[str, np.ndarray]
    seeds: np.ndarray
    status: np.ndarray
    message: list[str]
    t_fail: np.ndarray
    meta: dict[str, Any]

    @property
    def batch(self) -> int:
        """Number of runs ``B``."""
        return len(self.seeds)

    @property
    def success(self) -> np.ndarray:
        """Boolean mask of runs that stayed within the envelope."""
        return self.status == STATUS_OK

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self.signals[name]
        except KeyError:
            raise KeyError(
                f"no logged signal {name!r}; logged ones are {sorted(self.signals)}"
            ) from None

    def run(self, i: int) -> Trajectory:
        """The sub-trajectory of run ``i`` (a batch of one)."""
        sl = slice(i, i + 1)
        return Trajectory(
            t=self.t,
            signals={k: v[sl] for k, v in self.signals.items()},
            seeds=self.seeds[sl],
            status=self.status[sl],
            message=self.message[sl],
            t_fail=self.t_fail[sl],
            meta=dict(self.meta),
        )

    def to_frame(self) -> pd.DataFrame:
        """Long table: one row per run and logged instant, SI units and radians.

        Columns ``run, seed, t`` then every logged signal.
        """
        b, n = self.batch, len(self.t)
        data: dict[str, np.ndarray] = {
            "run": np.repeat(np.arange(b), n),
            "seed": np.repeat(self.seeds, n),
            "t": np.tile(self.t, b),
        }
        for key, value in self.signals.items():
            flat = value.reshape(-1)  # run-major: a copy of the time-major logs, except for one run
            data[key] = flat.copy() if np.shares_memory(flat, value) else flat
        return pd.DataFrame(data, copy=False)  # the frame owns fresh arrays: no second copy
