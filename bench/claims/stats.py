"""The statistics of a claim: tests on population members, Friedman rankings, Holm per claim.

All tests and intervals come from scipy.stats and scikit-posthocs; Holm's adjustment is
:func:`holm` (checked against statsmodels).
The unit of replication is the population member (``docs/claims.md``, "Rules
fixed before the rerun"): every function here receives **member values**
(each member's mean over its seeds), never single runs.

A *cell* is one claimed ``(better, worse)`` pair, or one arm for ``share`` and
``within`` claims, over the members of a case.  Its member improvements ``d``
are oriented so that positive means "as claimed".  Each cell carries three
one-sided p-values, one per verdict the data can support:

- ``p_pass``: ``d > min_effect`` (the claimed direction beyond the effect that matters);
- ``p_refuted``: ``d < -min_effect`` (the reverse beyond it);
- ``p_negligible``: ``-min_effect < d < min_effect`` (two one-sided tests, TOST).

:func:`case_pvalues` combines the cells of a case, :func:`holm` adjusts each
kind over the cases of one claim, and :func:`verdict` applies the one rule.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pandas as pd
from scipy import stats

BOOTSTRAP_RESAMPLES = 2000
BOOTSTRAP_SEED = 2025
"""The bootstrap is seeded, so an interval is reproducible bit for bit."""

KINDS = ("refuted", "pass", "negligible")
"""The verdicts a test can support, in the order the rule checks them (else ``inconclusive``)."""


@dataclass
class Cell:
    """The judgement of one cell of a claim.

    Attributes
    ----------
    label : str
        What was compared, e.g. ``"a > b"`` or ``"guidance.tf=6"``.
    effect, low, high : float
        Median member improvement (positive as claimed; for ``within``: median
        minus the target) and its seeded bootstrap interval at ``1 - 2 alpha``
        (the two one-sided bounds at ``alpha``), in the metric's unit.
    n : int
        Number of members the cell was judged on.
    p : dict
        One-sided p-values ``{"pass", "refuted", "negligible"}`` (1 when a kind cannot apply).
    note : str
        What the numbers do not say, e.g. how many members never converged.
    """

    label: str
    effect: float
    low: float
    high: float
    n: int
    p: dict[str, float] = field(default_factory=dict)
    note: str = ""

    def verdict(self, alpha: float) -> str:
        """The cell's own verdict at ``alpha`` (no multiplicity correction; for display)."""
        return verdict(self.p, alpha)


def holm(pvalues: list[float]) -> np.ndarray:
    """Holm step-down adjusted p-values, in the order given.

    With the ``m`` p-values sorted ascending, the ``k``-th smallest (from 0)
    is multiplied by ``m - k``; the running maximum of these products, capped
    at 1, is its adjusted value (Holm 1979).  Equal to statsmodels'
    ``multipletests(method="holm")[1]`` (``tests/test_claims_stats.py``),
    which is not called here: it runs a full garbage collection on every
    call (about 0.15 s in a process that holds many configurations).
    """
    p = np.asarray(pvalues, float)
    order = np.argsort(p, kind="stable")
    adjusted = np.empty_like(p)
    adjusted[order] = np.minimum(np.maximum.accumulate(p[order] * np.arange(p.size, 0, -1)), 1.0)
    return adjusted


def verdict(p: dict[str, float], alpha: float) -> str:
    """The one rule: ``refuted``, else ``pass``, else ``negligible`` when its p is below alpha."""
    for kind in KINDS:
        if p.get(kind, 1.0) < alpha:
            return kind
    return "inconclusive"


def orient(values: np.ndarray, direction: str) -> np.ndarray:
    """Values as "lower is better" (negated when higher is better)."""
    return np.asarray(values, float) if direction == "lower" else -np.asarray(values, float)


def improvement(better: np.ndarray, worse: np.ndarray, direction: str) -> np.ndarray:
    """Paired improvement of the claimed-better arm, positive as claimed.

    Both infinite (both members diverged) counts as a tie.
    """
    with np.errstate(invalid="ignore"):
        d = orient(worse, direction) - orient(better, direction)
    return np.where(np.isnan(d), 0.0, d)


def one_sided_p(d: np.ndarray, test: str) -> float:
    """p-value of "``d`` is positive": one-sided Wilcoxon signed-rank or sign test.

    Zero differences (ties) are dropped; no non-zero difference gives ``p = 1``.
    """
    d = np.asarray(d, float)
    nonzero = d[d != 0]
    if nonzero.size == 0:
        return 1.0
    k = int((nonzero > 0).sum())
    if test == "sign" or not np.all(np.isfinite(nonzero)):  # ranks of infinite values are undefined
        return float(stats.binomtest(k, nonzero.size, 0.5, alternative="greater").pvalue)
    return float(stats.wilcoxon(nonzero, alternative="greater").pvalue)


def smallest_p(n: int) -> float:
    """The smallest one-sided p-value a signed-rank or sign test can give with ``n`` members."""
    return 0.5 ** n


def shifted_pvalues(d: np.ndarray, m: float, test: str) -> dict[str, float]:
    """The three one-sided p-values of member improvements ``d`` with ``min_effect = m``.

    ``test="inequality"`` (deterministic, one run per member): 0 or 1 — pass when
    every member improves by at least ``m`` (and by more than 0), refuted when some
    member is worse by at least ``m`` (and by more than 0), negligible when every
    ``|d| < m``.
    """
    d = np.asarray(d, float)
    if d.size == 0:  # no member to judge (e.g. every member left out because neither arm converges)
        return {"pass": 1.0, "refuted": 1.0, "negligible": 1.0}
    if test == "inequality":
        return {"pass": float(not (np.all(d >= m) and np.all(d > 0))),
                "refuted": float(not np.any((d <= -m) & (d < 0))),
                "negligible": float(not (m > 0 and np.all(np.abs(d) < m)))}
    negligible = max(one_sided_p(d + m, test), one_sided_p(m - d, test)) if m > 0 else 1.0
    return {"pass": one_sided_p(d - m, test), "refuted": one_sided_p(-d - m, test), "negligible": negligible}


def median_interval(d: np.ndarray, alpha: float) -> tuple[float, float, float]:
    """Median of ``d`` and its seeded percentile bootstrap interval at ``1 - 2 alpha``."""
    d = np.asarray(d, float)
    if d.size == 0:
        return np.nan, np.nan, np.nan
    point = float(np.median(d))
    if d.size < 2 or np.all(d == d[0]):
        return point, point, point
    with np.errstate(invalid="ignore"):  # infinite values (diverged members) give an infinite standard error
        res = stats.bootstrap((d,), np.median, vectorized=True, confidence_level=1 - 2 * alpha,
                              n_resamples=BOOTSTRAP_RESAMPLES, method="percentile",
                              rng=np.random.default_rng(BOOTSTRAP_SEED))
    return point, float(res.confidence_interval.low), float(res.confidence_interval.high)


def paired_cell(label: str, better: np.ndarray, worse: np.ndarray, direction: str, test: str,
                alpha: float, min_effect: float, note: str = "") -> Cell:
    """One claimed pair over the members (``better[i]`` and ``worse[i]``: member ``i``'s values)."""
    d = improvement(better, worse, direction)
    effect, low, high = median_interval(d, alpha)
    return Cell(label, effect, low, high, d.size, shifted_pvalues(d, min_effect, test), note)


def share_cell(label: str, shares: np.ndarray, direction: str, threshold: float, alpha: float,
               min_effect: float, note: str = "") -> Cell:
    """Member shares of runs with a property against ``threshold`` (sign test over members).

    ``direction="higher"``: the claim is "more than ``threshold`` of the runs"
    (``d = share - threshold``); ``"lower"``: "fewer than" (``d = threshold - share``).
    The effect shown is the median member share.
    """
    shares = np.asarray(shares, float)
    d = shares - threshold if direction == "higher" else threshold - shares
    effect, low, high = median_interval(shares, alpha)
    return Cell(label, effect, low, high, d.size, shifted_pvalues(d, min_effect, "sign"), note)


def within_cell(label: str, x: np.ndarray, target: float, tolerance: float, alpha: float,
                note: str = "") -> Cell:
    """Member values ``x`` lie within ``target ± tolerance`` (the claim).

    ``pass``: two one-sided signed-rank tests (TOST) of ``|x - target| < tolerance``;
    ``refuted``: ``x - target`` beyond ``tolerance`` on one side (the smaller of the two
    one-sided p-values, doubled); ``negligible`` does not apply.
    """
    e = np.asarray(x, float) - target
    p_pass = max(one_sided_p(e + tolerance, "wilcoxon"), one_sided_p(tolerance - e, "wilcoxon"))
    p_ref = min(1.0, 2 * min(one_sided_p(e - tolerance, "wilcoxon"), one_sided_p(-e - tolerance, "wilcoxon")))
    effect, low, high = median_interval(e, alpha)
    return Cell(label, effect, low, high, e.size, {"pass": p_pass, "refuted": p_ref, "negligible": 1.0}, note)


def case_pvalues(cells: list[Cell]) -> dict[str, float]:
    """A case's p-values from its cells.

    ``pass``: every cell must pass (intersection-union: the largest p);
    ``refuted`` and ``negligible``: some cell is (the smallest p times the number
    of cells, Bonferroni).
    """
    if not cells:
        return {kind: 1.0 for kind in KINDS}
    k = len(cells)
    return {"pass": max(c.p["pass"] for c in cells),
            "refuted": min(1.0, k * min(c.p["refuted"] for c in cells)),
            "negligible": min(1.0, k * min(c.p["negligible"] for c in cells))}


@dataclass
class Ranking:
    """A Friedman ranking of several arms over member blocks, with its post-hoc comparison."""

    p: float
    statistic: float
    mean_ranks: pd.Series
    posthoc: pd.DataFrame
    blocks: int
    cd: float
    """Nemenyi critical difference of mean ranks at the claim's alpha (shown on the diagram)."""


def critical_difference(k: int, n: int, alpha: float) -> float:
    """Nemenyi critical difference ``q_alpha sqrt(k (k + 1) / (6 n))`` for ``k`` arms, ``n`` blocks."""
    q = stats.studentized_range.ppf(1 - alpha, k, np.inf) / np.sqrt(2.0)
    return float(q * np.sqrt(k * (k + 1) / (6.0 * n)))


def friedman(data: pd.DataFrame, direction: str, posthoc: str = "conover", alpha: float = 0.05) -> Ranking:
    """Friedman test over member blocks (rows) of arms (columns); rank 1 is the best arm.

    ``posthoc``: scikit-posthocs Conover (Holm-adjusted) or Nemenyi.
    """
    values = orient(data.to_numpy(float), direction)
    values = np.where(np.isnan(values), np.inf, values)
    oriented = pd.DataFrame(values, columns=data.columns)
    n, k = values.shape
    ranks = pd.Series(stats.rankdata(values, axis=1).mean(axis=0), index=data.columns)
    if n < 2 or np.all(values == values[:, :1]):
        stat, p = 0.0, 1.0
        ph = pd.DataFrame(1.0, index=data.columns, columns=data.columns)
    else:
        import scikit_posthocs as sp  # 2.3 s to import (seaborn, statsmodels): only for a ranking

        stat, p = stats.friedmanchisquare(*values.T)
        with np.errstate(divide="ignore", invalid="ignore"):  # perfectly concordant ranks: t = inf, p = 0
            ph = (sp.posthoc_conover_friedman(oriented, p_adjust="holm") if posthoc == "conover"
                  else sp.posthoc_nemenyi_friedman(oriented))
    # Conover's statistic is 0/0 when the ranks are perfectly concordant (no residual variance):
    # two arms with different mean ranks are then as separated as the data can show (p = 0)
    differ = ranks.to_numpy()[:, None] != ranks.to_numpy()[None, :]
    ph = ph.mask(ph.isna() & differ, 0.0).fillna(1.0)
    return Ranking(float(p), float(stat), ranks, ph, n, critical_difference(k, max(n, 1), alpha))


def cliques(ranking: Ranking, alpha: float) -> list[list[str]]:
    """Maximal runs of arms, in mean-rank order, whose post-hoc p-values are all >= alpha."""
    order = list(ranking.mean_ranks.sort_values().index)
    out: list[list[str]] = []
    for i in range(len(order)):
        j = i
        while j + 1 < len(order) and all(ranking.posthoc.loc[a, order[j + 1]] >= alpha
                                         for a in order[i:j + 1]):
            j += 1
        group = order[i:j + 1]
        if len(group) > 1 and not any(set(group) <= set(g) for g in out):
            out.append(group)
    return out


def ranking_cells(ranking: Ranking, data: pd.DataFrame, pairs: list[tuple[str, str]], direction: str,
                  alpha: float, min_effect: float) -> list[Cell]:
    """One cell per claimed ``(better, worse)`` pair of a ranking, over the member blocks.

    The cell's ``pass`` p is the largest of the Friedman p, the post-hoc p (1 when
    the mean ranks are not in the claimed order) and the signed-rank p of
    ``d > min_effect``; ``refuted`` likewise with the reverse order and ``d < -min_effect``.
    """
    cells = []
    for better, worse in pairs:
        cell = paired_cell(f"{better} > {worse}", data[better].to_numpy(float), data[worse].to_numpy(float),
                           direction, "wilcoxon", alpha, min_effect)
        posthoc = float(ranking.posthoc.loc[better, worse])
        rb, rw = ranking.mean_ranks[better], ranking.mean_ranks[worse]
        cell.p["pass"] = max(cell.p["pass"], ranking.p, posthoc if rb < rw else 1.0)
        cell.p["refuted"] = max(cell.p["refuted"], ranking.p, posthoc if rw < rb else 1.0)
        cell.note = f"mean ranks {rb:.2f} and {rw:.2f}, post-hoc p = {posthoc:.3g}"
        cells.append(cell)
    return cells
