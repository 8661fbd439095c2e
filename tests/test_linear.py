"""The linearised-cascade analysis agrees with the nonlinear simulation."""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest
from hydra.utils import instantiate
from omegaconf import OmegaConf

from bench.poles import cascade_matrix, max_real_pole, pitch_loop_matrix
from bench.scenario import Scenario
from bench.simulate import simulate
from controllers.proposed import ProposedController
from estimators.truth import Truth
from guidance.proposed import ProposedGuidance
from plants import Sensors

CONF = "conf/plant/{}.yaml"


@pytest.fixture(scope="module")
def remus():
    from pathlib import Path

    path = Path(__file__).resolve().parents[1] / CONF.format("remus100")
    return instantiate(OmegaConf.load(path))


def small_step_growth(plant, tc):
    """Late depth-error envelope (t > 90 s) relative to a 2 cm step (linear regime)."""
    sc = Scenario(duration=120.0, final_window=30.0, amplitude=0.02)
    traj = simulate(plant, ProposedGuidance(tf=10.0), ProposedController(tc=tc), Truth(), sc,
                    sensors=Sensors(ideal=True), seeds=1, h=0.01 if plant.dt <= 0.01 else plant.dt)
    e = np.abs(traj["z"][0] - traj["z_ref"][0])
    t = traj.t
    return traj, e[t > 90].max() / 0.02


def test_paper_tc_is_linearly_unstable_and_simulation_agrees(remus):
    assert max_real_pole(pitch_loop_matrix(remus, tc=9.0)) > 0
    assert max_real_pole(cascade_matrix(remus, tc=9.0, tf=10.0, lookahead=3.0)) > 0
    _, growth = small_step_growth(remus, tc=9.0)
    assert growth > 5.0  # the error grows (to a limit cycle) instead of decaying


def test_short_tc_is_linearly_stable_and_simulation_converges(remus):
    assert max_real_pole(pitch_loop_matrix(remus, tc=1.0)) < 0
    assert max_real_pole(cascade_matrix(remus, tc=1.0, tf=10.0, lookahead=3.0)) < 0
    traj, growth = small_step_growth(remus, tc=1.0)
    assert growth < 0.1 and traj.status[0] == "ok"


# -- bench.linear.analyse and the plug-ins' linearise() ---------------------------------------------

def hand_cascade_matrix(plant, tc, tf, lookahead):
    """The proposed cascade typed out by hand from Qu et al. (2025) Eqs. 7, 10-13 (an independent oracle).

    States ``[w, q, z, theta, D_hat, alpha_hat]``; ``sigma = 1 / tc``.
    """
    x0, d0 = plant.trim()
    a, b = plant.linearise(x0, d0)
    b = b[:, 0]
    u, m_theta, sigma = plant.params.u, plant.params.pitch_control_inertia(), 1.0 / tc
    n, z, th, q, d, al = 6, 2, 3, 1, 4, 5
    zdot = np.zeros(n)
    zdot[:4] = a[z]
    al_dot = np.zeros(n)
    al_dot[z] += 6.0 / (u * tf**2)
    al_dot += 4.0 / (u * tf) * zdot
    th_g = np.zeros(n)
    th_g[z], th_g[al] = 1.0 / lookahead, 1.0
    e, e_dot = np.eye(n)[th] - th_g, np.eye(n)[q] - (zdot / lookahead + al_dot)
    acc = -6.0 / tc**2 * e - 4.0 / tc * e_dot
    acl = np.zeros((n, n))
    acl[:4, :4] = a
    acl[:4, :] += np.outer(b, m_theta * acc + np.eye(n)[d])
    acl[d, :] = sigma * m_theta * acc
    acl[al, :] = al_dot
    return acl


@pytest.mark.parametrize("tc", [1.0, 9.0])
def test_analyse_matches_the_hand_derived_cascade(remus, tc):
    from bench.linear import analyse

    res = analyse(remus, ProposedGuidance(tf=10.0), ProposedController(tc=tc))
    expected = np.sort_complex(np.linalg.eigvals(hand_cascade_matrix(remus, tc, 10.0, 3.0)))
    np.testing.assert_allclose(np.sort_complex(res.cascade_poles), expected, rtol=1e-9, atol=1e-12)
    assert res.cascade_stable is (tc == 1.0) and res.pitch_stable is (tc == 1.0)
    assert len(res.pitch_poles) == 4 and res.plant == "remus100"


def test_pitch_margins_are_where_the_loop_loses_stability(remus):
    """Scaling the controller by the gain margin puts a closed-loop pole on the imaginary axis."""
    import control

    from bench.linear import analyse, pitch_loop, plant_jacobian

    ctrl = ProposedController(tc=1.0)
    res = analyse(remus, ProposedGuidance(), ctrl)
    assert res.pitch_stable and res.phase_margin > 0 and math.isfinite(res.gain_margin)
    c = copy.deepcopy(ctrl)
    c.reset(remus, 0.05, 1)
    _, loop = pitch_loop(*plant_jacobian(remus), c.linearise())
    poles = control.feedback(res.gain_margin * loop, 1).poles()
    assert np.min(np.abs(poles.real)) < 1e-6
    assert np.isclose(np.min(np.abs(np.abs(poles.imag) - res.phase_crossover)), 0.0, atol=1e-6)
    mag = abs(control.evalfr(loop, 1j * res.gain_crossover))
    assert np.isclose(mag, 1.0, rtol=1e-6)


LINEARISABLE = [("guidance", "proposed"), ("guidance", "los"), ("guidance", "ilos"), ("guidance", "alos"),
                ("controller", "proposed"), ("controller", "pd"), ("controller", "pid")]


@pytest.mark.parametrize(("kind", "name"), LINEARISABLE)
def test_linearise_agrees_with_step_near_zero_error(remus, kind, name):
    """One step of the plug-in at a small error: output = D u, state change / h = B u (state at trim)."""
    from bench.plugin import Observation
    from bench.registry import CONTROLLERS, GUIDANCE

    obj = (GUIDANCE if kind == "guidance" else CONTROLLERS).get(name)()
    h, eps = 0.05, 1e-6
    obj.reset(remus, h, 1)
    sys = obj.linearise()
    before = {k: v.copy() for k, v in obj.internals().items()}
    u = np.array([eps, -0.5 * eps])
    obs = Observation(0.0, *(np.zeros(1) for _ in range(5)))
    obs.z_e, obs.z_e_dot, obs.theta_e, obs.theta_e_dot = (np.array([v]) for v in (*u, *u))
    out = obj.step(0.0, obs)
    trim = 0.0 if kind == "guidance" else remus.trim()[1]
    np.testing.assert_allclose(out[0] - trim, (np.asarray(sys.D) @ u)[0], rtol=1e-5, atol=1e-15)
    after = obj.internals()
    rates = [(after[s][0] - before[s][0]) / h for s in sys.state_labels]
    np.testing.assert_allclose(rates, np.asarray(sys.B) @ u, rtol=1e-5, atol=1e-15)


def test_plugins_without_linearisation_give_none(remus):
    from bench.linear import analyse
    from controllers.adrc import ADRC
    from controllers.tsmc import TSMC

    res = analyse(remus, ProposedGuidance(), TSMC())
    assert res.pitch_poles is None and res.cascade_poles is None and res.gain_margin is None
    assert res.pitch_stable is None and len(res.open_loop_poles) == 4
    adrc = analyse(remus, ProposedGuidance(), ADRC())
    assert adrc.pitch_poles is not None and adrc.cascade_poles is not None
    assert np.all(np.isfinite(adrc.cascade_poles))


def test_per_run_gains_cannot_be_linearised(remus):
    from bench.linear import analyse

    with pytest.raises(ValueError, match=r"linearisation B must be a finite \(1, 2\) matrix.*per-run gains"):
        analyse(remus, ProposedGuidance(), ProposedController(sigma=np.array([0.1, 0.2])))
