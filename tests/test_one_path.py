"""One path from configuration to metrics: the table is a function of the trajectory alone.

``compute_metrics(simulate(...))`` on the default job is the table ``bench.run``
returns and the table the command line writes (``metrics.parquet``, which
adds only the ``job`` column): no field is patched in after the simulation.
"""

from __future__ import annotations

import dataclasses

import pandas as pd
import pytest
from _support import cli
from pandas.testing import assert_frame_equal

import bench
from bench.api import build, compose_config
from bench.metrics import compute_metrics
from bench.simulate import simulate


def default_job_by_hand():
    """The default job, composed and simulated without bench.api's run/execute."""
    cfg = compose_config()
    parts = build(cfg)
    traj = simulate(parts["plant"], parts["guidance"], parts["controller"], parts["estimator"],
                    parts["scenario"], sensors=parts["sensors"], disturbance=parts["disturbance"],
                    seeds=range(cfg.seeds), h=cfg.h, log_every=cfg.log_every, envelope=parts["envelope"],
                    log=cfg.log, labels={"gains": parts["gains"]})
    assert traj.info.disturbance_onset == parts["disturbance"].onset  # recorded by simulate itself
    return traj, compute_metrics(traj)


def test_compute_metrics_of_simulate_equals_run_and_the_cli(tmp_path):
    traj, direct = default_job_by_hand()
    _, via_run = bench.run()
    assert_frame_equal(direct, via_run, check_exact=True)

    cli(["plot=false", f"results_dir={tmp_path}"], tmp_path)
    written = pd.read_parquet(next((tmp_path / "runs").iterdir()) / "metrics.parquet")
    assert set(written["job"]) == {"default"}
    assert_frame_equal(direct, written.drop(columns="job"), check_exact=True)
    # the onset matters: without it the transient indices are judged over the whole run
    traj.info = dataclasses.replace(traj.info, disturbance_onset=None)
    assert not compute_metrics(traj).equals(direct)


def test_onset_is_none_without_water():
    traj, _ = bench.run(disturbance="none", seeds=1, overrides=["scenario.duration=12",
                                                                "scenario.final_window=6"])
    assert traj.info.disturbance_onset is None
    assert traj.info.disturbance_vector[2] == 0.0


def test_labels_recorded_by_simulate_become_columns():
    """A label of the run (e.g. the gain set) goes through simulate's run info, not a patch of the table."""
    from bench.scenario import Scenario
    from controllers.proposed import ProposedController
    from estimators.truth import Truth
    from guidance.proposed import ProposedGuidance
    from plants import Sensors

    cfg = compose_config()
    parts = build(cfg)
    args = (parts["plant"], ProposedGuidance(), ProposedController(), Truth(),
            Scenario(duration=4.0, final_window=2.0))
    traj = simulate(*args, sensors=Sensors(ideal=True), seeds=2, labels={"gains": "tuned"})
    table = compute_metrics(traj)
    assert traj.info.labels == {"gains": "tuned"} and set(table["gains"]) == {"tuned"}
    assert list(table.columns)[-1] == "gains"
    with pytest.raises(ValueError, match=r"labels \['plant'\] would overwrite metrics table columns"):
        simulate(*args, seeds=1, labels={"plant": "x"})
