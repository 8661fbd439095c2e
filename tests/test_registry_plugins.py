"""Plug-ins from other packages: entry points, their Hydra configs, clashes, broken ones, the matrix.

Each test writes a small fake distribution (a ``*.dist-info`` folder with
``entry_points.txt``, and its modules) into a temporary folder and puts it on
the path, as ``pip install`` would.
"""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
from importlib.metadata import entry_points
from pathlib import Path

import pandas as pd
import pytest
from _support import SHORT, cli
from hydra import compose, initialize_config_module
from hydra.core.hydra_config import HydraConfig
from hydra.test_utils.test_utils import SweepTaskFunction

from bench import registry
from bench.api import compose_config
from bench.plugin import Controller
from bench.registry import CONTROLLERS, GUIDANCE, PluginError, Registry, check_config_packages, matrix_list
from hydra_plugins.depthbench_searchpath.depthbench_searchpath import DepthbenchSearchPathPlugin

# load the real registries now, before any test puts a fake distribution on the path
CONTROLLERS.names()

CONTROLLER_MODULE = '''
import numpy as np

from bench.plugin import Controller


class Gain(Controller):
    """Saturated proportional elevator law (a fake plug-in).

    References
    ----------
    Astrom, K. J. and Murray, R. M. (2008) Feedback Systems. Princeton University Press.
    """

    def __init__(self, gain: float = 0.5) -> None:
        self.gain = gain

    def reset(self, plant, h, batch):
        self.delta_max_ = plant.delta_max
        self.trim_ = plant.trim()[1]

    def step(self, t, obs):
        return np.clip(self.trim_ + self.gain * obs.theta_e, -self.delta_max_, self.delta_max_)


class OtherGain(Gain):
    """Another law (a fake plug-in of another package)."""


class NotAController:
    """Not a subclass of bench.plugin.Controller."""
'''


@pytest.fixture(autouse=True)
def forget_fake_modules():
    """Each test writes its own ``fakectl`` package: drop the one the previous test imported."""
    yield
    for name in [m for m in sys.modules if m == "fakectl" or m.startswith("fakectl.")]:
        del sys.modules[name]


def fake_dist(root: Path, dist: str, eps: dict[str, dict[str, str]], files: dict[str, str] | None = None):
    """Write distribution ``dist`` with entry points ``{group: {name: value}}`` and ``files`` in ``root``."""
    info = root / f"{dist.replace('-', '_')}-1.0.dist-info"
    info.mkdir(parents=True)
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {dist}\nVersion: 1.0\n")
    lines = []
    for group, entries in eps.items():
        lines += [f"[{group}]", *(f"{name} = {value}" for name, value in entries.items()), ""]
    (info / "entry_points.txt").write_text("\n".join(lines))
    for rel, text in (files or {}).items():
        path = root / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(textwrap.dedent(text))


def fake_controller_package(root: Path, dist: str = "fake-plugin", name: str = "fake") -> None:
    """A plug-in package ``fakectl`` with controller ``name`` and its config ``controller/<name>.yaml``."""
    fake_dist(root, dist, {"depthbench.controllers": {name: "fakectl.law:Gain"},
                           "depthbench.conf": {"fakectl": "fakectl.conf"}}, {
        "fakectl/__init__.py": "",
        "fakectl/law.py": CONTROLLER_MODULE,
        "fakectl/conf/__init__.py": "",
        f"fakectl/conf/controller/{name}.yaml": "# fake controller\n_target_: fakectl.law.Gain\ngain: 0.5\n",
    })


def eps_of(dist: str, group: str):
    return [ep for ep in entry_points(group=group) if ep.dist is not None and ep.dist.name == dist]


def fresh_controllers() -> Registry:
    return Registry("controller", "controllers", "depthbench.controllers", Controller)


# -- the registries ------------------------------------------------------------------------------

def test_an_entry_point_registers_its_class_under_its_name(tmp_path, monkeypatch):
    fake_controller_package(tmp_path)
    monkeypatch.syspath_prepend(tmp_path)
    reg = fresh_controllers()
    reg.add_entry_points(eps_of("fake-plugin", reg.group))
    cls = reg.get("fake")
    assert cls.__module__ == "fakectl.law" and reg.name_of(cls) == "fake"
    assert reg.origin("fake") == ("package 'fake-plugin' (entry point 'fake = fakectl.law:Gain' in group "
                                  "'depthbench.controllers')")


def test_a_plugin_that_cannot_be_imported_names_its_package(tmp_path, monkeypatch):
    fake_dist(tmp_path, "broken-plugin", {"depthbench.controllers": {"bad": "no_such_module_xyz:Law"}})
    monkeypatch.syspath_prepend(tmp_path)
    with pytest.raises(PluginError) as info:
        fresh_controllers().add_entry_points(eps_of("broken-plugin", "depthbench.controllers"))
    assert str(info.value) == (
        "controller plug-in 'bad' of package 'broken-plugin' (entry point 'bad = no_such_module_xyz:Law' in "
        "group 'depthbench.controllers') cannot be loaded: ModuleNotFoundError: No module named "
        "'no_such_module_xyz'")


def test_load_all_reports_a_broken_plugin_at_every_call(tmp_path, monkeypatch):
    fake_dist(tmp_path, "broken-plugin", {"depthbench.controllers": {"bad": "no_such_module_xyz:Law"}})
    monkeypatch.syspath_prepend(tmp_path)
    fresh = {kind: Registry(r.kind, r.package, r.group, r.base) for kind, r in registry.REGISTRIES.items()}
    monkeypatch.setattr(registry, "REGISTRIES", fresh)
    monkeypatch.setattr(registry, "_loaded", False)
    monkeypatch.setattr(registry, "_error", None)
    for _ in range(2):  # not only the first time
        with pytest.raises(PluginError, match="package 'broken-plugin'"):
            registry.load_all()


def test_a_plugin_of_the_wrong_kind_names_its_package(tmp_path, monkeypatch):
    fake_controller_package(tmp_path)
    fake_dist(tmp_path, "odd-plugin", {"depthbench.controllers": {"odd": "fakectl.law:NotAController"}})
    monkeypatch.syspath_prepend(tmp_path)
    with pytest.raises(PluginError, match=r"controller plug-in 'odd' of package 'odd-plugin' \(entry point "
                                          r"'odd = fakectl.law:NotAController'.*\) is <class "
                                          r"'fakectl.law.NotAController'>, not a subclass of "
                                          r"bench.plugin.Controller"):
        fresh_controllers().add_entry_points(eps_of("odd-plugin", "depthbench.controllers"))


def test_a_name_clash_with_a_builtin_names_both(tmp_path, monkeypatch):
    fake_controller_package(tmp_path, name="pd")
    monkeypatch.syspath_prepend(tmp_path)
    reg = fresh_controllers()
    reg.register("pd")(CONTROLLERS.get("pd"))
    with pytest.raises(PluginError, match=r"controller 'pd' of package 'fake-plugin' \(entry point 'pd = "
                                          r"fakectl.law:Gain'.*\) clashes with the controller of the same "
                                          r"name from built-in controllers.pd.PD"):
        reg.add_entry_points(eps_of("fake-plugin", reg.group))


def test_a_name_clash_between_two_packages_names_both(tmp_path, monkeypatch):
    fake_controller_package(tmp_path)
    fake_dist(tmp_path, "twin-plugin", {"depthbench.controllers": {"fake": "fakectl.law:OtherGain"}})
    monkeypatch.syspath_prepend(tmp_path)
    reg = fresh_controllers()
    reg.add_entry_points(eps_of("twin-plugin", reg.group))
    with pytest.raises(PluginError, match=r"package 'fake-plugin' .* clashes with the controller of the "
                                          r"same name from package 'twin-plugin'"):
        reg.add_entry_points(eps_of("fake-plugin", reg.group))


def test_a_config_package_that_cannot_be_imported_names_its_package(tmp_path, monkeypatch):
    fake_dist(tmp_path, "confless-plugin", {"depthbench.conf": {"confless": "no_such_conf_xyz"}})
    monkeypatch.syspath_prepend(tmp_path)
    with pytest.raises(PluginError, match=r"config package 'no_such_conf_xyz' of package 'confless-plugin' "
                                          r"\(entry point 'confless = no_such_conf_xyz' in group "
                                          r"'depthbench.conf'\) is not importable"):
        check_config_packages(eps_of("confless-plugin", "depthbench.conf"))


def test_matrix_names_leave_out_plugins_that_opt_out():
    assert "replay" in CONTROLLERS.names() and "replay" not in CONTROLLERS.matrix_names()
    assert set(CONTROLLERS.matrix_names()) == {n for n in CONTROLLERS.names() if CONTROLLERS.get(n).in_matrix}
    assert GUIDANCE.matrix_names() == GUIDANCE.names()
    assert matrix_list("controller") == ",".join(CONTROLLERS.matrix_names())
    with pytest.raises(ValueError, match=r"unknown kind 'plant'; valid ones are \['controller', "):
        matrix_list("plant")


# -- their Hydra configs -------------------------------------------------------------------------

def test_the_search_path_plugin_serves_a_plugins_configs_to_compose_config(tmp_path, monkeypatch):
    """``bench.api.compose_config`` (``initialize_config_module``) sees a plug-in package's configs."""
    fake_controller_package(tmp_path)
    monkeypatch.syspath_prepend(tmp_path)
    cfg = compose_config(["controller=fake"])
    assert cfg.controller._target_ == "fakectl.law.Gain" and cfg.controller.gain == 0.5


def test_the_search_path_plugin_is_discovered_by_hydra():
    from hydra.core.plugins import Plugins
    from hydra.plugins.search_path_plugin import SearchPathPlugin

    found = [f"{p.__module__}.{p.__qualname__}" for p in Plugins.instance().discover(SearchPathPlugin)]
    assert f"{DepthbenchSearchPathPlugin.__module__}.{DepthbenchSearchPathPlugin.__qualname__}" in found


def test_cli_runs_a_plugin_from_another_package(tmp_path):
    """``depthbench controller=fake`` with a package on the path that declares the entry points."""
    fake_controller_package(tmp_path / "site")
    env = {"PYTHONPATH": os.pathsep.join([str(tmp_path / "site"), os.environ.get("PYTHONPATH", "")])}
    proc = cli(["controller=fake", "seeds=1", *SHORT, f"results_dir={tmp_path}"], tmp_path, env=env)
    assert "+ fake" in proc.stdout
    table = pd.read_parquet(next((tmp_path / "runs").iterdir()) / "metrics.parquet")
    assert set(table.controller) == {"fake"} and set(table.status) == {"ok"}


def test_cli_reports_a_broken_plugin_in_one_line(tmp_path):
    fake_dist(tmp_path, "broken-plugin", {"depthbench.controllers": {"bad": "no_such_module_xyz:Law"}})
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(tmp_path), os.environ.get("PYTHONPATH", "")]))
    proc = subprocess.run([sys.executable, "-m", "bench", "seeds=1"], cwd=tmp_path, env=env,
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 1
    assert proc.stderr.strip().splitlines() == [
        "depthbench: controller plug-in 'bad' of package 'broken-plugin' (entry point 'bad = "
        "no_such_module_xyz:Law' in group 'depthbench.controllers') cannot be loaded: "
        "ModuleNotFoundError: No module named 'no_such_module_xyz'"]


# -- the matrix ----------------------------------------------------------------------------------

def test_the_matrix_lists_come_from_the_registries():
    with initialize_config_module(config_module="conf", version_base="1.3"):
        cfg = compose(config_name="config", overrides=["+experiment=matrix"], return_hydra_config=True)
    params = cfg.hydra.sweeper.params
    assert params.guidance == ",".join(GUIDANCE.matrix_names())
    assert params.controller == ",".join(CONTROLLERS.matrix_names())


@pytest.mark.parametrize("sweeper", [  # slow: Hydra's basic sweeper (the fallback) composes every job twice
    "depthbench", pytest.param("basic", marks=pytest.mark.slow)])
@pytest.mark.usefixtures("restore_logging")
def test_a_matrix_sweep_runs_every_registered_controller(tmp_path, sweeper):
    """With depthbench's sweeper and with Hydra's basic one (the lists are resolved before either runs)."""
    seen = []

    def task(cfg):
        seen.append((cfg.guidance._target_, cfg.controller._target_))
        return HydraConfig.get().job.override_dirname

    sweep = SweepTaskFunction()
    sweep.calling_file, sweep.calling_module = None, "bench.app"
    sweep.config_path, sweep.config_name = "pkg://conf", "config"
    sweep.temp_dir = str(tmp_path / "sweep")
    sweep.overrides = ["+experiment=matrix", f"hydra/sweeper={sweeper}", "hydra.sweeper.params.guidance=los"]
    sweep.task_function = task
    with sweep:
        labels = [r.return_value for batch in sweep.returns for r in batch]
    expected = CONTROLLERS.matrix_names()
    assert labels == [f"controller={c},guidance=los" for c in expected]
    classes = [CONTROLLERS.get(c) for c in expected]
    assert [t for _, t in seen] == [f"{c.__module__}.{c.__qualname__}" for c in classes]


def test_ci_installs_the_example_plugin_with_the_readmes_test_command():
    root = Path(__file__).resolve().parents[1]
    command = (root / ".ci/run").read_text().strip().splitlines()[-1]
    assert "pip install ./examples/depthbench-example-controller && pytest -q" in command
    assert f"```bash\n{command}\n```" in (root / "README.md").read_text()
    assert (root / "examples/depthbench-example-controller/pyproject.toml").is_file()


def test_a_class_has_one_name_and_the_registry_writes_nothing_into_it():
    reg = Registry("controller", "nowhere", "depthbench.none", Controller)

    class Law(Controller):
        pass

    reg.register("first")(Law)
    with pytest.raises(PluginError, match=r"controller 'second' .* already registered as 'first'"):
        reg.register("second")(Law)
    assert reg.name_of(Law) == "first" and reg.get("first") is Law and "second" not in reg
    assert "name" not in vars(Law)
