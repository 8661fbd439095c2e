"""The linearised-cascade analysis agrees with the nonlinear simulation."""

from __future__ import annotations

import numpy as np
import pytest
from hydra.utils import instantiate
from omegaconf import OmegaConf

from bench.linear import cascade_matrix, max_real_pole, pitch_loop_matrix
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
