"""Gyro and filtered backward-difference estimator (the baselines' plain estimator)."""

from __future__ import annotations

import math

import numpy as np

from bench.perrun import elementwise, per_run
from bench.plugin import ChannelSample, Estimator, check_positive
from bench.registry import ESTIMATORS


@ESTIMATORS.register("plain")
class Plain(Estimator):
    """Measured value, and a rate from the gyro or a filtered backward difference.

    The value estimate is the measured sample ``y`` itself.  The rate is
    ``sample.ydot_meas`` when the channel has a direct rate measurement (the
    pitch channel: gyro minus the reference's backward difference) and
    otherwise (the depth channel) a first-order low-pass of the one-step
    backward difference:

    .. math::

        d_k = (y_k - y_{k-1}) / h, \\qquad
        r_k = r_{k-1} + a (d_k - r_{k-1}), \\quad a = 1 - e^{-h / \\tau}

    i.e. the filter ``1 / (tau s + 1)`` discretised step-invariantly, stable
    for every ``h``; it starts at rest (``r_0 = 0``, as the proposed
    differentiator does).  The difference filter runs on every channel, so a
    channel whose rate measurement comes and goes keeps a warm estimate.

    Parameters
    ----------
    tau : float or array of shape (B,), default 0.5
        Low-pass time constant (s).  ASSUMED: about the span of the proposed
        differentiator's quadratic fit (10 samples, 0.45 s at h = 0.05 s), so
        both estimators average the depth noise over a similar window.

    References
    ----------
    Franklin, G. F., Powell, J. D. and Workman, M. L. (1998) Digital Control
    of Dynamic Systems, 3rd ed., Addison-Wesley (backward difference, ZOH
    discretisation of a first-order low-pass).
    """

    tunable = {"tau": 0.3}

    def __init__(self, tau: float = 0.5) -> None:
        self.tau = tau

    def reset(self, plant, h: float, batch: int) -> None:
        check_positive("plain estimator", h=h)
        tau = per_run("plain estimator", "tau", self.tau, batch)
        self.h_ = float(h)
        self.alpha_ = elementwise(lambda v: -math.expm1(-h / v), tau)
        self.prev_ = np.zeros(batch)
        self.rate_ = np.zeros(batch)
        self.started_ = False

    def step(self, t: float, sample: ChannelSample) -> tuple[np.ndarray, np.ndarray]:
        y = np.asarray(sample.y, dtype=float)
        if self.started_:
            diff = (y - self.prev_) / self.h_
            self.rate_ = self.rate_ + self.alpha_ * (diff - self.rate_)
        self.started_ = True
        self.prev_ = y.copy()
        rate = self.rate_ if sample.ydot_meas is None else np.asarray(sample.ydot_meas, float).copy()
        return y.copy(), rate.copy()
