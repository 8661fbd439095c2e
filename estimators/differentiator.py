"""The noise-filtering differentiator of Qu et al. (2025), Eqs. 14-19."""

from __future__ import annotations

import math

import numba
import numpy as np

from bench.perrun import per_run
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
    applies the update for the next sample, in one compiled call (numba, with
    numpy's order of operations: the results are those of the numpy sums).  The estimate starts at
    ``(y, 0)``; before ``k`` (or ``N``) samples exist the history is padded with
    the first sample, so the first fits see a constant signal.

    Parameters
    ----------
    td : float or array of shape (B,), default 2.0
        Planning window (s); the paper's value.
    k : int, default 10
        Samples in the quadratic fit (the paper gives none; ASSUMED: 10 samples,
        0.45 s at h = 0.05 s, short against td yet averaging the noise).
    n_filter : int, default 10
        Samples ``N`` in the acceleration regression (ASSUMED, same reasoning).

    References
    ----------
    Qu et al. (2025) Cascaded guidance, state estimation, and control for
    depth tracking of underactuated autonomous underwater vehicles.
    Communications Engineering. Eqs. 14-19.
    """

    internal_names = ("y_hat", "y_hat_dot", "a_f")
    tunable = {"td": 1.5}

    def __init__(self, td: float = 2.0, k: int = 10, n_filter: int = 10) -> None:
        self.td = td
        self.k = k
        self.n_filter = n_filter

    def reset(self, plant, h: float, batch: int) -> None:
        check_positive("differentiator", h=h)
        td = per_run("differentiator", "td", self.td, batch)
        for name in ("k", "n_filter"):
            v = getattr(self, name)
            if not (math.isfinite(v) and int(v) == v):
                raise ValueError(f"differentiator: {name} must be an integer, got {v!r}")
        if self.k < 3:
            raise ValueError(f"differentiator: k must be at least 3 for a quadratic fit, got {self.k}")
        if self.n_filter < 2:
            raise ValueError(f"differentiator: n_filter must be at least 2, got {self.n_filter}")
        k, n = int(self.k), int(self.n_filter)
        h = float(h)
        p = fit_weights(k, h, 2)
        # The filter is linear, and each step is three weighted sums (see _filter_step):
        #   steps 1-2   a = c . window - (6 / td^2) y_hat - (4 / td) y_hat_dot,
        #               c = 2 p2 + (6 / td^2) p0 + (4 / td) p1
        #               (one sum instead of three fits; equal up to round-off);
        #   step 3      a_f = line . (last n_filter values of a);
        #   step 4      [a_f, y_hat, y_hat_dot]_next = T [a_f, y_hat, y_hat_dot],
        #               T = [[1, 0, 0], [h^2 / 2, 1, h], [h, 0, 1]].
        # Weights are columns: one for every run, or one per run when td is per run.
        g_a, g_v = 6.0 / (td * td), 4.0 / td
        self.batch_ = batch
        if np.ndim(td) == 0:
            acc_w = (2.0 * p[2] + g_a * p[0] + g_v * p[1])[:, None]
            state_w = np.array([[-g_a], [-g_v]])
        else:
            acc_w = 2.0 * p[2][:, None] + g_a * p[0][:, None] + g_v * p[1][:, None]
            state_w = np.stack([-g_a, -g_v])
        self.acc_w_, self.state_w_ = np.ascontiguousarray(acc_w), np.ascontiguousarray(state_w)
        self.line_w_ = np.ascontiguousarray(fit_weights(n, h, 1)[0][:, None])
        self.taylor_ = np.array([[1.0, 0.0, 0.0], [0.5 * h * h, 1.0, h], [h, 0.0, 1.0]])
        # Time-major doubled ring buffers (rows are instants, columns runs): a sample is
        # written at rows i and i + k, so the window ending at i is the contiguous block of
        # rows [i + 1, i + k + 1), oldest first; ring_ holds the last rows written (i, j).
        self.ybuf_ = np.zeros((2 * k, batch))
        self.abuf_ = np.zeros((2 * n, batch))
        self.ring_ = np.zeros(2, dtype=np.int64)
        self.acc_ = np.zeros(batch)
        self.started_ = False
        self.y_hat_ = np.zeros(batch)
        self.y_hat_dot_ = np.zeros(batch)
        self.a_f_ = np.zeros(batch)

    def step(self, t: float, sample: ChannelSample) -> tuple[np.ndarray, np.ndarray]:
        y = np.asarray(sample.y, dtype=np.float64)
        first = not self.started_
        if first:
            self.y_hat_ = y.copy()
            self.started_ = True
        y_hat, y_hat_dot = self.y_hat_, self.y_hat_dot_
        nxt = np.empty((3, self.batch_))  # fresh arrays for the outputs
        _filter_step(y, y_hat, y_hat_dot, first, self.ring_, self.ybuf_, self.abuf_, self.acc_w_,
                     self.state_w_, self.line_w_, self.taylor_, self.acc_, nxt)
        self.a_f_, self.y_hat_, self.y_hat_dot_ = nxt[0], nxt[1], nxt[2]  # (indexing beats unpacking)
        return y_hat, y_hat_dot

    def internals(self) -> dict[str, np.ndarray]:
        return {"y_hat": self.y_hat_, "y_hat_dot": self.y_hat_dot_, "a_f": self.a_f_}


_T = numba.types
_M = _T.float64[:, ::1]
# the inputs y, y_hat, y_hat_dot: contiguous vectors (the engine's; an exact match is the fast call),
# or any float64 vector (strided or read-only: converted, about 2 us more per call)
_SIGNATURES = [_T.void(v, v, v, _T.boolean, _T.int64[::1], _M, _M, _M, _M, _M, _M, _T.float64[::1], _M)
               for v in (_T.float64[::1], _T.Array(_T.float64, 1, "A", readonly=True))]


@numba.njit(cache=True, inline="always")
def _weighted_rows(buf, start, w, out):
    """``out[b] = 0 + buf[start, b] w[0] + buf[start + 1, b] w[1] + ...``, added left to right.

    ``w`` is ``(rows, 1)`` (one weight column for every run) or ``(rows, B)``.
    """
    nb = buf.shape[1]
    for b in range(nb):
        out[b] = 0.0
    if w.shape[1] == 1:
        for r in range(w.shape[0]):
            wr = w[r, 0]
            for b in range(nb):
                out[b] = out[b] + buf[start + r, b] * wr
    else:
        for r in range(w.shape[0]):
            for b in range(nb):
                out[b] = out[b] + buf[start + r, b] * w[r, b]


@numba.njit(cache=True, inline="always")
def _push(buf, pos, values, fill):
    """Write ``values`` ``(B,)`` at rows ``pos`` and ``pos + len(buf) // 2`` of the doubled ring ``buf``
    (every row with ``fill``: the first sample)."""
    half = buf.shape[0] // 2
    for r in range(2 * half if fill else 0):
        for b in range(buf.shape[1]):
            buf[r, b] = values[b]
    for b in range(buf.shape[1]):
        buf[pos, b] = values[b]
        buf[pos + half, b] = values[b]


@numba.njit(_SIGNATURES, cache=True, nogil=True)
def _filter_step(y, y_hat, y_hat_dot, first, ring, ybuf, abuf, acc_w, state_w, line_w, taylor, acc, nxt):
    """One step of :class:`Differentiator` for every run: the sample ``y`` into the rings, then
    ``nxt`` ``(3, B)`` = the next ``(a_f, y_hat, y_hat_dot)`` from the current ``y_hat, y_hat_dot``.

    Every sum starts at 0 and adds its terms in order (numpy's row-by-row reductions, whatever
    the batch: each run gets the same operations), and the Taylor step multiplies by the zeros
    of ``taylor`` too, so a NaN or inf spreads as in the matrix product.  ``ring`` holds the
    rows last written in ``ybuf`` and ``abuf``; ``first`` fills both rings with the first values.
    """
    nb = ybuf.shape[1]
    if y.shape[0] != nb or y_hat.shape[0] != nb or y_hat_dot.shape[0] != nb:
        raise ValueError("differentiator: the sample and the estimate need one value per run")
    k = ybuf.shape[0] // 2
    n = abuf.shape[0] // 2
    i = ring[0] = (ring[0] + 1) % k
    j = ring[1] = (ring[1] + 1) % n
    _push(ybuf, i, y, first)
    # 1-2: quadratic fit of the window and planned acceleration, one weighted sum
    _weighted_rows(ybuf, i + 1, acc_w, acc)
    per_run = state_w.shape[1] > 1
    for b in range(nb):
        c = b if per_run else 0
        acc[b] = (acc[b] + y_hat[b] * state_w[0, c]) + y_hat_dot[b] * state_w[1, c]
    # 3: intercept of the straight line through the last n_filter accelerations
    _push(abuf, j, acc, first)
    a_f = nxt[0]
    _weighted_rows(abuf, j + 1, line_w, a_f)
    # 4: second-order Taylor step to the next sample
    for b in range(nb):
        x0, x1, x2 = a_f[b], y_hat[b], y_hat_dot[b]
        for r in range(3):
            nxt[r, b] = ((0.0 + taylor[r, 0] * x0) + taylor[r, 1] * x1) + taylor[r, 2] * x2
