"""The noise-filtering differentiator of Qu et al. (2025), Eqs. 14-19."""

from __future__ import annotations

import numpy as np

from bench.plugin import ChannelSample, Estimator, check_positive
from bench.registry import ESTIMATORS


def fit_weights(n: int, h: float, degree: int) -> np.ndarray:
    """Least-squares polynomial-fit weights on samples at times ``-(n-1)h, ..., -h, 0``.

    Returns an array of shape ``(degree + 1, n)`` whose row ``i`` maps the
    samples (oldest first) to the ``t**i`` coefficient of the fit at ``t = 0``.
    """
    if n < degree + 1:
        raise ValueError(f"a degree-{degree} fit needs at least {degree + 1} samples, got {n}")
    times = -h * np.arange(n - 1, -1, -1, dtype=float)
    a = np.vander(times, degree + 1, increasing=True)
    return np.linalg.pinv(a)


@ESTIMATORS.register("proposed")
class Differentiator(Estimator):
    """Second-order noise-filtering differentiator with planning window ``td``.

    Per control step, for the measured signal ``y``:

    1. fit a quadratic by least squares to the last ``k`` samples (Qu 14-16),
       giving the nominal ``(y, y_dot, y_ddot)``;
    2. plan the estimated acceleration (Qu 17)
       ``a = y_ddot - 6 (y_hat - y) / td**2 - 4 (y_hat_dot - y_dot) / td``;
    3. filter it: ``a_f`` is the intercept at the current time of a straight
       line fitted to the last ``N`` values of ``a`` (Qu 18);
    4. update by a second-order Taylor step (Qu 19)
       ``y_hat += h y_hat_dot + h**2 / 2 a_f``, ``y_hat_dot += h a_f``.

    The step returns the current estimate ``(y_hat, y_hat_dot)`` and then
    applies the update for the next sample.  The estimate starts at
    ``(y, 0)``; before ``k`` (or ``N``) samples exist the history is padded with
    the first sample, so the first fits see a constant signal.

    Parameters
    ----------
    td : float, default 2.0
        Planning window (s); the paper's value.
    k : int, default 10
        Samples in the quadratic fit (the paper gives none; ASSUMED: 10 samples,
        0.45 s at h = 0.05 s, short against td yet averaging the noise).
    n_filter : int, default 10
        Samples ``N`` in the acceleration regression (ASSUMED, same reasoning).

    References
    ----------
    Qu, Y. et al. (2025) Cascaded guidance, state estimation, and control for
    depth tracking of underactuated autonomous underwater vehicles.
    Communications Engineering. Eqs. 14-19.
    """

    internal_names = ("y_hat", "y_hat_dot", "a_f")

    def __init__(self, td: float = 2.0, k: int = 10, n_filter: int = 10) -> None:
        self.td = td
        self.k = k
        self.n_filter = n_filter

    def reset(self, plant, h: float, batch: int) -> None:
        check_positive("differentiator", td=self.td, h=h)
        for name in ("k", "n_filter"):
            v = getattr(self, name)
            if int(v) != v:
                raise ValueError(f"differentiator: {name} must be an integer, got {v!r}")
        if self.k < 3:
            raise ValueError(f"differentiator: k must be at least 3 for a quadratic fit, got {self.k}")
        if self.n_filter < 2:
            raise ValueError(f"differentiator: n_filter must be at least 2, got {self.n_filter}")
        k, n = int(self.k), int(self.n_filter)
        p = fit_weights(k, h, 2)
        # rows: y, y_dot, y_ddot = 2 * c2
        self.quad_w_ = np.stack([p[0], p[1], 2.0 * p[2]])[:, None, :]
        self.line_w_ = fit_weights(n, h, 1)[0]
        self.h_ = float(h)
        self.batch_ = batch
        # doubled ring buffers: a sample is written at i and i + n, so the
        # window ending at i is the contiguous slice [i + 1, i + n + 1)
        self.ybuf_ = np.zeros((batch, 2 * k))
        self.abuf_ = np.zeros((batch, 2 * n))
        self.yi_ = 0
        self.ai_ = 0
        self.started_ = False
        self.y_hat_ = np.zeros(batch)
        self.y_hat_dot_ = np.zeros(batch)
        self.a_f_ = np.zeros(batch)

    def step(self, t: float, sample: ChannelSample) -> tuple[np.ndarray, np.ndarray]:
        y = sample.y
        k, n = int(self.k), int(self.n_filter)
        first = not self.started_
        if first:
            self.ybuf_[:] = y[:, None]
            self.y_hat_ = y.copy()
            self.started_ = True
        i = self.yi_ = (self.yi_ + 1) % k
        self.ybuf_[:, i] = y
        self.ybuf_[:, i + k] = y
        window = self.ybuf_[:, i + 1:i + k + 1]
        y_nom, yd_nom, ydd_nom = (window[None, :, :] * self.quad_w_).sum(axis=2)
        td = self.td
        a = ydd_nom - 6.0 * (self.y_hat_ - y_nom) / td**2 - 4.0 * (self.y_hat_dot_ - yd_nom) / td
        if first:
            self.abuf_[:] = a[:, None]
        j = self.ai_ = (self.ai_ + 1) % n
        self.abuf_[:, j] = a
        self.abuf_[:, j + n] = a
        a_f = (self.abuf_[:, j + 1:j + n + 1] * self.line_w_).sum(axis=1)
        out = self.y_hat_, self.y_hat_dot_
        h = self.h_
        self.y_hat_ = self.y_hat_ + h * self.y_hat_dot_ + 0.5 * h * h * a_f
        self.y_hat_dot_ = self.y_hat_dot_ + h * a_f
        self.a_f_ = a_f
        return out

    def internals(self) -> dict[str, np.ndarray]:
        return {"y_hat": self.y_hat_, "y_hat_dot": self.y_hat_dot_, "a_f": self.a_f_}
