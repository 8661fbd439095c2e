"""``bench.api.compose_config`` keeps the config-group choices it composed and applies value
overrides to a copy: the result and the errors are Hydra's whole composition's."""

from __future__ import annotations

import pytest
from hydra import initialize_config_module
from omegaconf import OmegaConf

from bench.api import compose_config


def whole(overrides: list[str]):
    """Hydra composing the whole list (``compose_config`` inside an initialised Hydra)."""
    with initialize_config_module(config_module="conf", version_base="1.3"):
        return compose_config(overrides)


def same(a, b) -> None:
    assert OmegaConf.to_yaml(a) == OmegaConf.to_yaml(b)  # the same keys, values and order
    assert OmegaConf.is_struct(a) == OmegaConf.is_struct(b) is True


@pytest.mark.parametrize("overrides", [
    ["seeds=3"],
    ["scenario.duration=12", "scenario.final_window=6", "disturbance=none", "plot=false"],
    ["controller=pd", "controller.kp=2.5", "controller.kd=null"],
    ["controller.kp=2.5", "controller=pd"],  # a value override before the group choice it needs
    ["plant.params.delta_max_deg=20", "plant=qu_prototype", "sensors=ideal"],
    ["+extra=[1, 2, 3]", "~envelope.max_depth_error", "++seeds=4"],  # add, delete, force-add
    ["sensors={depth_std: 0.01, ideal: true}"],  # a dict for a group: merged into it, as Hydra does
    ["guidance.tf=${controller.tc}", "results_dir='a b'"],  # an interpolation, a quoted string
    ["+experiment=table2", "seeds=2"],
    ["gains=tuned", "guidance=alos", "controller=adrc", "seeds=1"],
    ["hydra.run.dir=elsewhere", "seeds=2"],  # a hydra override: composed whole
], ids=" ".join)
def test_the_kept_composition_with_value_overrides_is_hydras(overrides):
    fast, full = compose_config(overrides), whole(overrides)
    same(fast, full)
    fast.seeds = 99  # a copy: the kept composition is untouched
    same(compose_config(overrides), full)


@pytest.mark.parametrize("overrides", [
    ["nosuch=1"],  # not in struct
    ["+seeds=3"],  # already there: Hydra's "remove + prefix" advice
    ["~nosuch"],
    ["plant=nosuch", "seeds=2"],
    ["guidance=los,alos"],  # a sweep outside a sweep
    ["guidance.tf=[1,"],  # does not parse
])
def test_errors_are_hydras_own(overrides):
    with pytest.raises(Exception) as fast:
        compose_config(overrides)
    with pytest.raises(Exception) as full:
        whole(overrides)
    assert type(fast.value) is type(full.value)
    assert str(fast.value) == str(full.value)
