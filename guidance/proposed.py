"""The depth-tracking-acceleration guidance of Qu et al. (2025), Eqs. 7 and 10."""

from __future__ import annotations

import math

import numba
import numpy as np

from bench.perrun import columns, per_run, radians
from bench.plugin import Guidance, Observation, check_positive
from bench.registry import GUIDANCE


@GUIDANCE.register("proposed")
class ProposedGuidance(Guidance):
    """LOS guidance with an attack-angle estimate driven by a planned acceleration.

    .. math::

        \\theta_G = \\arctan(z_e / L) + \\hat\\alpha, \\qquad
        \\dot{\\hat\\alpha} = M_z \\left(-\\frac{6 z_e}{t_f^2} - \\frac{4 \\dot z_e}{t_f}\\right),
        \\qquad M_z = -\\frac{\\sqrt{z_e^2 + L^2}}{U L}

    ``alpha_hat`` is integrated by forward Euler at the control period; the
    step returns ``theta_G`` with the current estimate and then updates it.
    ``U`` is the plant's surge speed (cruise speed; ``w`` is small).  The step
    is numpy's ``arctan`` and one compiled call (numba) for the rest, with
    numpy's operations in numpy's order (the same results bit for bit).

    Parameters
    ----------
    tf : float or array of shape (B,), default 10.0
        Planning window (s); the paper's value (Fig. 3 also uses 6 and 13).
    lookahead : float or array of shape (B,), default 3.0
        Look-ahead distance ``L`` (m).  Not given in the paper; the shared
        rule for every LOS-type law here is the look-ahead of the public
        REMUS ALOS depth example (3 m).
    alpha_max_deg : float, array of shape (B,) or None, default None
        Optional bound on ``|alpha_hat|`` (deg), by clipping after each update.
    theta_max_deg : float, array of shape (B,) or None, default None
        Optional limit on the pitch reference (deg).

    References
    ----------
    Qu et al. (2025) Cascaded guidance, state estimation, and control for
    depth tracking of underactuated autonomous underwater vehicles.
    Communications Engineering. Eqs. 7-10.
    """

    internal_names = ("alpha_hat",)
    tunable = {"tf": 8.0, "lookahead": 3.0, "alpha_max_deg": 3.0, "theta_max_deg": 25.0}

    def __init__(
        self,
        tf: float = 10.0,
        lookahead: float = 3.0,
        alpha_max_deg: float | None = None,
        theta_max_deg: float | None = None,
    ) -> None:
        self.tf = tf
        self.lookahead = lookahead
        self.alpha_max_deg = alpha_max_deg
        self.theta_max_deg = theta_max_deg

    def reset(self, plant, h: float, batch: int) -> None:
        owner = "proposed guidance"
        check_positive(owner, h=h)
        tf = self.tf_ = per_run(owner, "tf", self.tf, batch)
        lookahead = self.lookahead_ = per_run(owner, "lookahead", self.lookahead, batch)
        self.h_ = float(h)
        self.speed_ = float(plant.u)
        self.alpha_max_ = radians(owner, "alpha_max_deg", self.alpha_max_deg, batch)
        self.theta_max_ = radians(owner, "theta_max_deg", self.theta_max_deg, batch)
        self.alpha_hat_ = np.zeros(batch)
        self.c6_ = 6.0 / (tf * tf)
        self.c4_ = 4.0 / tf
        self.l2_ = lookahead * lookahead
        self.gain_ = -self.h_ / (self.speed_ * lookahead)
        # no bound is an infinite one: clipping to +-inf changes no value (NaN included)
        self.coef_ = columns(self.c6_, self.c4_, self.l2_, self.gain_, self.theta_max_, self.alpha_max_)
        self.batch_ = batch

    def step(self, t: float, obs: Observation) -> np.ndarray:
        ze = np.asarray(obs.z_e, dtype=np.float64)
        los = np.arctan(ze / self.lookahead_)  # numpy's arctan: the kernel has none with the same bits
        out = np.empty((2, self.batch_))  # fresh arrays: theta_G and the next alpha_hat
        _guidance_step(los, ze, np.asarray(obs.z_e_dot, dtype=np.float64), self.alpha_hat_, self.coef_, out)
        self.alpha_hat_ = out[1]
        return out[0]

    def internals(self) -> dict[str, np.ndarray]:
        return {"alpha_hat": self.alpha_hat_}

    def linearise(self):
        """The law at ``z_e = 0`` (after :meth:`reset`), continuous time: see :mod:`bench.linear_blocks`.

        ``theta_G = z_e / L + alpha_hat`` and ``d alpha_hat / dt = (6 z_e / t_f^2
        + 4 z_e_dot / t_f) / U`` (``atan`` and ``M_z = -1 / U`` at zero error;
        no clipping).

        Returns
        -------
        control.StateSpace
            State ``alpha_hat``; inputs ``z_e, z_e_dot``; output ``theta_G``.
        """
        from bench.linear_blocks import guidance_system

        return guidance_system([[0.0]], [[self.c6_ / self.speed_, self.c4_ / self.speed_]], [[1.0]],
                               1.0 / self.lookahead, ["alpha_hat"])


_T = numba.types
_M = _T.float64[:, ::1]
# atan(z_e / L), z_e, z_e_dot, alpha_hat: contiguous vectors (an exact match is the fast call) or any
_SIGNATURES = [_T.void(v, v, v, v, _M, _M)
               for v in (_T.float64[::1], _T.Array(_T.float64, 1, "A", readonly=True))]


@numba.njit(cache=True, inline="always")
def _clip(v, bound):
    """``numpy.clip(v, -bound, bound)`` on a float (a NaN passes through)."""
    low = v if v >= -bound or v != v else -bound
    return low if low <= bound or low != low else bound


@numba.njit(_SIGNATURES, cache=True, nogil=True)
def _guidance_step(los, ze, ze_dot, alpha_hat, coef, out):
    """The law of :class:`ProposedGuidance` for every run, after numpy's ``los = arctan(z_e / L)``.

    ``coef`` holds the rows ``c6 = 6 / tf^2``, ``c4 = 4 / tf``, ``L^2``, ``-h / (U L)`` and the
    bounds on ``theta_G`` and ``alpha_hat`` (rad; ``inf`` for none), one column or one per run
    (:func:`bench.perrun.columns`); ``out`` ``(2, B)`` receives ``theta_G`` and the next
    ``alpha_hat``, with numpy's operations in numpy's order.
    """
    nb = out.shape[1]
    if los.shape[0] != nb or ze.shape[0] != nb or ze_dot.shape[0] != nb or alpha_hat.shape[0] != nb:
        raise ValueError("proposed guidance: z_e, z_e_dot and alpha_hat need one value per run")
    per_run = coef.shape[1] > 1
    for b in range(nb):
        c = b if per_run else 0
        e = ze[b]
        out[0, b] = _clip(los[b] + alpha_hat[b], coef[4, c])
        # h * M_z * acc with M_z = -sqrt(ze^2 + L^2) / (U L)
        acc = -(coef[0, c] * e) - coef[1, c] * ze_dot[b]
        out[1, b] = _clip(alpha_hat[b] + coef[3, c] * math.sqrt(e * e + coef[2, c]) * acc, coef[5, c])
