"""Bad input is refused early with a ValueError whose message names the parameter."""

from __future__ import annotations

import math
import re
import warnings
from pathlib import Path

import numpy as np
import pytest
from omegaconf import OmegaConf

import plants
from bench.registry import CONTROLLERS, ESTIMATORS, GUIDANCE
from bench.scenario import Scenario
from bench.simulate import Envelope, simulate
from controllers.proposed import ProposedController
from estimators.differentiator import Differentiator
from guidance.proposed import ProposedGuidance

CONF = Path(__file__).resolve().parents[1] / "conf" / "plant"
SHORT = dict(duration=1.0, final_window=0.5)


@pytest.fixture(scope="module")
def plant():
    cfg = OmegaConf.to_container(OmegaConf.load(CONF / "remus100.yaml"))
    cfg.pop("_target_")
    p = plants.make_plant(**cfg)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        p.trim()
    return p


def sim(plant, guidance=None, controller=None, estimator=None, scenario=None, **kwargs):
    return simulate(
        plant,
        ProposedGuidance() if guidance is None else guidance,
        ProposedController() if controller is None else controller,
        Differentiator() if estimator is None else estimator,
        Scenario(**SHORT) if scenario is None else scenario,
        **kwargs,
    )


def test_good_input_runs(plant):
    """The baseline call of this module works, so the failures below are the parameter's."""
    assert sim(plant, seeds=2).status.tolist() == ["ok", "ok"]


# --------------------------------------------------------------------------------------
# planning windows (checked when simulate resets the plug-ins)
# --------------------------------------------------------------------------------------
@pytest.mark.parametrize("value", [0.0, -2.0, math.nan, math.inf])
@pytest.mark.parametrize("param", ["td", "tc", "tf"])
def test_bad_windows(plant, param, value):
    layers = {
        "td": dict(estimator=Differentiator(td=value)),
        "tc": dict(controller=ProposedController(tc=value)),
        "tf": dict(guidance=ProposedGuidance(tf=value)),
    }[param]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)  # the window-order warning may come first
        with pytest.raises(ValueError, match=rf"\b{param} must be a positive"):
            sim(plant, **layers)


# --------------------------------------------------------------------------------------
# scenario
# --------------------------------------------------------------------------------------
@pytest.mark.parametrize("kwargs, param", [
    (dict(duration=-10.0, final_window=5.0), "duration"),
    (dict(duration=0.0, final_window=5.0), "duration"),
    (dict(duration=math.nan, final_window=5.0), "duration"),
    (dict(duration=math.inf, final_window=5.0), "duration"),
    (dict(duration=10.0, final_window=-1.0), "final_window"),
    (dict(duration=10.0, final_window=0.0), "final_window"),
    (dict(duration=10.0, final_window=20.0), "final_window"),
    (dict(t_step=-1.0), "t_step"),
    (dict(t_step=math.nan), "t_step"),
    (dict(amplitude=math.nan), "amplitude"),
    (dict(z0=math.inf), "z0"),
    (dict(kind="sine", offset=math.nan), "offset"),
    (dict(kind="sine", period=0.0), "period"),
    (dict(kind="sine", period=math.inf), "period"),
    (dict(kind="staircase"), "levels and times"),
    (dict(kind="staircase", levels=[1.0, 2.0], times=[0.0]), "levels and times"),
    (dict(kind="staircase", levels=[1.0, 2.0], times=[10.0, 5.0]), "times"),
    (dict(kind="staircase", levels=[1.0, 2.0], times=[-1.0, 5.0]), "times"),
    (dict(kind="staircase", levels=[1.0, math.nan], times=[0.0, 5.0]), "levels"),
    (dict(kind="staircase", levels=[1.0], times=[math.nan]), "times"),
])
def test_bad_scenario(kwargs, param):
    with pytest.raises(ValueError, match=re.escape(param)):
        Scenario(**kwargs)


def test_final_window_longer_than_the_duration_says_what_to_set():
    with pytest.raises(ValueError, match=r"final_window \(60.0 s\) is longer than the duration \(30.0 s\); "
                                         r"shorten it too, e.g. scenario.final_window=15"):
        Scenario(duration=30.0)


def test_unknown_scenario_kind():
    with pytest.raises(ValueError, match=r"unknown scenario kind 'ramp'.*'step', 'staircase', 'sine'"):
        Scenario(kind="ramp")


def test_duration_shorter_than_the_period(plant):
    with pytest.raises(ValueError, match="duration 0.01 s is shorter than h"):
        sim(plant, scenario=Scenario(duration=0.01, final_window=0.01), h=0.05)


# --------------------------------------------------------------------------------------
# disturbance and sensors
# --------------------------------------------------------------------------------------
@pytest.mark.parametrize("kwargs, param", [
    (dict(onset=-1.0), "onset"),
    (dict(onset=math.nan), "onset"),
    (dict(fill_time=-5.0), "fill_time"),
    (dict(fill_time=math.inf), "fill_time"),
    (dict(mass_fraction=-0.01), "mass_fraction"),
    (dict(mass_fraction=0.5), "mass_fraction"),
    (dict(x_fraction=0.8), "x_fraction"),
    (dict(x_fraction=math.nan), "x_fraction"),
    (dict(z_tank=math.nan), "z_tank"),
])
def test_bad_ballast(kwargs, param):
    with pytest.raises(ValueError, match=rf"ballast {param}"):
        plants.Ballast(**kwargs)


@pytest.mark.parametrize("kwargs, param", [
    (dict(depth_std=-0.002), "depth_std"),
    (dict(pitch_std_deg=-0.5), "pitch_std_deg"),
    (dict(gyro_std_deg_s=-0.1), "gyro_std_deg_s"),
    (dict(depth_std=math.nan), "depth_std"),
    (dict(pitch_std_deg=math.inf), "pitch_std_deg"),
    (dict(seed_base=-1), "seed_base"),
    (dict(seed_base=2.5), "seed_base"),
])
def test_bad_sensors(kwargs, param):
    with pytest.raises(ValueError, match=rf"sensor {param}"):
        plants.Sensors(**kwargs)


def test_zero_sensor_noise_is_allowed():
    assert not np.any(plants.Sensors(depth_std=0.0, pitch_std_deg=0.0, gyro_std_deg_s=0.0).stds)


# --------------------------------------------------------------------------------------
# envelope
# --------------------------------------------------------------------------------------
@pytest.mark.parametrize("kwargs, param", [
    (dict(max_pitch_deg=0.0), "max_pitch_deg"),
    (dict(max_pitch_deg=-10.0), "max_pitch_deg"),
    (dict(max_pitch_deg=120.0), "max_pitch_deg"),
    (dict(max_pitch_deg=math.nan), "max_pitch_deg"),
    (dict(max_depth_error=0.0), "max_depth_error"),
    (dict(max_depth_error=-5.0), "max_depth_error"),
    (dict(max_depth_error=math.nan), "max_depth_error"),
])
def test_bad_envelope(kwargs, param):
    with pytest.raises(ValueError, match=rf"envelope {param}"):
        Envelope(**kwargs)


# --------------------------------------------------------------------------------------
# registries
# --------------------------------------------------------------------------------------
@pytest.mark.parametrize("registry, kind, known", [
    (GUIDANCE, "guidance", "proposed"),
    (CONTROLLERS, "controller", "replay"),
    (ESTIMATORS, "estimator", "truth"),
])
def test_unknown_registry_name_lists_valid_ones(registry, kind, known):
    with pytest.raises(ValueError, match=rf"unknown {kind} 'nope'; valid ones are \[") as info:
        registry.get("nope")
    message = str(info.value)
    for name in registry.names():
        assert repr(name) in message
    assert known in registry.names() and repr(known) in message
    assert registry.get(known).name == known  # a valid name resolves
    with pytest.raises(ValueError, match=rf"unknown {kind}"):
        registry.get(None)


# --------------------------------------------------------------------------------------
# simulate arguments
# --------------------------------------------------------------------------------------
@pytest.mark.parametrize("seeds", [[], 0, -3, np.array([], dtype=int), [[1, 2]]])
def test_bad_seeds(plant, seeds):
    with pytest.raises(ValueError, match="seeds must be"):
        sim(plant, seeds=seeds)


@pytest.mark.parametrize("h", [0.0, -0.05, math.nan, math.inf, "0.05"])
def test_bad_control_period(plant, h):
    with pytest.raises(ValueError, match="control period h must be a positive"):
        sim(plant, h=h)


def test_control_period_not_a_multiple_of_dt(plant):
    with pytest.raises(ValueError, match=r"h=0\.055 s must be an integer multiple .* dt=0\.01 s"):
        sim(plant, h=0.055)


@pytest.mark.parametrize("log_every", [0, -1, 1.5])
def test_bad_log_every(plant, log_every):
    with pytest.raises(ValueError, match="log_every must be a positive integer"):
        sim(plant, log_every=log_every)


def test_bad_controller_initial_value(plant):
    for d0 in ("level", math.nan):
        with pytest.raises(ValueError, match="initial elevator d0"):
            sim(plant, controller=ProposedController(d0=d0))


def test_bad_plant_parameter_type():
    values = OmegaConf.to_container(OmegaConf.load(CONF / "remus100.yaml"))["params"]
    values["Iyy"] = "heavy"
    with pytest.raises(ValueError, match="plant parameter 'Iyy' must be a number"):
        plants.PlantParams.from_mapping(values)


# --------------------------------------------------------------------------------------
# replay files
# --------------------------------------------------------------------------------------
@pytest.mark.parametrize("text, match", [
    ("time,delta_s\n0,0\n", r"lacks columns \['t'\]"),
    ("t,delta\n0,0\n", r"lacks columns \['delta_s'\]"),
    ("t,delta_s\n", "empty"),
    ("t,delta_s\n0,0\n1,nan\n", "non-finite"),
    ("t,delta_s\n0,0\n1,0.1\n1,0.2\n", "strictly increasing"),
])
def test_bad_replay_file(tmp_path, text, match):
    from controllers.replay import load_elevator_csv

    path = tmp_path / "input.csv"
    path.write_text(text)
    with pytest.raises(ValueError, match=match):
        load_elevator_csv(path)


def test_missing_replay_file(tmp_path):
    from controllers.replay import load_elevator_csv

    with pytest.raises(FileNotFoundError, match="does not exist"):
        load_elevator_csv(tmp_path / "nope.csv")
