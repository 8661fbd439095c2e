"""A plug-in without a config file works by name, from its constructor's defaults (Hydra's ConfigStore)."""

from __future__ import annotations

import numpy as np
import pytest
from _support import SHORT, depthbench, depthbench_exit

import bench
from bench.api import compose_config
from bench.config_check import ConfigError
from bench.plugin import Controller, Observation, check_positive, initial_elevator
from bench.plugin_configs import constructor_node, find_config_file, store_plugin_configs
from bench.registry import CONTROLLERS, REGISTRIES

NAME = "gentle_no_yaml"

class Gentle(Controller):
    """A PD pitch law with hand-set gains (test plug-in, no config file)."""

    def __init__(self, kp=2.0, kd=1.0, bias="trim"):
        self.kp = kp
        self.kd = kd
        self.bias = bias

    def reset(self, plant, h, batch):
        check_positive("gentle controller", kp=self.kp, kd=self.kd)
        self.bias_ = initial_elevator(plant, self.bias, name="bias")
        self.limit_ = plant.delta_max

    def step(self, t, obs: Observation):
        delta = self.bias_ + self.kp * obs.theta_e + self.kd * obs.theta_e_dot
        return np.clip(delta, -self.limit_, self.limit_)


ARRAY = np.ones(2)


class Required(Controller):
    """A class with a parameter without default, one with an array default and one with a tuple default."""

    def __init__(self, gain, window=ARRAY, pair=(1, 2), name="x", scale=1.5):
        self.gain, self.window, self.pair, self.name, self.scale = gain, window, pair, name, scale


@pytest.fixture
def gentle():
    CONTROLLERS.register(NAME)(Gentle)
    yield Gentle
    CONTROLLERS.unregister(NAME)


def test_constructor_node_holds_the_defaults_a_config_can_hold():
    node = constructor_node(Required)
    assert node == {"_target_": f"{__name__}.Required", "gain": "???", "name": "x", "scale": 1.5}


def test_run_by_name_uses_the_constructor_defaults(gentle):
    assert find_config_file("controller", NAME) is None
    cfg = compose_config([f"controller={NAME}"])
    assert dict(cfg.controller) == {"_target_": f"{__name__}.Gentle", "kp": 2.0, "kd": 1.0, "bias": "trim"}
    traj, table = bench.run(controller=NAME, seeds=1, overrides=SHORT)
    assert set(table["controller"]) == {NAME} and set(table["status"]) == {"ok"}
    by_object, _ = bench.run(controller=gentle(), seeds=1, overrides=SHORT)
    np.testing.assert_array_equal(traj["delta_s"], by_object["delta_s"])  # the defaults are the class's
    _, changed = bench.run(controller=NAME, seeds=1, overrides=[*SHORT, "controller.kp=3.0"])
    assert set(changed["controller"]) == {f"{NAME}[kp=3.0]"}


def test_unknown_names_still_list_the_valid_ones(gentle):
    with pytest.raises(ValueError, match=rf"unknown controller 'nope'; valid ones are \[.*'{NAME}'"):
        bench.run(controller="nope", seeds=1)


def test_a_parameter_without_default_is_named_when_missing():
    CONTROLLERS.register("required_no_yaml")(Required)
    try:
        with pytest.raises(ConfigError, match=r"gain"):
            bench.run(controller="required_no_yaml", seeds=1, overrides=SHORT)
    finally:
        CONTROLLERS.unregister("required_no_yaml")


def test_names_with_a_config_file_get_no_structured_config():
    """The config files (whose provenance tests/test_provenance.py checks) stay the only config of a name."""
    stored = store_plugin_configs()
    with_file = [f"{g}/{n}" for g, reg in REGISTRIES.items() for n in reg.names() if find_config_file(g, n)]
    assert "controller/pd" in with_file and not set(stored) & set(with_file)
    cfg = compose_config(["controller=pd"])
    assert set(cfg.controller) == {"_target_", "kp", "kd", "bias", "bandwidth_tc", "bandwidth_sigma"}


@pytest.mark.usefixtures("restore_logging", "gentle")
def test_command_line_runs_it_by_name(tmp_path, capsys):
    """The command line in this process, the plug-in registered in code before it (as a user's script)."""
    depthbench([f"controller={NAME}", "seeds=1", *SHORT, f"results_dir={tmp_path / 'out'}"], capsys)
    resolved = next((tmp_path / "out").rglob("config_resolved.yaml")).read_text()
    assert f"_target_: {__name__}.Gentle\n  kp: 2.0\n  kd: 1.0\n  bias: trim" in resolved
    code, err = depthbench_exit(["controller=nope", "seeds=1", f"results_dir={tmp_path / 'out'}"], capsys)
    assert code == 2
    assert err.strip().count("\n") == 0 and f"'{NAME}'" in err and "'pd'" in err
