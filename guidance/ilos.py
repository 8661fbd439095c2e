"""Integral line-of-sight depth guidance (baseline)."""

from __future__ import annotations

import numpy as np

from bench.perrun import per_run, radians, saturate
from bench.plugin import Guidance, Observation, check_positive
from bench.registry import GUIDANCE
from guidance.alos import REMUS_EXAMPLE_GAMMA


@GUIDANCE.register("ilos")
class ILOS(Guidance):
    """Integral LOS, vertical form of Borhaug, Pavlov & Pettersen (2008).

    .. math::

        \\theta_G = \\arctan\\frac{z_e + \\kappa z_{int}}{\\Delta}, \\qquad
        \\dot z_{int} = \\frac{\\Delta z_e}{\\Delta^2 + (z_e + \\kappa z_{int})^2}

    (by analogy with the horizontal law of Fossen 2021 and the MSS toolbox's ``ILOSpsi``,
    Fossen & Perez 2004; ``docs/references.md``).
    Sign decision: with ``z_e = z - z_ref`` the formula is used as written; a
    persistent ``z_e > 0`` (too deep) grows ``z_int`` and so raises
    ``theta_G`` (more nose-up), the direction that removes the error, and at
    equilibrium ``kappa z_int = Delta tan(alpha)`` cancels the attack angle.
    The horizontal law's ``-atan`` is absent because here ``theta_G > 0`` must
    follow ``z_e > 0``.  The integral's rate falls as ``1 / z_int^2`` when
    ``kappa z_int`` grows, which bounds it without extra anti-windup.
    ``z_int`` starts at 0 and is integrated by forward Euler at the control
    period; the step returns ``theta_G`` with the current ``z_int``, then
    updates it.

    Default ``kappa`` (``None``): ``kappa = gamma Delta^2`` with the ALOS
    gain ``gamma = 0.01`` of the public REMUS ALOS depth example.  Linearised
    at small errors (``theta - alpha`` tracked exactly), both laws then give
    the same error dynamics ``s^2 + (U / Delta) s + U gamma``, so ILOS and
    ALOS are compared at equal integral strength.

    Parameters
    ----------
    lookahead : float or array of shape (B,), default 3.0
        Look-ahead ``Delta`` (m); the shared rule for every LOS-type law.
    kappa : float, array of shape (B,) or None, default None
        Integral gain (dimensionless); ``None``: ``0.01 Delta^2``.
    theta_max_deg : float, array of shape (B,) or None, default None
        Optional limit on ``|theta_G|`` (deg), by clipping.

    References
    ----------
    Borhaug, E., Pavlov, A. and Pettersen, K. Y. (2008) Integral LOS control
    for path following of underactuated marine surface vessels in the
    presence of constant ocean currents. Proc. 47th IEEE Conference on Decision and Control.
    Fossen, T. I. (2021) Handbook of Marine Craft Hydrodynamics and Motion
    Control, 2nd ed., Wiley, Sec. 12.4 (ILOS).
    """

    internal_names = ("z_int",)
    tunable = {"lookahead": 3.0, "kappa": 0.5, "theta_max_deg": 25.0}

    def __init__(
        self,
        lookahead: float = 3.0,
        kappa: float | None = None,
        theta_max_deg: float | None = None,
    ) -> None:
        self.lookahead = lookahead
        self.kappa = kappa
        self.theta_max_deg = theta_max_deg

    def reset(self, plant, h: float, batch: int) -> None:
        check_positive("ilos guidance", h=h)
        d = self.lookahead_ = per_run("ilos guidance", "lookahead", self.lookahead, batch)
        self.kappa_ = per_run("ilos guidance", "kappa", REMUS_EXAMPLE_GAMMA * (d * d) if self.kappa is None
                              else self.kappa, batch)
        self.theta_max_ = radians("ilos guidance", "theta_max_deg", self.theta_max_deg, batch)
        self.h_d_, self.d2_ = float(h) * d, d * d  # per-step constants
        self.z_int_ = np.zeros(batch)

    def step(self, t: float, obs: Observation) -> np.ndarray:
        ze, d = obs.z_e, self.lookahead_
        arg = ze + self.kappa_ * self.z_int_
        theta_g = saturate(np.arctan(arg / d), self.theta_max_)
        self.z_int_ = self.z_int_ + self.h_d_ * ze / (self.d2_ + arg * arg)
        return theta_g

    def internals(self) -> dict[str, np.ndarray]:
        return {"z_int": self.z_int_}

    def linearise(self):
        """The law at ``z_e = z_int = 0`` (after :meth:`reset`), continuous time.

        ``theta_G = (z_e + kappa z_int) / Delta`` and ``d z_int / dt = z_e / Delta``.

        Returns
        -------
        control.StateSpace
            State ``z_int``; inputs ``z_e, z_e_dot``; output ``theta_G`` (see :mod:`bench.linear_blocks`).
        """
        from bench.linear_blocks import guidance_system

        d = self.lookahead
        return guidance_system([[0.0]], [[1.0 / d, 0.0]], [[self.kappa_ / d]], 1.0 / d, ["z_int"])
