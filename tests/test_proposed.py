"""The paper's controller (Qu 11-13) and guidance (Qu 7, 10): closed loop, signs, limits.

Model for the controller's closed loop: ``theta_ddot = delta / M_theta + D`` with
``M_theta`` from the controller's own ``reset`` and a constant disturbance ``D``.  With
``delta = M_theta a + D_hat``, ``D_hat' = sigma M_theta a``, ``a = -6 e / tc^2 - 4 e' / tc``
the characteristic polynomial is Qu 21:
``s^3 + (4/tc) s^2 + (4 sigma/tc + 6/tc^2) s + 6 sigma/tc^2``.
"""

from __future__ import annotations

import math

import control
import numpy as np
import pytest
from _support import trimmed_plant

from bench.plugin import Observation
from controllers.proposed import ProposedController
from guidance.proposed import ProposedGuidance

make_plant = trimmed_plant


@pytest.fixture(scope="module")
def remus():
    return make_plant("remus100")


def obs_for(theta_e, theta_e_dot=0.0, z_e=0.0, z_e_dot=0.0, batch=1):
    full = np.full
    return Observation(
        t=0.0, z_meas=full(batch, 0.0), theta_meas=full(batch, 0.0), q_meas=full(batch, 0.0),
        z_ref=full(batch, 0.0), z_ref_dot=full(batch, 0.0),
        z_e=np.broadcast_to(np.asarray(z_e, float), (batch,)).copy(),
        z_e_dot=np.broadcast_to(np.asarray(z_e_dot, float), (batch,)).copy(),
        theta_ref=full(batch, 0.0),
        theta_e=np.broadcast_to(np.asarray(theta_e, float), (batch,)).copy(),
        theta_e_dot=np.broadcast_to(np.asarray(theta_e_dot, float), (batch,)).copy(),
    )


def qu21_roots(tc, sigma):
    return np.roots([1.0, 4.0 / tc, 4.0 * sigma / tc + 6.0 / tc**2, 6.0 * sigma / tc**2])


def double_integrator(m_theta):
    """Inputs (delta, D), outputs (theta, theta_dot)."""
    return control.ss([[0, 1], [0, 0]], [[0, 0], [1 / m_theta, 1]], np.eye(2), np.zeros((2, 2)),
                      inputs=["delta", "D"], outputs=["theta", "theta_dot"], name="plant")


def controller_ss(m_theta, tc, sigma):
    """Qu 12-13 in continuous time: inputs (theta_G, theta, theta_dot), state D_hat, output delta.

    theta_G is a constant reference, so theta_e = theta - theta_G and theta_e' = theta_dot."""
    acc = np.array([[6 / tc**2, -6 / tc**2, -4 / tc]])  # a as a row over (theta_G, theta, theta_dot)
    return control.ss([[0.0]], sigma * m_theta * acc, [[1.0]], m_theta * acc,
                      inputs=["theta_G", "theta", "theta_dot"], outputs=["delta"], name="ctrl")


PARAMS = [(9.0, None), (9.0, 0.5), (4.0, 0.1), (2.0, 2.0), (13.0, 1 / 13)]


def probe_gains(plant, tc, sigma, h=0.05):
    """Read the implemented law's gains off ``step``: with D_hat = 0 and no saturation,
    ``delta = kp e + kd e'`` and ``D_hat`` gains ``h (ip e + id e')`` per step."""
    gains = []
    for e, ed in ((1e-3, 0.0), (0.0, 1e-3)):
        ctrl = ProposedController(tc=tc, sigma=sigma, d0=0.0)
        ctrl.reset(plant, h, 1)
        delta = ctrl.step(0.0, obs_for(e, ed))[0]
        gains.append((delta / 1e-3, ctrl.d_hat_[0] / (h * 1e-3)))
    (kp, ip), (kd, idd) = gains
    return kp, kd, ip, idd


@pytest.mark.parametrize("tc, sigma", PARAMS)
def test_linear_closed_loop_matches_qu21(remus, tc, sigma):
    ctrl = ProposedController(tc=tc, sigma=sigma, d0=0.0)
    ctrl.reset(remus, 0.05, 1)
    p = remus.params
    m = ctrl.m_theta_
    assert m == pytest.approx((p.Iyy - p.Mqd) / (p.Muuds * p.u**2), rel=1e-14)
    assert m < 0
    sig = ctrl.sigma_
    assert sig == (1 / tc if sigma is None else sigma)
    # the implemented gains are those of Qu 12-13
    kp, kd, ip, idd = probe_gains(remus, tc, sigma)
    np.testing.assert_allclose([kp, kd, ip, idd],
                               [-6 * m / tc**2, -4 * m / tc, -6 * sig * m / tc**2, -4 * sig * m / tc],
                               rtol=1e-9)
    # continuous law with those gains, state D_hat, fed back around the plant's delta channel
    law = control.ss([[0.0]], [[ip, idd]], [[1.0]], [[kp, kd]])
    plant = control.ss([[0, 1], [0, 0]], [[0], [1 / m]], np.eye(2), np.zeros((2, 1)))
    closed = control.feedback(plant, law, sign=+1)
    poles = np.sort_complex(control.poles(closed))
    expected = np.sort_complex(qu21_roots(tc, sig))
    np.testing.assert_allclose(poles, expected, rtol=1e-8, atol=1e-10)
    assert np.all(poles.real < 0)


def continuous_response(m_theta, tc, sigma, t, theta_g, dist):
    closed = control.interconnect(
        [double_integrator(m_theta), controller_ss(m_theta, tc, sigma)],
        inputs=["theta_G", "D"], outputs=["theta", "theta_dot", "delta"],
    )
    u = np.vstack([np.full_like(t, theta_g), np.full_like(t, dist)])
    return control.forced_response(closed, t, u).outputs


def discrete_response(plant, tc, sigma, h, t_end, theta_g, dist):
    """The controller's step() on the exact double integrator, delta held over each period."""
    ctrl = ProposedController(tc=tc, sigma=sigma, d0=0.0)
    ctrl.reset(plant, h, 1)
    n = round(t_end / h)
    theta, rate = 0.0, 0.0
    out = np.empty((3, n + 1))
    obs = obs_for(0.0)
    for k in range(n + 1):
        obs.theta_e, obs.theta_e_dot = np.array([theta - theta_g]), np.array([rate])
        delta = float(ctrl.step(k * h, obs)[0])
        out[:, k] = theta, rate, delta
        acc = delta / ctrl.m_theta_ + dist
        theta, rate = theta + h * rate + 0.5 * h * h * acc, rate + h * acc
    return h * np.arange(n + 1), out


def compare(plant, tc, sigma, h, t_end, theta_g=0.1, dist=0.05):
    """Max |discrete - continuous| of (theta, theta_dot, delta) for a theta_G step of 0.1 rad
    under a constant disturbance D = 0.05 rad/s^2."""
    sig = 1 / tc if sigma is None else sigma
    t, disc = discrete_response(plant, tc, sigma, h, t_end, theta_g, dist)
    cont = continuous_response(remus_m_theta(plant), tc, sig, t, theta_g, dist)
    assert np.all(np.abs(disc[2]) < plant.delta_max)  # linear: no saturation in this test
    assert np.max(cont[0]) > 0.9 * theta_g  # a real transient, not a flat line
    return np.max(np.abs(disc - cont), axis=1), disc


def test_discrete_controller_follows_the_continuous_loop(remus):
    """Paper's tc = 9 s, sigma = 1/tc, h = 1 ms: theta within 0.1 % of the step and the
    elevator within 0.1 % of the disturbance's equivalent elevator -M_theta D, over 40 s
    (3.6 time constants of the slowest pole, -0.09 1/s)."""
    err, disc = compare(remus, 9.0, None, 0.001, 40.0)
    m = remus_m_theta(remus)
    assert err[0] < 1e-3 * 0.1, err
    assert err[2] < 1e-3 * abs(m * 0.05), err
    assert disc[2, -1] == pytest.approx(-m * 0.05, rel=0.1)  # D_hat is learning -M_theta D


def test_discrete_controller_error_is_first_order_in_h(remus):
    """Sampling plus the forward-Euler D_hat make the discrete law O(h) from the continuous one."""
    coarse, _ = compare(remus, 4.0, 0.5, 0.004, 20.0)
    fine, _ = compare(remus, 4.0, 0.5, 0.002, 20.0)
    ratio = coarse / fine
    assert np.all((ratio > 1.7) & (ratio < 2.3)), (coarse, fine, ratio)
    assert fine[0] < 1e-3 * 0.1


def remus_m_theta(plant):
    p = plant.params
    return (p.Iyy - p.Mqd) / (p.Muuds * p.u**2)


# --------------------------------------------------------------------------------------
# signs and limits
# --------------------------------------------------------------------------------------
@pytest.mark.parametrize("name", ["remus100", "qu_prototype"])
def test_controller_signs(name):
    plant = make_plant(name)
    ctrl = ProposedController(d0=0.0)
    ctrl.reset(plant, 0.05, 4)
    # nose too high (theta_e > 0) -> positive, nose-down elevator; and symmetric
    cmd = ctrl.step(0.0, obs_for([0.05, -0.05, 0.0, 0.0], [0.0, 0.0, 0.02, -0.02], batch=4))
    assert cmd[0] > 0 and cmd[1] < 0 and cmd[2] > 0 and cmd[3] < 0
    assert cmd[0] == -cmd[1]
    # integral: D_hat moves the same way while the error persists
    assert ctrl.d_hat_[0] > 0 and ctrl.d_hat_[1] < 0
    # the default start is the trim elevator (bumpless from trim)
    fresh = ProposedController()
    fresh.reset(plant, 0.05, 2)
    assert np.all(fresh.d_hat_ == plant.trim()[1])
    assert np.all(fresh.step(0.0, obs_for(0.0, batch=2)) == plant.trim()[1])


def test_controller_saturation_and_anti_windup(remus):
    big = [10.0, -10.0]
    for anti_windup in (True, False):
        ctrl = ProposedController(anti_windup=anti_windup, d0=0.0)
        ctrl.reset(remus, 0.05, 2)
        for _ in range(20):
            cmd = ctrl.step(0.0, obs_for(big, batch=2))
            assert cmd[0] == remus.delta_max and cmd[1] == -remus.delta_max
        if anti_windup:
            np.testing.assert_array_equal(ctrl.d_hat_, [0.0, 0.0])
        else:
            assert ctrl.d_hat_[0] > 0 and ctrl.d_hat_[1] < 0
    # leaving saturation: updates that pull back are kept
    ctrl = ProposedController(anti_windup=True, d0=1.0)  # D_hat far beyond the limit
    ctrl.reset(remus, 0.05, 1)
    cmd = ctrl.step(0.0, obs_for(-0.01))
    assert cmd[0] == remus.delta_max and ctrl.d_hat_[0] < 1.0


def test_guidance_signs():
    plant = make_plant("remus100")
    gd = ProposedGuidance()
    gd.reset(plant, 0.05, 3)
    obs = obs_for(0.0, z_e=[0.5, -0.5, 0.0], batch=3)
    first = gd.step(0.0, obs)
    # too deep (z_e > 0) -> nose up (theta_G > 0); alpha_hat starts at zero
    assert first[0] > 0 and first[1] < 0 and first[2] == 0.0
    assert first[0] == pytest.approx(math.atan(0.5 / gd.lookahead))
    # alpha_hat integrates in the same direction while the error persists
    second = gd.step(0.05, obs)
    assert second[0] > first[0] and second[1] < first[1]
    lo, tf, u = gd.lookahead, gd.tf, plant.u
    expected = -math.sqrt(0.25 + lo**2) / (u * lo) * (-6 * 0.5 / tf**2) * 0.05
    assert gd.alpha_hat_[0] == pytest.approx(2 * expected, rel=1e-12)
    # rising fast enough towards the reference (z_e_dot < 0) reduces the correction
    damped = ProposedGuidance()
    damped.reset(plant, 0.05, 1)
    damped.step(0.0, obs_for(0.0, z_e=0.5, z_e_dot=-1.0))
    assert damped.alpha_hat_[0] < 0


def test_guidance_limits():
    plant = make_plant("remus100")
    gd = ProposedGuidance(alpha_max_deg=2.0, theta_max_deg=10.0)
    gd.reset(plant, 0.05, 2)
    obs = obs_for(0.0, z_e=[100.0, -100.0], batch=2)
    for _ in range(500):
        theta = gd.step(0.0, obs)
    assert theta[0] == pytest.approx(math.radians(10.0)) and theta[1] == pytest.approx(-math.radians(10.0))
    assert gd.alpha_hat_[0] == pytest.approx(math.radians(2.0))
    assert gd.alpha_hat_[1] == pytest.approx(-math.radians(2.0))


@pytest.mark.parametrize("cls, kwargs, match", [
    (ProposedController, dict(tc=0.0), "tc"),
    (ProposedController, dict(tc=-9.0), "tc"),
    (ProposedController, dict(sigma=0.0), "sigma"),
    (ProposedController, dict(d0="level"), "initial elevator"),
    (ProposedGuidance, dict(tf=0.0), "tf"),
    (ProposedGuidance, dict(lookahead=-3.0), "lookahead"),
    (ProposedGuidance, dict(alpha_max_deg=-1.0), "alpha_max_deg"),
])
def test_bad_hyper_parameters(remus, cls, kwargs, match):
    with pytest.raises(ValueError, match=match):
        cls(**kwargs).reset(remus, 0.05, 1)


def test_per_run_parameters_match_scalar_runs(remus):
    """Hyper-parameters may be arrays of shape (B,) (DESIGN contract): column j of a batch
    with per-run values equals a batch-of-one run with the scalar value j."""
    tcs, sigmas = np.array([9.0, 4.0, 13.0]), np.array([0.1, 0.5, 0.05])
    alphas, thetas = np.array([1.0, 2.0, 30.0]), np.array([5.0, 10.0, 40.0])
    ctrl = ProposedController(tc=tcs, sigma=sigmas, d0=0.0)
    gd = ProposedGuidance(tf=tcs + 1, alpha_max_deg=alphas, theta_max_deg=thetas)
    ctrl.reset(remus, 0.05, 3)
    gd.reset(remus, 0.05, 3)
    singles = []
    for j in range(3):
        c = ProposedController(tc=tcs[j], sigma=sigmas[j], d0=0.0)
        g = ProposedGuidance(tf=tcs[j] + 1, alpha_max_deg=alphas[j], theta_max_deg=thetas[j])
        c.reset(remus, 0.05, 1)
        g.reset(remus, 0.05, 1)
        singles.append((c, g))
    rng = np.random.default_rng(3)
    for _ in range(200):
        th_e, th_e_dot, z_e = rng.normal(0, 0.2, 3), rng.normal(0, 0.05, 3), rng.normal(2.0, 1.0, 3)
        cmd = ctrl.step(0.0, obs_for(th_e, th_e_dot, batch=3))
        theta_g = gd.step(0.0, obs_for(0.0, z_e=z_e, batch=3))
        for j, (c, g) in enumerate(singles):
            assert cmd[j] == c.step(0.0, obs_for(th_e[j], th_e_dot[j]))[0]
            assert theta_g[j] == g.step(0.0, obs_for(0.0, z_e=z_e[j]))[0]
    assert abs(gd.alpha_hat_[0]) == pytest.approx(math.radians(1.0))  # run 0 hit its own clip


def _layouts(values: np.ndarray) -> list[np.ndarray]:
    """The same float64 values contiguous, as a strided view and read-only (the compiled steps' inputs)."""
    frozen = values.copy()
    frozen.flags.writeable = False
    return [values.copy(), np.repeat(values, 2)[::2], frozen]


def _steps(plugin, remus, n: int, **signals) -> np.ndarray:
    """``n`` steps of a reset plug-in fed the same signals each step; the outputs ``(n, B)``."""
    plugin.reset(remus, 0.05, len(next(iter(signals.values()))))
    obs = obs_for(0.0, batch=len(next(iter(signals.values()))))
    for name, value in signals.items():
        setattr(obs, name, value)
    return np.array([plugin.step(0.05 * k, obs) for k in range(n)])


@pytest.mark.parametrize("make, names", [(ProposedController, ("theta_e", "theta_e_dot")),
                                         (ProposedGuidance, ("z_e", "z_e_dot"))])
def test_any_float64_layout_gives_the_same_bits_and_a_nan_stays_in_its_run(remus, make, names):
    e, rate = np.array([0.3, np.nan, -2.0, 0.0]), np.array([-0.1, 0.2, np.inf, -0.0])
    outs = [_steps(make(), remus, 5, **dict(zip(names, pair, strict=True)))
            for pair in zip(_layouts(e), _layouts(rate), strict=True)]
    for out in outs[1:]:
        np.testing.assert_array_equal(out, outs[0])  # NaN in the same places, the same bits elsewhere
    assert np.isnan(outs[0][:, 1]).all() and np.isfinite(outs[0][:, [0, 3]]).all()
    for run in (0, 3):  # each run as if alone
        alone = _steps(make(), remus, 5, **{n: v[[run]] for n, v in zip(names, (e, rate), strict=True)})
        np.testing.assert_array_equal(alone[:, 0], outs[0][:, run])
