"""Adaptive line-of-sight depth guidance with a projection-bounded estimate (baseline)."""

from __future__ import annotations

import numpy as np

from bench.perrun import per_run, radians, saturate
from bench.plugin import Guidance, Observation, check_positive
from bench.registry import GUIDANCE

REMUS_EXAMPLE_GAMMA = 0.01
"""ALOS adaptation gain of the public REMUS ALOS + ADRC depth example (with Delta = 3 m)."""


@GUIDANCE.register("alos")
class ALOS(Guidance):
    """Adaptive LOS: an attack-angle estimate added to the LOS angle.

    .. math::

        \\theta_G = \\hat\\alpha + \\arctan(z_e / \\Delta), \\qquad
        \\dot{\\hat\\alpha} = \\mathrm{Proj}\\left(\\gamma
        \\frac{\\Delta}{\\sqrt{\\Delta^2 + z_e^2}} z_e\\right)

    (Fossen 2023; vertical law of Fossen & Aguiar 2024 on a horizontal path).
    Sign decision: with ``z_e = z - z_ref`` and ``theta`` nose-up positive the
    formula is used as written: a persistent ``z_e > 0`` (too deep) raises
    ``alpha_hat`` and so ``theta_G``; at equilibrium ``alpha_hat = alpha``
    (``z_dot = U sin(alpha - theta) = 0``).

    Projection: the simple (discontinuous) projection operator onto
    ``|alpha_hat| <= M_alpha`` (Ioannou & Sun 1996; Krstic,
    Kanellakopoulos & Kokotovic 1995, App. E): the update ``tau`` is used
    unchanged inside the bound or when it points inward, and set to zero when
    ``|alpha_hat| = M_alpha`` and ``alpha_hat tau > 0``.  Discretised with
    forward Euler at the control period, an interior step that would cross
    the bound is stopped at it (the Euclidean projection of the Euler step
    onto the interval, Goodwin & Sin 1984), so ``|alpha_hat| <= M_alpha``
    holds at every step.  The step returns ``theta_G`` with the current
    estimate, then updates it.

    Parameters
    ----------
    lookahead : float or array of shape (B,), default 3.0
        Look-ahead ``Delta`` (m); the shared rule for every LOS-type law.
    gamma : float or array of shape (B,), default 0.01
        Adaptation gain (1/(m s)); the public REMUS ALOS depth example's value
        with ``Delta = 3 m`` (MSS's long-path REMUS example: 0.001 with 20 m).
    alpha_max_deg : float or array of shape (B,), default 20.0
        Projection bound ``M_alpha`` (deg); MSS's REMUS ALOS example.
    theta_max_deg : float, array of shape (B,) or None, default None
        Optional limit on ``|theta_G|`` (deg), by clipping.

    References
    ----------
    Fossen, T. I. (2023) An adaptive line-of-sight (ALOS) guidance law for
    path following of aircraft and marine craft. IEEE Trans. Control Systems
    Technology 31(6).
    Fossen, T. I. and Aguiar, A. P. (2024) A uniform semiglobal exponential
    stable adaptive line-of-sight (ALOS) guidance law for 3-D path following.
    Automatica 163, 111556.
    Ioannou, P. A. and Sun, J. (1996) Robust Adaptive Control. Prentice Hall
    (projection operator).
    """

    internal_names = ("alpha_hat",)
    tunable = {"lookahead": 3.0, "gamma": 0.05, "alpha_max_deg": 3.0, "theta_max_deg": 25.0}

    def __init__(
        self,
        lookahead: float = 3.0,
        gamma: float = REMUS_EXAMPLE_GAMMA,
        alpha_max_deg: float = 20.0,
        theta_max_deg: float | None = None,
    ) -> None:
        self.lookahead = lookahead
        self.gamma = gamma
        self.alpha_max_deg = alpha_max_deg
        self.theta_max_deg = theta_max_deg

    def reset(self, plant, h: float, batch: int) -> None:
        owner = "alos guidance"
        check_positive(owner, h=h)
        self.lookahead_ = per_run(owner, "lookahead", self.lookahead, batch)
        self.gamma_ = per_run(owner, "gamma", self.gamma, batch)
        self.alpha_max_ = radians(owner, "alpha_max_deg", self.alpha_max_deg, batch)
        self.theta_max_ = radians(owner, "theta_max_deg", self.theta_max_deg, batch)
        self.h_ = float(h)
        self.gamma_d_ = self.gamma_ * self.lookahead_  # per-step constants
        self.d2_ = self.lookahead_ * self.lookahead_
        self.alpha_hat_ = np.zeros(batch)

    def step(self, t: float, obs: Observation) -> np.ndarray:
        ze, d = obs.z_e, self.lookahead_
        a = self.alpha_hat_
        theta_g = saturate(a + np.arctan(ze / d), self.theta_max_)
        tau = self.gamma_d_ * ze / np.sqrt(self.d2_ + ze * ze)
        m = self.alpha_max_
        tau = np.where((np.abs(a) >= m) & (a * tau > 0.0), 0.0, tau)
        self.alpha_hat_ = saturate(a + self.h_ * tau, m)
        return theta_g

    def internals(self) -> dict[str, np.ndarray]:
        return {"alpha_hat": self.alpha_hat_}

    def linearise(self):
        """The law at ``z_e = 0`` inside the projection bound (after :meth:`reset`), continuous time.

        ``theta_G = alpha_hat + z_e / Delta`` and ``d alpha_hat / dt = gamma z_e``.

        Returns
        -------
        control.StateSpace
            State ``alpha_hat``; inputs ``z_e, z_e_dot``; output ``theta_G`` (see :mod:`bench.linear_blocks`).
        """
        from bench.linear_blocks import guidance_system

        return guidance_system([[0.0]], [[self.gamma, 0.0]], [[1.0]], 1.0 / self.lookahead,
                               ["alpha_hat"])
