"""Misbehaving plug-ins for fault-injection tests: a PD controller that fails in one chosen run.

Importable by Hydra as ``_faulty.FaultyPD`` when ``tests/`` is on the path
(pytest puts it there).  Every run but ``run`` gets exactly the PD law.
"""

from __future__ import annotations

import numpy as np

from bench.plugin import Observation
from controllers.pd import PD

FAULTS = ("none", "nan", "diverge", "saturate", "raise")
"""What :class:`FaultyPD` does to its chosen run."""


class FaultyPD(PD):
    """The PD law, except in run ``run`` (its index in the batch), where it misbehaves.

    Parameters
    ----------
    fault : {"none", "nan", "diverge", "saturate", "raise"}
        ``nan``: commands NaN from ``t_fault`` on; ``diverge``: commands the
        PD law mirrored about its bias (positive feedback in pitch);
        ``saturate``: commands +1 rad throughout (clipped to the limit);
        ``raise``: raises ``RuntimeError`` at ``t_fault`` (a broken plug-in).
    run : int, default 2
        Index of the run that misbehaves.
    t_fault : float, default 3.0
        Time of the ``nan`` and ``raise`` faults (s).
    kp, kd, bias, bandwidth_tc, bandwidth_sigma
        The PD law's parameters (:class:`controllers.pd.PD`).
    """

    def __init__(self, fault: str = "none", run: int = 2, t_fault: float = 3.0, kp: float | None = None,
                 kd: float | None = None, bias: str | float = "trim", bandwidth_tc: float = 9.0,
                 bandwidth_sigma: float | None = None) -> None:
        super().__init__(kp=kp, kd=kd, bias=bias, bandwidth_tc=bandwidth_tc, bandwidth_sigma=bandwidth_sigma)
        if fault not in FAULTS:
            raise ValueError(f"fault must be one of {FAULTS}, got {fault!r}")
        self.fault = fault
        self.run = run
        self.t_fault = t_fault

    def step(self, t: float, obs: Observation) -> np.ndarray:
        delta = np.array(super().step(t, obs), dtype=float)
        if self.run >= delta.shape[0] or self.fault == "none":
            return delta
        if self.fault == "nan" and t >= self.t_fault:
            delta[self.run] = np.nan
        elif self.fault == "diverge":
            delta[self.run] = 2.0 * self.bias_ - delta[self.run]
        elif self.fault == "saturate":
            delta[self.run] = 1.0
        elif self.fault == "raise" and t >= self.t_fault:
            raise RuntimeError(f"injected failure at t = {t:.2f} s")
        return delta

