"""Nonsingular terminal sliding-mode pitch controller (baseline)."""

from __future__ import annotations

import math

import numpy as np

from bench.perrun import per_run, saturate
from bench.plugin import Controller, Observation, check_positive, initial_elevator
from bench.registry import CONTROLLERS
from controllers.default_gains import rule_frequency


@CONTROLLERS.register("tsmc")
class TSMC(Controller):
    """Nonsingular terminal sliding mode (NTSM) with a boundary layer.

    Variant: the nonsingular terminal sliding mode of Feng, Yu & Man (2002),
    not the fast TSM of Yu & Man (2002).  On ``theta_ddot = f + b delta_s``
    with ``e = theta_e`` (the reference's acceleration is left to the
    robustness term):

    .. math::

        s = e + \\frac{1}{\\beta} |\\dot e|^{p/q} \\operatorname{sign}(\\dot e),

        \\delta_s = -\\frac{1}{b} \\left[\\hat f + \\beta \\frac{q}{p}
        |\\dot e|^{2 - p/q} \\operatorname{sign}(\\dot e)
        + K \\operatorname{sat}(s / \\phi)\\right]

    with odd ``p > q`` and ``1 < p/q < 2`` (no negative power of ``e_dot``:
    nonsingular), ``sat`` the unit saturation replacing ``sign`` inside the
    boundary layer ``|s| < phi`` against chattering.  ``f_hat = -b delta_0``,
    the drift at trim, so ``-f_hat / b`` is the trim elevator (``bias``).  The
    law is static (nothing to wind up); the command is clipped to the limit.
    ``b = plant.params.pitch_input_gain()`` is computed in :meth:`reset`.

    Default gains (``None``), the shared rule of :mod:`controllers.default_gains`
    with the PD pole frequency ``omega`` as time scale:

    * ``K = |b| (delta_max + |delta_0|)``: the largest pitch acceleration the
      elevator can produce relative to the feed-forward ``delta_0``, so the
      switching term can reach either elevator limit and never saturates
      before the actuator;
    * ``phi = K / omega^2``: inside the layer near ``e_dot = 0`` the law is a
      spring ``e_ddot = -omega^2 e``, the stiffness of the matched PD;
    * ``beta = omega^(p/q)``: on ``s = 0`` the error decays at the rate
      ``omega`` at ``|e| = 1 rad`` and faster below (finite time).

    In the time ``omega t`` the nominal loop is then fixed,
    ``e'' = -e - (q/p) |e'|^(2-p/q) sign(e') - |e'|^(p/q) sign(e')``.

    Parameters
    ----------
    p, q : int, default 5, 3
        Odd integers with ``1 < p/q < 2``; ``5/3`` is the smallest odd pair
        inside the range (ASSUMED).
    beta : float, array of shape (B,) or None, default None
        Surface gain (rad^(1 - p/q) s^(-p/q) in SI); ``None``: rule.
    k : float, array of shape (B,) or None, default None
        Switching gain (rad/s^2); ``None``: ``|b| (delta_max + |delta_0|)``.
    phi : float, array of shape (B,) or None, default None
        Boundary-layer half width on ``s`` (rad); ``None``: ``K / omega^2``.
    bias : {"trim"} or float, default "trim"
        Elevator equivalent of ``f_hat`` (rad); ``"trim"`` is the trim elevator.
    bandwidth_tc, bandwidth_sigma : float, float or None
        Window (s) and adaptation gain (1/s) of the proposed controller whose
        bandwidth sets ``omega``.

    References
    ----------
    Feng, Y., Yu, X. and Man, Z. (2002) Non-singular terminal sliding mode
    control of rigid manipulators. Automatica 38(12).
    Slotine, J.-J. E. and Li, W. (1991) Applied Nonlinear Control,
    Prentice Hall, Sec. 7.2 (boundary layer).
    """

    internal_names = ("s",)
    tunable = {"beta": 0.5, "k": 0.3, "phi": 0.5}
    signed_params = ("bias",)  # an elevator offset (rad): negative values are valid

    def __init__(
        self,
        p: int = 5,
        q: int = 3,
        beta: float | None = None,
        k: float | None = None,
        phi: float | None = None,
        bias: str | float = "trim",
        bandwidth_tc: float = 9.0,
        bandwidth_sigma: float | None = None,
    ) -> None:
        self.p = p
        self.q = q
        self.beta = beta
        self.k = k
        self.phi = phi
        self.bias = bias
        self.bandwidth_tc = bandwidth_tc
        self.bandwidth_sigma = bandwidth_sigma

    def reset(self, plant, h: float, batch: int) -> None:
        check_positive("tsmc controller", h=h)
        p, q = self.p, self.q
        if not (math.isfinite(p) and math.isfinite(q) and int(p) == p and int(q) == q
                and p % 2 == 1 and q % 2 == 1 and 1 < p / q < 2):
            raise ValueError(f"tsmc controller: p and q must be odd integers with 1 < p/q < 2, "
                             f"got p={p!r}, q={q!r}")
        self.ratio_ = p / q
        b = plant.params.pitch_input_gain()
        if not (math.isfinite(b) and b != 0):
            raise ValueError(f"tsmc controller: plant pitch input gain must be nonzero, got {b!r}")
        self.b_ = b
        omega = rule_frequency("pd", self.bandwidth_tc, self.bandwidth_sigma)
        self.bias_ = initial_elevator(plant, self.bias, name="bias")
        owner = "tsmc controller"
        self.k_ = per_run(owner, "k", abs(b) * (plant.delta_max + abs(self.bias_)) if self.k is None
                          else self.k, batch)
        self.phi_ = per_run(owner, "phi", self.k_ / omega**2 if self.phi is None else self.phi, batch)
        self.beta_ = per_run(owner, "beta", omega**self.ratio_ if self.beta is None else self.beta, batch)
        self.reach_gain_ = self.beta_ / self.ratio_
        self.delta_max_ = plant.delta_max
        self.s_ = np.zeros(batch)

    def step(self, t: float, obs: Observation) -> np.ndarray:
        e, ed = obs.theta_e, obs.theta_e_dot
        r = self.ratio_
        mag = np.abs(ed)
        sgn = np.sign(ed)
        s = e + mag**r * sgn / self.beta_
        reach = self.reach_gain_ * mag ** (2.0 - r) * sgn
        switch = self.k_ * saturate(s / self.phi_, 1.0)
        raw = self.bias_ - (reach + switch) / self.b_
        self.s_ = s
        return saturate(raw, self.delta_max_)

    def internals(self) -> dict[str, np.ndarray]:
        return {"s": self.s_}
