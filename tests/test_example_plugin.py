"""The example external plug-in (examples/depthbench-example-controller), installed as a package.

``.ci/run`` installs it; elsewhere these tests skip until it is installed with
``pip install ./examples/depthbench-example-controller``.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from _support import SHORT, depthbench

import bench
from bench.registry import CONTROLLERS, GUIDANCE
from bench.testing import H, check_plugin, config_file, default_plant, drive, synthetic_inputs

example = pytest.importorskip(
    "depthbench_example_controller",
    reason="the example plug-in is not installed: pip install ./examples/depthbench-example-controller",
)

DIST = "depthbench-example-controller"


def test_it_is_discovered_from_its_entry_point():
    assert CONTROLLERS.get("pidf") is example.FilteredPID
    assert "pidf" in CONTROLLERS.matrix_names()
    assert CONTROLLERS.origin("pidf") == (
        f"package {DIST!r} (entry point 'pidf = depthbench_example_controller.pidf:FilteredPID' "
        "in group 'depthbench.controllers')")
    assert config_file("controller", "pidf").parent.parent.name == "conf"


def test_it_passes_check_plugin():
    results = check_plugin(example.FilteredPID)
    assert set(results.values()) == {"passed"}


def test_the_filtered_derivative_follows_a_ramp():
    """On a pitch-error ramp the filtered derivative term settles at K_d times the slope."""
    plant = default_plant()
    ctrl = example.FilteredPID(n_filter=10.0)
    sig = synthetic_inputs(1, n=400)
    slope = 0.01  # rad/s
    sig["theta_e"] = (slope * H * np.arange(400))[None, :] - 0.02
    _, internals = drive(ctrl, "controller", plant, sig)
    omega = 3.0 * ctrl.ki_ / ctrl.kp_  # K_i / K_p = omega / 3
    kd = -3.0 * omega / plant.params.pitch_input_gain()
    np.testing.assert_allclose(internals["derivative"][0, -1], kd * slope, rtol=1e-9)
    np.testing.assert_allclose(internals["derivative"][0, 0], 0.0)  # no derivative kick at the start


def test_bench_run_by_name():
    traj, table = bench.run(controller="pidf", seeds=2, overrides=SHORT)
    assert traj.batch == 2 and set(table.status) == {"ok"}
    assert set(table.controller) == {"pidf"}
    assert {"controller.integral", "controller.derivative"} <= traj.signals.keys()


def matrix_sweep(tmp_path, extra: list[str], capsys) -> pd.DataFrame:
    """The matrix sweep, run by the command line in this process (the plug-in found by its entry point)."""
    depthbench(["-m", "+experiment=matrix", "seeds=2", *extra, f"results_dir={tmp_path}",
                f"hydra.sweep.dir={tmp_path / 'multirun' / 'matrix'}"], capsys)
    return pd.read_csv(tmp_path / "multirun" / "matrix" / "sweep_table.csv")


@pytest.mark.usefixtures("restore_logging")
def test_it_joins_a_two_seed_matrix_sweep(tmp_path, capsys):
    """Fast variant: one guidance law, every matrix controller, a 12 s scenario."""
    table = matrix_sweep(tmp_path, [*SHORT, "hydra.sweeper.params.guidance=proposed"], capsys)
    assert sorted(table.controller) == CONTROLLERS.matrix_names()
    assert "pidf" in set(table.controller) and "replay" not in set(table.controller)
    assert set(table.ok) == {"2/2"}


@pytest.mark.slow
@pytest.mark.usefixtures("restore_logging")
def test_it_joins_the_full_two_seed_matrix(tmp_path, capsys):
    table = matrix_sweep(tmp_path, [], capsys)
    pairs = set(zip(table.guidance, table.controller))
    assert pairs == {(g, c) for g in GUIDANCE.matrix_names() for c in CONTROLLERS.matrix_names()}
