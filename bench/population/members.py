"""Population members: one (vehicle, scenario) pair each, drawn from its own seed.

A population is data (a ``conf/population/<name>.yaml`` file, read with
``yaml.safe_load`` semantics through OmegaConf, never instantiated): its
``size``, a ``seed``, and the perturbation models of the vehicle, the
actuator, the ballast disturbance and the scenario.  Member ``i`` draws
every random quantity from ``numpy.random.default_rng(SeedSequence([seed, i]))``
in a fixed order, so it is the same member whatever the method, the
population's size or how the population is split into jobs (common random
numbers).  See ``docs/populations.md`` for the models and why the member is
the unit of replication.

Vehicle models (keys of ``vehicle:``, applied in this order):

``variants``
    Discrete alternatives, each a mapping ``choice -> value`` with
    ``weights``: a value is ``nominal``, a number for one coefficient, or per
    plant name (``{remus100: -9.4, qu_prototype: -2.2}``); the ``form``
    variant's value names a whole plant config (``remus100_fossen``).
``uniform``
    ``spread`` p and ``coefficients``: each multiplied by its own
    ``1 + U(-p, p)``.
``groups``
    Correlated groups (``added_mass``, ``damping``, ``lift``) with a spread
    each: one factor ``1 + U(-p, p)`` shared by every coefficient of the group.
``net_buoyancy``
    ``spread`` p: the net buoyancy ``B - W`` (one quantity) is multiplied by
    ``1 + U(-p, p)``; ``W`` stays, ``B`` follows.

``chunks`` and ``chunk`` split the members into contiguous parts, one per job
(``depthbench -m population=robustness population.chunks=4 population.chunk=0,1,2,3``):
the parts' tables together are the whole population's, row for row.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
from omegaconf import OmegaConf

import conf
from plants.params import PlantParams

__all__ = ["GROUPS", "Member", "Population", "load_population", "population_names"]

POP_DIR = Path(conf.__file__).parent / "population"
VEHICLE_DIRS = (Path(conf.__file__).parent / "plant", Path(conf.__file__).parent / "vehicles")
"""Where a ``form`` variant's vehicle is looked up: the plants, then the other published vehicles."""

GROUPS: dict[str, tuple[str, ...]] = {
    "added_mass": ("Zwd", "Zqd", "Mwd", "Mqd"),
    "damping": ("Zww", "Zqq", "Mww", "Mqq"),
    "lift": ("Zuw", "Zuq", "Muw", "Muq", "Zuuds", "Muuds"),
}
"""Correlated coefficient groups: one shared factor per group and member."""

SCENARIO_KEYS = ("amplitude", "z0", "noise_scale")
"""Scenario settings a population may draw (choices; members sharing them run in one batch)."""
BALLAST_KEYS = ("mass_fraction", "x_fraction", "z_tank", "onset", "fill_time")
"""Ballast settings a population may draw (per run in the kernels)."""
ACTUATOR_KEYS = ("rate_limit_deg", "servo_tau")
"""Actuator settings of a population (a number, ``null`` or a uniform range)."""


@dataclasses.dataclass(frozen=True)
class Member:
    """One population member: its vehicle, scenario and disturbance settings, and what was drawn.

    ``error`` is set (and ``vehicle`` is ``None``) when the drawn coefficients
    are not a valid vehicle: a recorded failure of that member.
    """

    id: int
    vehicle: PlantParams | None
    scenario: dict[str, float]
    ballast: dict[str, float]
    actuator: dict[str, float | None]
    drawn: dict[str, Any]
    error: str = ""


def population_names() -> list[str]:
    """The populations in ``conf/population/``."""
    return sorted(p.stem for p in POP_DIR.glob("*.yaml"))


def load_plant_params(name: str) -> dict[str, Any]:
    """The ``params`` mapping of ``conf/plant/<name>.yaml`` or ``conf/vehicles/<name>.yaml`` (data only)."""
    for folder in VEHICLE_DIRS:
        path = folder / f"{name}.yaml"
        if path.is_file():
            return dict(OmegaConf.to_container(OmegaConf.load(path))["params"])
    valid = sorted(p.stem for folder in VEHICLE_DIRS for p in folder.glob("*.yaml"))
    raise ValueError(f"unknown vehicle {name!r} in a population variant; valid ones are {valid}")


def _resolve(value: Any, plant: str) -> Any:
    """A variant's value for plant ``plant``: per-plant mappings resolved, ``nominal`` when absent."""
    if isinstance(value, Mapping):
        return value.get(plant, "nominal")
    return value


def _draw(rng: np.random.Generator, spec: Any) -> float | None:
    """A number, ``null``, ``{uniform: [lo, hi]}`` or ``{choices: [...]}`` (uniform choice)."""
    if spec is None or isinstance(spec, (int, float)):
        return None if spec is None else float(spec)
    if isinstance(spec, Mapping) and "uniform" in spec:
        lo, hi = (float(v) for v in spec["uniform"])
        return float(rng.uniform(lo, hi))
    if isinstance(spec, Mapping) and "choices" in spec:
        values = list(spec["choices"])
        return values[int(rng.integers(len(values)))]
    raise ValueError(f"a population setting must be a number, null, {{uniform: [lo, hi]}} or "
                     f"{{choices: [...]}}, got {spec!r}")


@dataclasses.dataclass(frozen=True)
class Population:
    """A named population: ``size`` members drawn from ``seed`` (see the module notes)."""

    name: str
    size: int
    seed: int
    seeds_per_member: int = 1
    design: str = "nominal"
    vehicle: dict = dataclasses.field(default_factory=dict)
    actuator: dict = dataclasses.field(default_factory=dict)
    ballast: dict = dataclasses.field(default_factory=dict)
    scenario: dict = dataclasses.field(default_factory=dict)
    description: str = ""
    chunks: int = 1
    chunk: int = 0

    def __post_init__(self) -> None:
        if isinstance(self.size, bool) or int(self.size) != self.size or self.size < 1:
            raise ValueError(f"population.size must be a positive integer, got {self.size!r}")
        if int(self.seeds_per_member) != self.seeds_per_member or self.seeds_per_member < 1:
            raise ValueError(f"population.seeds_per_member must be a positive integer, "
                             f"got {self.seeds_per_member!r}")
        whole = isinstance(self.chunks, int) and isinstance(self.chunk, int)
        if not (whole and 0 <= self.chunk < self.chunks):
            raise ValueError(f"population.chunk must be an integer in 0 .. chunks - 1 = {self.chunks - 1}, "
                             f"got {self.chunk!r}")
        if self.design not in ("nominal", "member"):
            raise ValueError(f"population.design must be 'nominal' or 'member', got {self.design!r}")
        for key, allowed in (("vehicle", ("variants", "uniform", "groups", "net_buoyancy")),
                             ("actuator", ACTUATOR_KEYS), ("ballast", BALLAST_KEYS),
                             ("scenario", SCENARIO_KEYS)):
            unknown = sorted(set(getattr(self, key)) - set(allowed))
            if unknown:
                raise ValueError(f"population.{key}: unknown keys {unknown}; valid ones are {list(allowed)}")
        unknown = sorted(set(self.vehicle.get("groups", {})) - set(GROUPS))
        if unknown:
            raise ValueError(f"population.vehicle.groups: unknown groups {unknown}; valid ones are "
                             f"{sorted(GROUPS)}")

    @property
    def is_nominal(self) -> bool:
        """True for a population that changes nothing (``none``): one nominal member."""
        return not (self.vehicle or self.actuator or self.ballast or self.scenario) and self.size == 1

    def member(self, i: int, nominal: PlantParams) -> Member:
        """Member ``i`` for the design vehicle ``nominal`` (its draws depend on ``seed`` and ``i`` only)."""
        rng = np.random.default_rng(np.random.SeedSequence([int(self.seed), int(i)]))
        values = dataclasses.asdict(nominal)
        drawn: dict[str, Any] = {}
        other_form = False  # after a whole other vehicle (form), the table variants do not apply
        for name, spec in self.vehicle.get("variants", {}).items():
            choices = list(spec["choices"])
            weights = np.asarray([float((spec.get("weights") or {}).get(c, 1.0)) for c in choices])
            pick = choices[int(rng.choice(len(choices), p=weights / weights.sum()))]
            value = _resolve(spec["choices"][pick], nominal.name)
            if value == "nominal":  # label the draw by the nominal choice (the same vehicle)
                pick = next(c for c in choices if _resolve(spec["choices"][c], nominal.name) == "nominal")
            if other_form:
                drawn[f"variant_{name}"] = "n/a"
                continue
            drawn[f"variant_{name}"] = str(pick)
            if value == "nominal":
                continue
            if name == "form":
                values = {**load_plant_params(str(value)), "name": nominal.name}
                other_form = True
            else:
                values[name] = float(value)
        uniform = self.vehicle.get("uniform", {})
        for name in uniform.get("coefficients", []):
            factor = 1.0 + rng.uniform(-1.0, 1.0) * float(uniform["spread"])
            values[name] = values[name] * factor
        for group, spread in self.vehicle.get("groups", {}).items():
            factor = 1.0 + rng.uniform(-1.0, 1.0) * float(spread)
            drawn[f"factor_{group}"] = factor
            for name in GROUPS[group]:
                values[name] = values[name] * factor
        if "net_buoyancy" in self.vehicle:
            factor = 1.0 + rng.uniform(-1.0, 1.0) * float(self.vehicle["net_buoyancy"]["spread"])
            values["B"] = values["W"] + (values["B"] - values["W"]) * factor
        drawn.update({k: values[k] for k in self._drawn_coefficients()})
        drawn["net_buoyancy"] = values["B"] - values["W"]
        act = {k: _draw(rng, self.actuator.get(k)) for k in ACTUATOR_KEYS}
        ballast = {k: _draw(rng, v) for k, v in self.ballast.items()}
        scenario = {k: _draw(rng, v) for k, v in self.scenario.items()}
        drawn.update({f"ballast_{k}": v for k, v in ballast.items()})
        drawn.update({f"scenario_{k}": v for k, v in scenario.items()})
        drawn.update({k: (math.nan if v is None else v) for k, v in act.items()})
        try:
            vehicle = PlantParams.from_mapping(values)
        except ValueError as err:
            return Member(i, None, scenario, ballast, act, drawn, f"invalid vehicle: {err}")
        return Member(i, vehicle, scenario, ballast, act, drawn)

    def _drawn_coefficients(self) -> list[str]:
        """The coefficients a member's table rows report (those any model may change)."""
        names = list(self.vehicle.get("uniform", {}).get("coefficients", []))
        for group in self.vehicle.get("groups", {}):
            names += list(GROUPS[group])
        names += [n for n in self.vehicle.get("variants", {}) if n != "form"]
        if "form" in self.vehicle.get("variants", {}):
            names += ["Muw", "Mqq", "Muq", "Zuuds", "Muuds"]
        return list(dict.fromkeys(names))

    def ids(self) -> range:
        """This job's member ids: part ``chunk`` of ``0 .. size - 1`` cut into ``chunks`` contiguous parts."""
        return range(self.size * self.chunk // self.chunks, self.size * (self.chunk + 1) // self.chunks)

    def members(self, nominal: PlantParams, ids=None) -> list[Member]:
        """Members ``ids`` (default this job's chunk, :meth:`ids`: all of them with ``chunks = 1``)."""
        return [self.member(i, nominal) for i in (self.ids() if ids is None else ids)]


def load_population(name_or_mapping: str | Mapping, size: int | None = None) -> Population:
    """A population from ``conf/population/<name>.yaml`` or a mapping, with an optional new ``size``.

    Raises
    ------
    ValueError
        For an unknown name (listing the valid ones) or an invalid field.
    """
    if isinstance(name_or_mapping, str):
        path = POP_DIR / f"{name_or_mapping}.yaml"
        if not path.is_file():
            raise ValueError(f"unknown population {name_or_mapping!r}; valid ones are {population_names()}")
        data = OmegaConf.to_container(OmegaConf.load(path))
    else:
        data = OmegaConf.to_container(OmegaConf.create(dict(name_or_mapping)))
    fields = {f.name for f in dataclasses.fields(Population)}
    unknown = sorted(set(data) - fields)
    if unknown:
        raise ValueError(f"population: unknown keys {unknown}; valid ones are {sorted(fields)}")
    if size is not None:
        data["size"] = size
    return Population(**{k: ({} if v is None and k in ("vehicle", "actuator", "ballast", "scenario") else v)
                         for k, v in data.items()})
