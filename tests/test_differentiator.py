"""The noise-filtering differentiator (Qu 14-19) on quadratics, sinusoids and bad input.

What is exact on a quadratic ``y = c0 + c1 t + c2 t^2`` once ``k`` true samples are in
the window: the least-squares quadratic fit returns ``(y, y_dot, 2 c2)`` exactly, and the
Taylor update is exact.  The estimation errors ``e = y_hat - y``, ``e' = y_hat_dot - y_dot``
then obey the planned linear recursion

    e_{n+1} = e_n + h e'_n + h^2/2 r_n,   e'_{n+1} = e'_n + h r_n,
    r_n = intercept of the line fitted to the last N values of  -6 e / td^2 - 4 e' / td,

which does not depend on the signal: it decays like the planned cubic, exp(-2 t / td)
(the poles of s^2 + 4 s / td + 6 / td^2 are (-2 +- j sqrt 2) / td), and zero error stays zero.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from bench.plugin import ChannelSample
from estimators.differentiator import Differentiator, fit_weights

H = 0.05


def run(diff: Differentiator, y: np.ndarray, h: float = H):
    """Feed samples ``y`` (shape (n,) or (n, B)); returns y_hat, y_hat_dot, a_f, each (n, B)."""
    y = np.asarray(y, float)
    if y.ndim == 1:
        y = y[:, None]
    out = np.empty((3,) + y.shape)
    for i, yi in enumerate(y):
        y_hat, y_hat_dot = diff.step(i * h, ChannelSample(yi.copy(), yi.copy(), np.zeros_like(yi)))
        out[0, i], out[1, i] = y_hat, y_hat_dot
        out[2, i] = diff.internals()["a_f"]
    return out


def started(td=2.0, k=10, n_filter=10, batch=1, h=H) -> Differentiator:
    d = Differentiator(td=td, k=k, n_filter=n_filter)
    d.reset(None, h, batch)
    return d


def quadratic(c, t):
    c0, c1, c2 = c
    return c0 + c1 * t + c2 * t * t, c1 + 2 * c2 * t


QUADRATICS = [(0.3, 0.7, -0.25), (-2.0, -1.5, 0.1), (5.0, 0.0, 0.4)]


# --------------------------------------------------------------------------------------
# quadratics
# --------------------------------------------------------------------------------------
@pytest.mark.parametrize("td", [2.0, 4.0])
@pytest.mark.parametrize("c", QUADRATICS)
def test_start_up_transient_decays_as_planned(td, c):
    """After 5 td and 10 td the error is below the planned envelope exp(-2 t / td).

    Tolerance: the start-up error scale is E = |c1| td + |c2| td^2 in y (the estimate
    starts with zero rate; the padded history hides the curvature) and E / td in the rate;
    the error is bounded by E exp(-2 t / td).  At 5 td that is E e^-10 ~ 4.5e-5 E; at
    10 td, E e^-20 ~ 2e-9 E.  Observed errors sit 4-25x below.  A slower law (e.g. the
    gains 4/td and 6/td^2 halved) or a bias (an inexact fit or update) breaks the bound.
    The envelope is the continuous plan's, so it needs the fit windows (k h = N h = 0.45 s)
    short against td: at td = 1 s the windows' lag slows the rate error to ~1.5x the envelope.
    """
    t = H * np.arange(round(12 * td / H) + 1)
    y, yd = quadratic(c, t)
    y_hat, y_hat_dot, _ = run(started(td=td), y)
    e, ed = y_hat[:, 0] - y, y_hat_dot[:, 0] - yd
    scale = abs(c[1]) * td + abs(c[2]) * td**2
    for m in (5, 10):
        j = round(m * td / H)
        env = math.exp(-2.0 * m)
        assert np.max(np.abs(e[j:])) < scale * env, (m, np.max(np.abs(e[j:])), scale * env)
        assert np.max(np.abs(ed[j:])) < scale / td * env, (m, np.max(np.abs(ed[j:])), scale / td * env)
    # there was a transient to decay (the test is not vacuous)
    assert np.max(np.abs(ed)) > 0.1 * abs(c[1]) + 0.01


@pytest.mark.parametrize("c", QUADRATICS)
def test_error_obeys_the_planned_linear_recursion(c):
    """Black-box check of the recursion above, once k + N samples have been seen."""
    td, k, n_filter = 2.0, 10, 10
    n = 200
    t = H * np.arange(n)
    y, yd = quadratic(c, t)
    y_hat, y_hat_dot, a_f = (v[:, 0] for v in run(started(td, k, n_filter), y))
    e, ed = y_hat - y, y_hat_dot - yd
    r = a_f - 2.0 * c[2]  # a_f minus the true acceleration
    # the step returns the estimate at t_n, then updates it with a_f[n] for t_{n+1}
    np.testing.assert_allclose(e[1:], e[:-1] + H * ed[:-1] + 0.5 * H**2 * r[:-1], rtol=0, atol=1e-12)
    np.testing.assert_allclose(ed[1:], ed[:-1] + H * r[:-1], rtol=0, atol=1e-11)
    # planned acceleration error, then its straight-line intercept over the last N values
    planned = -6.0 * e / td**2 - 4.0 * ed / td
    tt = H * np.arange(-(n_filter - 1), 1)
    start = k + n_filter
    expected = np.array([np.polyfit(tt, planned[i - n_filter + 1:i + 1], 1)[1] for i in range(start, n)])
    np.testing.assert_allclose(r[start:], expected, rtol=0, atol=1e-10)
    assert np.max(np.abs(r[start:])) > 1e-3  # a live transient, not zeros compared with zeros


def start_at_truth(diff: Differentiator, c, n_hist: int):
    """Feed ``n_hist`` true samples of the quadratic at t = -n_hist h ... -h with the
    estimate forced to the truth before each step, so that the sample window and the
    acceleration window hold error-free history; returns the time of the next sample."""
    for i in range(n_hist):
        t = (i - n_hist) * H
        y, yd = quadratic(c, np.array([t]))
        diff.y_hat_, diff.y_hat_dot_ = y.copy(), yd.copy()
        diff.step(t, ChannelSample(y, y, yd))
    y, yd = quadratic(c, np.array([0.0]))
    diff.y_hat_, diff.y_hat_dot_ = y.copy(), yd.copy()


@pytest.mark.parametrize("c", QUADRATICS)
def test_zero_error_is_preserved_from_the_true_state(c):
    """Started at the true state with full history, the estimate tracks a quadratic exactly.

    Round-off only: the fit weights are O(1/h^2) for y_ddot, so y_ddot carries
    ~eps |y| / h^2 ~ 1e-13 and the integrated errors stay far below 1e-9 over 10 td."""
    td, k, n_filter = 2.0, 10, 10
    d = started(td, k, n_filter)
    start_at_truth(d, c, k + n_filter + 5)
    t = H * np.arange(round(10 * td / H))
    y, yd = quadratic(c, t)
    y_hat, y_hat_dot, a_f = (v[:, 0] for v in run(d, y))
    scale = 1.0 + np.max(np.abs(y))
    assert np.max(np.abs(y_hat - y)) < 1e-10 * scale
    assert np.max(np.abs(y_hat_dot - yd)) < 1e-10 * scale
    assert np.max(np.abs(a_f - 2 * c[2])) < 1e-9 * scale
    # the same signal from the default start has an O(1) transient: the start matters
    y_hat0, _, _ = run(started(td, k, n_filter), y)
    assert np.max(np.abs(y_hat0[:, 0] - y)) > 1e-3


def test_constant_signal_is_exact_from_the_default_start():
    """A constant is the one quadratic whose padded start is the true state."""
    y_hat, y_hat_dot, a_f = run(started(), np.full(100, 1.234))
    assert np.all(y_hat == pytest.approx(1.234, abs=1e-13))
    assert np.max(np.abs(y_hat_dot)) < 1e-12 and np.max(np.abs(a_f)) < 1e-10


def test_batch_runs_are_independent():
    """Each column of a batch is the same filter as a batch of one."""
    t = H * np.arange(300)
    ys = np.stack([quadratic(c, t)[0] for c in QUADRATICS], axis=1)
    batch = run(started(batch=3), ys)
    for j in range(3):
        single = run(started(batch=1), ys[:, j])
        np.testing.assert_allclose(batch[:, :, j], single[:, :, 0], rtol=1e-14, atol=1e-15)


# --------------------------------------------------------------------------------------
# sinusoid with noise
# --------------------------------------------------------------------------------------
def test_sinusoid_with_noise_converges_within_a_few_td():
    """A 1 m, 20 s sinusoid with 2 mm depth-gauge noise (the paper's accuracy), td = 2 s.

    After 3 td the initial rate error (the full amplitude A w, since the estimate starts
    at zero rate) has decayed by e^-6 ~ 2.5e-3; what remains is the smooth lag on the
    sinusoid (noise-free run) plus the filtered noise (noisy minus noise-free run).
    Measured: lag 1.2e-3 m/s rms in rate, 4.3 mm rms in position; noise share
    0.010 m/s and 1.4 mm rms, against sqrt(2) sigma / h = 0.057 m/s for a raw difference.
    """
    td, amp, period, sigma = 2.0, 1.0, 20.0, 0.002
    w = 2 * math.pi / period
    t = H * np.arange(round(12 * td / H))
    y, yd = amp * np.sin(w * t), amp * w * np.cos(w * t)
    noise = np.random.default_rng(7).normal(0.0, sigma, size=(len(t), 32))
    clean = run(started(td=td), y)
    noisy = run(started(td=td, batch=32), y[:, None] + noise)
    late = t >= 3 * td
    rate_clean = np.abs(clean[1][late, 0] - yd[late])
    assert abs(clean[1][0, 0] - yd[0]) == pytest.approx(amp * w)  # starts with the full rate error
    # converged: after 3 td the noise-free rate error is small against A w and its start
    assert np.max(rate_clean) < 0.05 * amp * w
    assert np.max(rate_clean) < 0.05 * np.max(np.abs(clean[1][~late, 0] - yd[~late]))
    # with noise: total rate error small against A w, noise share well filtered
    rate_noisy = np.sqrt(np.mean((noisy[1][late] - yd[late, None]) ** 2))
    assert rate_noisy < 0.1 * amp * w
    share_rate = np.std(noisy[1][late] - clean[1][late])
    share_pos = np.std(noisy[0][late] - clean[0][late])
    assert share_rate < 0.25 * math.sqrt(2) * sigma / H
    assert share_pos < sigma  # the position estimate is smoother than the gauge
    assert share_rate > 0.0 and share_pos > 0.0


# --------------------------------------------------------------------------------------
# fit weights
# --------------------------------------------------------------------------------------
@pytest.mark.parametrize("degree, n, h", [(1, 10, 0.05), (2, 10, 0.05), (2, 3, 0.1), (3, 25, 0.01)])
def test_fit_weights_reproduce_polynomial_coefficients(degree, n, h):
    rng = np.random.default_rng(degree * 100 + n)
    w = fit_weights(n, h, degree)
    assert w.shape == (degree + 1, n)
    times = -h * np.arange(n - 1, -1, -1)  # oldest first, newest at t = 0
    for _ in range(5):
        coeffs = rng.normal(size=degree + 1)
        samples = np.polynomial.polynomial.polyval(times, coeffs)
        np.testing.assert_allclose(w @ samples, coeffs, rtol=1e-9, atol=1e-9)
    # least squares, not interpolation: a higher-degree term is averaged, not reproduced
    if n > degree + 1:
        assert not np.allclose(w @ times ** (degree + 1), 0.0)


def test_fit_weights_need_enough_samples():
    with pytest.raises(ValueError, match="degree-2 fit needs at least 3 samples"):
        fit_weights(2, 0.05, 2)


# --------------------------------------------------------------------------------------
# bad hyper-parameters
# --------------------------------------------------------------------------------------
@pytest.mark.parametrize("kwargs, match", [
    (dict(k=2), "k must be at least 3"),
    (dict(k=4.5), "k must be an integer"),
    (dict(n_filter=1), "n_filter must be at least 2"),
    (dict(n_filter=3.5), "n_filter must be an integer"),
    (dict(td=0.0), "td must be a positive"),
    (dict(td=-2.0), "td must be a positive"),
    (dict(td=math.nan), "td must be a positive"),
    (dict(td=math.inf), "td must be a positive"),
])
def test_bad_hyper_parameters(kwargs, match):
    with pytest.raises(ValueError, match=match):
        Differentiator(**kwargs).reset(None, H, 2)


@pytest.mark.parametrize("h", [0.0, -0.05])
def test_bad_period(h):
    with pytest.raises(ValueError, match="h must be a positive"):
        Differentiator().reset(None, h, 2)


def test_any_float64_layout_gives_the_same_bits_and_a_nan_stays_in_its_run():
    """The compiled step takes contiguous, strided and read-only samples alike; a NaN sample (run 1,
    from step 3 on) poisons its own run only; every run equals the same run alone."""
    rng = np.random.default_rng(7)
    y = rng.normal(size=(30, 3))
    y[3:, 1] = np.nan

    def feed(layout):
        d = started(batch=3)
        out = []
        for i, yi in enumerate(y):
            sample = layout(yi)
            y_hat, y_hat_dot = d.step(i * H, ChannelSample(sample, sample, np.zeros(3)))
            out.append([y_hat.copy(), y_hat_dot.copy()])
        return np.array(out)

    def frozen(v):
        v = v.copy()
        v.flags.writeable = False
        return v

    contiguous = feed(np.copy)
    np.testing.assert_array_equal(feed(lambda v: np.repeat(v, 2)[::2]), contiguous)
    np.testing.assert_array_equal(feed(frozen), contiguous)
    assert np.isnan(contiguous[4:, :, 1]).all() and np.isfinite(contiguous[:, :, [0, 2]]).all()
    for r in (0, 2):
        alone = run(started(), y[:, r])
        np.testing.assert_array_equal(alone[0, :, 0], contiguous[:, 0, r])
        np.testing.assert_array_equal(alone[1, :, 0], contiguous[:, 1, r])
