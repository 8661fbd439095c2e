"""The basic sweeper, composing each job's configuration once instead of twice.

Hydra's ``BasicSweeper`` composes every job's configuration twice: once to
validate the batch before any job starts (so that a bad override fails before
anything runs), and again when the launcher runs the job.  Composition costs
about 0.1 s per depthbench job, as much as simulating 10 seeds of the 120 s
scenario.  :class:`DepthbenchSweeper` keeps the validation up front, with the
same errors, and hands the configurations it composed to the launcher instead
of composing them again.  Everything else (the cartesian product of the sweep,
``params``, ``max_batch_size``, the configured launcher) is the basic
sweeper's.  Its configuration is ``conf/hydra/sweeper/depthbench.yaml``,
selected in ``conf/config.yaml``.

This module imports only Hydra and OmegaConf: Hydra imports every plug-in
module whenever it starts.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from hydra._internal.core_plugins.basic_sweeper import BasicSweeper
from hydra.core.config_loader import ConfigLoader
from hydra.core.object_type import ObjectType
from hydra.types import HydraContext, RunMode, TaskFunction
from omegaconf import DictConfig


class PrecomposedConfigLoader(ConfigLoader):
    """A config loader that serves job configurations composed ahead of time, each once.

    :meth:`compose` composes a job's configuration with the wrapped loader and
    keeps it; the next :meth:`load_sweep_config` with the same master
    configuration and overrides returns that object (it is not composed
    again, and not shared: a second request composes afresh).  Everything
    else is delegated to the wrapped loader.
    """

    def __init__(self, loader: ConfigLoader) -> None:
        self.loader = loader
        self._master: DictConfig | None = None
        self._ready: dict[tuple[str, ...], list[DictConfig]] = {}

    def compose(self, master_config: DictConfig, overrides: Sequence[str]) -> DictConfig:
        """Compose one job's configuration (raising as Hydra does) and keep it for the launcher."""
        cfg = self.loader.load_sweep_config(master_config=master_config, sweep_overrides=list(overrides))
        if master_config is not self._master:
            self._ready.clear()
            self._master = master_config
        self._ready.setdefault(tuple(overrides), []).append(cfg)
        return cfg

    def clear(self) -> None:
        """Forget the configurations not handed out yet."""
        self._ready.clear()

    def pending(self) -> int:
        """How many composed configurations wait for the launcher."""
        return sum(len(v) for v in self._ready.values())

    def load_sweep_config(self, master_config: DictConfig, sweep_overrides: list[str]) -> DictConfig:
        key = tuple(sweep_overrides)
        ready = self._ready.get(key)
        if ready and master_config is self._master:
            cfg = ready.pop(0)
            if not ready:
                del self._ready[key]
            return cfg
        return self.loader.load_sweep_config(master_config=master_config, sweep_overrides=sweep_overrides)

    # the rest of the interface: delegated
    def load_configuration(self, config_name: str | None, overrides: list[str], run_mode: RunMode,
                           from_shell: bool = True, validate_sweep_overrides: bool = True) -> DictConfig:
        return self.loader.load_configuration(config_name=config_name, overrides=overrides,
                                              run_mode=run_mode, from_shell=from_shell,
                                              validate_sweep_overrides=validate_sweep_overrides)

    def get_search_path(self) -> Any:
        return self.loader.get_search_path()

    def get_sources(self) -> Any:
        return self.loader.get_sources()

    def list_groups(self, parent_name: str) -> list[str]:
        return self.loader.list_groups(parent_name)

    def get_group_options(self, group_name: str, results_filter: ObjectType | None = ObjectType.CONFIG,
                          config_name: str | None = None, overrides: list[str] | None = None) -> list[str]:
        return self.loader.get_group_options(group_name, results_filter=results_filter,
                                             config_name=config_name, overrides=overrides)

    def compute_defaults_list(self, config_name: str | None, overrides: list[str], run_mode: RunMode) -> Any:
        return self.loader.compute_defaults_list(config_name, overrides, run_mode)

    def __getstate__(self) -> dict[str, Any]:
        # a launcher that runs jobs in other processes pickles its context: there, compose afresh
        return {"loader": self.loader, "_master": None, "_ready": {}}

    def __setstate__(self, state: dict[str, Any]) -> None:
        self.__dict__.update(state)

    def __getattr__(self, name: str) -> Any:  # attributes of the concrete loader (e.g. its repository)
        if name == "loader":  # not set yet
            raise AttributeError(name)
        return getattr(self.loader, name)


class DepthbenchSweeper(BasicSweeper):
    """Hydra's basic sweeper, composing each job's configuration once (see the module docstring)."""

    def __init__(self, max_batch_size: int | None = None, params: dict[str, str] | None = None) -> None:
        super().__init__(max_batch_size=max_batch_size, params=params)
        self.precomposed: PrecomposedConfigLoader | None = None

    def setup(self, *, hydra_context: HydraContext, task_function: TaskFunction, config: DictConfig) -> None:
        self.precomposed = PrecomposedConfigLoader(hydra_context.config_loader)
        context = HydraContext(config_loader=self.precomposed, callbacks=hydra_context.callbacks)
        super().setup(hydra_context=context, task_function=task_function, config=config)

    def validate_batch_is_legal(self, batch: Sequence[Sequence[str]]) -> None:
        """Compose every job of the batch before any runs (errors as Hydra's) and keep the results."""
        assert self.precomposed is not None and self.config is not None
        self.precomposed.clear()
        for overrides in batch:
            self.precomposed.compose(self.config, overrides)
