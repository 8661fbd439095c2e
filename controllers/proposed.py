"""The planned-acceleration pitch controller of Qu et al. (2025), Eqs. 11-13."""

from __future__ import annotations

import numba
import numpy as np

from bench.perrun import columns, per_run
from bench.plugin import Controller, Observation, check_positive, initial_elevator
from bench.registry import CONTROLLERS


@CONTROLLERS.register("proposed")
class ProposedController(Controller):
    """Elevator law realising a cubic-planned pitch-error acceleration.

    .. math::

        \\delta_s = M_\\theta \\ddot\\theta_d + \\hat D, \\quad
        \\dot{\\hat D} = \\sigma M_\\theta \\ddot\\theta_d, \\quad
        \\ddot\\theta_d = -\\frac{6 \\theta_e}{t_c^2} - \\frac{4 \\dot\\theta_e}{t_c},
        \\quad M_\\theta = \\frac{I_{yy} - M_{\\dot q}}{M_{uu\\delta_s} u^2}

    ``M_theta`` is computed in :meth:`reset` from the plant.  ``D_hat`` is
    integrated by forward Euler at the control period.  The command is clipped
    to the elevator limit; with ``anti_windup`` the ``D_hat`` update is skipped
    while the command is saturated and the update would push further into
    saturation (conditional integration, an addition to the paper's law).
    The step is one compiled call (numba), with numpy's operations in numpy's
    order (the same results bit for bit).

    Parameters
    ----------
    tc : float or array of shape (B,), default 9.0
        Planning window (s); the paper's value.
    sigma : float, array of shape (B,) or None, default None
        Adaptation gain (1/s).  Not given in the paper; ``None`` uses the
        documented choice ``sigma = 1 / tc`` (adaptation on the planning scale).
    anti_windup : bool, default True
        Conditional integration of ``D_hat`` under saturation.
    d0 : {"trim"} or float, default "trim"
        Initial ``D_hat`` (rad): the trim elevator (bumpless start from the
        trimmed state, the rule shared by every integrating controller here).

    References
    ----------
    Qu et al. (2025) Cascaded guidance, state estimation, and control for
    depth tracking of underactuated autonomous underwater vehicles.
    Communications Engineering. Eqs. 11-13, closed loop Eq. 21.
    """

    internal_names = ("D_hat", "theta_dd_des")
    tunable = {"tc": 3.0, "sigma": 0.2}
    signed_params = ("d0",)  # an elevator offset (rad): negative values are valid

    def __init__(
        self,
        tc: float = 9.0,
        sigma: float | None = None,
        anti_windup: bool = True,
        d0: str | float = "trim",
    ) -> None:
        self.tc = tc
        self.sigma = sigma
        self.anti_windup = anti_windup
        self.d0 = d0

    def reset(self, plant, h: float, batch: int) -> None:
        check_positive("proposed controller", h=h)
        tc = self.tc_ = per_run("proposed controller", "tc", self.tc, batch)
        self.sigma_ = per_run("proposed controller", "sigma", 1.0 / tc if self.sigma is None
                              else self.sigma, batch)
        self.m_theta_ = plant.params.pitch_control_inertia()
        self.delta_max_ = plant.delta_max
        self.h_ = float(h)
        d0 = initial_elevator(plant, self.d0)
        self.d_hat_ = np.full(batch, d0)
        self.acc_ = np.zeros(batch)
        self.c6_ = 6.0 / (tc * tc)
        self.c4_ = 4.0 / tc
        self.gain_ = self.h_ * self.sigma_ * self.m_theta_
        self.coef_ = columns(self.c6_, self.c4_, self.m_theta_, self.gain_, self.delta_max_)
        self.batch_ = batch

    def step(self, t: float, obs: Observation) -> np.ndarray:
        out = np.empty((3, self.batch_))  # fresh arrays: the command, the next D_hat, the acceleration
        theta_e = np.asarray(obs.theta_e, dtype=np.float64)
        theta_e_dot = np.asarray(obs.theta_e_dot, dtype=np.float64)
        _control_step(theta_e, theta_e_dot, self.d_hat_, self.coef_, bool(self.anti_windup), out)
        self.d_hat_, self.acc_ = out[1], out[2]
        return out[0]

    def internals(self) -> dict[str, np.ndarray]:
        return {"D_hat": self.d_hat_, "theta_dd_des": self.acc_}

    def linearise(self):
        """The law about trim, unsaturated (after :meth:`reset`), continuous time.

        ``delta = M_theta acc + D_hat`` and ``d D_hat / dt = sigma M_theta acc`` with
        ``acc = -6 theta_e / t_c^2 - 4 theta_e_dot / t_c``; ``delta`` and ``D_hat``
        are deviations from the trim elevator.

        Returns
        -------
        control.StateSpace
            State ``D_hat``; inputs ``theta_e, theta_e_dot``; output ``delta``
            (see :mod:`bench.linear_blocks`).
        """
        from bench.linear_blocks import error_controller_system

        acc = (-self.c6_, -self.c4_)  # gains per run (arrays) give a 3-D matrix: a clear error
        return error_controller_system([[0.0]], [[self.sigma_ * self.m_theta_ * g for g in acc]], [[1.0]],
                                       [[self.m_theta_ * g for g in acc]], ["D_hat"])


_T = numba.types
_M = _T.float64[:, ::1]
# theta_e, theta_e_dot, D_hat: contiguous vectors (an exact match is the fast call) or any float64 vector
_SIGNATURES = [_T.void(v, v, v, _M, _T.boolean, _M) for v in (_T.float64[::1],
                                                              _T.Array(_T.float64, 1, "A", readonly=True))]


@numba.njit(_SIGNATURES, cache=True, nogil=True)
def _control_step(theta_e, theta_e_dot, d_hat, coef, anti_windup, out):
    """The law of :class:`ProposedController` for every run, with numpy's operations in numpy's order.

    ``coef`` holds the rows ``c6 = 6 / tc^2``, ``c4 = 4 / tc``, ``M_theta``, ``h sigma M_theta`` and
    ``delta_max`` (one column, or one per run: :func:`bench.perrun.columns`); ``out`` ``(3, B)``
    receives the command, the next ``D_hat`` and the planned acceleration.  The clip propagates a
    NaN as ``numpy.maximum`` and ``numpy.minimum`` do, and the anti-windup multiplies the update by
    0 or 1 (so a NaN update stays NaN).
    """
    nb = out.shape[1]
    if theta_e.shape[0] != nb or theta_e_dot.shape[0] != nb or d_hat.shape[0] != nb:
        raise ValueError("proposed controller: theta_e, theta_e_dot and D_hat need one value per run")
    per_run = coef.shape[1] > 1
    for b in range(nb):
        c = b if per_run else 0
        acc = -(coef[0, c] * theta_e[b]) - coef[1, c] * theta_e_dot[b]
        raw = coef[2, c] * acc + d_hat[b]
        top = coef[4, c]
        low = raw if raw >= -top or raw != raw else -top
        cmd = low if low <= top or low != low else top
        inc = coef[3, c] * acc
        if anti_windup:  # skip the update while saturated and pushing further out (raw * inc > 0)
            inc = inc * (0.0 if raw != cmd and raw * inc > 0 else 1.0)
        out[0, b] = cmd
        out[1, b] = d_hat[b] + inc
        out[2, b] = acc
