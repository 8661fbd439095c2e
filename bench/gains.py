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
"""Where the tuned sets live, one folder per plant."""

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
    for key, name in (("plant.params.name", plant), ("guidance", guidance), ("controller", controller)):
        if not PLAIN_NAME.fullmatch(name) or ".." in name:
            raise ConfigError(f"gains=tuned: {key}={name!r} is not a plain name (letters, digits, '_', "
                              f"'-', '.'; no '..'), so it names no tuned set under {root}")
    return Path(root) / plant / f"{guidance}-{controller}.yaml"


def pair_path(cfg: DictConfig) -> Path:
    """:func:`tuned_path` for the plant and pair of a composed configuration."""
    return tuned_path(str(cfg.plant.params.name), plugin_name(cfg.guidance), plugin_name(cfg.controller))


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
    the file and its provenance under ``gain_set``.  Applying it twice gives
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
    if choice == "paper" or "gain_set" in cfg:  # nothing to do, or already applied
        return cfg
    path = pair_path(cfg)
    data = load_tuned(path)
    keep = explicit_keys(overrides)
    with open_dict(cfg):
        for group in TUNED_GROUPS:
            for key, value in (data[group] or {}).items():
                if key not in cfg[group]:
                    raise ValueError(f"tuned set {path}: {group} has no parameter {key!r}")
                if f"{group}.{key}" not in keep:
                    cfg[group][key] = value
        cfg.gain_set = {"file": str(path.relative_to(TUNED_DIR.parents[2])),
                        "provenance": data["provenance"]}
    return cfg


def hydra_overrides() -> list[str]:
    """The running Hydra job's task overrides (empty outside a Hydra app)."""
    from hydra.core.hydra_config import HydraConfig

    if not HydraConfig.initialized():
        return []
    return list(HydraConfig.get().overrides.task)
