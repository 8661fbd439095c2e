"""Plain line-of-sight depth guidance without attack-angle compensation (baseline)."""

from __future__ import annotations

import numpy as np

from bench.perrun import per_run, radians, saturate
from bench.plugin import Guidance, Observation, check_positive
from bench.registry import GUIDANCE


@GUIDANCE.register("los")
class LOS(Guidance):
    """Proportional LOS for a horizontal depth path: ``theta_G = atan(z_e / Delta)``.

    With ``z_e = z - z_ref > 0`` (too deep) the reference is nose-up
    (``theta_G > 0``).  No attack-angle compensation: at equilibrium
    ``theta = alpha`` and the depth settles with the offset
    ``z_e = Delta tan(alpha)`` (about -13 cm for REMUS at trim), the known
    weakness the ILOS and ALOS laws remove.  The law has no state.

    Parameters
    ----------
    lookahead : float or array of shape (B,), default 3.0
        Look-ahead distance ``Delta`` (m); the shared rule for every LOS-type
        law (the public REMUS ALOS depth example's 3 m).
    theta_max_deg : float, array of shape (B,) or None, default None
        Optional limit on ``|theta_G|`` (deg), by clipping.

    References
    ----------
    Fossen, T. I. (2021) Handbook of Marine Craft Hydrodynamics and Motion
    Control, 2nd ed., Wiley, Sec. 12.4 (LOS guidance for path following).
    """

    tunable = {"lookahead": 3.0, "theta_max_deg": 25.0}

    def __init__(self, lookahead: float = 3.0, theta_max_deg: float | None = None) -> None:
        self.lookahead = lookahead
        self.theta_max_deg = theta_max_deg

    def reset(self, plant, h: float, batch: int) -> None:
        check_positive("los guidance", h=h)
        self.lookahead_ = per_run("los guidance", "lookahead", self.lookahead, batch)
        self.theta_max_ = radians("los guidance", "theta_max_deg", self.theta_max_deg, batch)

    def step(self, t: float, obs: Observation) -> np.ndarray:
        theta_g = np.arctan(obs.z_e / self.lookahead_)
        return saturate(theta_g, self.theta_max_)

    def linearise(self):
        """The law at ``z_e = 0`` (after :meth:`reset`): the static gain ``theta_G = z_e / Delta``.

        Returns
        -------
        control.StateSpace
            No state; inputs ``z_e, z_e_dot``; output ``theta_G`` (see :mod:`bench.linear_blocks`).
        """
        from bench.linear_blocks import guidance_system

        return guidance_system(None, None, None, 1.0 / self.lookahead, [])
