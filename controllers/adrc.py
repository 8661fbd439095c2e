"""Linear active disturbance rejection pitch controller (baseline)."""

from __future__ import annotations

import math

import numpy as np
from scipy import linalg

from bench.perrun import per_run, saturate
from bench.plugin import Controller, Observation, check_positive, initial_elevator
from bench.registry import CONTROLLERS
from controllers.default_gains import rule_frequency


@CONTROLLERS.register("adrc")
class ADRC(Controller):
    """Linear ADRC with its own third-order extended state observer (ESO).

    Model ``theta_ddot = f + b0 delta_s`` with the total disturbance ``f`` as
    an extra state.  Continuous ESO on the measured pitch ``y = theta_meas``
    and the *applied* (saturated, and rate-limited when the plant has a slew
    limit) elevator ``u``:

    .. math::

        \\dot z_1 = z_2 + 3\\omega_o (y - z_1), \\quad
        \\dot z_2 = z_3 + 3\\omega_o^2 (y - z_1) + b_0 u, \\quad
        \\dot z_3 = \\omega_o^3 (y - z_1)

    and control ``u = (omega_c^2 (r - z_1) - 2 omega_c z_2 - z_3) / b0`` with
    ``r = theta_ref`` (Gao 2003).  The command is clipped to the limit.

    Discrete form: ZOH-exact (step-invariant).  The ESO is linear,
    ``z' = A_o z + B_o [u, y]`` with ``A_o = A - L C`` (all poles at
    ``-omega_o``); with ``u`` and ``y`` held over the period,
    ``z_{k+1} = Phi z_k + Gamma [u_k, y_k]``, ``Phi = exp(A_o h)``,
    ``Gamma = int_0^h exp(A_o s) ds B_o``, computed in :meth:`reset` from one
    matrix exponential of the augmented matrix.  Its poles are
    ``exp(-omega_o h)``, stable for every ``h`` (no forward-Euler limit).  The
    command at ``t_k`` uses the one-step prediction ``z_k`` (data up to
    ``t_{k-1}``), then the ESO absorbs ``y_k`` and the applied ``u_k`` (in
    :meth:`applied`, called by the loop right after :meth:`step`).
    Feeding the applied input keeps ``z_3`` from winding up.

    ``b0 = plant.params.pitch_input_gain()`` (negative for REMUS-like
    vehicles), computed in :meth:`reset`.  Start: ``z_1`` = first measured
    pitch, ``z_2 = 0``, ``z_3 = -b0 delta_0`` so that the first command is the
    trim elevator when on reference (the shared ``d0: trim`` rule).

    Default bandwidths (``None``), the shared rule of :mod:`controllers.default_gains`:
    ``omega_c`` gives the ideal loop ``omega_c^2 / (s + omega_c)^2`` the
    proposed controller's -3 dB bandwidth, ``omega_o = 5 omega_c``.

    Parameters
    ----------
    wc : float, array of shape (B,) or None, default None
        Controller bandwidth (rad/s); ``None``: rule.
    wo_ratio : float or array of shape (B,), default 5.0
        ``omega_o / omega_c``; 5 lies in the 3-10 range of the ADRC
        literature (Gao 2003; ``docs/references.md``), ASSUMED.
    d0 : {"trim"} or float, default "trim"
        Elevator (rad) whose disturbance ``-b0 d0`` initialises ``z_3``.
    bandwidth_tc, bandwidth_sigma : float, float or None
        Window (s) and adaptation gain (1/s) of the proposed controller whose
        bandwidth the rule matches.

    References
    ----------
    Gao, Z. (2003) Scaling and bandwidth-parameterization based controller
    tuning. Proc. American Control Conference.
    Miklosovic, R., Radke, A. and Gao, Z. (2006) Discrete implementation and
    generalization of the extended state observer. Proc. American Control
    Conference (discrete ESO forms).
    """

    internal_names = ("z1", "z2", "z3")
    tunable = {"wc": 1.0, "wo_ratio": 4.0}
    signed_params = ("d0",)  # an elevator offset (rad): negative values are valid

    def __init__(
        self,
        wc: float | None = None,
        wo_ratio: float = 5.0,
        d0: str | float = "trim",
        bandwidth_tc: float = 9.0,
        bandwidth_sigma: float | None = None,
    ) -> None:
        self.wc = wc
        self.wo_ratio = wo_ratio
        self.d0 = d0
        self.bandwidth_tc = bandwidth_tc
        self.bandwidth_sigma = bandwidth_sigma

    def reset(self, plant, h: float, batch: int) -> None:
        check_positive("adrc controller", h=h)
        wo_ratio = per_run("adrc controller", "wo_ratio", self.wo_ratio, batch)
        b0 = plant.params.pitch_input_gain()
        if not (math.isfinite(b0) and b0 != 0):
            raise ValueError(f"adrc controller: plant pitch input gain must be nonzero, got {b0!r}")
        self.b0_ = b0
        wc = rule_frequency("adrc", self.bandwidth_tc, self.bandwidth_sigma) if self.wc is None \
            else self.wc
        wc = per_run("adrc controller", "wc", wc, batch)
        wo = wo_ratio * wc
        self.wc_, self.wo_ = wc, wo
        if np.ndim(wo) == 0:
            self.phi_, self.gamma_ = eso_discretisation(wo, b0, h)
        else:  # one discretisation per run, (3, 3, B) and (3, 2, B): entries [i, j] are (B,) arrays
            pairs = [eso_discretisation(float(w), b0, h) for w in wo]
            self.phi_ = np.stack([f for f, _ in pairs], axis=-1)
            self.gamma_ = np.stack([g for _, g in pairs], axis=-1)
        self.h_ = float(h)
        self.delta_max_ = plant.delta_max
        d0 = initial_elevator(plant, self.d0)
        self.y_ = np.zeros(batch)
        self.z1_ = np.zeros(batch)
        self.z2_ = np.zeros(batch)
        self.z3_ = np.full(batch, -b0 * d0)
        self.started_ = False

    def step(self, t: float, obs: Observation) -> np.ndarray:
        y = obs.theta_meas
        if not self.started_:
            self.z1_ = np.array(y, dtype=float, copy=True)
            self.started_ = True
        wc = self.wc_
        raw = (wc * wc * (obs.theta_ref - self.z1_) - 2.0 * wc * self.z2_ - self.z3_) / self.b0_
        self.y_ = y
        return saturate(raw, self.delta_max_)

    def applied(self, delta: np.ndarray) -> None:
        """ESO update with this period's measurement and the elevator the loop applied."""
        f, g, y = self.phi_, self.gamma_, self.y_
        z1, z2, z3 = self.z1_, self.z2_, self.z3_
        self.z1_ = f[0, 0] * z1 + f[0, 1] * z2 + f[0, 2] * z3 + g[0, 0] * delta + g[0, 1] * y
        self.z2_ = f[1, 0] * z1 + f[1, 1] * z2 + f[1, 2] * z3 + g[1, 0] * delta + g[1, 1] * y
        self.z3_ = f[2, 0] * z1 + f[2, 1] * z2 + f[2, 2] * z3 + g[2, 0] * delta + g[2, 1] * y

    def internals(self) -> dict[str, np.ndarray]:
        return {"z1": self.z1_, "z2": self.z2_, "z3": self.z3_}

    def linearise(self):
        """The law and its continuous-time ESO about trim, unsaturated (after :meth:`reset`).

        ESO ``dz/dt = A z + b0 e2 delta + L (theta - z1)`` with ``L = (3 wo, 3 wo^2, wo^3)``
        and the command ``delta = (wc^2 (theta_ref - z1) - 2 wc z2 - z3) / b0`` fed
        back to the ESO inside the controller (applied = commanded when unsaturated).
        ADRC does not act on the pitch error alone, so its inputs are the reference
        and the measured pitch.

        Returns
        -------
        control.StateSpace
            States ``z1, z2, z3``; inputs ``theta_ref, theta``; output ``delta``
            (see :mod:`bench.linear_blocks`).
        """
        from bench.linear_blocks import state_space

        wc, b0 = self.wc_, self.b0_
        a_o, b_o = eso_matrices(self.wo_, b0)
        k = np.array([-wc * wc, -2.0 * wc, -1.0]) / b0  # delta = k z + (wc^2 / b0) theta_ref
        b = b_o[:, 0]
        a = a_o + np.outer(b, k)
        bb = np.column_stack([b * wc * wc / b0, b_o[:, 1]])
        return state_space(a, bb, k[None, :], [[wc * wc / b0, 0.0]], ["z1", "z2", "z3"],
                           ["theta_ref", "theta"], ["delta"])


def eso_matrices(wo: float, b0: float) -> tuple[np.ndarray, np.ndarray]:
    """The continuous-time ESO with all poles at ``-wo``: ``dz/dt = A_o z + B_o (delta, theta)``.

    ``A_o = A - L e1^T`` and ``B_o = [b0 e2, L]`` with ``L = (3 wo, 3 wo^2, wo^3)``.
    """
    gains = np.array([3.0 * wo, 3.0 * wo**2, wo**3])
    a = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 0.0]])
    return a - np.outer(gains, [1.0, 0.0, 0.0]), np.column_stack([[0.0, b0, 0.0], gains])


def eso_discretisation(wo: float, b0: float, h: float) -> tuple[np.ndarray, np.ndarray]:
    """ZOH-exact ``(Phi, Gamma)`` of :func:`eso_matrices` (one matrix exponential)."""
    a_o, b_o = eso_matrices(wo, b0)
    aug = np.zeros((5, 5))
    aug[:3, :3] = a_o * h
    aug[:3, 3:] = b_o * h
    e = linalg.expm(aug)
    return e[:3, :3].copy(), e[:3, 3:].copy()
