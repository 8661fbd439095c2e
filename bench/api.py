"""The config pipeline: compose -> check and build (once) -> run -> result.

The command line, the sweeper and the notebook API share this path, so a
name means the same configuration (with the same documented default gains)
in all of them:

1. :func:`compose_config` composes ``conf/config.yaml`` with overrides and
   merges the selected gain set (:mod:`bench.gains`);
2. :func:`prepare` checks the composed configuration and builds every part
   once: top-level keys (:func:`bench.config_check.check_top_level`), the
   groups (:func:`bench.config_check.build_checked`), the parts together
   (:func:`bench.config_check.check_parts`), then the engine's own
   preparation (:func:`bench.simulate.prepare`: each plug-in cloned and reset
   once).  Every usage error is a :class:`~bench.config_check.ConfigError`;
3. :func:`execute` runs the prepared :class:`Job` and scores it.

:func:`check_config` is :func:`prepare` for the command line and the
sweeper: they check every job before anything runs or is written, and the
job that runs is the one they prepared (kept for :func:`take_job`, so it is
not built twice).
"""

from __future__ import annotations

import dataclasses
import os
import re
from collections.abc import Mapping, Sequence
from typing import Any

from hydra import compose, initialize_config_module
from hydra.core.global_hydra import GlobalHydra
from omegaconf import DictConfig, OmegaConf

import conf
from bench.config_check import (
    GROUPS,
    ConfigError,
    build_checked,
    check_all_targets,
    check_parts,
    check_top_level,
    prefixed,
)
from bench.gains import apply_gain_set, hydra_overrides
from bench.metrics import compute_metrics
from bench.plugin_configs import store_plugin_configs, stored_state
from bench.registry import REGISTRIES, load_all, matrix_list
from bench.simulate import Prepared, run_prepared
from bench.simulate import prepare as prepare_simulation
from bench.trajectory import Trajectory

__all__ = ["GROUPS", "Job", "build", "check_config", "compose_config", "execute", "prepare", "resolved_yaml",
           "run", "take_job"]

MATRIX_RESOLVER = "depthbench.matrix"
"""OmegaConf resolver: ``${depthbench.matrix:controller}`` is the comma-separated
``CONTROLLERS.matrix_names()`` (used by ``conf/experiment/matrix.yaml``)."""

CHECKED_JOBS_KEPT = 16
"""How many checked jobs :func:`check_config` keeps for :func:`take_job` (a sweep's later jobs are
prepared again when they run)."""


def register_resolvers() -> None:
    """Register depthbench's OmegaConf resolvers (done when this module is imported)."""
    if not OmegaConf.has_resolver(MATRIX_RESOLVER):
        OmegaConf.register_new_resolver(MATRIX_RESOLVER, matrix_list)


register_resolvers()

_composed: dict[tuple, DictConfig] = {}
_checked: dict[str, Job] = {}


def _conf_fingerprint() -> tuple:
    """Paths and modification times of depthbench's config files (an edited file composes afresh)."""
    found, stack = [], [os.path.dirname(conf.__file__)]
    while stack:
        with os.scandir(stack.pop()) as entries:
            for entry in entries:
                if entry.is_dir():
                    stack.append(entry.path)
                elif entry.name.endswith(".yaml"):
                    found.append((entry.path, entry.stat().st_mtime_ns))
    return tuple(sorted(found))


def compose_config(overrides: Sequence[str] = ()) -> DictConfig:
    """Compose ``conf/config.yaml`` with Hydra overrides, outside a Hydra app, gain set merged.

    A registered plug-in without a config file composes from its
    constructor's defaults (:func:`bench.plugin_configs.store_plugin_configs`).
    The gain set ``gains`` selects is merged in (:func:`bench.gains.apply_gain_set`);
    parameters set explicitly in ``overrides`` keep their values.

    Outside an initialised Hydra, the config groups an override list chooses
    are composed once per process (kept with the config files' modification
    times; plug-in packages' config folders are read when first composed),
    and its value overrides (``key=value``, ``+key=value``, ``~key``, ...)
    are applied to a copy by Hydra's own override step
    (:func:`_with_value_overrides`), which is what Hydra does after
    composing the groups.  A list that this cannot take (a ``hydra`` or
    sweep override), or whose value overrides fail, is composed whole by
    Hydra, so an error is always Hydra's own.  ``tests/test_compose_cache.py``
    compares both ways.
    """
    overrides = list(overrides)
    store_plugin_configs()  # a registered plug-in without a config file composes from its constructor
    if GlobalHydra.instance().is_initialized():
        cfg = compose(config_name="config", overrides=overrides)
    else:
        state = (_conf_fingerprint(), stored_state())
        split = _split_overrides(overrides, state)
        cfg = None
        if split is not None and split[1]:
            cfg = _with_value_overrides(*split, state)
        if cfg is None:
            cfg = _composed_copy(overrides, state)
    return apply_gain_set(cfg, overrides)


def chooses(overrides: Sequence[str], group: str) -> bool:
    """Whether an override of ``overrides`` sets (or adds, deletes) ``group`` or a key below it."""
    return any(re.match(rf"[+~]*{re.escape(group)}\b", o) for o in overrides)


LIGHT_HYDRA_NODE = ("hydra/job_logging=none", "hydra/hydra_logging=none")
"""Overrides of Hydra's own groups for a composition outside a Hydra app.  ``compose()`` drops
the ``hydra`` node, so composing it without its logging configurations gives the same config
for 6.5 % fewer Python calls (460,340 against 492,158 a composition, measured on 2026-12-18)."""


def _composed_copy(overrides: list[str], state: tuple) -> DictConfig:
    """A copy of Hydra's composition of ``overrides``, composed once per ``state``.

    A list that sets nothing of Hydra's own is composed with :data:`LIGHT_HYDRA_NODE`.
    """
    key = (tuple(overrides), state)
    if key not in _composed:
        light = () if chooses(overrides, "hydra") else LIGHT_HYDRA_NODE
        with initialize_config_module(config_module="conf", version_base="1.3"):
            _composed[key] = compose(config_name="config", overrides=[*overrides, *light])
    return _composed[key].copy()


def _split_overrides(overrides: list[str], state: tuple) -> tuple[list[str], list] | None:
    """``overrides`` as (config-group choices, parsed value overrides), as Hydra tells them apart.

    Hydra takes an override for a group choice when its key names a config
    group and its value is not a dict; everything else is applied to the
    composed config.  ``None`` for a list with a sweep or ``hydra`` override,
    or one that does not parse (Hydra composes those whole, and reports).
    """
    from hydra.core.override_parser.overrides_parser import OverridesParser

    try:
        parsed = OverridesParser.create().parse_overrides(overrides=overrides)
    except Exception:  # Hydra's whole composition raises its own error for it
        return None
    groups = _config_groups(state)
    choices, values = [], []
    for override in parsed:
        if override.is_sweep_override() or override.is_hydra_override():
            return None
        if override.key_or_group in groups and not isinstance(override.value(), dict):
            choices.append(override.input_line)
        else:
            values.append(override)
    return choices, values


_groups: dict[tuple, frozenset[str]] = {}


def _config_groups(state: tuple) -> frozenset[str]:
    """Every config group's path (``plant``, ``hydra/launcher``, ...) that composition sees."""
    if state not in _groups:
        with initialize_config_module(config_module="conf", version_base="1.3"):
            loader = GlobalHydra.instance().config_loader()
            found, stack = set(), [""]
            while stack:
                parent = stack.pop()
                for name in loader.list_groups(parent):
                    path = f"{parent}/{name}" if parent else name
                    found.add(path)
                    stack.append(path)
        _groups[state] = frozenset(found)
    return _groups[state]


def _with_value_overrides(choices: list[str], values: list, state: tuple) -> DictConfig | None:
    """The composition of ``choices`` (kept) with the parsed ``values`` applied by Hydra's own step.

    The step is ``ConfigLoaderImpl._apply_overrides_to_config``, a private
    method of Hydra 1.3 (``pyproject.toml`` keeps hydra-core below 1.4;
    ``tests/test_compose_cache.py`` shows any difference from the whole
    composition).  ``None`` when either fails: the caller composes the whole
    list, so that the error a user sees is the one Hydra gives for it.
    """
    from hydra._internal.config_loader_impl import ConfigLoaderImpl

    try:
        cfg = _composed_copy(choices, state)
        ConfigLoaderImpl._apply_overrides_to_config(values, cfg)
    except Exception:  # Hydra/OmegaConf raise many types; the whole composition raises Hydra's own
        return None
    return cfg


def _task_overrides(cfg: DictConfig) -> list[str]:
    """The overrides that made ``cfg``: its own ``hydra`` node's, else the running Hydra job's."""
    return list(cfg.hydra.overrides.task) if "hydra" in cfg else hydra_overrides()


def build(cfg: DictConfig) -> dict[str, Any]:
    """Instantiate every group of ``cfg`` (the parts a run, a tuning or a claim starts from).

    A configuration straight from a Hydra app gets its gain set merged here
    (in place, the job's explicit overrides winning); one from
    :func:`compose_config` already has it.  A constructor's error is a
    :class:`~bench.config_check.ConfigError` naming its field; the parts
    are not checked together and the plug-ins not reset: :func:`prepare`
    does both, once, for a run.
    """
    apply_gain_set(cfg, _task_overrides(cfg))
    return _instantiate(cfg)


def _instantiate(cfg: DictConfig) -> dict[str, Any]:
    load_all()  # plug-ins from other packages get their registered names (and any clash is reported)
    parts = build_checked(cfg)
    parts["gains"] = str(cfg.get("gains", "paper"))
    return parts


@dataclasses.dataclass
class Job:
    """A checked configuration with its parts built and its simulation prepared: :func:`execute` runs it.

    Attributes
    ----------
    cfg : DictConfig
        The configuration, gain set merged (what ``config_resolved.yaml`` records).
    parts : dict
        The built groups (``plant``, ``guidance``, ..., ``envelope``) and ``gains``.
    simulation : Prepared
        The engine's prepared run: the plug-ins' reset clones (:func:`bench.simulate.prepare`).
    population : Population or None
        A population whose members run instead (:func:`bench.population.run_population`; the
        prepared nominal run then served as the check).
    log : str
        The ``log`` preset of the run (``bench.simulate.simulate(log=...)``).
    """

    cfg: DictConfig
    parts: dict[str, Any]
    simulation: Prepared
    population: Any = None
    log: str = "all"


def _reset_error(role: str, exc: BaseException) -> ConfigError:
    return ConfigError(prefixed(role, exc))


def prepare(cfg: DictConfig, objects: Mapping[str, Any] | None = None, seeds: Sequence[int] | None = None,
            log_every: int | None = None, log: str | None = None, population: Any = None) -> Job:
    """Check and build a composed configuration once: the :class:`Job` that :func:`execute` runs.

    Parameters
    ----------
    cfg : DictConfig
        From :func:`compose_config` or a Hydra app (its gain set is merged in place).
    objects : mapping, optional
        Plug-in instances that replace built groups (``bench.run(controller=MyLaw())``).
    seeds, log_every, log : optional
        Replace ``range(cfg.seeds)``, ``cfg.log_every`` and ``cfg.log`` for this run.
    population : optional
        A population (name, mapping or :class:`~bench.population.Population`) instead of
        ``cfg.population``.

    Raises
    ------
    ConfigError
        On the first usage error, naming the field (a plug-in's ``reset`` included).
    """
    check_all_targets(cfg)  # before anything the configuration names is imported
    apply_gain_set(cfg, _task_overrides(cfg))  # a missing tuned set is reported before the other keys
    pop = _population(cfg.get("population") if population is None else population)
    batch = check_top_level(cfg)
    batch = batch if seeds is None else len(seeds)
    parts = _instantiate(cfg)
    parts.update(objects or {})
    log = str(cfg.log if log is None else log)
    log_every = int(cfg.log_every if log_every is None else log_every)
    log_dtype = str(cfg.get("log_dtype", "float64"))
    check_parts(parts, batch=batch, h=float(cfg.h), log=log, log_every=log_every, log_dtype=log_dtype,
                population=pop)
    seed_list = range(int(cfg.seeds)) if seeds is None else list(seeds)
    simulation = prepare_simulation(
        parts["plant"], parts["guidance"], parts["controller"], parts["estimator"], parts["scenario"],
        sensors=parts["sensors"], disturbance=parts["disturbance"], seeds=seed_list, h=float(cfg.h),
        log_every=log_every, envelope=parts["envelope"], log=log, log_dtype=log_dtype,
        labels={"gains": parts["gains"]},
        on_reset_error=_reset_error, own=not objects and pop is None)  # the job's own parts
    if pop is not None:
        from bench.population import compile_helpers

        compile_helpers(parts["plant"])  # its batches' version, compiled now as prepare_simulation does
    return Job(cfg, parts, simulation, pop, log)


def execute(job: Job) -> tuple[Trajectory, Any]:
    """Run a prepared job and score it: ``(trajectory, compute_metrics(trajectory))``.

    The trajectory's :class:`~bench.trajectory.RunInfo` holds everything the
    metrics read, so the table is a function of the trajectory alone.  A
    population job runs its members (:func:`bench.population.run_population`)
    and returns the list of its batches' trajectories first.
    """
    if job.population is not None:
        from bench.population import run_population

        sim = job.simulation
        return run_population(job.parts, job.population, h=sim.setup.constants.h,
                              log_every=sim.setup.log_every, log=job.log, labels=dict(sim.info.labels))
    traj = run_prepared(job.simulation)
    return traj, compute_metrics(traj)


def _cache_key(cfg: DictConfig) -> str:
    """The resolved configuration without Hydra's own node: equal keys build equal jobs."""
    keys = [k for k in cfg if k != "hydra"]
    return OmegaConf.to_yaml(OmegaConf.masked_copy(cfg, keys), resolve=True)


def check_config(cfg: DictConfig) -> None:
    """Check a configuration before anything runs or is written, keeping the prepared job.

    The command line calls it before Hydra creates a run folder, the sweeper
    for every job before the first one starts; :func:`take_job` hands the
    prepared job to the run.  ``cfg`` itself is not changed.

    Raises
    ------
    ConfigError
        On the first usage error found, naming the field.
    """
    job = prepare(cfg.copy())
    if len(_checked) < CHECKED_JOBS_KEPT:
        _checked[_cache_key(job.cfg)] = job


def take_job(cfg: DictConfig) -> Job:
    """The job :func:`check_config` prepared for this configuration, or :func:`prepare`'s (once each).

    The job holds ``cfg`` itself (gain set merged in place): a sweeper's
    checked copy also held Hydra's node.
    """
    apply_gain_set(cfg, _task_overrides(cfg))
    job = _checked.pop(_cache_key(cfg), None)
    return prepare(cfg) if job is None else dataclasses.replace(job, cfg=cfg)


def _population(population: Any):
    """A :class:`~bench.population.Population`, or ``None`` for no population (``none``)."""
    if population is None:
        return None
    from bench.population import Population, load_population

    if isinstance(population, DictConfig):
        population = OmegaConf.to_container(population)
    try:
        pop = population if isinstance(population, Population) else load_population(population)
    except (ValueError, TypeError) as err:
        raise ConfigError(f"population: {err}") from None
    return None if pop.is_nominal else pop


def run(
    plant: str = "remus100",
    guidance: Any = "proposed",
    controller: Any = "proposed",
    estimator: Any = "proposed",
    scenario: str = "qu2025_step",
    disturbance: str = "ballast",
    sensors: str = "noisy",
    gains: str = "paper",
    seeds: int | Sequence[int] = 10,
    overrides: Sequence[str] = (),
    h: float | None = None,
    population: Any = None,
) -> tuple[Trajectory, Any]:
    """Run one configuration from Python and return ``(trajectory, metrics table)``.

    Each of ``guidance``, ``controller`` and ``estimator`` may be a registered
    name (its config file's defaults are used), a plug-in class (built with
    its constructor defaults) or an instance.  ``overrides`` are Hydra
    override strings such as ``"guidance.tf=6"``.  ``gains`` selects the gain
    set of named plug-ins: ``"paper"`` (documented defaults) or ``"tuned"``
    (``conf/gains/tuned/<plant>/<guidance>-<controller>.yaml``; overrides win).
    ``population`` (a name in ``conf/population/``, a mapping or a
    :class:`~bench.population.Population`) runs its members instead of the one
    configured vehicle: the result is then ``(trajectories, table)`` with the
    ``member`` and ``member_<name>`` columns (``docs/populations.md``).

    Examples
    --------
    >>> traj, table = run(guidance="proposed", controller="proposed", seeds=2)  # doctest: +SKIP
    """
    if gains != "paper" and not (isinstance(guidance, str) and isinstance(controller, str)):
        raise ConfigError(f"gains={gains!r}: a tuned set belongs to a named guidance x controller pair; "
                          "pass registered names for both, or gains='paper' with plug-in objects")
    names: list[str] = []
    objects: dict[str, Any] = {}
    for group, value in (("plant", plant), ("guidance", guidance), ("controller", controller),
                         ("estimator", estimator), ("scenario", scenario),
                         ("disturbance", disturbance), ("sensors", sensors)):
        if isinstance(value, str):
            if group in REGISTRIES:
                REGISTRIES[group].get(value)  # clear error listing valid names
            names.append(f"{group}={value}")
        else:
            objects[group] = value() if isinstance(value, type) else value
    cfg = compose_config([*names, f"gains={gains}", *overrides])
    seed_list = range(seeds) if isinstance(seeds, int) else list(seeds)
    cfg.seeds = seeds if isinstance(seeds, int) else len(seed_list)  # checked as a count
    if h is not None:
        cfg.h = h
    return execute(prepare(cfg, objects, seeds=seed_list, population=population))


def resolved_yaml(cfg: DictConfig) -> str:
    """The fully resolved configuration as YAML text."""
    return OmegaConf.to_yaml(cfg, resolve=True)
