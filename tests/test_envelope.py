"""The divergence envelope and the bookkeeping of failed runs, on hand-made states."""

from __future__ import annotations

import math

import numpy as np
import pytest

from bench.envelope import Envelope, failure_reason, record_failures


def test_defaults_and_pitch_in_radians():
    env = Envelope()
    assert (env.max_pitch_deg, env.max_depth_error) == (80.0, 50.0)
    assert env.max_pitch == pytest.approx(math.radians(80.0))
    assert Envelope(max_pitch_deg=45.0).max_pitch == pytest.approx(math.pi / 4)


@pytest.mark.parametrize("kwargs, message", [
    ({"max_pitch_deg": 0.0}, "envelope max_pitch_deg must lie in (0, 90], got 0.0"),
    ({"max_pitch_deg": 90.5}, "envelope max_pitch_deg must lie in (0, 90], got 90.5"),
    ({"max_depth_error": 0.0}, "envelope max_depth_error must be positive, got 0.0"),
    ({"max_depth_error": -1.0}, "envelope max_depth_error must be positive, got -1.0"),
])
def test_invalid_bounds(kwargs, message):
    with pytest.raises(ValueError) as info:
        Envelope(**kwargs)
    assert str(info.value) == message


def test_boundary_bounds_are_accepted():
    assert Envelope(max_pitch_deg=90.0).max_pitch_deg == 90.0
    assert Envelope(max_pitch_deg=0.5).max_pitch_deg == 0.5  # any positive bound
    assert Envelope(max_depth_error=1e-9).max_depth_error == 1e-9


def test_failure_reasons():
    env = Envelope(max_pitch_deg=30.0, max_depth_error=5.0)
    assert failure_reason(np.array([0.0, np.nan, 0.0, 0.0]), 2.0, 1.234, env) == \
        "state became non-finite at t = 1.23 s"
    assert failure_reason(np.array([0.0, 0.0, 2.0, math.radians(-31.0)]), 2.0, 3.0, env) == \
        "|pitch| = 31.0 deg exceeded 30.0 deg at t = 3.00 s"
    assert failure_reason(np.array([0.0, 0.0, -4.5, math.radians(30.0)]), 2.0, 7.5, env) == \
        "|depth error| = 6.5 m exceeded 5.0 m at t = 7.50 s"  # a pitch at the limit is not beyond it
    assert failure_reason(np.array([0.0, 0.0, 8.25, 0.0]), 2.0, 0.0, env) == \
        "|depth error| = 6.2 m exceeded 5.0 m at t = 0.00 s"


def test_record_failures_marks_only_the_bad_runs():
    env = Envelope(max_pitch_deg=30.0, max_depth_error=5.0)
    x = np.array([[0.1, 0.2, 0.3], [0.0, 0.0, 0.0], [2.0, 9.0, 2.0], [0.0, 0.0, math.radians(40.0)]])
    bad = np.array([False, True, True])
    alive = np.array([True, True, False])  # run 2 had failed before
    status = np.array(["ok", "ok", "diverged"], dtype=object)
    t_fail = np.array([np.nan, np.nan, 1.0])
    message = ["", "", "earlier"]
    dead = record_failures(x, bad, alive, status, t_fail, message, 2.0, 4.0, env)
    np.testing.assert_array_equal(dead, [False, True, True])
    np.testing.assert_array_equal(alive, [True, False, False])
    assert list(status) == ["ok", "diverged", "diverged"]
    np.testing.assert_array_equal(t_fail, [np.nan, 4.0, 4.0])
    assert message == ["", "|depth error| = 7.0 m exceeded 5.0 m at t = 4.00 s",
                       "|pitch| = 40.0 deg exceeded 30.0 deg at t = 4.00 s"]
    np.testing.assert_array_equal(x[:, 0], [0.1, 0.0, 2.0, 0.0])  # the live run is untouched
    assert np.isnan(x[:, 1:]).all()


def test_record_failures_with_nothing_bad_blanks_the_runs_already_dead():
    env = Envelope()
    x = np.ones((4, 2))
    alive = np.array([True, False])
    status = np.array(["ok", "diverged"], dtype=object)
    t_fail = np.array([np.nan, 2.0])
    message = ["", "before"]
    dead = record_failures(x, np.array([False, False]), alive, status, t_fail, message, 0.0, 5.0, env)
    np.testing.assert_array_equal(dead, [False, True])
    assert list(status) == ["ok", "diverged"] and message == ["", "before"]
    np.testing.assert_array_equal(t_fail, [np.nan, 2.0])
    np.testing.assert_array_equal(x[:, 0], np.ones(4))
    assert np.isnan(x[:, 1]).all()
