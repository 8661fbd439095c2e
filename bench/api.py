"""Python entry points: compose a configuration, build its parts, run and score it.

The command line and the notebook API share this path, so a name means the
same configuration (with the same documented default gains) in both.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from hydra import compose, initialize_config_module
from hydra.core.global_hydra import GlobalHydra
from omegaconf import DictConfig, OmegaConf

from bench.config_check import ConfigError, build_checked, check_parts, check_top_level
from bench.gains import apply_gain_set, hydra_overrides
from bench.metrics import compute_metrics
from bench.registry import REGISTRIES, load_all, matrix_list
from bench.simulate import simulate
from bench.trajectory import Trajectory

GROUPS = ("plant", "guidance", "controller", "estimator", "scenario", "disturbance", "sensors")
MATRIX_RESOLVER = "depthbench.matrix"
"""OmegaConf resolver: ``${depthbench.matrix:controller}`` is the comma-separated
``CONTROLLERS.matrix_names()`` (used by ``conf/experiment/matrix.yaml``)."""


def register_resolvers() -> None:
    """Register depthbench's OmegaConf resolvers (done when this module is imported)."""
    if not OmegaConf.has_resolver(MATRIX_RESOLVER):
        OmegaConf.register_new_resolver(MATRIX_RESOLVER, matrix_list)


register_resolvers()


def compose_config(overrides: Sequence[str] = ()) -> DictConfig:
    """Compose ``conf/config.yaml`` with Hydra overrides, outside a Hydra app.

    The gain set ``gains`` selects is merged in (:func:`bench.gains.apply_gain_set`);
    parameters set explicitly in ``overrides`` keep their values.
    """
    gh = GlobalHydra.instance()
    if gh.is_initialized():
        cfg = compose(config_name="config", overrides=list(overrides))
    else:
        with initialize_config_module(config_module="conf", version_base="1.3"):
            cfg = compose(config_name="config", overrides=list(overrides))
    return apply_gain_set(cfg, overrides)


def build(cfg: DictConfig) -> dict[str, Any]:
    """Instantiate every group of a composed configuration.

    A configuration straight from a Hydra app gets its gain set merged here
    (in place, the running job's overrides winning); one from
    :func:`compose_config` already has it.
    """
    apply_gain_set(cfg, hydra_overrides())
    load_all()  # plug-ins from other packages get their registered names (and any clash is reported)
    parts = build_checked(cfg)  # a constructor's error names its field (ConfigError)
    parts["gains"] = str(cfg.get("gains", "paper"))
    return parts


def execute(parts: dict[str, Any], seeds, h: float = 0.05, log_every: int = 1, log: str = "all",
            population: Any = None, log_dtype: str = "float64"):
    """Simulate built parts and score them: returns ``(trajectory, compute_metrics(trajectory))``.

    ``log="metrics"`` keeps only the signals the indices need (large batches).
    The trajectory's ``meta`` holds everything the metrics read, so the table
    is a function of the trajectory alone.  With a ``population`` (a name, a
    mapping or a :class:`~bench.population.Population`; not ``none``) its
    members run instead (:func:`bench.population.run_population`; ``seeds``
    is then the population's ``seeds_per_member``) and the first element is
    the list of the batches' trajectories.
    """
    pop = _population(population)
    if pop is not None:
        from bench.population import run_population

        return run_population(parts, pop, h=h, log_every=log_every, log=log,
                              labels={"gains": parts.get("gains", "paper")})
    traj = simulate(
        parts["plant"], parts["guidance"], parts["controller"], parts["estimator"],
        parts["scenario"], sensors=parts["sensors"], disturbance=parts["disturbance"],
        seeds=seeds, h=h, log_every=log_every, envelope=parts["envelope"], log=log, log_dtype=log_dtype,
        labels={"gains": parts.get("gains", "paper")},
    )
    traj.meta["gains"] = traj.meta["labels"]["gains"]
    return traj, compute_metrics(traj)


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
        elif isinstance(value, type):
            objects[group] = value()
        else:
            objects[group] = value
    cfg = compose_config([*names, f"gains={gains}", *overrides])
    seed_list = range(seeds) if isinstance(seeds, int) else list(seeds)
    cfg.seeds = seeds if isinstance(seeds, int) else len(seed_list)  # checked as a count
    if h is not None:
        cfg.h = h
    batch = check_top_level(cfg)
    parts = build(cfg)
    parts.update(objects)
    check_parts(parts, batch=batch, h=float(cfg.h), log=str(cfg.log), log_every=int(cfg.log_every),
                log_dtype=str(cfg.log_dtype))
    pop = population if population is not None else cfg.get("population")
    return execute(parts, seeds=seed_list, h=cfg.h, log_every=cfg.log_every, log=cfg.log, population=pop,
                   log_dtype=str(cfg.log_dtype))


def resolved_yaml(cfg: DictConfig) -> str:
    """The fully resolved configuration as YAML text."""
    return OmegaConf.to_yaml(cfg, resolve=True)
