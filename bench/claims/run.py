"""Run the simulations a claims file needs and judge every claim.

Each arm × scenario × plant × gain set is one configuration, composed with
:func:`bench.api.compose_config` and run with all its seeds in one batched
:func:`bench.api.execute` call (``log="metrics"``).  Its tidy metrics table is
cached in ``<out>/cache/<key>.parquet``, where the key hashes the resolved
configuration, the seeds and the simulation's source code (:func:`simulation_hash`:
the package's source without the claims code, claims files and suites), so a stored
result is reused only for the same experiment on the same simulation code.

Per-run values (see :data:`bench.claims.schema.METRICS`): a convergence time
that is never reached is censored at the end of its horizon (the disturbance
onset, or the end of the run without one); a pair of arms that both never
converge in a member leaves that member out of the comparison.  A diverged run
counts as the worst possible value (``+inf`` when lower is better).  The unit
of replication is the population member: values are averaged over the seeds of
each member first (:func:`member_values`), and the tests run on the members.
"""

from __future__ import annotations

import contextlib
import functools
import hashlib
import math
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.figure import Figure
from omegaconf import DictConfig, OmegaConf

from bench.api import execute
from bench.claims import stats
from bench.claims.configs import Unavailable, arm_overrides, checked_job, compose_split, composed_for_worker
from bench.claims.parallel import prefetch
from bench.claims.schema import (
    FLAG,
    TIME,
    VERDICT,
    Claim,
    ClaimsFile,
    ClaimsFileError,
    load_claims,
)
from bench.config_check import ConfigError
from bench.console import progress
from bench.jobstore import SOURCE_PACKAGES
from bench.results import atomic_write, write_table

NOT_SIMULATION = ("bench/claims", "conf/claims", "conf/suite")
"""Source folders a stored run does not depend on: the claims code, claims files and suites
(a suite entry's scenario is in the resolved configuration, which is part of the key)."""


@functools.cache
def simulation_hash() -> str:
    """SHA-256 of the source and config files a simulation depends on (:data:`SOURCE_PACKAGES`
    without :data:`NOT_SIMULATION`), so that editing a claim or its comment reuses stored runs."""
    root = Path(__file__).resolve().parents[2]
    digest = hashlib.sha256()
    for package in SOURCE_PACKAGES:
        for path in sorted((root / package).rglob("*")):
            rel = path.relative_to(root).as_posix()
            if (path.suffix in (".py", ".yaml", ".csv") and "__pycache__" not in path.parts
                    and not rel.startswith(NOT_SIMULATION)):
                digest.update(rel.encode())
                digest.update(path.read_bytes())
    return digest.hexdigest()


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


def _run_config(overrides: list[str], seeds: int, cache: Path | None,
                composed: DictConfig | None = None) -> pd.DataFrame:
    try:
        cfg, job = checked_job(overrides, seeds, composed)
    except ConfigError as exc:  # a refused configuration is a file error (exit 2), not a skip
        raise ClaimsFileError(f"refused configuration {' '.join(overrides)}: {exc}") from None
    text = OmegaConf.to_yaml(cfg, resolve=True)
    key = hashlib.sha256(f"{text}\nseeds={seeds}\ncode={simulation_hash()}".encode()).hexdigest()[:20]
    path = cache / f"{key}.parquet" if cache is not None else None
    if path is not None and path.is_file():
        return pd.read_parquet(path)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)  # trim and td < tc < tf notes: the claims are the point
        traj, table = execute(job)
    onset = traj.info.disturbance_onset
    table["horizon"] = onset if onset is not None and math.isfinite(onset) else traj.info.duration
    if path is not None:
        write_table(table, path.with_suffix(""), csv=False)
    return table


MEMBER = "member"
"""The tidy table's member-id column (``docs/populations.md``: 0 outside a population). A
configuration whose runs all have one id (one vehicle in one scenario) is one member."""


def per_run(table: pd.DataFrame, claim: Claim) -> pd.DataFrame:
    """The claim's metric per run: columns ``member``, ``seed``, ``value``, ``censored``.

    Flags are 1/0, or ``NaN`` where undefined (e.g. ``ordered`` without all three
    times); a never-reached time is censored at the horizon; a diverged run is
    the worst value (see the module docstring).
    """
    runs = table.drop_duplicates("run").sort_values("run")
    ok = (runs["status"] == "ok").to_numpy()
    member = runs[MEMBER].astype(str).to_numpy() if MEMBER in runs else np.full(len(runs), "")
    censored = np.zeros(len(runs), bool)
    if claim.kind == VERDICT:
        v = (runs["verdict"] == claim.index).to_numpy(float)
    else:
        rows = table[(table["signal"] == claim.signal) & (table["metric"] == claim.index)].sort_values("run")
        v = rows["value"].to_numpy(float)
        if claim.kind == FLAG:
            v = np.where(ok, v, 0.0)  # a diverged run does not have the property
        else:
            if claim.kind == TIME:
                censored = np.isnan(v) & ok
                v = np.where(censored, runs["horizon"].to_numpy(float), v)
            v = np.where(ok, v, np.inf if claim.direction == "lower" else -np.inf)
    return pd.DataFrame({MEMBER: member, "seed": runs["seed"].to_numpy(), "value": v, "censored": censored})


def member_values(runs: pd.DataFrame, key: str) -> pd.DataFrame:
    """Member means over seeds (``NaN`` values, undefined flags, left out), indexed by member key.

    Columns ``value`` (the mean), ``seeds`` (how many seeds were defined) and
    ``never`` (every seed censored: the time was never reached).
    """
    several = runs[MEMBER].nunique() > 1  # a population: its member ids; else the configuration is one member
    runs = runs.assign(key=[f"{key}#{m}" if several else key for m in runs[MEMBER]])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # inf - inf in the mean of diverged members
        grouped = runs.groupby("key", sort=False)
        return pd.DataFrame({"value": grouped["value"].mean(), "seeds": grouped["value"].count(),
                             "never": grouped["censored"].all()})


@dataclass
class CaseResult:
    """The judgement of one claim on one plant and gain set."""

    claim: Claim
    plant: str
    gains: str
    expected: str
    cells: list[stats.Cell] = field(default_factory=list)
    p: dict[str, float] | None = None
    p_adjusted: dict[str, float] | None = None
    members: int = 0
    verdict: str = "skipped"
    reason: str = ""
    figure: str | None = None
    ranking: str = ""
    configs: int = 0

    @property
    def matches(self) -> bool:
        """The verdict equals the recorded expectation (a skipped case matches only ``pending``)."""
        return self.verdict == self.expected or (self.verdict == "skipped" and self.expected == "pending")

    @property
    def shown(self) -> stats.Cell | None:
        """The cell that decides the verdict (the strongest of its kind; else the weakest for a pass)."""
        cells = [c for c in self.cells if c.n] or self.cells
        if not cells:
            return None
        if self.verdict in ("refuted", "negligible"):
            return min(cells, key=lambda c: c.p[self.verdict])
        return max(cells, key=lambda c: c.p["pass"])


def _cd_diagram(ranking: stats.Ranking, groups: list[list[str]], title: str, path: Path) -> None:
    import scikit_posthocs as sp  # 3 s to import (seaborn, pyplot): only for a diagram

    fig = Figure(figsize=(8, 2.8))
    ax = fig.subplots()
    sp.critical_difference_diagram(ranking.mean_ranks, ranking.posthoc, ax=ax)
    text = "; ".join("{" + ", ".join(g) + "}" for g in groups) or "none (every pair differs)"
    ax.set_title(f"{title}\nN = {ranking.blocks} members, CD (Nemenyi) = {ranking.cd:.2f}; "
                 f"cliques (post-hoc p >= alpha): {text}", fontsize=8)
    fig.tight_layout()
    atomic_write(path, lambda p: fig.savefig(p, format="png", dpi=110, bbox_inches="tight"))


def _member_data(claim: Claim, plant: str, gains: str, seeds: int, cache: Path | None,
                 memo: dict | None, res: CaseResult) -> dict[str, pd.DataFrame]:
    """Per arm label, the member values of every entry (and every plant of a pooled case)."""
    n = 1 if claim.deterministic else seeds
    data: dict[str, list[pd.DataFrame]] = {arm.label: [] for arm in claim.arms}
    for arm in claim.arms:
        for entry in claim.entries:
            for one in plant.split("+"):
                table = run_config(arm_overrides(claim, one, gains, arm, entry), n, cache, memo)
                key = entry.label if "+" not in plant else f"{one}:{entry.label}"
                data[arm.label].append(member_values(per_run(table, claim), key))
                res.configs += 1
    return {label: pd.concat(parts) for label, parts in data.items()}


def _paired(claim: Claim, values: dict[str, pd.DataFrame]) -> list[stats.Cell]:
    cells = []
    for b, w in claim.pairs():
        vb, vw = values[b.label], values[w.label]
        both_never = vb["never"] & vw["never"]
        keep = ~both_never & vb["value"].notna() & vw["value"].notna()
        note = (f"{int(both_never.sum())} member(s) left out: both arms never reach it"
                if both_never.any() else "")
        cells.append(stats.paired_cell(f"{b.label} > {w.label}", vb["value"][keep].to_numpy(),
                                       vw["value"][keep].to_numpy(), claim.direction, claim.test,
                                       claim.alpha, claim.min_effect, note))
    return cells


def _one_arm(claim: Claim, values: dict[str, pd.DataFrame]) -> list[stats.Cell]:
    cells = []
    for arm in claim.arms:
        v = values[arm.label]
        x = v["value"][v["value"].notna()].to_numpy()
        notes = [f"{int(v['never'].sum())} of {len(v)} member(s) never converge (censored at the horizon)"
                 if v["never"].any() else "",
                 f"{int(v['value'].isna().sum())} member(s) undefined in every seed"
                 if v["value"].isna().any() else ""]
        note = "; ".join(n for n in notes if n)
        if claim.test == "share":
            cells.append(stats.share_cell(arm.label, x, claim.direction, claim.threshold, claim.alpha,
                                          claim.min_effect, note))
        else:
            cells.append(stats.within_cell(arm.label, x, claim.target, claim.min_effect, claim.alpha, note))
    return cells


def _ranked(claim: Claim, values: dict[str, pd.DataFrame], res: CaseResult,
            out: Path | None) -> list[stats.Cell]:
    frame = pd.DataFrame({label: v["value"] for label, v in values.items()}).dropna()
    ranking = stats.friedman(frame.reset_index(drop=True), claim.direction, claim.posthoc, claim.alpha)
    pairs = [(b.label, w.label) for b, w in claim.pairs()]
    cells = stats.ranking_cells(ranking, frame, pairs, claim.direction, claim.alpha, claim.min_effect)
    groups = stats.cliques(ranking, claim.alpha)
    res.ranking = (f"Friedman chi-square {ranking.statistic:.3g} over N = {ranking.blocks} members, "
                   f"p = {ranking.p:.3g}; CD (Nemenyi) = {ranking.cd:.2f}; mean ranks "
                   + ", ".join(f"{k} {v:.2f}" for k, v in ranking.mean_ranks.sort_values().items())
                   + "; cliques " + ("; ".join("{" + ", ".join(g) + "}" for g in groups) or "none"))
    if out is not None:
        path = out / f"cd_{claim.id}_{res.plant}_{res.gains}.png"
        title = f"{claim.id} ({res.plant}, gains={res.gains}): mean rank, 1 = best"
        _cd_diagram(ranking, groups, title, path)
        res.figure = path.name
    return cells


def evaluate_case(claim: Claim, plant: str, gains: str, seeds: int, out: Path | None,
                  memo: dict | None = None) -> CaseResult:
    """Run one case's configurations and judge its cells (before the Holm correction over the claim)."""
    res = CaseResult(claim, plant, gains, claim.expected[(plant, gains)])
    cache = out / "cache" if out is not None else None
    try:
        values = _member_data(claim, plant, gains, seeds, cache, memo, res)
    except Unavailable as exc:
        res.reason = str(exc)
        return res
    res.members = len(next(iter(values.values())))
    if claim.test in ("wilcoxon", "sign", "inequality"):
        res.cells = _paired(claim, values)
    elif claim.test in ("share", "within"):
        res.cells = _one_arm(claim, values)
    else:
        res.cells = _ranked(claim, values, res, out)
    res.p = stats.case_pvalues(res.cells)
    return res


def _reason(r: CaseResult, cases: int) -> str:
    alpha, c = r.claim.alpha, r.shown
    what = "" if c is None else f"{c.label}: {c.effect:.3g} [{c.low:.3g}, {c.high:.3g}], N = {c.n} members"
    if c is not None and c.note:
        what += f"; {c.note}"
    if r.verdict != "inconclusive":
        p = r.p_adjusted[r.verdict]
        return f"{r.verdict} by {what}" + (f" (adjusted p = {p:.2g})" if not r.claim.deterministic else "")
    n = min((c.n for c in r.cells), default=0)
    if not any(c.n for c in r.cells):
        return f"no member left to compare in any cell ({what})"
    if not r.claim.deterministic and stats.smallest_p(n) * cases >= alpha:
        return (f"{n} member(s) cannot reach alpha = {alpha:g} after Holm over the claim's {cases} case(s) "
                f"({what})")
    p = min(r.p_adjusted.values())
    return f"no verdict reaches alpha = {alpha:g} (smallest adjusted p = {p:.2g}; {what})"


def judge(results: list[CaseResult]) -> None:
    """Holm-adjust each kind of p-value over the cases of each claim and set every verdict in place.

    The family is the claim's full list of cases (:meth:`Claim.cases`); a case not
    run here (the fast tier runs one plant) counts as ``p = 1``, so an adjusted p is
    never smaller than the full tier's.
    """
    by_claim: dict[str, list[CaseResult]] = {}
    for r in results:
        if r.p is not None:
            by_claim.setdefault(r.claim.id, []).append(r)
    for cases in by_claim.values():
        family = len(cases[0].claim.cases())
        for r in cases:
            r.p_adjusted = {}
        for kind in stats.KINDS:
            padded = [r.p[kind] for r in cases] + [1.0] * (family - len(cases))
            for r, adj in zip(cases, stats.holm(padded)):
                r.p_adjusted[kind] = float(adj)
        for r in cases:
            r.verdict = stats.verdict(r.p_adjusted, r.claim.alpha)
            r.reason = _reason(r, family)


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
            cfg = compose_split(overrides)
        except Exception as exc:  # Hydra/OmegaConf raise many types; the first line says which key
            raise ClaimsFileError(f"{spec.path}: claim {claim.id!r}: field '{field_name}': "
                                  f"{str(exc).splitlines()[0]}") from None
        if arm.parameter is not None and OmegaConf.select(cfg, arm.parameter) is None:
            raise ClaimsFileError(f"{spec.path}: claim {claim.id!r}: field 'parameter': "
                                  f"{arm.parameter!r} is not a configuration key")
        check_configurations(spec.path, claim, field_name)


def check_configurations(path: Path, claim: Claim, field_name: str) -> None:
    """Each arm of a claim with overrides or a parameter passes the command line's checks.

    :func:`checked_job` (the ``_target_`` allowlist included) on the
    first case and scenario of every arm, before anything
    runs: a refused override is a file error (exit 2), never a silent
    ``skipped``.  The other configurations are checked when they run
    (:func:`_run_config`).
    """
    plant, gains = claim.cases()[0]
    for arm in claim.arms:
        try:
            checked_job(arm_overrides(claim, plant.split("+")[0], gains, arm, claim.entries[0]), 1)
        except Unavailable:
            continue
        except ConfigError as exc:
            raise ClaimsFileError(f"{path}: claim {claim.id!r}: field '{field_name}': {exc} "
                                  f"[{arm.label} on {plant}/{gains}]") from None


def needed_configs(todo: list[tuple[Claim, str, str]], seeds: int, out: Path | None) -> list[tuple]:
    """The distinct configurations of ``todo``'s cases, as ``(memo key, _run_config arguments)``."""
    cache = out / "cache" if out is not None else None
    needed: dict[tuple, tuple] = {}
    for claim, plant, gains in todo:
        n = 1 if claim.deterministic else seeds
        for arm in claim.arms:
            for entry, one in ((e, p) for e in claim.entries for p in plant.split("+")):
                with contextlib.suppress(Unavailable):  # reported by the judging loop
                    overrides = arm_overrides(claim, one, gains, arm, entry)
                    needed.setdefault((tuple(overrides), n), (overrides, n, cache))
    return list(needed.items())


def check_file(path: str | Path, fast: bool = False, out: Path | None = None,
               log: Callable[[str], None] | None = None, jobs: int | None = None) -> list[CaseResult]:
    """Judge every claim of a file (``fast``: only ``fast: true`` claims, fewer seeds and plants).

    ``log`` receives one line per case as it starts; on an interactive stderr a progress bar over the
    cases (:func:`bench.console.progress`) shows instead. The distinct configurations run first in
    ``jobs`` worker processes (default: the CPUs here; 1: all in this process; :mod:`bench.claims.parallel`).
    """
    spec = load_claims(path)
    check_experiments(spec)
    seeds = spec.fast_seeds if fast else spec.seeds
    todo = [(claim, plant, gains) for claim in spec.claims if claim.fast or not fast
            for plant, gains in claim.cases() if not fast or spec.in_fast_tier(plant, gains)]
    if not todo:
        raise ClaimsFileError(f"{path}: no claim to check" + (" in the fast tier (mark some 'fast: true')"
                                                               if fast else ""))
    results: list[CaseResult] = []
    memo: dict = prefetch(needed_configs(todo, seeds, out), _run_config, jobs, extra=composed_for_worker)
    with progress(len(todo), "claims", unit="case") as bar:
        for claim, plant, gains in todo:
            if bar.disable and log is not None:
                log(f"  {claim.id} on {plant}/{gains}")
            bar.set_postfix_str(f"{claim.id} on {plant}/{gains}", refresh=False)
            results.append(evaluate_case(claim, plant, gains, seeds, out, memo))
            bar.update(1)
    judge(results)
    return results
