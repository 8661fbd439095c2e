"""Run the simulations a claims file needs and judge every claim.

Each arm × scenario × plant × gain set is one configuration, composed with
:func:`bench.api.compose_config` and run with all its seeds in one batched
:func:`bench.api.execute` call (``log="metrics"``).  Its tidy metrics table is
cached in ``<out>/cache/<key>.parquet``, where the key hashes the resolved
configuration, the seeds and the source code (:func:`bench.jobstore.source_hash`),
so a stored result is reused only for the same experiment on the same code.

Per-run values (see :data:`bench.claims.schema.METRICS`): a convergence time
that is never reached is censored at the end of its horizon (the disturbance
onset, or the end of the run without one), the same value for every method,
so two runs that never converge tie.  A diverged run counts as the worst
possible value (``+inf`` when lower is better).
"""

from __future__ import annotations

import functools
import hashlib
import math
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import scikit_posthocs as sp  # noqa: E402
from omegaconf import DictConfig, OmegaConf  # noqa: E402

from bench.api import build, compose_config, execute  # noqa: E402
from bench.claims import stats  # noqa: E402
from bench.claims.schema import (  # noqa: E402
    FLAG,
    TIME,
    VERDICT,
    Arm,
    Claim,
    ClaimsFile,
    ClaimsFileError,
    Entry,
    load_claims,
)
from bench.config_check import ConfigError, check_parts, check_top_level  # noqa: E402
from bench.gains import MissingGainSet  # noqa: E402
from bench.jobstore import source_hash  # noqa: E402
from bench.results import atomic_write, write_table  # noqa: E402


@functools.cache
def gains_available() -> bool:
    """Whether this checkout has gain sets (a top-level ``gains`` key in ``conf/config.yaml``)."""
    return "gains" in compose_config()


class Unavailable(Exception):
    """An experiment that cannot run here (e.g. a gain set that is not available)."""


def arm_overrides(claim: Claim, plant: str, gains: str, arm: Arm, entry: Entry) -> list[str]:
    """The Hydra overrides of one configuration of a claim."""
    out = [f"plant={plant}", *arm.overrides(), f"scenario={entry.scenario}",
           f"disturbance={entry.disturbance}", f"sensors={claim.sensors}"]
    if gains_available():
        out.append(f"gains={gains}")
    elif gains != "paper":
        raise Unavailable(f"gain set {gains!r} is not available in this checkout "
                          "(conf/config.yaml has no 'gains' key; see the tuning work)")
    return [*out, *claim.overrides]


def run_config(overrides: list[str], seeds: int, cache: Path | None,
               memo: dict | None = None) -> pd.DataFrame:
    """The tidy metrics table of one configuration over seeds ``0..seeds-1``, with its ``horizon``.

    ``memo`` (a dict kept by the caller) returns a configuration already seen in
    this check without composing it again; ``cache`` is the folder of stored runs.
    """
    if memo is not None and (tuple(overrides), seeds) in memo:
        return memo[(tuple(overrides), seeds)]
    table = _run_config(overrides, seeds, cache)
    if memo is not None:
        memo[(tuple(overrides), seeds)] = table
    return table


def _run_config(overrides: list[str], seeds: int, cache: Path | None) -> pd.DataFrame:
    try:
        cfg, parts = checked_parts(overrides, seeds)
    except ConfigError as exc:  # a refused configuration is a file error (exit 2), not a skip
        raise ClaimsFileError(f"refused configuration {' '.join(overrides)}: {exc}") from None
    text = OmegaConf.to_yaml(cfg, resolve=True)
    key = hashlib.sha256(f"{text}\nseeds={seeds}\ncode={source_hash()}".encode()).hexdigest()[:20]
    path = cache / f"{key}.parquet" if cache is not None else None
    if path is not None and path.is_file():
        return pd.read_parquet(path)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)  # trim and td < tc < tf notes: the claims are the point
        traj, table = execute(parts, seeds=range(seeds), h=cfg.h, log_every=cfg.log_every, log="metrics")
    onset = traj.meta.get("disturbance_onset")
    table["horizon"] = onset if onset is not None and math.isfinite(onset) else traj.meta["duration"]
    if path is not None:
        write_table(table, path.with_suffix(""), csv=False)
    return table


def per_run(table: pd.DataFrame, claim: Claim) -> np.ndarray:
    """The claim's metric per run, ordered by seed (see the module docstring for censoring)."""
    runs = table.drop_duplicates("run").sort_values("seed")
    ok = (runs["status"] == "ok").to_numpy()
    if claim.kind == VERDICT:
        return (runs["verdict"] == claim.index).to_numpy()

    def metric(signal: str, index: str) -> np.ndarray:
        rows = table[(table["signal"] == signal) & (table["metric"] == index)].sort_values("seed")
        return rows["value"].to_numpy(float)

    if claim.kind == FLAG:
        if claim.index == "estimator_first":
            t_est, t_ctrl = metric("convergence", "estimator"), metric("convergence", "controller")
            return ok & np.isfinite(t_est) & (np.isnan(t_ctrl) | (t_est < t_ctrl))
        return ok & (metric(claim.signal, claim.index) == 1.0)
    v = metric(claim.signal, claim.index)
    if claim.kind == TIME:
        v = np.where(np.isnan(v) & ok, runs["horizon"].to_numpy(float), v)
    worst = np.inf if claim.direction == "lower" else -np.inf
    return np.where(ok, v, worst)


@dataclass
class CaseResult:
    """The judgement of one claim on one plant and gain set."""

    claim: Claim
    plant: str
    gains: str
    expected: str
    cells: list[stats.Cell] = field(default_factory=list)
    p: float | None = None
    p_adjusted: float | None = None
    verdict: str = "skipped"
    reason: str = ""
    figure: str | None = None
    configs: int = 0

    @property
    def matches(self) -> bool:
        """The verdict equals the recorded expectation (a skipped case matches only ``pending``)."""
        return self.verdict == self.expected or (self.verdict == "skipped" and self.expected == "pending")

    @property
    def shown(self) -> stats.Cell | None:
        """The cell that decides the verdict: the first refuting one, else the weakest."""
        if not self.cells:
            return None
        refuted = [c for c in self.cells if c.refuted]
        if refuted:
            return refuted[0]
        if self.p is not None:
            return max(self.cells, key=lambda c: (c.p if c.p is not None else 0.0, -c.effect))
        return min(self.cells, key=lambda c: c.effect)


def _cd_diagram(ranking: stats.Ranking, title: str, path: Path) -> None:
    fig, ax = plt.subplots(figsize=(8, 2.4))
    sp.critical_difference_diagram(ranking.mean_ranks, ranking.posthoc, ax=ax)
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    atomic_write(path, lambda p: fig.savefig(p, format="png", dpi=110, bbox_inches="tight"))
    plt.close(fig)


def evaluate_case(claim: Claim, plant: str, gains: str, seeds: int, out: Path | None,
                  memo: dict | None = None) -> CaseResult:
    """Run one case's configurations and judge its cells (before Holm correction)."""
    res = CaseResult(claim, plant, gains, claim.expected[(plant, gains)])
    n = 1 if claim.deterministic else seeds
    cache = out / "cache" if out is not None else None
    data: dict[tuple[str, str], np.ndarray] = {}
    blocks: dict[str, list[np.ndarray]] = {arm.label: [] for arm in claim.arms}  # rankings: every plant
    try:
        for arm in claim.arms:
            for entry in claim.entries:
                for one in plant.split("+"):
                    table = run_config(arm_overrides(claim, one, gains, arm, entry), n, cache, memo)
                    data[(arm.label, entry.label)] = per_run(table, claim)
                    blocks[arm.label].append(data[(arm.label, entry.label)])
                    res.configs += 1
    except Unavailable as exc:
        res.reason = str(exc)
        return res
    a, m = claim.alpha, claim.min_effect
    if claim.test in ("wilcoxon", "sign", "inequality"):
        res.cells = [stats.paired_cell(f"{b.label} > {w.label} on {e.label}", data[(b.label, e.label)],
                                       data[(w.label, e.label)], claim.direction, claim.test, a, m)
                     for b, w in claim.pairs() for e in claim.entries]
    elif claim.test == "share":
        res.cells = [stats.share_cell(f"{arm.label} on {e.label}", data[(arm.label, e.label)],
                                      claim.direction, claim.threshold, a, m)
                     for arm in claim.arms for e in claim.entries]
    elif claim.test == "within":
        res.cells = [stats.within_cell(f"{arm.label} on {e.label}", data[(arm.label, e.label)],
                                       claim.target, m, a)
                     for arm in claim.arms for e in claim.entries]
    else:
        frame = pd.DataFrame({label: np.concatenate(values) for label, values in blocks.items()})
        ranking = stats.friedman(frame, claim.direction, claim.posthoc)
        pairs = [(b.label, w.label) for b, w in claim.pairs()]
        res.cells = stats.ranking_cells(ranking, frame, pairs, claim.direction, a, m)
        res.cells.insert(0, stats.Cell(f"Friedman chi-square over {ranking.blocks} blocks", ranking.statistic,
                                       ranking.statistic, ranking.statistic, ranking.p, ranking.blocks,
                                       True, False, ranking.smallest_p < a))
        if out is not None:
            path = out / f"cd_{claim.id}_{plant}_{gains}.png"
            _cd_diagram(ranking, f"{claim.id} ({plant}, gains={gains}): mean rank, 1 = best", path)
            res.figure = path.name
    ps = [c.p for c in res.cells if c.p is not None]
    res.p = max(ps) if ps else None
    return res


def judge(results: list[CaseResult]) -> None:
    """Holm-correct the p-values of a file's cases and set every verdict in place."""
    tested = [r for r in results if r.cells and r.p is not None]
    for r, adj in zip(tested, stats.holm([r.p for r in tested])):
        r.p_adjusted = float(adj)
    for r in results:
        if r.cells:
            r.verdict, r.reason = stats.case_verdict(r.cells, r.p_adjusted, r.claim.alpha)


def check_experiments(spec: ClaimsFile) -> None:
    """Compose each claim's parameter and overrides once, so that a wrong key is a file error (exit 2)."""
    for claim in spec.claims:
        if claim.arms[0].parameter is None and not claim.overrides:
            continue
        arm, entry = claim.arms[0], claim.entries[0]
        overrides = [f"plant={claim.plants[0]}", *arm.method.overrides(), f"scenario={entry.scenario}",
                     f"disturbance={entry.disturbance}", *claim.overrides]
        field_name = "overrides"
        if arm.parameter is not None:
            overrides.append(f"{arm.parameter}={arm.value}")
            field_name = "parameter' or 'overrides"
        try:
            cfg = compose_config(overrides)
        except Exception as exc:  # Hydra/OmegaConf raise many types; the first line says which key
            raise ClaimsFileError(f"{spec.path}: claim {claim.id!r}: field '{field_name}': "
                                  f"{str(exc).splitlines()[0]}") from None
        if arm.parameter is not None and OmegaConf.select(cfg, arm.parameter) is None:
            raise ClaimsFileError(f"{spec.path}: claim {claim.id!r}: field 'parameter': "
                                  f"{arm.parameter!r} is not a configuration key")
        check_configurations(spec.path, claim, field_name)


def check_configurations(path: Path, claim: Claim, field_name: str) -> None:
    """Each arm of a claim with overrides or a parameter passes the command line's checks.

    :func:`checked_parts` (the ``_target_`` allowlist included) on the
    first case and scenario of every arm, before anything
    runs: a refused override is a file error (exit 2), never a silent
    ``skipped``.  The other configurations are checked when they run
    (:func:`_run_config`).
    """
    plant, gains = claim.cases()[0]
    for arm in claim.arms:
        try:
            checked_parts(arm_overrides(claim, plant.split("+")[0], gains, arm, claim.entries[0]), 1)
        except Unavailable:
            continue
        except ConfigError as exc:
            raise ClaimsFileError(f"{path}: claim {claim.id!r}: field '{field_name}': {exc} "
                                  f"[{arm.label} on {plant}/{gains}]") from None


def checked_parts(overrides: list[str], seeds: int) -> tuple[DictConfig, dict]:
    """Compose ``overrides``, build and check them as the command line does; the config and its parts.

    The checks of :func:`bench.config_check.check_config` (top-level keys,
    the ``_target_`` allowlist, the gain set, every group's constructor, the
    parts together) for ``seeds`` runs logging ``metrics``, building once.
    A configuration that does not compose or a missing tuned set is
    :class:`Unavailable` (a skip with its reason); any other refusal is a
    :class:`~bench.config_check.ConfigError`.
    """
    try:
        cfg = compose_config(overrides)
    except Exception as exc:  # Hydra/OmegaConf raise many types; the message says what is missing
        raise Unavailable(f"cannot compose {' '.join(overrides)}: {str(exc).splitlines()[0]}") from None
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)  # trim and td < tc < tf notes: the claims are the point
        try:
            check_top_level(cfg)
            parts = build(cfg)  # the allowlist, the gain set, the constructors (bench.api.build)
        except MissingGainSet as exc:
            raise Unavailable(str(exc)) from None
        check_parts(parts, batch=seeds, h=float(cfg.h), log="metrics", log_every=int(cfg.log_every),
                    log_dtype=str(cfg.get("log_dtype", "float64")))
    return cfg, parts


def check_file(path: str | Path, fast: bool = False, out: Path | None = None,
               log: Callable[[str], None] | None = None) -> list[CaseResult]:
    """Judge every claim of a file (``fast``: only ``fast: true`` claims, fewer seeds and plants)."""
    spec = load_claims(path)
    check_experiments(spec)
    seeds = spec.fast_seeds if fast else spec.seeds
    results: list[CaseResult] = []
    memo: dict = {}
    for claim in spec.claims:
        if fast and not claim.fast:
            continue
        for plant, gains in claim.cases():
            if fast and not set(plant.split("+")) <= set(spec.fast_plants):
                continue
            if log is not None:
                log(f"  {claim.id} on {plant}/{gains}")
            results.append(evaluate_case(claim, plant, gains, seeds, out, memo))
    if not results:
        raise ClaimsFileError(f"{path}: no claim to check" + (" in the fast tier (mark some 'fast: true')"
                                                               if fast else ""))
    judge(results)
    return results
