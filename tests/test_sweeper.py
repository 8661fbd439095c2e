"""depthbench's Hydra sweeper: every job composed once, all jobs run, bad overrides rejected up front."""

from __future__ import annotations

import pickle
import sys
from pathlib import Path

import pandas as pd
import pytest
from _support import SHORT, cli, depthbench
from hydra._internal.config_loader_impl import ConfigLoaderImpl
from hydra.core.hydra_config import HydraConfig
from hydra.errors import ConfigCompositionException
from hydra.test_utils.test_utils import SweepTaskFunction
from omegaconf import OmegaConf

from bench.app import SWEEPER_PLUGIN, sweeper_fallback
from hydra_plugins.depthbench_sweeper.depthbench_sweeper import DepthbenchSweeper, PrecomposedConfigLoader


def sweep_in_process(tmp_path: Path, overrides: list[str], task=None) -> list:
    """Run a multirun of ``conf/config.yaml`` in this process with a cheap task; return its job returns."""
    sweep = SweepTaskFunction()
    sweep.calling_file, sweep.calling_module = None, "bench.app"
    sweep.config_path, sweep.config_name = "pkg://conf", "config"
    sweep.temp_dir = str(tmp_path / "sweep")
    sweep.overrides = overrides
    sweep.task_function = task
    with sweep:
        return [r for batch in sweep.returns for r in batch]


def count_compositions(monkeypatch) -> list[list[str]]:
    calls: list[list[str]] = []
    original = ConfigLoaderImpl.load_sweep_config

    def counting(self, master_config, sweep_overrides):
        calls.append(list(sweep_overrides))
        return original(self, master_config, sweep_overrides)

    monkeypatch.setattr(ConfigLoaderImpl, "load_sweep_config", counting)
    return calls


def test_the_app_uses_the_sweeper():
    cfg = OmegaConf.load(Path(__file__).resolve().parents[1] / "conf/hydra/sweeper/depthbench.yaml")
    assert cfg._target_ == f"{DepthbenchSweeper.__module__}.{DepthbenchSweeper.__name__}"


@pytest.mark.usefixtures("restore_logging")
def test_sweeper_composes_each_job_once_and_runs_every_job(tmp_path, monkeypatch):
    seen = []

    def task(cfg):
        hc = HydraConfig.get()
        seen.append((hc.job.num, hc.job.override_dirname, cfg.guidance._target_, cfg.controller._target_))
        return hc.job.override_dirname

    calls = count_compositions(monkeypatch)
    returns = sweep_in_process(tmp_path, ["guidance=los,alos", "controller=pd,pid", "seeds=1"], task)
    assert len(calls) == 4  # Hydra's basic sweeper composes 8 times (see below)
    assert [r.return_value for r in returns] == [
        "controller=pd,guidance=los", "controller=pid,guidance=los",
        "controller=pd,guidance=alos", "controller=pid,guidance=alos",  # seeds: excluded
    ]
    assert [s[0] for s in seen] == [0, 1, 2, 3]
    for _, label, guidance, controller in seen:  # each job got its own configuration
        assert f"guidance={guidance.split('.')[1]}" in label
        assert f"controller={controller.split('.')[1]}" in label
    assert OmegaConf.select(returns[0].hydra_cfg, "hydra.sweeper._target_").endswith("DepthbenchSweeper")

    calls.clear()
    basic = sweep_in_process(tmp_path / "basic", ["guidance=los,alos", "controller=pd,pid", "seeds=1",
                                                  "hydra/sweeper=basic"], task)
    assert len(calls) == 8 and [r.return_value for r in basic] == [r.return_value for r in returns]


@pytest.mark.usefixtures("restore_logging")
def test_sweeper_in_small_batches_composes_each_job_once(tmp_path, monkeypatch):
    """With max_batch_size the sweep runs batch by batch; each batch is composed, then run."""
    order = []
    calls = count_compositions(monkeypatch)

    def task(cfg):
        order.append(("run", len(calls)))
        return HydraConfig.get().job.override_dirname

    returns = sweep_in_process(tmp_path, ["guidance=los,ilos,alos", "seeds=1",
                                          "hydra.sweeper.max_batch_size=2"], task)
    assert [r.return_value for r in returns] == ["guidance=los", "guidance=ilos", "guidance=alos"]
    assert len(calls) == 3
    # jobs of the first batch ran after its two compositions, the third after its own
    assert order == [("run", 2), ("run", 2), ("run", 3)]


@pytest.mark.usefixtures("restore_logging")
def test_sweeper_rejects_a_bad_override_before_any_job(tmp_path):
    ran = []
    with pytest.raises(ConfigCompositionException, match="Could not find 'guidance/nope'") as err:
        sweep_in_process(tmp_path, ["guidance=los,nope", "seeds=1"], ran.append)
    assert "alos" in str(err.value) and not ran  # lists the valid options; nothing ran
    with pytest.raises(ConfigCompositionException, match="Could not override 'guidance.tff'"):
        sweep_in_process(tmp_path / "key", ["guidance.tff=1,2"], ran.append)
    assert not ran


class CountingLoader:
    """Stands in for Hydra's config loader: numbers the configurations it composes."""

    def __init__(self):
        self.calls = 0

    def load_sweep_config(self, master_config, sweep_overrides):
        self.calls += 1
        return OmegaConf.create({"n": self.calls, "o": list(sweep_overrides)})


def test_precomposed_loader_hands_out_each_configuration_once():
    # Hydra's plug-in scan re-executes the module (new class objects): take the current class
    module = sys.modules[PrecomposedConfigLoader.__module__]
    loader, master = CountingLoader(), OmegaConf.create({})
    pre = module.PrecomposedConfigLoader(loader)
    a = pre.compose(master, ["x=1"])
    pre.compose(master, ["x=1"])  # the same job twice in a sweep: two configurations
    assert loader.calls == 2
    assert pre.load_sweep_config(master, ["x=1"]) is a  # handed out as composed, first in first out
    assert pre.load_sweep_config(master, ["x=1"]).n == 2 and loader.calls == 2
    assert pre.load_sweep_config(master, ["x=1"]).n == 3  # none left: composed afresh
    pre.compose(master, ["x=2"])
    assert pre.load_sweep_config(OmegaConf.create({}), ["x=2"]).n == 5  # another master: composed
    pre.compose(master, ["x=3"])
    # sent to a launcher's worker process (where the master is another object): carries the two
    # configurations not handed out, each handed out once there, then composed afresh
    copied = pickle.loads(pickle.dumps(pre))
    other = OmegaConf.create({})
    assert copied.load_sweep_config(other, ["x=3"]).n == 6 and copied.load_sweep_config(other, ["x=2"]).n == 4
    assert copied.load_sweep_config(other, ["x=3"]).n == 7 and loader.calls == 6  # by its own copy
    assert pre.load_sweep_config(master, ["x=3"]).n == 6 and pre.load_sweep_config(master, ["x=2"]).n == 4
    assert copied.pending() == 0 and pre.pending() == 0
    pre.compose(master, ["x=4"])
    pre.clear()  # forgets what was not handed out
    assert pre.load_sweep_config(master, ["x=4"]).n == 8
    pre.compose(master, ["x=5"])  # n=9
    pre.SHIP_LIMIT = 10  # bytes: more than that is not carried; the worker composes
    assert pickle.loads(pickle.dumps(pre)).load_sweep_config(other, ["x=5"]).n == 10
    assert pre.load_sweep_config(master, ["x=5"]).n == 9


def test_sweeper_fallback_only_without_the_plugin(monkeypatch, capsys):
    assert sweeper_fallback(["-m", "seeds=1"]) == []  # the plug-in is installed
    import importlib.util

    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec",
                        lambda name, *a: None if name == SWEEPER_PLUGIN else real(name, *a))
    assert sweeper_fallback(["seeds=1"]) == ["hydra/sweeper=basic"]
    assert capsys.readouterr().err == ""
    assert sweeper_fallback(["-m", "seeds=1,2"]) == ["hydra/sweeper=basic"]
    assert "basic sweeper" in capsys.readouterr().err
    assert sweeper_fallback(["-m", "hydra/sweeper=basic"]) == []


@pytest.mark.usefixtures("restore_logging")
def test_a_sweep_runs_every_job_with_its_label(tmp_path, capsys):
    """In this process (the sweep as a command: tests/test_faults.py, killed and resumed)."""
    out = depthbench(["-m", "controller=pd,pid", "seeds=1", *SHORT, f"results_dir={tmp_path}"], capsys)
    assert "verdicts (per seed):" in out and "sweep_table.csv, sweep_table.parquet" in out
    sweep = next((tmp_path / "multirun").iterdir())
    table = pd.read_csv(sweep / "sweep_table.csv")
    labels = [f"controller={c},disturbance=none,scenario.duration=12,scenario.final_window=6"
              for c in ("pd", "pid")]
    assert table["job"].tolist() == labels and table["ok"].tolist() == ["1/1", "1/1"]
    assert sorted(pd.read_parquet(sweep / "sweep_metrics.parquet")["job"].unique()) == labels
    for job in ("0", "1"):
        for name in ("metrics.parquet", "metrics.csv", "summary.csv", "config_resolved.yaml",
                     "versions.json", "meta.json", "preview.parquet"):
            assert (sweep / job / name).exists(), name
    assert "DepthbenchSweeper" in (sweep / "multirun.yaml").read_text()
    assert not list(sweep.rglob(".*.tmp"))


@pytest.mark.slow
def test_cli_sweep_with_a_bad_override_fails_before_any_job(tmp_path):
    proc = cli(["-m", "guidance=los,nope", "seeds=1", *SHORT, f"results_dir={tmp_path}"], tmp_path,
               check=False)
    assert proc.returncode == 2
    assert "guidance=nope: no such option" in proc.stderr and "'alos'" in proc.stderr
    assert not list(tmp_path.rglob("metrics.parquet")) and not (tmp_path / "multirun").exists()
