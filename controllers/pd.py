"""Proportional-derivative pitch controller (baseline)."""

from __future__ import annotations

import numpy as np

from bench.perrun import per_run, saturate
from bench.plugin import Controller, Observation, check_positive, initial_elevator
from bench.registry import CONTROLLERS
from controllers.default_gains import rule_frequency


@CONTROLLERS.register("pd")
class PD(Controller):
    """PD elevator law on the estimated pitch error and its rate.

    .. math::

        \\delta_s = \\delta_0 + K_p \\theta_e + K_d \\dot\\theta_e,
        \\qquad \\theta_e = \\theta - \\theta_G

    clipped to ``+-plant.delta_max``.  With ``Muuds < 0`` both gains are
    positive: a nose-up error (``theta_e > 0``) commands ``delta_s > 0``, a
    nose-down moment.  The law has no state, so it cannot wind up.

    Default gains (``kp = kd = None``) follow the shared bandwidth rule of
    :mod:`controllers.default_gains`: on ``theta_ddot = b delta_s`` the closed loop is
    ``(s + omega)^2`` (Gao 2003 pole placement), ``K_p = -omega^2 / b``,
    ``K_d = -2 omega / b``, with ``b = plant.params.pitch_input_gain()`` and
    ``omega`` giving the same -3 dB bandwidth as the proposed controller at
    ``(bandwidth_tc, bandwidth_sigma)``.

    Parameters
    ----------
    kp : float, array of shape (B,) or None, default None
        Proportional gain (rad/rad); ``None`` uses the bandwidth rule.
        Prestero (2001) gives ``kp = 10.3`` for REMUS.
    kd : float, array of shape (B,) or None, default None
        Derivative gain (rad s/rad); ``None`` uses the bandwidth rule.
        Prestero (2001): ``kd / kp = 0.21 s``.
    bias : {"trim"} or float, default "trim"
        Constant elevator offset ``delta_0`` (rad).  ``"trim"`` applies the
        shared "start at trim" rule of the integrating controllers as a
        feed-forward (the only form a stateless law can take); ``0.0`` gives
        the textbook law.
    bandwidth_tc, bandwidth_sigma : float, float or None
        Window (s) and adaptation gain (1/s) of the proposed controller whose
        bandwidth the rule matches (its defaults: 9 s and ``1 / tc``).

    References
    ----------
    Prestero, T. (2001) Verification of a six-degree of freedom simulation
    model for the REMUS autonomous underwater vehicle. MS thesis, MIT/WHOI
    (REMUS depth-plane PD, ``Kp = 10.3``, ``Kd / Kp = 0.21 s``).
    Gao, Z. (2003) Scaling and bandwidth-parameterization based controller
    tuning. Proc. American Control Conference (pole placement at ``-omega``).
    """

    tunable = {"kp": 0.5, "kd": 0.4}
    signed_params = ("bias",)  # an elevator offset (rad): negative values are valid

    def __init__(
        self,
        kp: float | None = None,
        kd: float | None = None,
        bias: str | float = "trim",
        bandwidth_tc: float = 9.0,
        bandwidth_sigma: float | None = None,
    ) -> None:
        self.kp = kp
        self.kd = kd
        self.bias = bias
        self.bandwidth_tc = bandwidth_tc
        self.bandwidth_sigma = bandwidth_sigma

    def reset(self, plant, h: float, batch: int) -> None:
        check_positive("pd controller", h=h)
        b = plant.params.pitch_input_gain()
        omega = rule_frequency("pd", self.bandwidth_tc, self.bandwidth_sigma)
        kp = -omega**2 / b if self.kp is None else self.kp
        kd = -2.0 * omega / b if self.kd is None else self.kd
        self.kp_ = per_run("pd controller", "kp", kp, batch)
        self.kd_ = per_run("pd controller", "kd", kd, batch, inclusive=True)
        self.bias_ = initial_elevator(plant, self.bias, name="bias")
        self.delta_max_ = plant.delta_max

    def step(self, t: float, obs: Observation) -> np.ndarray:
        raw = self.bias_ + self.kp_ * obs.theta_e + self.kd_ * obs.theta_e_dot
        return saturate(raw, self.delta_max_)

    def linearise(self):
        """The law about its bias, unsaturated (after :meth:`reset`): ``delta = kp theta_e + kd theta_e_dot``.

        Returns
        -------
        control.StateSpace
            No state; inputs ``theta_e, theta_e_dot``; output ``delta`` (see :mod:`bench.linear_blocks`).
        """
        from bench.linear_blocks import error_controller_system

        return error_controller_system(None, None, None, [[self.kp_, self.kd_]], [])
