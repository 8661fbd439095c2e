"""PID pitch controller with back-calculation anti-windup (baseline)."""

from __future__ import annotations

import math

import numpy as np

from bench.perrun import elementwise, per_run, saturate
from bench.plugin import Controller, Observation, check_positive, initial_elevator
from bench.registry import CONTROLLERS
from controllers.default_gains import rule_frequency


@CONTROLLERS.register("pid")
class PID(Controller):
    """PID elevator law with back-calculation anti-windup.

    .. math::

        v_k = K_p \\theta_{e,k} + I_k + K_d \\dot\\theta_{e,k}, \\qquad
        \\delta_k = \\mathrm{sat}(v_k),

        I_{k+1} = I_k + h K_i \\theta_{e,k} + (1 - e^{-h/T_t}) (\\delta_k - v_k)

    The integral ``I`` (rad of elevator) is integrated by forward Euler; the
    back-calculation term pulls it back at the tracking time constant ``T_t``
    whenever the command saturates (Astrom & Hagglund 2006, Sec. 6.5), written
    in its exact discrete form ``1 - exp(-h / T_t)`` so that it is stable for
    any ``h``.  ``I`` is also clamped to ``+-delta_max`` (an integral beyond
    the elevator range can never be applied).  ``I`` starts at the trim elevator (bumpless start, the shared
    ``d0: trim`` rule).  Signs as for :class:`controllers.pd.PD`: all gains
    are positive and ``theta_e > 0`` commands ``delta_s > 0`` (nose down).

    Default gains (``None``) follow the shared bandwidth rule of
    :mod:`controllers.default_gains`: on ``theta_ddot = b delta_s`` the closed loop is
    ``(s + omega)^3`` (Gao 2003), i.e. ``K_p = -3 omega^2 / b``,
    ``K_i = -omega^3 / b``, ``K_d = -3 omega / b`` with
    ``b = plant.params.pitch_input_gain()`` and ``omega`` matching the proposed
    controller's -3 dB bandwidth.  Default ``T_t = sqrt(T_i T_d)`` with
    ``T_i = K_p / K_i`` and ``T_d = K_d / K_p`` (Astrom & Hagglund's rule;
    ``T_t = T_i`` without derivative action).

    Parameters
    ----------
    kp, ki, kd : float, array of shape (B,) or None, default None
        Gains (rad/rad, rad/(rad s), rad s/rad); ``None`` uses the rule.
    tt : float, array of shape (B,) or None, default None
        Tracking time constant (s); ``None`` uses ``sqrt(T_i T_d)``.
    d0 : {"trim"} or float, default "trim"
        Initial integral (rad).
    bandwidth_tc, bandwidth_sigma : float, float or None
        Window (s) and adaptation gain (1/s) of the proposed controller whose
        bandwidth the rule matches.

    References
    ----------
    Astrom, K. J. and Hagglund, T. (2006) Advanced PID Control. ISA
    (back-calculation anti-windup, tracking time constant ``sqrt(Ti Td)``).
    Gao, Z. (2003) Scaling and bandwidth-parameterization based controller
    tuning. Proc. American Control Conference.
    """

    internal_names = ("integral",)
    tunable = {"kp": 0.5, "ki": 0.1, "kd": 0.4, "tt": 1.0}
    signed_params = ("d0",)  # an elevator offset (rad): negative values are valid

    def __init__(
        self,
        kp: float | None = None,
        ki: float | None = None,
        kd: float | None = None,
        tt: float | None = None,
        d0: str | float = "trim",
        bandwidth_tc: float = 9.0,
        bandwidth_sigma: float | None = None,
    ) -> None:
        self.kp = kp
        self.ki = ki
        self.kd = kd
        self.tt = tt
        self.d0 = d0
        self.bandwidth_tc = bandwidth_tc
        self.bandwidth_sigma = bandwidth_sigma

    def reset(self, plant, h: float, batch: int) -> None:
        check_positive("pid controller", h=h)
        b = plant.params.pitch_input_gain()
        omega = rule_frequency("pid", self.bandwidth_tc, self.bandwidth_sigma)
        owner = "pid controller"
        self.kp_ = per_run(owner, "kp", -3.0 * omega**2 / b if self.kp is None else self.kp, batch)
        self.ki_ = per_run(owner, "ki", -(omega**3) / b if self.ki is None else self.ki, batch)
        self.kd_ = per_run(owner, "kd", -3.0 * omega / b if self.kd is None else self.kd, batch,
                           inclusive=True)
        if self.tt is None:
            ti = self.kp_ / self.ki_
            td = self.kd_ / self.kp_
            self.tt_ = per_run(owner, "tt", np.where(td > 0, np.sqrt(ti * td), ti), batch)
        else:
            self.tt_ = per_run(owner, "tt", self.tt, batch)
        self.track_ = elementwise(lambda tt: -math.expm1(-h / tt), self.tt_)
        self.h_ki_ = float(h) * self.ki_  # the integral increment per unit error, per step
        self.delta_max_ = plant.delta_max
        self.integral_ = np.full(batch, initial_elevator(plant, self.d0))

    def step(self, t: float, obs: Observation) -> np.ndarray:
        e = obs.theta_e
        raw = self.kp_ * e + self.integral_ + self.kd_ * obs.theta_e_dot
        cmd = saturate(raw, self.delta_max_)
        integral = self.integral_ + self.h_ki_ * e + self.track_ * (cmd - raw)
        self.integral_ = saturate(integral, self.delta_max_)
        return cmd

    def internals(self) -> dict[str, np.ndarray]:
        return {"integral": self.integral_}

    def linearise(self):
        """The law about trim, unsaturated (no tracking term) (after :meth:`reset`), continuous time.

        ``delta = kp theta_e + integral + kd theta_e_dot``, ``d integral / dt = ki theta_e``.

        Returns
        -------
        control.StateSpace
            State ``integral``; inputs ``theta_e, theta_e_dot``; output ``delta``
            (see :mod:`bench.linear_blocks`).
        """
        from bench.linear_blocks import error_controller_system

        return error_controller_system([[0.0]], [[self.ki_, 0.0]], [[1.0]], [[self.kp_, self.kd_]],
                                       ["integral"])
