"""Per-run hyper-parameters: every tunable parameter of every built-in takes one value per run."""

from __future__ import annotations

import numpy as np
import pytest
from _support import assert_same_run, trimmed_plant

from bench.checks.per_run import check_per_run_params
from bench.perrun import per_run, saturate
from bench.registry import CONTROLLERS, GUIDANCE
from bench.scenario import Scenario
from bench.simulate import simulate
from controllers.adrc import ADRC
from controllers.pd import PD
from estimators.plain import Plain
from guidance.alos import ALOS
from guidance.los import LOS


@pytest.fixture(scope="module")
def plant():
    return trimmed_plant()


# Every registered plug-in (built-in or installed) passes check_per_run_params through
# bench.testing.check_plugin's "per_run_params" check: see tests/test_conformance.py.


def test_closed_loop_plugins_have_tunable_parameters():
    """Every built-in closed-loop law declares what the tuner may change (an installed plug-in
    without ``tunable`` is left out of ``depthbench-tune --all``)."""
    for registry in (GUIDANCE, CONTROLLERS):
        for name in registry.names():
            cls = registry.get(name)
            if name != "replay" and registry.is_builtin(name):
                assert cls.tunable, name


class FirstValuePD(PD):
    """A plug-in that accepts an array but uses only its first value."""

    def reset(self, plant, h, batch):
        super().reset(plant, h, batch)
        self.kp_ = float(np.ravel(self.kp_)[0])


def test_check_fails_on_a_plugin_that_ignores_array_values(plant):
    with pytest.raises(AssertionError, match=r"run 1 of a batch with kp=.* differs"):
        check_per_run_params(FirstValuePD, plant)


class UnusedLimitLOS(LOS):
    """An example value that never reaches the loop (the limit is never hit)."""

    tunable = {"theta_max_deg": 89.0}


def test_check_refuses_an_example_value_without_effect(plant):
    with pytest.raises(AssertionError, match="give identical runs"):
        check_per_run_params(UnusedLimitLOS, plant)


def test_wrong_length_names_the_parameter(plant):
    with pytest.raises(ValueError, match=r"pd controller: kd must be a number or an array of shape \(4,\)"):
        PD(kd=np.ones(3)).reset(plant, 0.05, 4)
    with pytest.raises(ValueError, match=r"gamma must be a positive finite number, got -1.0 \(run 1\)"):
        ALOS(gamma=np.array([0.1, -1.0])).reset(plant, 0.05, 2)
    assert per_run("x", "y", 2, 5) == 2.0 and isinstance(per_run("x", "y", 2, 5), float)


def test_repeated_seed_indices_give_identical_runs(plant):
    scenario = Scenario(duration=10.0, final_window=5.0)
    both = simulate(plant, ALOS(), ADRC(), Plain(), scenario, seeds=[2, 2, 4])
    alone = simulate(plant, ALOS(), ADRC(), Plain(), scenario, seeds=[2])
    assert_same_run(both, 0, both, 1)
    assert_same_run(both, 0, alone, 0)
    assert not np.array_equal(both["z"][0], both["z"][2])  # another seed, other noise


def test_saturate_is_a_symmetric_clip_per_run():
    """Hand values: a scalar limit, one limit per run, no limit (inf); NaN passes; -0.0 keeps its sign."""
    x = np.array([-2.0, 0.5, 3.0, np.nan, -0.0])
    np.testing.assert_array_equal(saturate(x, 1.0), [-1.0, 0.5, 1.0, np.nan, -0.0])
    np.testing.assert_array_equal(saturate(x, np.array([3.0, 0.25, 2.5, 1.0, 1.0])),
                                  [-2.0, 0.25, 2.5, np.nan, -0.0])
    np.testing.assert_array_equal(saturate(x, np.inf), x)
    assert np.signbit(saturate(x, 1.0)[-1])
    rng = np.random.default_rng(7)
    y, limit = rng.normal(0.0, 2.0, 1000), rng.uniform(0.1, 3.0, 1000)
    assert saturate(y, limit).tobytes() == np.clip(y, -limit, limit).tobytes()
