"""The Hydra app and the Python API: compose, run, sweep, failure rows."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from _support import SHORT, cli, depthbench, depthbench_exit
from hydra import compose, initialize_config_module
from hydra.utils import instantiate

import bench
from bench.api import GROUPS, build
from bench.registry import REGISTRIES
from guidance.proposed import ProposedGuidance

CONF = Path(__file__).resolve().parents[1] / "conf"


def options(group: str) -> list[str]:
    return sorted(p.stem for p in (CONF / group).glob("*.yaml"))


@pytest.mark.parametrize("group", GROUPS)
def test_every_config_option_composes_and_instantiates(group):
    """Every option of every group composes and instantiates.  In a registry's group every built-in has
    its file in conf/, and every registered name (installed plug-ins too) composes to its own class."""
    reg = REGISTRIES.get(group)
    names = set(options(group))
    if reg is not None:
        assert {n for n in reg.names() if reg.origin(n).startswith("built-in ")} == names
        names |= set(reg.names())
    with initialize_config_module(config_module="conf", version_base="1.3"):
        for name in sorted(names):
            cfg = compose(config_name="config", overrides=[f"{group}={name}"])
            obj = instantiate(cfg[group])
            assert obj is not None
            assert reg is None or type(obj) is reg.get(name), name


def test_default_composition_is_the_paper_cascade():
    with initialize_config_module(config_module="conf", version_base="1.3"):
        cfg = compose(config_name="config")
    parts = build(cfg)
    assert parts["guidance"].tf == 10.0 and parts["controller"].tc == 9.0
    assert parts["estimator"].td == 2.0 and parts["plant"].params.name == "remus100"
    assert cfg.seeds == 10 and cfg.h == 0.05 and parts["plant"].dt == 0.01


def test_run_api_names_classes_and_instances():
    traj, table = bench.run(seeds=2, overrides=SHORT)
    assert traj.batch == 2 and set(table.status) == {"ok"}
    traj2, _ = bench.run(guidance=ProposedGuidance, seeds=[0], overrides=SHORT)
    traj3, _ = bench.run(guidance=ProposedGuidance(tf=10.0), seeds=[0], overrides=SHORT)
    # the class defaults equal the config defaults, so all three agree on seed 0
    assert (traj2["z"][0] == traj["z"][0]).all() and (traj3["z"][0] == traj["z"][0]).all()
    with pytest.raises(ValueError, match=r"^unknown guidance 'nope'; valid ones are \['alos', "):
        bench.run(guidance="nope")


@pytest.mark.usefixtures("restore_logging")
@pytest.mark.filterwarnings("ignore::UserWarning")  # the trim note of REMUS 100
def test_cli_single_run_writes_results(tmp_path, capsys):
    """In this process; the command as a process: tests/test_one_path.py."""
    out = depthbench(["seeds=2", *SHORT, "plot=true", "save_trajectory=true", f"results_dir={tmp_path}"],
                     capsys)
    assert "depth" in out and "AAE" in out and "IACI" in out
    run_dir = next((tmp_path / "runs").iterdir())
    for name in ("metrics.parquet", "metrics.csv", "summary.csv", "config_resolved.yaml",
                 "versions.json", "figure.png", "trajectory.parquet"):
        assert (run_dir / name).exists(), name
    traj = pd.read_parquet(run_dir / "trajectory.parquet")
    for col in ("run", "seed", "t", "z", "z_ref", "theta", "theta_ref", "delta_s", "w", "q",
                "guidance.alpha_hat", "controller.D_hat"):
        assert col in traj.columns
    assert not list(run_dir.glob(".*.tmp"))  # atomic writes leave no temporaries


@pytest.mark.usefixtures("restore_logging", "faulty_controller")
def test_cli_sweep_combined_table_and_failed_job(tmp_path, capsys):
    """A job that raises at run time records an ``error`` row, the sweep goes on, and a rerun retries it.

    The failure comes from ``tests/_faulty.py`` (a PD controller that raises at t = 3 s):
    a value refused by the configuration check (such as ``guidance.tf=-1``) stops the
    sweep before any job runs instead (``tests/test_bad_input.py``).
    """
    from bench.app import main
    from bench.jobstore import read_marker

    folder = tmp_path / "sweep"
    args = ["-m", "controller=pd", "controller._target_=_faulty.FaultyPD", "+controller.faults=none,raise:0",
            "seeds=3", "verbose=1", *SHORT, f"hydra.sweep.dir={folder}"]
    main(args)  # in this process (tests/ is on the path, for _faulty)
    out = capsys.readouterr().out
    assert "verdicts (per seed):" in out and "error: the job failed" in out
    table = pd.read_csv(folder / "sweep_table.csv")
    assert table["ok"].tolist() == ["3/3", "0/1"] and table["verdict"].iloc[1] == "error 1"
    metrics = pd.read_parquet(folder / "sweep_metrics.parquet")
    error = metrics[metrics.status == "error"]
    assert len(error) == 1 and "injected failure at t = 3.00 s" in error.message.iloc[0]
    assert read_marker(folder / "1")["status"] == "error" and (folder / "1/error.txt").exists()
    main(args)  # again: the good job is cached, the failure is not
    again = capsys.readouterr()
    assert f"cached result in {folder / '0'}" in again.out
    assert f"cached result in {folder / '1'}" not in again.out
    assert "injected failure" in again.out + again.err
    assert read_marker(folder / "1")["status"] == "error"


def test_cli_unknown_option_lists_valid_ones(tmp_path, capsys):
    code, err = depthbench_exit(["guidance=nope", f"results_dir={tmp_path}"], capsys)
    assert code == 2
    assert err.strip() == (
        "depthbench: error: guidance=nope: no such option in config group "
        "'guidance'; valid ones are ['alos', 'ilos', 'los', 'proposed']")
    assert not (tmp_path / "runs").exists()


@pytest.mark.slow
def test_cli_window_order_warning(tmp_path):
    proc = cli(["guidance.tf=6", "seeds=1", *SHORT, f"results_dir={tmp_path}"], tmp_path)
    assert "td < tc < tf" in proc.stderr


def test_atomic_write_gives_normal_permissions_and_cleans_up(tmp_path):
    from bench.results import atomic_write, write_text

    out = write_text(tmp_path / "a.txt", "x")
    assert out.stat().st_mode & 0o777 == 0o666 & ~_current_umask()

    def broken(p):
        p.write_text("half")
        raise RuntimeError("crash while writing")

    with pytest.raises(RuntimeError, match="crash while writing"):
        atomic_write(tmp_path / "b.txt", broken)
    assert not (tmp_path / "b.txt").exists() and not list(tmp_path.glob(".*.tmp"))


def _current_umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


@pytest.mark.slow  # in this process, the default tier: tests/test_plant.py (replay and RK4 order)
def test_cli_replay_matches_independent_integration(tmp_path):
    """The must-show of the model check: 1e-5 m over 30 s, fourth order on the smooth stretch."""
    import re

    proc = cli(["controller=replay", "scenario.duration=30", "scenario.final_window=10",
                "disturbance=none", "sensors=ideal", "seeds=1", "log=metrics", "plot=false",
                f"results_dir={tmp_path}"], tmp_path)
    err = float(re.search(r"z_independent\| = ([0-9.e+-]+) m", proc.stdout).group(1))
    assert err < 1e-5
    table = pd.read_csv(next((tmp_path / "runs").iterdir()) / "replay_convergence.csv")
    orders = table["order_smooth"].dropna().to_numpy()
    assert len(orders) == 3 and ((orders > 3.7) & (orders < 4.3)).all()


@pytest.mark.parametrize("batch", [1, 2, 3, 10, 11])
def test_seed_bands_equal_nanquantile(batch):
    """The sorted-column bands equal numpy.nanquantile's min, median and max, NaN tails included."""
    import warnings

    from bench.app import _min_median_max

    rng = np.random.default_rng(batch)
    v = np.asfortranarray(rng.normal(size=(batch, 300)))
    v[0, 100:] = np.nan  # run 0 diverged at instant 100; with batch 1 every later instant is NaN
    if batch > 2:
        v[1, 200:] = np.nan
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        expected = np.nanquantile(v, [0.0, 0.5, 1.0], axis=0)
    np.testing.assert_array_equal(np.array(_min_median_max(v)), expected)
