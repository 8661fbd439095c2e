"""Property-based tests (hypothesis): the indices, the differentiator and configuration checks."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from omegaconf import OmegaConf

from bench.config_check import ConfigError, check_top_level
from bench.metrics import error_indices, input_indices, time_to_stay_within
from bench.plugin import ChannelSample
from estimators.differentiator import Differentiator, fit_weights

settings.register_profile("depthbench", deadline=None, max_examples=60)
settings.load_profile("depthbench")

finite = st.floats(-1e3, 1e3, allow_nan=False, allow_infinity=False)
errors = arrays(np.float64, st.tuples(st.integers(1, 4), st.integers(1, 50)), elements=finite)


# --------------------------------------------------------------------------------------
# indices
# --------------------------------------------------------------------------------------
@given(errors)
def test_average_and_spread_never_exceed_the_maximum(e):
    idx = error_indices(e)
    tol = 1e-9 * (1.0 + idx["MAE"])
    assert np.all(idx["AAE"] >= 0) and np.all(idx["SDE"] >= 0)
    assert np.all(idx["AAE"] <= idx["MAE"] + tol)
    assert np.all(idx["SDE"] <= idx["MAE"] + tol)


@given(errors, finite)
def test_spread_ignores_a_shift(e, c):
    scale = 1e-9 * (1.0 + np.abs(e).max() + abs(c))
    np.testing.assert_allclose(error_indices(e + c)["SDE"], error_indices(e)["SDE"], atol=scale)


@given(errors, st.floats(-100, 100, allow_nan=False).filter(lambda k: abs(k) > 1e-3))
def test_indices_scale_with_the_error(e, k):
    a, b = error_indices(k * e), error_indices(e)
    for name in ("AAE", "SDE", "MAE"):
        np.testing.assert_allclose(a[name], abs(k) * b[name], rtol=1e-9, atol=1e-9 * abs(k))


@given(finite, st.integers(1, 200), st.floats(1e-3, 1.0))
def test_input_indices_of_a_constant(u, n, dt):
    idx = input_indices(np.full((1, n), u), dt)
    assert idx["IACI"][0] == pytest.approx(abs(u) * n * dt, rel=1e-12, abs=1e-300)
    assert idx["SDCI"][0] == pytest.approx(0.0, abs=1e-12 * (1.0 + abs(u)))


@given(st.floats(0.0, 1.0), st.floats(1.001, 10.0), st.integers(2, 100))
def test_a_band_never_left_is_held_from_the_start(level, widen, n):
    t = np.arange(n, dtype=float)
    got = time_to_stay_within(t, np.full((1, n), level), tol=level * widen + 1e-12, hold=0.0)
    assert got[0] == t[0]


# --------------------------------------------------------------------------------------
# the differentiator
# --------------------------------------------------------------------------------------
@given(st.integers(3, 30), st.floats(0.01, 0.5), st.lists(finite, min_size=1, max_size=3))
def test_the_fit_is_exact_on_polynomials_up_to_degree_two(n, h, coefficients):
    """Qu 14-16: the least-squares quadratic recovers a polynomial of degree <= 2 exactly."""
    times = -h * np.arange(n - 1, -1, -1)
    samples = sum(c * times**i for i, c in enumerate(coefficients))
    got = fit_weights(n, h, 2) @ samples
    want = np.zeros(3)
    want[:len(coefficients)] = coefficients
    scale = 1.0 + np.abs(coefficients).max() * max(1.0, (n * h) ** 2)
    np.testing.assert_allclose(got, want, atol=1e-7 * scale / min(1.0, h) ** 2)


def run_differentiator(signal: np.ndarray, td: float, h: float) -> np.ndarray:
    """Estimates ``(y_hat, y_hat_dot)`` of shape (2, B, n) for signals of shape (B, n)."""
    est = Differentiator(td=td)
    est.reset(None, h, signal.shape[0])
    out = np.empty((2, *signal.shape))
    zero = np.zeros(signal.shape[0])
    for i in range(signal.shape[1]):
        out[:, :, i] = est.step(i * h, ChannelSample(signal[:, i].copy(), zero, zero))
    return out


signals = arrays(np.float64, st.tuples(st.integers(1, 3), st.integers(2, 40)), elements=finite)


@given(signals, signals, finite, finite, st.floats(0.5, 5.0))
def test_the_differentiator_is_linear(x, y, a, b, td):
    n = min(x.shape[1], y.shape[1])
    rows = min(x.shape[0], y.shape[0])
    x, y = x[:rows, :n], y[:rows, :n]
    h = 0.05
    combined = run_differentiator(a * x + b * y, td, h)
    separate = a * run_differentiator(x, td, h) + b * run_differentiator(y, td, h)
    scale = 1.0 + (abs(a) + abs(b)) * max(np.abs(x).max(), np.abs(y).max())
    np.testing.assert_allclose(combined, separate, atol=1e-6 * scale, rtol=0)


@given(finite, st.floats(0.5, 5.0), st.integers(2, 60))
def test_the_differentiator_holds_a_constant(c, td, n):
    out = run_differentiator(np.full((1, n), c), td, 0.05)
    np.testing.assert_allclose(out[0], c, atol=1e-9 * (1.0 + abs(c)))
    np.testing.assert_allclose(out[1], 0.0, atol=1e-8 * (1.0 + abs(c)))


# --------------------------------------------------------------------------------------
# configuration checks
# --------------------------------------------------------------------------------------
def top(**values):
    base = {"seeds": 10, "h": 0.05, "log_every": 1, "log": "all", "save_trajectory": False,
            "plot": True, "force": False}
    return OmegaConf.create({**base, **values})


@given(st.integers(1, 10**6))
def test_any_positive_seed_count_passes(n):
    assert check_top_level(top(seeds=n)) == n


@given(st.one_of(st.integers(max_value=0), st.floats(allow_nan=True), st.text(max_size=5), st.booleans()))
def test_anything_else_for_seeds_is_refused_naming_the_field(value):
    with pytest.raises(ConfigError, match=r"^seeds must be an integer >= 1"):
        check_top_level(top(seeds=value))


@given(st.floats(1e-6, 1e3))
def test_any_positive_period_passes(h):
    check_top_level(top(h=h))


@given(st.one_of(st.floats(max_value=0.0), st.just(math.inf), st.just(math.nan), st.text(max_size=3)))
def test_a_bad_period_is_refused_naming_the_field(h):
    with pytest.raises(ConfigError, match=r"^h must be a positive"):
        check_top_level(top(h=h))


@given(st.floats(0.1, 500), st.floats(1.0001, 10))
def test_a_window_longer_than_the_run_is_refused(duration, factor):
    from bench.scenario import Scenario

    with pytest.raises(ValueError, match="final_window"):
        Scenario(duration=duration, final_window=duration * factor)
