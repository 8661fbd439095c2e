"""The elevator actuator: a slew-rate limit and a first-order servo lag, applied per control period.

The engine saturates the command to ``+-delta_max``, then moves the elevator
from its previous value ``delta_prev`` by

    ``step = lag * (cmd_sat - delta_prev)``, clipped to ``+-rate_step``,

and holds ``delta_prev + step`` over the period (zero-order hold).
``lag = 1 - exp(-h / tau)`` is the first-order servo ``tau delta_dot = cmd - delta``
sampled at the control instants (exact there for a held command), and
``rate_step = rate_limit * h`` the largest change per period.  Without a lag
(``tau = None``) and a rate limit (``None``) the elevator is the saturated
command, bit for bit as before the actuator existed.

The held value is the servo's value at the end of the period, applied from
its start: the model leads a continuous servo by up to one control period
(0.05 s at the default ``h``), a documented approximation (``docs/populations.md``).

Sources (``docs/populations.md#actuator``): ``tau = 0.1 s`` is the stern-plane
time constant of Fossen's REMUS 100 in the Python Vehicle Simulator (MSS
family, ``vehicles/remus100.py``; an earlier version of our notes on it
uses 1.0 s).  No public source gives the REMUS 100 fin slew rate: the
population default of 30 deg/s is ASSUMED (reason: it crosses the 13.6 deg
range in under a second, far faster than the closed loops the methods are
designed for, yet below the 66 deg/s mean rate that noise drives ALOS + ADRC
to).  Off by default (decided before looking at any result, 17:05 UTC on the
day it was added): neither the paper's model (Qu et al. 2025, Eqs. 5-6) nor
Prestero's (2001) has an actuator, and the benchmark reproduces the paper's
setup; populations switch it on (``conf/population/``).
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["FOSSEN_SERVO_TAU", "POPULATION_RATE_DEG", "check", "lag_factor", "rate_step"]

FOSSEN_SERVO_TAU = 0.1
"""Stern-plane servo time constant (s) of Fossen's REMUS 100 (Python Vehicle Simulator, MSS)."""
POPULATION_RATE_DEG = 30.0
"""ASSUMED elevator slew-rate limit (deg/s) of the populations (see the module notes)."""


def _per_run(name: str, value, unit: str) -> float | np.ndarray | None:
    """``None``, a positive float or a float64 array of positive values (one per run)."""
    if value is None:
        return None
    arr = np.array(value, dtype=float)
    if arr.ndim > 1 or not np.all(np.isfinite(arr) & (arr > 0)):
        raise ValueError(f"elevator {name} must be positive ({unit}) or None, got {value!r}")
    return float(arr) if arr.ndim == 0 else arr


def check(rate_limit_deg, servo_tau) -> tuple:
    """Validate the actuator settings: each ``None``, a positive number or one per run."""
    return (_per_run("rate limit", rate_limit_deg, "deg/s"), _per_run("servo time constant", servo_tau, "s"))


def rate_step(rate_limit_deg, h: float) -> float | np.ndarray:
    """Largest elevator change per period (rad): ``radians(rate) * h``, ``inf`` without a limit."""
    if rate_limit_deg is None:
        return math.inf
    if np.ndim(rate_limit_deg) == 0:
        return math.radians(rate_limit_deg) * h
    return np.array([math.radians(float(r)) * h for r in rate_limit_deg])


def lag_factor(servo_tau, h: float) -> float | np.ndarray:
    """``1 - exp(-h / tau)`` (``-expm1``, run by run), ``1.0`` without a lag."""
    if servo_tau is None:
        return 1.0
    if np.ndim(servo_tau) == 0:
        return -math.expm1(-h / servo_tau)
    return np.array([-math.expm1(-h / float(tau)) for tau in servo_tau])

