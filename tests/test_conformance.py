"""Conformance suite run against every registered guidance law, controller and estimator.

Like scikit-learn's ``check_estimator``: the plug-in lists come from the
registries, so a newly registered plug-in gets every test here without edits.
Each plug-in is built from its own config file ``conf/<group>/<name>.yaml``.
"""

from __future__ import annotations

import inspect
import math
import re
from pathlib import Path

import numpy as np
import pytest
from hydra.utils import instantiate
from omegaconf import OmegaConf

import plants
from bench.plugin import ChannelSample, Observation
from bench.registry import CONTROLLERS, ESTIMATORS, GUIDANCE
from bench.scenario import Scenario
from bench.simulate import simulate
from bench.trajectory import STATUS_DIVERGED, STATUS_OK, Trajectory
from controllers import tuning

pytestmark = pytest.mark.filterwarnings("ignore:.*trim elevator.*:UserWarning")

ROOT = Path(__file__).resolve().parents[1]
CONF = ROOT / "conf"
H = 0.05
N_STEPS = 200
BATCH = 16
GROUPS = {"guidance": GUIDANCE, "controller": CONTROLLERS, "estimator": ESTIMATORS}

GUIDANCE_NAMES = GUIDANCE.names()
CONTROLLER_NAMES = CONTROLLERS.names()
ESTIMATOR_NAMES = ESTIMATORS.names()
ALL = ([("guidance", n) for n in GUIDANCE_NAMES] + [("controller", n) for n in CONTROLLER_NAMES]
       + [("estimator", n) for n in ESTIMATOR_NAMES])
ALL_IDS = [f"{g}-{n}" for g, n in ALL]
# estimators are exercised on the depth channel (no rate measurement) and the pitch channel (gyro)
CASES = ([("guidance", n, None) for n in GUIDANCE_NAMES]
         + [("controller", n, None) for n in CONTROLLER_NAMES]
         + [("estimator", n, ch) for n in ESTIMATOR_NAMES for ch in ("depth", "pitch")])
CASE_IDS = [f"{g}-{n}" + (f"-{c}" if c else "") for g, n, c in CASES]


# -- helpers -------------------------------------------------------------------------------------

def config_path(group: str, name: str) -> Path:
    return CONF / group / f"{name}.yaml"


def build(group: str, name: str, **overrides):
    """Instantiate a plug-in from its config file (optionally overriding parameters)."""
    cfg = OmegaConf.load(config_path(group, name))
    for key, value in overrides.items():
        cfg[key] = value
    return instantiate(cfg)


@pytest.fixture(scope="module")
def plant():
    return instantiate(OmegaConf.load(CONF / "plant" / "remus100.yaml"))


def synthetic_inputs(batch: int, n: int = N_STEPS) -> dict[str, np.ndarray]:
    """A smooth, noisy sample trajectory of every input signal, shape ``(batch, n)``.

    Run ``i`` draws from its own generator, so its inputs do not depend on the batch size.
    """
    t = H * np.arange(n)
    out: dict[str, list[np.ndarray]] = {}
    for i in range(batch):
        rng = np.random.default_rng([12345, i])
        amp_z, amp_th = rng.uniform(0.5, 2.5), rng.uniform(0.05, 0.3)
        w_z, w_th = rng.uniform(0.1, 0.6), rng.uniform(0.3, 1.5)
        ph_z, ph_th = rng.uniform(0, 2 * math.pi, 2)
        decay = np.exp(-t / 15.0)
        z_e = amp_z * decay * np.cos(w_z * t + ph_z)
        z_e_dot = amp_z * decay * (-w_z * np.sin(w_z * t + ph_z) - np.cos(w_z * t + ph_z) / 15.0)
        theta = -0.04 + amp_th * np.sin(w_th * t + ph_th)
        q = amp_th * w_th * np.cos(w_th * t + ph_th)
        theta_ref = np.arctan(z_e / 3.0)
        theta_ref_dot = z_e_dot / 3.0 / (1.0 + (z_e / 3.0) ** 2)
        noise = rng.standard_normal((5, n))
        sig = {
            "z_ref": np.full(n, 2.0), "z_ref_dot": np.zeros(n),
            "z_meas": 2.0 + z_e + 0.002 * noise[0],
            "theta_meas": theta + 0.009 * noise[1],
            "q_meas": q + 0.002 * noise[2],
            "z_e": z_e + 0.002 * noise[3], "z_e_dot": z_e_dot + 0.02 * noise[4],
            "z_e_true": z_e, "z_e_dot_true": z_e_dot,
            "theta_ref": theta_ref,
            "theta_e_true": theta - theta_ref, "theta_e_dot_true": q - theta_ref_dot,
        }
        sig["theta_e"] = sig["theta_meas"] - theta_ref
        sig["theta_e_dot"] = sig["q_meas"] - theta_ref_dot
        for key, value in sig.items():
            out.setdefault(key, []).append(value)
    return {k: np.stack(v) for k, v in out.items()}


def observation(sig: dict[str, np.ndarray], k: int) -> Observation:
    obs = Observation(k * H, sig["z_meas"][:, k].copy(), sig["theta_meas"][:, k].copy(),
                      sig["q_meas"][:, k].copy(), sig["z_ref"][:, k].copy(), sig["z_ref_dot"][:, k].copy())
    obs.z_e, obs.z_e_dot = sig["z_e"][:, k].copy(), sig["z_e_dot"][:, k].copy()
    obs.theta_ref = sig["theta_ref"][:, k].copy()
    obs.theta_e, obs.theta_e_dot = sig["theta_e"][:, k].copy(), sig["theta_e_dot"][:, k].copy()
    return obs


def channel_sample(sig: dict[str, np.ndarray], k: int, channel: str) -> ChannelSample:
    if channel == "depth":
        return ChannelSample(sig["z_e"][:, k].copy(), sig["z_e_true"][:, k].copy(),
                             sig["z_e_dot_true"][:, k].copy())
    return ChannelSample(sig["theta_e"][:, k].copy(), sig["theta_e_true"][:, k].copy(),
                         sig["theta_e_dot_true"][:, k].copy(), sig["theta_e_dot"][:, k].copy())


def run(plugin, group: str, plant, sig: dict[str, np.ndarray], channel: str | None = None):
    """Reset ``plugin`` for the batch of ``sig`` and feed every step.

    Returns the outputs, shape ``(n_outputs, B, n)``, and the internals, ``{name: (B, n)}``.
    """
    batch, n = sig["z_e"].shape
    plugin.reset(plant, H, batch)
    outputs, internals = [], {name: [] for name in plugin.internal_names}
    for k in range(n):
        if group == "estimator":
            res = plugin.step(k * H, channel_sample(sig, k, channel))
            assert isinstance(res, tuple) and len(res) == 2
        else:
            res = (plugin.step(k * H, observation(sig, k)),)
            if group == "controller":  # as the loop does: report the applied elevator
                plugin.applied(np.clip(res[0], -plant.delta_max, plant.delta_max))
        outputs.append(np.stack([np.array(r, dtype=float, copy=True) for r in res]))
        state = plugin.internals()
        assert sorted(state) == sorted(plugin.internal_names)
        for name in plugin.internal_names:
            internals[name].append(np.array(state[name], dtype=float, copy=True))
    return np.stack(outputs, axis=-1), {k: np.stack(v, axis=-1) for k, v in internals.items()}


def controller_on(plant, ctrl, theta_e: np.ndarray, theta_e_dot: np.ndarray | None = None) -> np.ndarray:
    """Drive an already reset controller with a pitch-error sequence ``(B, n)``; return commands.

    The measured pitch is the trim pitch plus the error and the reference the trim pitch,
    so that error-based and reference-based controllers see the same situation.
    """
    batch, n = theta_e.shape
    theta_e_dot = np.zeros_like(theta_e) if theta_e_dot is None else theta_e_dot
    th0 = plant.trim()[0][3]
    cmds = np.empty((batch, n))
    for k in range(n):
        ref = np.full(batch, th0)
        obs = Observation(k * H, np.zeros(batch), ref + theta_e[:, k], theta_e_dot[:, k],
                          np.zeros(batch), np.zeros(batch))
        obs.z_e, obs.z_e_dot = np.zeros(batch), np.zeros(batch)
        obs.theta_ref = ref
        obs.theta_e, obs.theta_e_dot = theta_e[:, k].copy(), theta_e_dot[:, k].copy()
        cmds[:, k] = ctrl.step(k * H, obs)
        ctrl.applied(np.clip(cmds[:, k], -plant.delta_max, plant.delta_max))
    return cmds


def is_open_loop(plant, name: str) -> bool:
    """True when a controller's command does not depend on its inputs (e.g. ``replay``)."""
    a, b = build("controller", name), build("controller", name)
    a.reset(plant, H, 1)
    b.reset(plant, H, 1)
    n = 40
    ca = controller_on(plant, a, np.full((1, n), 0.3))
    cb = controller_on(plant, b, np.full((1, n), -0.3))
    return bool(np.array_equal(ca, cb))


# -- construction and documentation ---------------------------------------------------------------

@pytest.mark.parametrize(("group", "name"), ALL, ids=ALL_IDS)
def test_builds_from_config(group, name):
    path = config_path(group, name)
    assert path.is_file(), f"{group} {name!r} has no config file {path}"
    obj = build(group, name)
    cls = GROUPS[group].get(name)
    assert type(obj) is cls
    assert obj.name == name
    cfg = OmegaConf.to_container(OmegaConf.load(path))
    keys = set(cfg) - {"_target_"}
    assert keys == set(cls.param_names()), "the config must list every hyper-parameter"
    # constructor stores its parameters verbatim
    assert obj.get_params() == {k: cfg[k] for k in keys}


@pytest.mark.parametrize(("group", "name"), ALL, ids=ALL_IDS)
def test_docstring_has_references(group, name):
    cls = GROUPS[group].get(name)
    doc = inspect.getdoc(cls) or ""
    assert doc.splitlines() and doc.splitlines()[0].strip(), "needs a one-line summary"
    assert re.search(r"^References\n-{3,}\n\S", doc, flags=re.MULTILINE), (
        f"{cls.__name__} docstring lacks a numpydoc 'References' section"
    )


def test_bad_parameters_are_rejected(plant):
    for group, name, bad in [("guidance", "los", {"lookahead": -1.0}),
                             ("guidance", "alos", {"gamma": 0.0}),
                             ("controller", "tsmc", {"p": 4}),
                             ("controller", "pd", {"kp": -1.0}),
                             ("estimator", "plain", {"tau": 0.0})]:
        param = next(iter(bad))  # the message names it as the subject: "kp must be", "p and q must be"
        with pytest.raises(ValueError, match=rf"\b{param}\b (?:and \w+ )?must be"):
            build(group, name, **bad).reset(plant, H, 1)


# -- generic numerical contracts ------------------------------------------------------------------

@pytest.mark.parametrize("batch", [1, BATCH])
@pytest.mark.parametrize(("group", "name", "channel"), CASES, ids=CASE_IDS)
def test_output_shapes(plant, group, name, channel, batch):
    out, internals = run(build(group, name), group, plant, synthetic_inputs(batch, n=20), channel)
    assert out.shape == (2 if group == "estimator" else 1, batch, 20)
    for key, value in internals.items():
        assert value.shape == (batch, 20), key


@pytest.mark.parametrize(("group", "name", "channel"), CASES, ids=CASE_IDS)
def test_batch_invariance(plant, group, name, channel):
    sig = synthetic_inputs(BATCH)
    out, internals = run(build(group, name), group, plant, sig, channel)
    for i in range(BATCH):
        alone = {k: v[i:i + 1] for k, v in sig.items()}
        out_i, int_i = run(build(group, name), group, plant, alone, channel)
        np.testing.assert_allclose(out[:, i:i + 1], out_i, rtol=1e-12, atol=1e-12)
        for key in internals:
            np.testing.assert_allclose(internals[key][i:i + 1], int_i[key], rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize(("group", "name", "channel"), CASES, ids=CASE_IDS)
def test_determinism(plant, group, name, channel):
    sig = synthetic_inputs(4)
    out1, int1 = run(build(group, name), group, plant, sig, channel)
    out2, int2 = run(build(group, name), group, plant, sig, channel)
    np.testing.assert_array_equal(out1, out2)
    for key in int1:
        np.testing.assert_array_equal(int1[key], int2[key])


@pytest.mark.parametrize(("group", "name", "channel"), CASES, ids=CASE_IDS)
def test_finite_outputs(plant, group, name, channel):
    out, internals = run(build(group, name), group, plant, synthetic_inputs(BATCH), channel)
    assert np.all(np.isfinite(out))
    for key, value in internals.items():
        assert np.all(np.isfinite(value)), key


@pytest.mark.parametrize(("group", "name", "channel"), CASES, ids=CASE_IDS)
def test_reset_restarts(plant, group, name, channel):
    """A second reset forgets the first run: same inputs, same outputs."""
    sig = synthetic_inputs(3)
    plugin = build(group, name)
    out1, _ = run(plugin, group, plant, sig, channel)
    out2, _ = run(plugin, group, plant, sig, channel)
    np.testing.assert_array_equal(out1, out2)


# -- guidance ------------------------------------------------------------------------------------

def guidance_on(plant, guid, z_e: np.ndarray) -> np.ndarray:
    batch, n = z_e.shape
    guid.reset(plant, H, batch)
    out = np.empty((batch, n))
    for k in range(n):
        obs = Observation(k * H, 2.0 + z_e[:, k], np.zeros(batch), np.zeros(batch),
                          np.full(batch, 2.0), np.zeros(batch))
        obs.z_e, obs.z_e_dot = z_e[:, k].copy(), np.zeros(batch)
        out[:, k] = guid.step(k * H, obs)
    return out


@pytest.mark.parametrize("name", GUIDANCE_NAMES)
def test_guidance_sign_convention(plant, name):
    """Too deep (z_e > 0) gives nose up, and compensation keeps pushing the same way."""
    out = guidance_on(plant, build("guidance", name), np.array([[0.5] * 400, [-0.5] * 400]))
    assert out[0, 0] > 0 > out[1, 0]
    assert np.all(np.diff(out[0]) >= -1e-15), "a persistent z_e > 0 must not lower theta_G"
    assert np.all(np.diff(out[1]) <= 1e-15), "a persistent z_e < 0 must not raise theta_G"


@pytest.mark.parametrize("name", GUIDANCE_NAMES)
def test_guidance_pitch_limit(plant, name):
    if "theta_max_deg" not in GUIDANCE.get(name).param_names():
        pytest.skip("no pitch-reference limit")
    out = guidance_on(plant, build("guidance", name, theta_max_deg=10.0),
                      np.array([[50.0] * 200, [-50.0] * 200]))
    assert np.all(np.abs(out) <= math.radians(10.0) + 1e-15)


def test_alos_projection_bound(plant):
    guid = build("guidance", "alos", gamma=0.5)
    z_e = np.concatenate([np.full(4000, 3.0), np.full(40, -3.0)])[None, :]
    guid.reset(plant, H, 1)
    alpha = []
    for k in range(z_e.shape[1]):
        obs = Observation(k * H, np.zeros(1), np.zeros(1), np.zeros(1), np.zeros(1), np.zeros(1))
        obs.z_e, obs.z_e_dot = z_e[:, k], np.zeros(1)
        guid.step(k * H, obs)
        alpha.append(guid.internals()["alpha_hat"][0])
    alpha = np.array(alpha)
    m = math.radians(guid.alpha_max_deg)
    assert np.all(np.abs(alpha) <= m)
    assert alpha[3999] == m, "the estimate should rest on the bound under a persistent error"
    assert alpha[4000] < m, "an inward update must act at once (no windup beyond the bound)"


# -- controllers ---------------------------------------------------------------------------------

@pytest.mark.parametrize("name", CONTROLLER_NAMES)
def test_controller_saturation(plant, name):
    rng = np.random.default_rng(7)
    ctrl = build("controller", name)
    ctrl.reset(plant, H, BATCH)
    e = rng.choice([-1.0, 1.0], (BATCH, 300)) * 10.0 ** rng.uniform(-3, 3, (BATCH, 300))
    ed = rng.choice([-1.0, 1.0], (BATCH, 300)) * 10.0 ** rng.uniform(-3, 3, (BATCH, 300))
    cmds = controller_on(plant, ctrl, e, ed)
    assert np.all(np.isfinite(cmds))
    assert np.all(np.abs(cmds) <= plant.delta_max)


@pytest.mark.parametrize("name", CONTROLLER_NAMES)
def test_controller_sign_convention(plant, name):
    """A nose-up error (theta_e > 0) commands more positive (nose-down) elevator."""
    if is_open_loop(plant, name):
        pytest.skip("open-loop controller: its command ignores the error")
    ctrl = build("controller", name)
    ctrl.reset(plant, H, 2)
    cmd = controller_on(plant, ctrl, np.array([[0.05], [-0.05]]))
    assert cmd[0, 0] > cmd[1, 0]


@pytest.mark.parametrize("name", CONTROLLER_NAMES)
def test_controller_no_windup(plant, name):
    """After 60 s pinned at +delta_max, an error reversal frees the command within 5 s.

    The error is huge (100 rad) so that even the low-gain laws saturate; an integrator
    without anti-windup would hold the command at the limit for tens of seconds.
    """
    if is_open_loop(plant, name):
        pytest.skip("open-loop controller: nothing to wind up")
    n_sat, n_free = 1200, 100
    ctrl = build("controller", name)
    ctrl.reset(plant, H, 1)
    e = np.concatenate([np.full(n_sat, 100.0), np.full(n_free, -100.0)])[None, :]
    cmds = controller_on(plant, ctrl, e)[0]
    at_limit = plant.delta_max * (1.0 - 1e-9)
    assert np.all(cmds[n_sat - 100:n_sat] >= at_limit), "a huge nose-up error should saturate"
    assert np.any(cmds[n_sat:] < at_limit), f"{name} stayed saturated {n_free} steps after reversal"
    assert cmds[-1] < 0, "the command should follow the reversed error"


@pytest.mark.parametrize("name", ["pd", "pid", "adrc"])
def test_rule_gains_match_target_bandwidth(plant, name):
    """The bandwidth rule holds with the gains actually computed in reset."""
    ctrl = build("controller", name)
    ctrl.reset(plant, H, 1)
    b = plant.params.pitch_input_gain()
    if name == "pd":
        num, den = [-b * ctrl.kd_, -b * ctrl.kp_], [1.0, -b * ctrl.kd_, -b * ctrl.kp_]
    elif name == "pid":
        num = [-b * ctrl.kd_, -b * ctrl.kp_, -b * ctrl.ki_]
        den = [1.0, *num]
    else:
        num, den = [ctrl.wc_**2], [1.0, 2 * ctrl.wc_, ctrl.wc_**2]
    target = tuning.target_bandwidth(9.0, 1.0 / 9.0)
    assert tuning.bandwidth_3db(num, den) == pytest.approx(target, rel=1e-9)
    assert target == pytest.approx(0.6796, abs=1e-4)


# -- estimators ----------------------------------------------------------------------------------

def test_plain_estimator_uses_gyro_and_measured_value(plant):
    sig = synthetic_inputs(3)
    out, _ = run(build("estimator", "plain"), "estimator", plant, sig, "pitch")
    np.testing.assert_array_equal(out[0], sig["theta_e"])
    np.testing.assert_array_equal(out[1], sig["theta_e_dot"])
    out, _ = run(build("estimator", "plain"), "estimator", plant, sig, "depth")
    np.testing.assert_array_equal(out[0], sig["z_e"])
    ramp = {k: v.copy() for k, v in sig.items()}
    ramp["z_e"] = np.tile(0.3 * H * np.arange(N_STEPS), (3, 1))
    out, _ = run(build("estimator", "plain"), "estimator", plant, ramp, "depth")
    np.testing.assert_allclose(out[1][:, -1], 0.3, rtol=1e-6)


# -- closed loop ---------------------------------------------------------------------------------

SMOKE = Scenario(duration=20.0, final_window=10.0)


def check_trajectory(traj, runs: int) -> None:
    assert isinstance(traj, Trajectory)
    assert traj.status.shape == (runs,)
    assert set(traj.status) <= {STATUS_OK, STATUS_DIVERGED}
    assert len(traj.message) == runs


@pytest.mark.parametrize("controller", CONTROLLER_NAMES)
@pytest.mark.parametrize("guidance", GUIDANCE_NAMES)
def test_closed_loop_smoke(plant, guidance, controller):
    traj = simulate(plant, build("guidance", guidance), build("controller", controller),
                    build("estimator", "proposed"), SMOKE, sensors=plants.Sensors(ideal=True), seeds=2)
    check_trajectory(traj, 2)


@pytest.mark.parametrize("estimator", ESTIMATOR_NAMES)
def test_closed_loop_smoke_estimator(plant, estimator):
    traj = simulate(plant, build("guidance", "proposed"), build("controller", "proposed"),
                    build("estimator", estimator), SMOKE, sensors=plants.Sensors(ideal=True), seeds=2)
    check_trajectory(traj, 2)
