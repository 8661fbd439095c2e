"""Misbehaving plug-ins for fault-injection tests: a PD controller that fails in chosen runs.

Importable by Hydra as ``_faulty.FaultyPD`` when ``tests/`` is on the path
(pytest puts it there).  Every other run gets exactly the PD law.
"""

from __future__ import annotations

import numpy as np

from bench.plugin import Observation
from controllers.pd import PD

KINDS = ("nan", "diverge", "saturate", "raise")
"""The faults :class:`FaultyPD` can inject."""


def parse_faults(spec: str) -> dict[int, str]:
    """``"nan:1/diverge:2"`` -> ``{1: "nan", 2: "diverge"}``; ``"none"`` -> ``{}``."""
    if spec in ("", "none"):
        return {}
    faults = {}
    for item in spec.split("/"):
        kind, _, run = item.partition(":")
        if kind not in KINDS or not run.isdigit():
            raise ValueError(f"faults: expected kind:run with kind in {KINDS}, got {item!r}")
        faults[int(run)] = kind
    return faults


class FaultyPD(PD):
    """The PD law, except in the chosen runs (indices in the batch), where it misbehaves.

    Parameters
    ----------
    faults : str, default "none"
        ``kind:run`` items joined by ``/``.  Kinds: ``nan`` commands NaN from
        ``t_fault`` on; ``diverge`` commands the PD law mirrored about its
        bias (positive feedback in pitch); ``saturate`` commands +1 rad
        throughout (clipped to the limit); ``raise`` raises ``RuntimeError``
        at ``t_fault`` (a broken plug-in: the whole job fails).
    t_fault : float, default 3.0
        Time of the ``nan`` and ``raise`` faults (s).
    kp, kd, bias, bandwidth_tc, bandwidth_sigma
        The PD law's parameters (:class:`controllers.pd.PD`).
    """

    def __init__(self, faults: str = "none", t_fault: float = 3.0, kp: float | None = None,
                 kd: float | None = None, bias: str | float = "trim", bandwidth_tc: float = 9.0,
                 bandwidth_sigma: float | None = None) -> None:
        super().__init__(kp=kp, kd=kd, bias=bias, bandwidth_tc=bandwidth_tc, bandwidth_sigma=bandwidth_sigma)
        parse_faults(faults)
        self.faults = faults
        self.t_fault = t_fault

    def step(self, t: float, obs: Observation) -> np.ndarray:
        delta = np.array(super().step(t, obs), dtype=float)
        for run, kind in parse_faults(self.faults).items():
            if run >= delta.shape[0]:
                continue
            if kind == "nan" and t >= self.t_fault:
                delta[run] = np.nan
            elif kind == "diverge":
                delta[run] = 2.0 * self.bias_ - delta[run]
            elif kind == "saturate":
                delta[run] = 1.0
            elif kind == "raise" and t >= self.t_fault:
                raise RuntimeError(f"injected failure at t = {t:.2f} s")
        return delta
