"""The statistics of claims on synthetic data: Holm, bootstrap, verdict rules, Friedman."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from statsmodels.stats.multitest import multipletests

from bench.claims import stats


def _pair(n: int, shift: float, noise: float = 0.1, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """``better`` and ``worse`` paired samples: worse = better + shift + noise (lower is better)."""
    rng = np.random.default_rng(seed)
    better = rng.normal(5.0, 1.0, n)
    return better, better + shift + rng.normal(0.0, noise, n)


def verdict(cells, alpha=0.05):
    ps = [c.p for c in cells if c.p is not None]
    return stats.case_verdict(cells, max(ps) if ps else None, alpha)[0]


def test_holm_by_hand_and_against_statsmodels():
    # sorted 0.01, 0.03, 0.04 -> 3 * 0.01, 2 * 0.03, max(0.06, 1 * 0.04): step-down keeps it monotone
    np.testing.assert_allclose(stats.holm([0.01, 0.04, 0.03]), [0.03, 0.06, 0.06])
    p = np.random.default_rng(1).uniform(0, 0.2, 12)
    np.testing.assert_allclose(stats.holm(p), multipletests(p, method="holm")[1])
    assert stats.holm([]).size == 0


def test_bootstrap_interval_covers_the_shift_and_is_reproducible():
    better, worse = _pair(30, shift=0.8, noise=0.2)
    a = stats.paired_cell("a", better, worse, "lower", "wilcoxon", 0.05, 0.1)
    b = stats.paired_cell("a", better, worse, "lower", "wilcoxon", 0.05, 0.1)
    assert a.low < 0.8 < a.high and a.low < a.effect < a.high
    assert (a.low, a.high) == (b.low, b.high)  # seeded
    wide = stats.paired_cell("a", better, worse + np.random.default_rng(3).normal(0, 1, 30), "lower",
                             "wilcoxon", 0.05, 0.1)
    assert wide.high - wide.low > a.high - a.low


def test_direction_higher_flips_the_sign():
    better, worse = _pair(20, shift=1.0)
    lower = stats.paired_cell("a", better, worse, "lower", "wilcoxon", 0.05, 0.5)
    higher = stats.paired_cell("a", worse, better, "higher", "wilcoxon", 0.05, 0.5)
    assert lower.effect == pytest.approx(higher.effect) and lower.effect > 0.5


@pytest.mark.parametrize("test", ["wilcoxon", "sign"])
def test_too_few_seeds_is_inconclusive_never_pass(test):
    better, worse = _pair(4, shift=2.0)  # a perfect improvement, but 0.5**4 > 0.05
    cell = stats.paired_cell("a", better, worse, "lower", test, 0.05, 0.5)
    assert not cell.reachable and verdict([cell]) == "inconclusive"
    reversed_cell = stats.paired_cell("a", worse, better, "lower", test, 0.05, 0.5)
    assert verdict([reversed_cell]) == "inconclusive"  # not even a fail on four pairs
    better, worse = _pair(8, shift=2.0)
    assert verdict([stats.paired_cell("a", better, worse, "lower", test, 0.05, 0.5)]) == "pass"


def test_fail_when_reversed_tied_or_too_small_to_matter():
    better, worse = _pair(20, shift=1.0)
    assert verdict([stats.paired_cell("a", worse, better, "lower", "wilcoxon", 0.05, 0.5)]) == "fail"
    assert verdict([stats.paired_cell("a", better, better, "lower", "wilcoxon", 0.05, 0.5)]) == "fail"
    tiny = stats.paired_cell("a", *_pair(20, shift=0.1, noise=0.01), "lower", "wilcoxon", 0.05, 0.5)
    assert tiny.p < 1e-4 and verdict([tiny]) == "fail"  # significant, but far below the effect that matters


def test_noisy_small_effect_is_inconclusive():
    better, worse = _pair(10, shift=0.3, noise=1.0, seed=4)
    cell = stats.paired_cell("a", better, worse, "lower", "wilcoxon", 0.05, 0.2)
    assert cell.low < 0.2 < cell.high and verdict([cell]) == "inconclusive"


def test_holm_adjusted_p_decides_pass():
    better, worse = _pair(20, shift=1.0)
    cell = stats.paired_cell("a", better, worse, "lower", "wilcoxon", 0.05, 0.5)
    assert stats.case_verdict([cell], 0.01, 0.05)[0] == "pass"
    assert stats.case_verdict([cell], 0.2, 0.05)[0] == "inconclusive"


def test_all_cells_must_hold():
    good = stats.paired_cell("good", *_pair(20, shift=1.0), "lower", "wilcoxon", 0.05, 0.5)
    bad = stats.paired_cell("bad", *_pair(20, shift=-1.0), "lower", "wilcoxon", 0.05, 0.5)
    assert verdict([good, bad]) == "fail"
    assert "bad" in stats.case_verdict([good, bad], 0.01, 0.05)[1]


def test_diverged_runs_are_worst_and_both_diverged_tie():
    better, worse = _pair(12, shift=1.0)
    worse[:3] = np.inf
    cell = stats.paired_cell("a", better, worse, "lower", "wilcoxon", 0.05, 0.5)
    assert verdict([cell]) == "pass" and np.isfinite(cell.effect)
    both = np.full(12, np.inf)
    assert stats.improvement(both, both, "lower").tolist() == [0.0] * 12


def test_inequality_is_a_plain_margin():
    def margin(better, worse):
        cell = stats.paired_cell("a", np.array([better]), np.array([worse]), "lower", "inequality", 0.05, 0.5)
        return verdict([cell])

    assert margin(1.0, 2.0) == "pass" and margin(1.0, 1.4) == "fail"


def test_share_test():
    assert verdict([stats.share_cell("s", np.ones(10, bool), "higher", 0.5, 0.05, 0.0)]) == "pass"
    assert verdict([stats.share_cell("s", np.zeros(10, bool), "higher", 0.5, 0.05, 0.0)]) == "fail"
    assert verdict([stats.share_cell("s", np.ones(10, bool), "lower", 0.5, 0.05, 0.0)]) == "fail"
    assert verdict([stats.share_cell("s", np.ones(3, bool), "higher", 0.5, 0.05, 0.0)]) == "inconclusive"
    half = stats.share_cell("s", np.arange(10) % 2 == 0, "higher", 0.5, 0.05, 0.0)
    assert verdict([half]) == "inconclusive" and half.low < 0.5 < half.high


def test_within_band():
    rng = np.random.default_rng(5)
    assert verdict([stats.within_cell("w", rng.normal(20, 0.5, 15), 20.0, 5.0, 0.05)]) == "pass"
    assert verdict([stats.within_cell("w", rng.normal(40, 0.5, 15), 20.0, 5.0, 0.05)]) == "fail"
    edge = 25.0 + np.linspace(-3.0, 3.0, 15)  # centred on the band edge
    assert verdict([stats.within_cell("w", edge, 20.0, 5.0, 0.05)]) == "inconclusive"


def _ranking(n: int, shifts: list[float], seed: int = 0) -> pd.DataFrame:
    rng = np.random.default_rng(seed)
    base = rng.normal(10, 2, n)
    return pd.DataFrame({f"m{i}": base + s + rng.normal(0, 0.2, n) for i, s in enumerate(shifts)})


def _rank_verdict(frame, pairs, posthoc="conover", min_effect=0.5):
    r = stats.friedman(frame, "lower", posthoc)
    cells = stats.ranking_cells(r, frame, pairs, "lower", 0.05, min_effect)
    return stats.case_verdict(cells, max([r.p] + [c.p for c in cells]), 0.05)[0]


@pytest.mark.parametrize("posthoc", ["conover", "nemenyi"])
def test_friedman_ranking(posthoc):
    frame = _ranking(30, [0.0, 1.0, 2.0])
    assert _rank_verdict(frame, [("m0", "m1"), ("m0", "m2"), ("m1", "m2")], posthoc) == "pass"
    assert _rank_verdict(frame, [("m2", "m0")], posthoc) == "fail"
    tie = _ranking(30, [0.0, 0.0, 0.0])
    assert _rank_verdict(tie, [("m0", "m1")], posthoc) in ("inconclusive", "fail")
    assert _rank_verdict(_ranking(2, [0.0, 1.0, 2.0]), [("m0", "m1")], posthoc) == "inconclusive"


def test_friedman_smallest_p_is_perfect_concordance():
    r = stats.friedman(_ranking(12, [0.0, 5.0, 10.0]), "lower")
    assert r.p == pytest.approx(r.smallest_p) and list(r.mean_ranks) == [1.0, 2.0, 3.0]
