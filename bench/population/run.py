"""Run a population: every member's runs in as few batches as its settings allow, one tidy table.

Members sharing their scenario settings (step, start depth, noise level,
ballast onset and fill time) run in one batch with per-run vehicles, ballast
size and tank position and actuator settings (:class:`plants.plant.VerticalPlane`
with ``vehicles``); with ``design: member`` each member runs alone, its
controllers designed on its own model.  A member whose coefficients are not a
vehicle, or whose vehicle has no trim, is a recorded failure (one status row,
``status`` ``invalid_vehicle`` or ``trim_failed``), never a crash.

Run ``r`` of the table is seed ``s`` of member ``m`` with
``r = position(m) * seeds_per_member + s``, and its noise seed index is
``m * seeds_per_member + s``: a member meets the same noise whatever the
method, the population's size or the split of the population into jobs.
"""

from __future__ import annotations

import copy
import dataclasses
from collections.abc import Sequence
from typing import Any

import numpy as np
import pandas as pd

from bench.metrics import compute_metrics
from bench.population.members import Member, Population
from bench.simulate import simulate
from bench.trajectory import Trajectory
from plants.backend import fused_steps
from plants.disturbances import Ballast
from plants.plant import TrimError, VerticalPlane, member_trim
from plants.sensors import Sensors

__all__ = ["MEMBER_PREFIX", "member_columns", "run_population"]

MEMBER_PREFIX = "member_"
"""Prefix of the tidy table's columns holding a member's drawn parameters (``member_Mqq``)."""


def member_columns(members: Sequence[Member]) -> pd.DataFrame:
    """One row per member: ``member`` and its drawn parameters as ``member_<name>`` columns."""
    rows = [{"member": m.id, **{f"{MEMBER_PREFIX}{k}": v for k, v in m.drawn.items()}} for m in members]
    return pd.DataFrame(rows)


def _group_key(pop: Population, m: Member) -> tuple:
    """Members with equal keys run in one batch."""
    scen = tuple(sorted(m.scenario.items()))
    timing = tuple((k, m.ballast[k]) for k in ("onset", "fill_time") if k in m.ballast)
    return (m.id,) if pop.design == "member" else scen + timing


def _scenario(base, settings: dict) -> Any:
    """A copy of the scenario with the member's step amplitude and start depth."""
    scen = copy.copy(base)
    for key in ("amplitude", "z0"):
        if settings.get(key) is not None:
            setattr(scen, key, float(settings[key]))
    return scen


def _sensors(base: Sensors, scale: float | None) -> Sensors:
    """The sensors with every noise level multiplied by ``scale``."""
    if scale is None or scale == 1.0:
        return base
    return Sensors(base.depth_std * scale, base.pitch_std_deg * scale, base.gyro_std_deg_s * scale,
                   base.ideal, base.seed_base)


def _actuator(plant: VerticalPlane, runs: list[Member], key: str):
    """Per-run actuator setting, or the plant's own when the population leaves it out."""
    values = [m.actuator.get(key) for m in runs]
    if all(v is None for v in values):
        return getattr(plant, key)
    return np.array(values, dtype=float)


def _ballast(base: Ballast, runs: list[Member]) -> Ballast:
    """The disturbance with the members' drawn settings, one value per run."""
    fields = ("onset", "fill_time", "mass_fraction", "x_fraction", "z_tank")
    values = {}
    for f in fields:
        drawn = [m.ballast.get(f) for m in runs]
        values[f] = getattr(base, f) if all(v is None for v in drawn) else np.array(drawn, dtype=float)
    return Ballast(**values)


def _failure_rows(failed: list[tuple[Member, str, str]], seeds_per_member: int, first_run: int,
                  meta: dict[str, Any]) -> pd.DataFrame:
    """Status rows of members that could not run: one per member and seed (signal ``run``)."""
    rows = []
    for i, (m, status, message) in enumerate(failed):
        for s in range(seeds_per_member):
            rows.append({"run": first_run + i * seeds_per_member + s, "seed": m.id * seeds_per_member + s,
                         "member": m.id, "status": status, "message": message, "t_fail": 0.0,
                         "signal": "run", "metric": "status", "unit": "", "value": np.nan, **meta,
                         "verdict": "diverged"})
    return pd.DataFrame(rows)


def compile_helpers(plant: VerticalPlane) -> None:
    """Compile (or load) the engine's step helpers in the version :func:`run_population`'s batches use
    (one vehicle per run, float64 logs), so that a sweep's check does it before any worker runs."""
    kernels = fused_steps(plant.kernel())
    if kernels is not None:
        kernels.fused(True, np.float64)


def run_population(parts: dict[str, Any], population: Population, h: float = 0.05, log_every: int = 1,
                   log: str = "metrics", ids: Sequence[int] | None = None,
                   labels: dict[str, str] | None = None) -> tuple[list[Trajectory], pd.DataFrame]:
    """Simulate the members ``ids`` (default all) of ``population`` with built ``parts``.

    Returns
    -------
    trajectories : list of Trajectory
        One per batch (members sharing their scenario settings).
    table : DataFrame
        The tidy table of every run (:func:`bench.metrics.compute_metrics`), with the
        columns ``population``, ``member`` and ``member_<name>`` (drawn parameters),
        and the failed members' status rows.
    """
    plant: VerticalPlane = parts["plant"]
    members = population.members(plant.params, ids)
    spm = population.seeds_per_member
    ok: list[Member] = []
    failed: list[tuple[Member, str, str]] = []
    for m in members:
        if m.vehicle is None:
            failed.append((m, "invalid_vehicle", m.error))
            continue
        try:
            member_trim(m.vehicle)
            ok.append(m)
        except TrimError as err:
            failed.append((m, "trim_failed", str(err)))
    groups: dict[tuple, list[Member]] = {}
    for m in ok:
        groups.setdefault(_group_key(population, m), []).append(m)
    trajectories, tables, run0 = [], [], 0
    for grp in groups.values():
        runs = [m for m in grp for _ in range(spm)]
        design = grp[0].vehicle if population.design == "member" else plant.params
        batch_plant = VerticalPlane(design, plant.dt, _actuator(plant, runs, "rate_limit_deg"), plant.backend,
                                    _actuator(plant, runs, "servo_tau"), vehicles=[m.vehicle for m in runs])
        seeds = [m.id * spm + s for m in grp for s in range(spm)]
        traj = simulate(batch_plant, parts["guidance"], parts["controller"], parts["estimator"],
                        _scenario(parts["scenario"], grp[0].scenario),
                        sensors=_sensors(parts["sensors"], grp[0].scenario.get("noise_scale")),
                        disturbance=_ballast(parts["disturbance"], runs), seeds=seeds, h=h,
                        log_every=log_every, envelope=parts.get("envelope"), log=log, labels=labels)
        traj.info = dataclasses.replace(traj.info, member=tuple(m.id for m in runs))
        table = compute_metrics(traj)
        table["run"] += run0
        run0 += len(runs)
        trajectories.append(traj)
        tables.append(table)
    if failed:
        keys = ("plant", "guidance", "controller", "estimator", "scenario")
        meta = {k: tables[0][k].iloc[0] for k in keys} if tables else {"plant": plant.params.name}
        meta.update(labels or {})
        tables.append(_failure_rows(failed, spm, run0, meta))
    table = pd.concat(tables, ignore_index=True)
    table = table.merge(member_columns(members), on="member", how="left")
    table.insert(0, "population", population.name)
    return trajectories, table
