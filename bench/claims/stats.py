"""The statistics of a claim: paired tests, bootstrap intervals, Friedman rankings, Holm.

All tests and intervals come from scipy.stats, scikit-posthocs and statsmodels.
Each function judges one *cell* of a claim (one pair of arms on one scenario,
or one arm for ``share`` and ``within`` claims) and returns a :class:`Cell`;
:func:`case_verdict` combines the cells of a case after Holm correction.

Conventions: ``improvement`` is oriented so that positive means "as claimed"
(the claimed-better arm has the better value); it is the *median* of the
paired differences over common-random-number seeds, with a seeded paired
bootstrap percentile interval at level ``1 - alpha``.  A cell is *refuted*
when the data exclude the claim (interval entirely below ``min_effect``;
the reverse one-sided share test significant; the interval entirely outside a
``within`` band), and *reachable* when the sample is large enough for the
test to reach ``alpha`` at all.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
import scikit_posthocs as sp
from scipy import stats
from statsmodels.stats.multitest import multipletests

BOOTSTRAP_RESAMPLES = 2000
BOOTSTRAP_SEED = 2025
"""The bootstrap is seeded, so a verdict is reproducible bit for bit."""


@dataclass
class Cell:
    """The judgement of one cell of a claim.

    Attributes
    ----------
    label : str
        What was compared, e.g. ``"a > b on qu2025_step/ballast"``.
    effect, low, high : float
        Point estimate and interval (in the metric's unit, oriented as claimed).
    p : float or None
        One-sided p-value of the claim in this cell (``None``: deterministic).
    n : int
        Number of paired observations (seeds, or blocks for a ranking).
    holds : bool
        The point estimate is at least the effect that matters.
    refuted : bool
        The data exclude the claim in this cell.
    reachable : bool
        The sample size allows ``p < alpha`` at all.
    """

    label: str
    effect: float
    low: float
    high: float
    p: float | None
    n: int
    holds: bool
    refuted: bool
    reachable: bool


def holm(pvalues: list[float]) -> np.ndarray:
    """Holm step-down adjusted p-values (statsmodels ``multipletests(method="holm")``)."""
    if len(pvalues) == 0:
        return np.array([])
    return multipletests(np.asarray(pvalues, float), method="holm")[1]


def _median_interval(samples: tuple[np.ndarray, ...], statistic, alpha: float,
                     paired: bool) -> tuple[float, float]:
    """Seeded percentile bootstrap interval of ``statistic`` (degenerate samples: a point)."""
    point = float(statistic(*samples, axis=-1))
    if samples[0].size < 2:
        return point, point
    with np.errstate(invalid="ignore"):  # infinite values (diverged runs) give an infinite standard error
        res = stats.bootstrap(samples, statistic, paired=paired, vectorized=True, confidence_level=1 - alpha,
                              n_resamples=BOOTSTRAP_RESAMPLES, method="percentile",
                              rng=np.random.default_rng(BOOTSTRAP_SEED))
    return float(res.confidence_interval.low), float(res.confidence_interval.high)


def orient(values: np.ndarray, direction: str) -> np.ndarray:
    """Values as "lower is better" (negated when higher is better)."""
    return np.asarray(values, float) if direction == "lower" else -np.asarray(values, float)


def improvement(better: np.ndarray, worse: np.ndarray, direction: str) -> np.ndarray:
    """Paired improvement of the claimed-better arm, positive as claimed.

    Both infinite (both runs diverged) counts as a tie.
    """
    with np.errstate(invalid="ignore"):
        d = orient(worse, direction) - orient(better, direction)
    return np.where(np.isnan(d), 0.0, d)


def _median_diff(worse, better, axis=-1):
    with np.errstate(invalid="ignore"):
        d = worse - better
    return np.median(np.where(np.isnan(d), 0.0, d), axis=axis)


def one_sided_p(d: np.ndarray, test: str) -> float:
    """p-value of "the paired improvement ``d`` is positive": Wilcoxon signed-rank or sign test.

    Zero differences (ties) are dropped, as in the sign test; no non-zero
    difference gives ``p = 1``.
    """
    nonzero = d[d != 0]
    if nonzero.size == 0:
        return 1.0
    if test == "sign":
        k = int((nonzero > 0).sum())
        return float(stats.binomtest(k, nonzero.size, 0.5, alternative="greater").pvalue)
    return float(stats.wilcoxon(nonzero, alternative="greater").pvalue)


def smallest_p(n: int) -> float:
    """The smallest one-sided p-value a signed-rank or sign test can give with ``n`` pairs (``0.5**n``)."""
    return 0.5 ** n


def _paired_interval(better: np.ndarray, worse: np.ndarray, direction: str,
                     alpha: float) -> tuple[float, float]:
    """Bootstrap interval of the median paired improvement (see :func:`improvement`)."""
    ob, ow = orient(better, direction), orient(worse, direction)
    return _median_interval((ow, ob), _median_diff, alpha, paired=True)


def paired_cell(label: str, better: np.ndarray, worse: np.ndarray, direction: str, test: str,
                alpha: float, min_effect: float) -> Cell:
    """One pair on one scenario: paired test across seeds (or a plain inequality, ``test="inequality"``)."""
    d = improvement(better, worse, direction)
    effect = float(np.median(d))
    if test == "inequality":
        return Cell(label, effect, effect, effect, None, d.size, effect >= min_effect,
                    effect < min_effect, True)
    low, high = _paired_interval(better, worse, direction, alpha)
    return Cell(label, effect, low, high, one_sided_p(d, test), d.size, effect >= min_effect,
                high < min_effect, smallest_p(d.size) < alpha)


def share_cell(label: str, hits: np.ndarray, direction: str, threshold: float, alpha: float,
               min_effect: float) -> Cell:
    """Share of runs with a property against ``threshold`` (one-sided exact binomial test).

    ``direction="higher"``: the claim is "more than ``threshold`` of the runs";
    ``"lower"``: "fewer than".  The interval is Clopper-Pearson at ``1 - alpha``.
    """
    hits = np.asarray(hits, bool)
    n, k = hits.size, int(hits.sum())
    claim, reverse = ("greater", "less") if direction == "higher" else ("less", "greater")
    res = stats.binomtest(k, n, threshold, alternative=claim)
    ci = stats.binomtest(k, n, threshold).proportion_ci(confidence_level=1 - alpha, method="exact")
    share = k / n
    holds = share >= threshold + min_effect if direction == "higher" else share <= threshold - min_effect
    refuted = stats.binomtest(k, n, threshold, alternative=reverse).pvalue < alpha
    best = threshold ** n if direction == "higher" else (1 - threshold) ** n
    return Cell(label, share, float(ci.low), float(ci.high), float(res.pvalue), n, bool(holds),
                bool(refuted), best < alpha)


def within_cell(label: str, x: np.ndarray, target: float, tolerance: float, alpha: float) -> Cell:
    """``x`` lies within ``target ± tolerance``: two one-sided signed-rank tests (TOST).

    The effect is ``median(x) - target`` with a seeded bootstrap interval;
    refuted when the interval lies entirely outside the band.
    """
    x = np.asarray(x, float)
    p = max(one_sided_p(x - (target - tolerance), "wilcoxon"),
            one_sided_p(target + tolerance - x, "wilcoxon"))
    effect = float(np.median(x) - target)
    low, high = _median_interval((x,), np.median, alpha, paired=False)
    low, high = low - target, high - target
    return Cell(label, effect, low, high, p, x.size, abs(effect) <= tolerance,
                low > tolerance or high < -tolerance, smallest_p(x.size) < alpha)


@dataclass
class Ranking:
    """A Friedman ranking of several arms over blocks, with its post-hoc comparison."""

    p: float
    statistic: float
    mean_ranks: pd.Series
    posthoc: pd.DataFrame
    blocks: int
    smallest_p: float


def friedman(data: pd.DataFrame, direction: str, posthoc: str = "conover") -> Ranking:
    """Friedman test over blocks (rows: seeds × scenarios × plants) of arms (columns).

    Rank 1 is the best arm.  ``posthoc``: scikit-posthocs Conover (Holm-adjusted)
    or Nemenyi.  ``smallest_p`` is the p-value of a perfectly concordant
    ranking with this many blocks: with fewer blocks than it takes to go below
    alpha, the ranking is inconclusive whatever the data.
    """
    values = orient(data.to_numpy(float), direction)
    values = np.where(np.isnan(values), np.inf, values)
    oriented = pd.DataFrame(values, columns=data.columns)
    n, k = values.shape
    ranks = pd.Series(stats.rankdata(values, axis=1).mean(axis=0), index=data.columns)
    if np.all(values == values[:, :1]):
        stat, p = 0.0, 1.0
        ph = pd.DataFrame(1.0, index=data.columns, columns=data.columns)
    else:
        stat, p = stats.friedmanchisquare(*values.T)
        with np.errstate(divide="ignore", invalid="ignore"):  # perfectly concordant ranks: t = inf, p = 0
            ph = (sp.posthoc_conover_friedman(oriented, p_adjust="holm") if posthoc == "conover"
                  else sp.posthoc_nemenyi_friedman(oriented))
    best = float(stats.chi2.sf(n * (k - 1), k - 1))
    return Ranking(float(p), float(stat), ranks, ph, n, best)


def ranking_cells(ranking: Ranking, data: pd.DataFrame, pairs: list[tuple[str, str]], direction: str,
                  alpha: float, min_effect: float) -> list[Cell]:
    """One cell per claimed ``(better, worse)`` pair of a ranking.

    The cell's p is the post-hoc p when the mean ranks are in the claimed
    order, else 1; its effect is the median paired improvement over blocks.
    """
    cells = []
    reachable = ranking.smallest_p < alpha
    for better, worse in pairs:
        xb, xw = data[better].to_numpy(float), data[worse].to_numpy(float)
        d = improvement(xb, xw, direction)
        low, high = _paired_interval(xb, xw, direction, alpha)
        in_order = ranking.mean_ranks[better] < ranking.mean_ranks[worse]
        p = float(ranking.posthoc.loc[better, worse]) if in_order else 1.0
        effect = float(np.median(d))
        cells.append(Cell(f"{better} > {worse}", effect, low, high, p, d.size, effect >= min_effect,
                          high < min_effect, reachable))
    return cells


def case_verdict(cells: list[Cell], p_adjusted: float | None, alpha: float) -> tuple[str, str]:
    """Verdict of a case from its cells and its Holm-adjusted p: ``(verdict, reason)``.

    - ``inconclusive`` when a cell's sample cannot reach ``alpha`` at all;
    - ``fail`` when any cell refutes the claim (deterministic: an inequality fails);
    - ``pass`` when the adjusted p is below ``alpha`` and every cell's effect
      is at least the effect that matters;
    - ``inconclusive`` otherwise.
    """
    short = [c for c in cells if not c.reachable]
    if short:
        return "inconclusive", f"{short[0].n} observations cannot reach alpha = {alpha:g} ({short[0].label})"
    refuted = [c for c in cells if c.refuted]
    if refuted:
        c = refuted[0]
        return "fail", f"refuted by {c.label}: {c.effect:.3g} [{c.low:.3g}, {c.high:.3g}]"
    if p_adjusted is None:
        return "pass", "every inequality holds"
    small = [c for c in cells if not c.holds]
    if p_adjusted < alpha and not small:
        return "pass", f"adjusted p = {p_adjusted:.2g} < {alpha:g}"
    if small:
        c = small[0]
        return "inconclusive", f"effect below the one that matters in {c.label}: {c.effect:.3g}"
    return "inconclusive", f"adjusted p = {p_adjusted:.2g} >= {alpha:g}"
