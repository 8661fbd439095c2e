"""Depth-reference scenarios against hand-computed references (steps, staircases, sines, start depths)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from bench.scenario import SCENARIO_KINDS, Scenario


def test_step_from_a_start_depth_and_its_time():
    s = Scenario(kind="step", z0=5.0, amplitude=2.0, t_step=3.0)
    z, dz = s.reference(np.array([0.0, 2.9, 3.0, 10.0]))
    np.testing.assert_array_equal(z, [5.0, 5.0, 7.0, 7.0])  # from t_step on, inclusive
    np.testing.assert_array_equal(dz, [0.0, 0.0, 0.0, 0.0])
    assert s.step_size() == 2.0


def test_negative_step_rises_and_its_size_is_positive():
    s = Scenario(kind="step", z0=10.0, amplitude=-2.0)
    z, _ = s.reference(np.array([0.0, 1.0]))
    np.testing.assert_array_equal(z, [8.0, 8.0])
    assert s.step_size() == 2.0


def test_staircase_levels_start_depth_and_size():
    s = Scenario(kind="staircase", z0=1.0, levels=[1.0, 3.0, 2.5], times=[5.0, 10.0, 20.0], duration=30.0,
                 final_window=10.0)
    t = np.array([0.0, 4.99, 5.0, 7.0, 10.0, 19.0, 20.0, 29.0])
    z, dz = s.reference(t)
    np.testing.assert_array_equal(z, [1.0, 1.0, 2.0, 2.0, 4.0, 4.0, 3.5, 3.5])  # z0 before the first time
    np.testing.assert_array_equal(dz, np.zeros(8))
    assert s.step_size() == 2.0  # 0 -> 1 -> 3 -> 2.5: the largest change is 1 -> 3


def test_staircase_size_counts_the_first_step_from_zero():
    s = Scenario(kind="staircase", levels=[-4.0, -3.0], times=[0.0, 10.0], duration=20.0, final_window=10.0)
    assert s.step_size() == 4.0
    z, _ = s.reference(np.array([0.0, 10.0]))
    np.testing.assert_array_equal(z, [-4.0, -3.0])


def test_sine_value_rate_offset_and_period():
    s = Scenario(kind="sine", z0=1.0, offset=2.0, amplitude=0.5, period=8.0, duration=40.0, final_window=8.0)
    t = np.array([0.0, 2.0, 4.0, 6.0, 1.0])
    z, dz = s.reference(t)
    w = 2 * math.pi / 8.0
    np.testing.assert_allclose(z, [3.0, 3.5, 3.0, 2.5, 3.0 + 0.5 * math.sin(w)], atol=1e-12)
    np.testing.assert_allclose(dz, [0.5 * w, 0.0, -0.5 * w, 0.0, 0.5 * w * math.cos(w)], atol=1e-12)
    assert s.step_size() == 0.5
    assert Scenario(kind="sine", amplitude=-0.7, duration=10, final_window=5).step_size() == 0.7


def test_stored_fields_and_repr():
    s = Scenario(name="x", kind="staircase", duration=50, final_window=20, z0=2, levels=[1], times=[0])
    assert (s.name, s.kind, s.duration, s.final_window, s.z0) == ("x", "staircase", 50.0, 20.0, 2.0)
    assert s.levels == (1.0,) and s.times == (0.0,)
    assert repr(s) == "Scenario('x', kind='staircase', duration=50.0)"
    d = Scenario()
    assert (d.name, d.kind, d.duration, d.final_window, d.z0, d.amplitude, d.t_step, d.offset, d.period) == (
        "qu2025_step", "step", 120.0, 60.0, 0.0, 2.0, 0.0, 0.0, 60.0)
    assert SCENARIO_KINDS == ("step", "staircase", "sine")


STAIR = "staircase scenario needs equally many levels and times (at least one)"
FINITE = "staircase levels and times must be finite numbers"
ORDER = "staircase times must be >= 0 and strictly increasing"


@pytest.mark.parametrize("kwargs, message", [
    ({"kind": "ramp"}, "unknown scenario kind 'ramp'; valid ones are ['step', 'staircase', 'sine']"),
    ({"duration": 0.0}, "scenario duration must be a positive number of seconds, got 0.0"),
    ({"duration": math.inf}, "scenario duration must be a positive number of seconds, got inf"),
    ({"final_window": -1.0}, "scenario final_window must be a positive number of seconds, got -1.0"),
    ({"duration": 10.0, "final_window": 20.0},
     "scenario final_window (20.0 s) is longer than the duration (10.0 s); shorten it too, "
     "e.g. scenario.final_window=5"),
    ({"z0": math.nan}, "scenario z0 must be a finite number, got nan"),
    ({"amplitude": math.inf}, "scenario amplitude must be a finite number, got inf"),
    ({"offset": -math.inf}, "scenario offset must be a finite number, got -inf"),
    ({"t_step": -1.0}, "scenario t_step must be a finite number >= 0, got -1.0"),
    ({"t_step": math.nan}, "scenario t_step must be a finite number >= 0, got nan"),
    ({"kind": "sine", "period": 0.0}, "sine scenario period must be a positive finite number, got 0.0"),
    ({"kind": "sine", "period": math.inf}, "sine scenario period must be a positive finite number, got inf"),
    ({"kind": "staircase", "levels": [], "times": []}, STAIR),
    ({"kind": "staircase", "levels": [1.0], "times": [0.0, 1.0]}, STAIR),
    ({"kind": "staircase", "levels": [math.nan], "times": [0.0]}, FINITE),
    ({"kind": "staircase", "levels": [1.0], "times": [math.inf]}, FINITE),
    ({"kind": "staircase", "levels": [1.0, 2.0], "times": [5.0, 5.0]}, ORDER),
    ({"kind": "staircase", "levels": [1.0], "times": [-1.0]}, ORDER),
])
def test_invalid_scenarios_name_the_field(kwargs, message):
    with pytest.raises(ValueError) as info:
        Scenario(**kwargs)
    assert str(info.value) == message


def test_boundary_values_are_accepted():
    assert Scenario(duration=10.0, final_window=10.0).final_window == 10.0  # window = duration is allowed
    assert Scenario(t_step=0.0).t_step == 0.0
    assert Scenario(kind="staircase", levels=[1.0], times=[0.0], duration=5, final_window=5).times == (0.0,)
    assert Scenario(kind="step", period=0.0).period == 0.0  # the period is only checked for a sine
    assert Scenario(duration=0.5, final_window=0.25).duration == 0.5  # any positive length
    assert Scenario(kind="sine", period=0.5, duration=1, final_window=1).period == 0.5
    close = Scenario(kind="staircase", levels=[1, 2], times=[0, 0.5], duration=5, final_window=5)
    assert close.times == (0.0, 0.5)
