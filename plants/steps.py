"""The closed loop's step helpers in plain numpy: the twins of the compiled ones.

:mod:`plants.kernels` compiles four helpers that fuse the engine's per-step
glue (:func:`~plants.kernels.measure`, :func:`~plants.kernels.pitch_sample`,
:func:`~plants.kernels.command_advance`, :func:`~plants.kernels.advance_checked`).
:class:`NumpySteps` has the same four methods, with the same arguments and
outputs, in numpy.  :func:`bench.simulate.simulate` runs one loop with either
set: the numpy one for a plant whose kernel is not the compiled RK4 (the numpy
backend, or a subclass with its own kernel), and, for one step, when a
plug-in's output does not fit the compiled signatures (another dtype,
read-only, or a shape that only broadcasts).  This module needs no numba.

A log row ``row`` (shape ``(n, B)``) receives signal ``i`` of a helper's list
in row ``slots[i]`` when that is >= 0.  The constants of a simulation are one
named record, :class:`StepConstants`, and travel to both sets of helpers as the
plain tuple of its fields, ``kt = tuple(k)``, which each helper names again
(``StepConstants(*kt)``): numba types a plain tuple from a C-level fingerprint,
a named one in Python field by field (about 4 us a call, at B = 1 most of a
compiled helper's cost).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from plants.vertical import ballast_mass_runs

MEASURE_LOG = ("z", "z_ref", "theta", "w", "q", "z_meas", "theta_meas", "q_meas", "alpha",
               "ballast_mass")
"""Signals ``measure`` can log, in the order of its ``slots``."""
PITCH_LOG = ("theta_ref", "z_e_hat", "z_e_dot_hat")
"""Signals ``pitch_sample`` can log, in the order of its ``slots``."""
COMMAND_LOG = ("delta_s", "delta_cmd", "theta_e_hat", "theta_e_dot_hat")
"""Signals ``command_advance`` can log, in the order of its ``slots``."""
PITCH_ROW = 8
"""First row of the step array where ``pitch_sample`` writes (after ``measure``'s 8)."""


class StepConstants(NamedTuple):
    """What the step helpers need that stays fixed over a simulation.

    Attributes
    ----------
    u : float
        Surge speed (m/s).
    h : float
        Control period (s).
    n_sub : int
        RK4 sub-steps per control period.
    delta_max : float
        Elevator limit (rad).
    rate_step : float or ndarray
        Largest elevator change per control period (rad; ``inf`` without a rate limit);
        one per run (C-contiguous ``(B,)``) when ``p`` is per run.
    max_pitch : float
        Envelope bound on ``|theta|`` (rad).
    max_err : float
        Envelope bound on ``|z - z_ref|`` (m).
    p : ndarray
        Packed plant parameters, in the order of :data:`plants.params.FIELDS` (C-contiguous float64):
        ``(23,)``, or ``(23, B)`` with one vehicle per run.
    d : ndarray
        Packed disturbance ``[t_on, t_fill, mass, x, z]`` (C-contiguous float64): ``(5,)`` or ``(5, B)``.
    lag : float or ndarray
        Servo lag factor ``1 - exp(-h / tau)`` (``1.0`` without a lag; :mod:`plants.actuator`);
        one per run when ``p`` is per run.
    """

    u: float
    h: float
    n_sub: int
    delta_max: float
    rate_step: float | np.ndarray
    max_pitch: float
    max_err: float
    p: np.ndarray
    d: np.ndarray
    lag: float | np.ndarray = 1.0


def _log(row: np.ndarray, slots: np.ndarray, values) -> None:
    """``row[slots[i]] = values[i]`` for the logged ones (a callable value is computed only then)."""
    for s, value in zip(slots, values):
        if s >= 0:
            row[s] = value() if callable(value) else value


class NumpySteps:
    """The step helpers in numpy, advancing the plant with ``kernel``.

    ``kernel(x, delta, t0, h, n_sub, p, d)`` advances the states ``x`` (shape
    ``(4, B)``) in place over one control period (a plant's
    :meth:`~plants.plant.VerticalPlane.kernel`).  ``kt`` is a
    :class:`StepConstants` or the plain tuple of its fields.
    """

    def __init__(self, kernel) -> None:
        self.kernel = kernel

    @staticmethod
    def measure(x, noise, c, t, z_ref, z_ref_dot, kt, out, row, slots) -> None:
        """As :func:`plants.kernels.measure`: rows 0-7 of ``out``, logs :data:`MEASURE_LOG`."""
        k = StepConstants(*kt)
        w, q, z, th = x
        out[0] = z_ref
        out[1] = z_ref_dot
        out[2] = z + noise[:, c, 0]
        out[3] = th + noise[:, c, 1]
        out[4] = q + noise[:, c, 2]
        out[5] = out[2] - z_ref
        out[6] = z - z_ref
        out[7] = (-k.u * np.sin(th) + w * np.cos(th)) - z_ref_dot
        _log(row, slots, (z, z_ref, th, w, q, out[2], out[3], out[4], lambda: np.arctan2(w, k.u),
                          lambda: ballast_mass_runs(t, k.d[0], k.d[1], k.d[2])))

    @staticmethod
    def pitch_sample(x, theta_ref, theta_ref_prev, first, kt, out, row, slots, z_e, z_e_dot) -> int:
        """As :func:`plants.kernels.pitch_sample` (any arrays that broadcast); returns 0."""
        rate = 0.0 if first else (theta_ref - theta_ref_prev) / StepConstants(*kt).h
        out[PITCH_ROW] = out[3] - theta_ref
        out[PITCH_ROW + 1] = x[3] - theta_ref
        out[PITCH_ROW + 2] = x[1] - rate
        out[PITCH_ROW + 3] = out[4] - rate
        _log(row, slots, (theta_ref, z_e, z_e_dot))
        return 0

    @staticmethod
    def command(cmd, delta_prev, delta, th_e, th_e_dot, kt, row, slots) -> None:
        """The command part of :meth:`command_advance`: ``delta`` from ``cmd``, and the logs."""
        k = StepConstants(*kt)
        new = np.minimum(np.maximum(cmd, -k.delta_max), k.delta_max)  # = np.clip, NaN kept
        lagged, limited = np.asarray(k.lag) < 1.0, np.asarray(k.rate_step) < math.inf
        if np.any(lagged | limited):  # the kernel's operations, run by run (where: others keep new)
            move = new - delta_prev
            move = np.where(lagged, k.lag * move, move)
            move = np.where(limited, np.clip(move, -k.rate_step, k.rate_step), move)
            new = np.where(lagged | limited, delta_prev + move, new)
        delta[...] = new
        _log(row, slots, (new, cmd, th_e, th_e_dot))

    def command_advance(self, x, cmd, delta_prev, delta, th_e, th_e_dot, t0, z_ref, kt, alive, bad, row,
                        slots) -> int:
        """As :func:`plants.kernels.command_advance`: :meth:`command`, then :meth:`advance_checked`."""
        self.command(cmd, delta_prev, delta, th_e, th_e_dot, kt, row, slots)
        return self.advance_checked(x, delta, t0, z_ref, kt, alive, bad)

    def advance_checked(self, x, delta, t0, z_ref, kt, alive, bad) -> int:
        """As :func:`plants.kernels.advance_checked`: ``kernel``, then the envelope test."""
        k = StepConstants(*kt)
        self.kernel(x, delta, t0, k.h, k.n_sub, k.p, k.d)
        bad[...] = alive & ~(np.isfinite(x).all(axis=0) & (np.abs(x[3]) <= k.max_pitch)
                             & (np.abs(x[2] - z_ref) <= k.max_err))
        return int(np.count_nonzero(bad))
