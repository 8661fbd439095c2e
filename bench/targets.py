"""The ``_target_`` allowlist: the only callables a configuration may name.

Hydra's ``instantiate`` imports and calls whatever a node's ``_target_``
names (``builtins.open``, ``pandas.read_pickle``, ...), and Hydra's own
blocklist stops only a few.  A configuration is data, whoever wrote it (the
command line, a claims file's ``overrides``, a shared results folder's
``config_resolved.yaml``), so depthbench resolves every ``_target_`` against
an allowlist before anything is imported or called:

- ``guidance``, ``controller``, ``estimator``: the registered plug-ins
  (built-ins, installed entry points, classes registered in code), by their
  ``module.ClassName``;
- the other groups: depthbench's own classes, :data:`FIXED_TARGETS`.

A ``_target_`` nested deeper in a group (Hydra instantiates those too) must
be one of the allowed targets of some group.  A refused target is a
:class:`TargetNotAllowed` (a ``ValueError``) naming the key and listing the
valid targets; nothing of it is imported.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from omegaconf import DictConfig, ListConfig, OmegaConf

FIXED_TARGETS: dict[str, tuple[str, ...]] = {
    "plant": ("plants.make_plant",),
    "scenario": ("bench.scenario.Scenario",),
    "disturbance": ("plants.disturbances.Ballast", "plants.disturbances.no_disturbance"),
    "sensors": ("plants.sensors.Sensors",),
    "envelope": ("bench.envelope.Envelope",),
}
"""The allowed ``_target_`` of each non-plug-in group: depthbench's own classes and factories."""


class TargetNotAllowed(ValueError):
    """A ``_target_`` outside the allowlist (the message names the key and the valid targets)."""


def allowed_targets(group: str) -> list[str]:
    """The ``_target_`` values allowed at the top of config group ``group``."""
    from bench.registry import REGISTRIES

    if group in REGISTRIES:
        return REGISTRIES[group].targets()
    return list(FIXED_TARGETS.get(group, ()))


def _every_allowed() -> set[str]:
    from bench.registry import REGISTRIES

    return {t for g in (*REGISTRIES, *FIXED_TARGETS) for t in allowed_targets(g)}


def check_targets(group: str, node: Any) -> None:
    """Refuse any ``_target_`` in ``node`` (the value of config group ``group``) not on the allowlist.

    Parameters
    ----------
    group : str
        The group's name (``plant``, ``controller``, ...), used for the allowlist and in messages.
    node : DictConfig, dict, list or scalar
        The group's configuration, as composed or as read back from a stored file.

    Raises
    ------
    TargetNotAllowed
        Naming the dotted key of the first refused target and the valid ones.
    """
    if isinstance(node, (DictConfig, ListConfig)):
        node = OmegaConf.to_container(node, resolve=True)
    for key, target in _targets(node, group):
        valid = allowed_targets(group) if key == f"{group}._target_" else sorted(_every_allowed())
        if target not in valid:
            raise TargetNotAllowed(f"{key}={target!r} is not allowed: a _target_ must be a registered "
                                   f"plug-in or one of depthbench's classes; valid ones here are {valid}")


def _targets(node: Any, prefix: str) -> list[tuple[str, Any]]:
    """Every ``(dotted key, value)`` of a ``_target_`` in a container, depth first."""
    found: list[tuple[str, Any]] = []
    if isinstance(node, Mapping):
        if "_target_" in node:
            found.append((f"{prefix}._target_", node["_target_"]))
        for k, v in node.items():
            found += _targets(v, f"{prefix}.{k}")
    elif isinstance(node, (list, tuple)):
        for i, v in enumerate(node):
            found += _targets(v, f"{prefix}[{i}]")
    return found


def instantiate_allowed(group: str, node: Any) -> Any:
    """``hydra.utils.instantiate(node)`` after :func:`check_targets` (for configurations read back)."""
    from hydra.utils import instantiate

    check_targets(group, node)
    return instantiate(OmegaConf.create(node) if isinstance(node, (dict, list)) else node)
