"""A claim's configurations: their overrides, their composition and their checked jobs.

:func:`arm_overrides` gives the Hydra overrides of one arm on one plant, gain
set and scenario entry; :func:`compose_split` composes them as two cached
halves (the methods and the scenario), and :func:`checked_job` checks and
builds them as the command line does.  A configuration that cannot run in
this checkout (no such gain set, or it does not compose) is
:class:`Unavailable`: the case is skipped with its reason.
"""

from __future__ import annotations

import copy
import functools
import warnings

from omegaconf import DictConfig, open_dict

from bench.api import Job, compose_config, prepare
from bench.claims.schema import Arm, Claim, Entry, effort_level
from bench.gains import MissingGainSet


@functools.cache
def gains_available() -> bool:
    """Whether this checkout has gain sets (a top-level ``gains`` key in ``conf/config.yaml``)."""
    return "gains" in compose_config()


class Unavailable(Exception):
    """An experiment that cannot run here (e.g. a gain set that is not available)."""


ENTRY_GROUPS = ("scenario", "disturbance")
"""The config groups a claim's scenario entry sets (:func:`compose_split` composes them apart)."""


def _is_entry(override: str) -> bool:
    return override.split("=", 1)[0].lstrip("+~").split(".")[0] in ENTRY_GROUPS


def compose_split(overrides: list[str]) -> DictConfig:
    """:func:`bench.api.compose_config` of ``overrides``, composed as two cached halves.

    The method half (plant, methods, sensors, gains, parameters) and the entry
    half (``scenario``, ``disturbance`` and their keys) are composed apart
    (each kept by ``compose_config``) and the entry's two groups replace the
    method half's: a claim's methods x entries then cost one Hydra composition
    per method and one per entry instead of one per pair.  The result equals
    the whole composition (``tests/test_claims.py`` compares them on the
    ledger's configurations); a gain set never depends on the scenario.
    """
    entry = [o for o in overrides if _is_entry(o)]
    method = [o for o in overrides if not _is_entry(o)]
    if not entry or not method:
        return compose_config(overrides)
    cfg, groups = compose_config(method), compose_config(entry)
    with open_dict(cfg):
        for group in ENTRY_GROUPS:
            cfg[group] = copy.deepcopy(groups[group])
    return cfg


def arm_overrides(claim: Claim, plant: str, gains: str, arm: Arm, entry: Entry) -> list[str]:
    """The Hydra overrides of one configuration of a claim (``tuned@L``: ``gains=tuned tuned_effort=L``)."""
    out = [f"plant={plant}", *arm.overrides(), f"scenario={entry.scenario}",
           f"disturbance={entry.disturbance}", f"sensors={claim.sensors}", *entry.overrides]
    level = effort_level(gains)
    if gains_available():
        out.append(f"gains={gains.partition('@')[0]}")
        if level is not None:
            out.append(f"tuned_effort={level:g}")
    elif gains != "paper":
        raise Unavailable(f"gain set {gains!r} is not available in this checkout "
                          "(conf/config.yaml has no 'gains' key; see the tuning work)")
    return [*out, *claim.overrides]


def checked_job(overrides: list[str], seeds: int,
                composed: DictConfig | None = None) -> tuple[DictConfig, Job]:
    """Compose ``overrides`` and check and build them as the command line does: the config and its job.

    The config pipeline's :func:`bench.api.prepare` (top-level keys, the
    ``_target_`` allowlist, the gain set, every group's constructor, the
    parts together, each plug-in reset once) for ``seeds`` runs logging
    ``metrics``.  A configuration that does not compose or a missing tuned
    set is :class:`Unavailable` (a skip with its reason); any other refusal
    is a :class:`~bench.config_check.ConfigError`.  ``composed``: the
    composition of ``overrides`` when the caller has it (a worker gets it
    from :func:`composed_for_worker`).
    """
    try:
        cfg = composed if composed is not None else compose_split(overrides)
    except MissingGainSet as exc:
        raise Unavailable(str(exc)) from None
    except Exception as exc:  # Hydra/OmegaConf raise many types; the message says what is missing
        raise Unavailable(f"cannot compose {' '.join(overrides)}: {str(exc).splitlines()[0]}") from None
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)  # trim and td < tc < tf notes: the claims are the point
        try:
            job = prepare(cfg, seeds=range(seeds), log="metrics")
        except MissingGainSet as exc:
            raise Unavailable(str(exc)) from None
    return cfg, job


def composed_for_worker(args: tuple) -> tuple[DictConfig | None]:
    """The composition of one :func:`needed_configs` entry's overrides, made in this process.

    Configurations share their halves (:func:`compose_split`), which this process composes once
    each; workers that composed their own would compose most halves again (measured on the fast
    tier with two workers: 17 s of composing in the workers against about 8 s for all of it in
    one process).  ``None`` when it does not compose: the worker composes it and reports why.
    """
    try:
        return (compose_split(args[0]),)
    except Exception:  # Hydra/OmegaConf raise many types: the worker's checked_job names it
        return (None,)
