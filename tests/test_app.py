"""The Hydra app and the Python API: compose, run, sweep, failure rows."""

from __future__ import annotations

import os
from pathlib import Path

import pandas as pd
import pytest
from _support import cli
from hydra import compose, initialize_config_module
from hydra.utils import instantiate

import bench
from bench.api import GROUPS, build
from bench.registry import REGISTRIES
from guidance.proposed import ProposedGuidance

CONF = Path(__file__).resolve().parents[1] / "conf"
SHORT = ["scenario.duration=12", "scenario.final_window=6", "plot=false"]


def options(group: str) -> list[str]:
    return sorted(p.stem for p in (CONF / group).glob("*.yaml"))


@pytest.mark.parametrize("group", GROUPS)
def test_every_config_option_composes_and_instantiates(group):
    with initialize_config_module(config_module="conf", version_base="1.3"):
        for option in options(group):
            cfg = compose(config_name="config", overrides=[f"{group}={option}"])
            obj = instantiate(cfg[group])
            assert obj is not None


@pytest.mark.parametrize("group", sorted(REGISTRIES))
def test_registries_match_config_files(group):
    """Every built-in has its file in conf/, and every registered name (installed plug-ins too) composes."""
    reg = REGISTRIES[group]
    assert {n for n in reg.names() if reg.origin(n).startswith("built-in ")} == set(options(group))
    with initialize_config_module(config_module="conf", version_base="1.3"):
        for name in reg.names():
            cfg = compose(config_name="config", overrides=[f"{group}={name}"])
            assert type(instantiate(cfg[group])) is reg.get(name)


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
    with pytest.raises(ValueError, match="valid ones are"):
        bench.run(guidance="nope")


def test_cli_single_run_writes_results(tmp_path):
    proc = cli(["seeds=2", *SHORT, "plot=true", "save_trajectory=true", f"results_dir={tmp_path}"],
               tmp_path)
    assert "depth" in proc.stdout and "AAE" in proc.stdout and "IACI" in proc.stdout
    run_dir = next((tmp_path / "runs").iterdir())
    for name in ("metrics.parquet", "metrics.csv", "summary.csv", "config_resolved.yaml",
                 "versions.json", "figure.png", "trajectory.parquet"):
        assert (run_dir / name).exists(), name
    traj = pd.read_parquet(run_dir / "trajectory.parquet")
    for col in ("run", "seed", "t", "z", "z_ref", "theta", "theta_ref", "delta_s", "w", "q",
                "guidance.alpha_hat", "controller.D_hat"):
        assert col in traj.columns
    assert not list(run_dir.glob(".*.tmp"))  # atomic writes leave no temporaries


def test_cli_sweep_combined_table_and_failed_job(tmp_path):
    """A sweep job with an impossible parameter records an ``error`` row; the others still run (8 s)."""
    proc = cli(["-m", "guidance.tf=6,-1,10", "seeds=1", *SHORT, f"results_dir={tmp_path}"], tmp_path)
    sweep = next((tmp_path / "multirun").iterdir())
    table = pd.read_csv(sweep / "sweep_table.csv")
    assert len(table) == 3
    assert "combined sweep table" in proc.stdout
    failed = table[table.job.str.startswith("guidance.tf=-1")]
    assert failed["verdict"].iloc[0] == "error 1" and failed["ok"].iloc[0] == "0/1"
    metrics = pd.read_parquet(sweep / "sweep_metrics.parquet")
    assert "tf must be a positive" in metrics[metrics.status == "error"].message.iloc[0]


def test_cli_unknown_option_lists_valid_ones(tmp_path):
    proc = cli(["guidance=nope", f"results_dir={tmp_path}"], tmp_path, check=False)
    assert proc.returncode != 0
    assert "proposed" in proc.stderr and "alos" in proc.stderr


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
