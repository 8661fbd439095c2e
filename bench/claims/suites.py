"""Scenario entries of claims and suites (``conf/suite/*.yaml``): each entry is one population member."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

import conf

CONF_DIR = Path(conf.__file__).resolve().parent
"""The package's Hydra configuration folder (scenarios, disturbances, suites)."""


@dataclass(frozen=True)
class Entry:
    """One scenario of a claim: a reference profile, a disturbance (config names) and overrides.

    A suite entry may be named and carry overrides (e.g. ``scenario.z0=10``); its label is
    the member key of the configuration.
    """

    scenario: str
    disturbance: str
    overrides: tuple[str, ...] = ()
    name: str | None = None

    @property
    def label(self) -> str:
        return self.name or f"{self.scenario}/{self.disturbance}"


def _config_names(group: str) -> list[str]:
    return sorted(p.stem for p in (CONF_DIR / group).glob("*.yaml"))


def suite_entries(name: str) -> list[Any]:
    """The entries of ``conf/suite/<name>.yaml``: ``scenario/disturbance`` strings or named mappings."""
    path = CONF_DIR / "suite" / f"{name}.yaml"
    if not path.is_file():
        raise KeyError(f"unknown suite {name!r}; valid ones are {_config_names('suite')}")
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    return list(data["entries"])


ENTRY_KEYS = {"name", "scenario", "disturbance", "overrides"}
"""Keys of a named suite entry (``conf/suite/*.yaml``)."""


def _entry(item: Any, err) -> Entry:
    """One ``scenario/disturbance`` string or ``{name, scenario, disturbance, overrides}`` mapping."""
    if isinstance(item, dict):
        if set(item) != ENTRY_KEYS:
            raise err("scenarios", f"a named entry needs exactly the keys {sorted(ENTRY_KEYS)}, "
                                   f"got {sorted(item)}")
        overrides = item["overrides"]
        if not isinstance(overrides, list) or not all(isinstance(o, str) and "=" in o for o in overrides):
            raise err("scenarios", f"entry {item['name']!r}: overrides must be a list of 'key=value'")
        scenario, disturbance, name = item["scenario"], item["disturbance"], item["name"]
    elif isinstance(item, str):
        scenario, _, disturbance = item.partition("/")
        overrides, name = [], None
        if not disturbance:
            raise err("scenarios", f"entry {item!r} must be 'scenario/disturbance', "
                                   "e.g. 'qu2025_step/ballast'")
    else:
        raise err("scenarios", f"entry {item!r} is not a string")
    for group, value in (("scenario", scenario), ("disturbance", disturbance)):
        if value not in _config_names(group):
            raise err("scenarios", f"unknown {group} {value!r} in {item!r}; valid ones are "
                                   f"{_config_names(group)}")
    return Entry(scenario, disturbance, tuple(overrides), name)


def _entries(value: Any, err) -> list[Entry]:
    if not isinstance(value, list) or not value:
        raise err("scenarios", "must be a non-empty list of 'scenario/disturbance' or 'suite:NAME'")
    out: list[Entry] = []
    for item in value:
        if isinstance(item, str) and item.startswith("suite:"):
            try:
                out.extend(_entries(suite_entries(item[6:]), err))
            except KeyError as exc:
                raise err("scenarios", exc.args[0]) from None
        else:
            out.append(_entry(item, err))
    labels = [e.label for e in out]
    if len(set(labels)) != len(labels):
        twice = sorted({x for x in labels if labels.count(x) > 1})
        raise err("scenarios", f"an entry is listed twice: {twice}")
    return out
