"""Gain sets: ``gains=paper`` (each method's documented defaults) or ``gains=tuned``.

A tuned set is one file per plant and guidance x controller pair,
``conf/gains/tuned/<plant>/<guidance>-<controller>.yaml``, written by
``depthbench-tune`` (:mod:`bench.tune`) with the keys ``guidance:`` and
``controller:`` (parameter values) and ``provenance:`` (how they were found).
:func:`apply_gain_set` merges the selected set into a composed
configuration; parameters given explicitly as overrides (``controller.kp=1``)
keep their values.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from omegaconf import DictConfig, OmegaConf, open_dict

import conf
from bench.config_check import ConfigError

GAIN_SETS = ("paper", "tuned")
"""Valid values of the top-level ``gains`` key."""

TUNED_DIR = Path(conf.__file__).parent / "gains" / "tuned"
"""Where the tuned sets of ``gains=tuned`` live, one folder per plant: each selected from the pair's
tracking-effort front (``conf/gains/fronts/``), or a labelled copy of its single-cost set where no
front exists (docs/tuning.md)."""

SINGLE_COST_DIR = Path(conf.__file__).parent / "gains" / "single_cost"
"""Where the single-cost sets of ``depthbench-tune --all`` live (one weighted cost, docs/tuning.md)."""

TUNED_GROUPS = ("guidance", "controller")
"""The configuration groups a gain set changes."""


class MissingGainSet(ConfigError):
    """``gains=tuned`` for a plant and pair that has no tuned set (a usage error, like a bad value)."""


def plugin_name(node: DictConfig) -> str:
    """The registered name of the plug-in a config node instantiates (its ``_target_``, not imported)."""
    from bench.registry import REGISTRIES

    target = str(node._target_)
    for registry in REGISTRIES.values():
        if target in registry.targets():
            return registry.name_of_target(target)
    raise ConfigError(f"_target_={target!r} is not a registered plug-in (a tuned set belongs to one)")


PLAIN_NAME = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.-]*")
"""What a plant or plug-in name must look like to name a tuned set's file (no ``/``, no ``..``)."""


def tuned_path(plant: str, guidance: str, controller: str, root: Path = TUNED_DIR) -> Path:
    """The file holding the tuned set of one plant and pair (under ``root``, default :data:`TUNED_DIR`).

    Raises
    ------
    ConfigError
        When a name is not a plain file name (``plant.params.name=../../..`` would read outside ``root``).
    """
    check_plain_names(plant, guidance, controller, root)
    return Path(root) / plant / f"{guidance}-{controller}.yaml"


def check_plain_names(plant: str, guidance: str, controller: str, root: Path) -> None:
    """Refuse names that are not plain file names (:data:`PLAIN_NAME`): they would leave ``root``."""
    for key, name in (("plant.params.name", plant), ("guidance", guidance), ("controller", controller)):
        if not PLAIN_NAME.fullmatch(name) or ".." in name:
            raise ConfigError(f"gains=tuned: {key}={name!r} is not a plain name (letters, digits, '_', "
                              f"'-', '.'; no '..'), so it names no tuned set under {root}")


def pair_names(cfg: DictConfig) -> tuple[str, str, str]:
    """The plant, guidance and controller names of a composed configuration (checked plain names)."""
    names = (str(cfg.plant.params.name), plugin_name(cfg.guidance), plugin_name(cfg.controller))
    check_plain_names(*names, TUNED_DIR)
    return names


def pair_path(cfg: DictConfig) -> Path:
    """:func:`tuned_path` for the plant and pair of a composed configuration."""
    return tuned_path(*pair_names(cfg))


def load_tuned(path: Path) -> dict[str, Any]:
    """Read a tuned set, with a clear error when it is missing or malformed."""
    if not path.is_file():
        raise MissingGainSet(
            f"gains=tuned: no tuned set for this plant and pair; looked for {path} "
            "(regenerate with depthbench-tune, see docs/tuning.md)")
    data = OmegaConf.to_container(OmegaConf.load(path))
    if not isinstance(data, dict) or not {*TUNED_GROUPS, "provenance"} <= data.keys():
        raise ValueError(f"tuned set {path} must hold the keys 'guidance', 'controller' and 'provenance'")
    return data


def explicit_keys(overrides: Sequence[str]) -> set[str]:
    """Dotted keys such as ``controller.kp`` set by override strings (``+`` and ``++`` included)."""
    from hydra.core.override_parser.overrides_parser import OverridesParser

    parsed = OverridesParser.create().parse_overrides(list(overrides))
    return {o.key_or_group for o in parsed if o.key_or_group.split(".")[0] in TUNED_GROUPS
            and "." in o.key_or_group}


def apply_gain_set(cfg: DictConfig, overrides: Sequence[str] = ()) -> DictConfig:
    """Merge the gain set ``cfg.gains`` selects into ``cfg`` (in place) and return it.

    ``paper`` changes nothing.  ``tuned`` sets the guidance and controller
    parameters of ``conf/gains/tuned/<plant>/<guidance>-<controller>.yaml``,
    except the keys in ``overrides`` (explicit overrides win), and records
    the file, its kind (front selection or single-cost set) and its provenance under
    ``gain_set``.  With ``tuned_effort=L`` (deg/s) the set is the point of the pair's
    tracking-effort front (``conf/gains/fronts/``) that :func:`bench.tune.selection.select`
    picks at level ``L`` instead of the committed file.  Applying it twice gives
    the same configuration.

    Raises
    ------
    ValueError
        For a ``gains`` value other than ``paper`` or ``tuned``.
    MissingGainSet
        A ``ValueError`` naming the file looked for when the tuned set does not exist.
    """
    choice = str(cfg.get("gains", "paper"))
    if choice not in GAIN_SETS:
        raise ConfigError(f"unknown gain set gains={choice!r}; valid ones are {list(GAIN_SETS)}")
    effort = cfg.get("tuned_effort")
    if choice == "paper" and effort is not None:
        raise ConfigError(f"tuned_effort={effort} selects a point of a tuned front; it needs gains=tuned")
    if choice == "paper" or "gain_set" in cfg:  # nothing to do, or already applied
        return cfg
    path, data = _tuned_data(cfg, effort)
    keep = explicit_keys(overrides)
    with open_dict(cfg):
        for group in TUNED_GROUPS:
            for key, value in (data[group] or {}).items():
                if key not in cfg[group]:
                    raise ValueError(f"tuned set {path}: {group} has no parameter {key!r}")
                if f"{group}.{key}" not in keep:
                    cfg[group][key] = value
        prov = data["provenance"]
        cfg.gain_set = {"file": str(path.relative_to(TUNED_DIR.parents[2])),
                        "kind": prov.get("kind", "single-cost set (no front selection)"),
                        "provenance": prov}
    return cfg


def _tuned_data(cfg: DictConfig, effort: Any) -> tuple[Path, dict[str, Any]]:
    """The tuned set's file and document: the committed set, or the front's point at level ``effort``."""
    if effort is None:
        path = pair_path(cfg)
        return path, load_tuned(path)
    from bench.tune.selection import front_path, load_front, select

    try:
        level = float(effort)
    except (TypeError, ValueError):
        raise ConfigError(f"tuned_effort must be a number of deg/s or null, got {effort!r}") from None
    path = front_path(*pair_names(cfg))
    try:
        point = select(load_front(path), level)
    except FileNotFoundError as err:
        raise MissingGainSet(f"gains=tuned tuned_effort={level:g}: {err}") from None
    except ValueError as err:
        raise ConfigError(str(err)) from None
    prov = {"kind": "front selection", "front": str(path.relative_to(TUNED_DIR.parents[2])),
            "effort_level_deg_s": level, "level_met": point["level_met"], "front_index": point["index"],
            "tuning": point["tuning"]}
    return path, {"guidance": point["guidance"], "controller": point["controller"], "provenance": prov}


def hydra_overrides() -> list[str]:
    """The running Hydra job's task overrides (empty outside a Hydra app)."""
    from hydra.core.hydra_config import HydraConfig

    if not HydraConfig.initialized():
        return []
    return list(HydraConfig.get().overrides.task)
