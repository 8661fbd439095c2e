"""The statistics of claims on synthetic member values: the four verdicts, Holm, Friedman, cliques."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest
from statsmodels.stats.multitest import multipletests

from bench.claims import stats


def _pair(n: int, shift: float, noise: float = 0.1, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """``better`` and ``worse`` member values: worse = better + shift + noise (lower is better)."""
    rng = np.random.default_rng(seed)
    better = rng.normal(5.0, 1.0, n)
    return better, better + shift + rng.normal(0.0, noise, n)


def case(cells, alpha=0.05):
    return stats.verdict(stats.case_pvalues(cells), alpha)


def test_holm_by_hand_and_against_statsmodels():
    np.testing.assert_allclose(stats.holm([0.01, 0.04, 0.03]), [0.03, 0.06, 0.06])
    np.testing.assert_allclose(stats.holm([0.04, 0.01]), [0.04, 0.02])  # the order given is kept
    np.testing.assert_allclose(stats.holm([0.01, 0.02, 0.011]), [0.03, 0.03, 0.03])  # the running maximum
    np.testing.assert_allclose(stats.holm([0.02, 0.5, 0.02]), [0.06, 0.5, 0.06])  # ties
    np.testing.assert_allclose(stats.holm([0.6, 0.7]), [1.0, 1.0])  # capped at 1 (1.2 and 0.7)
    np.testing.assert_allclose(stats.holm([0.2]), [0.2])
    rng = np.random.default_rng(1)
    for size in (2, 3, 12, 40):
        p = rng.uniform(0, 0.3, size)
        np.testing.assert_allclose(stats.holm(p), multipletests(p, method="holm")[1], rtol=0, atol=1e-15)
    assert stats.holm([]).size == 0


def test_the_one_rule_orders_refuted_pass_negligible():
    assert stats.verdict({"refuted": 0.01, "pass": 0.01, "negligible": 0.01}, 0.05) == "refuted"
    assert stats.verdict({"refuted": 0.05, "pass": 0.049, "negligible": 0.01}, 0.05) == "pass"
    assert stats.verdict({"refuted": 0.5, "pass": 0.5, "negligible": 0.049}, 0.05) == "negligible"
    assert stats.verdict({"refuted": 0.05, "pass": 0.05, "negligible": 0.05}, 0.05) == "inconclusive"


def test_shifted_pvalues_by_hand():
    # eight members all improving by 2 with min_effect 1: every d - 1 > 0 -> 0.5**8 exactly
    p = stats.shifted_pvalues(np.full(8, 2.0), 1.0, "sign")
    assert p["pass"] == pytest.approx(0.5 ** 8) and p["refuted"] == 1.0 and p["negligible"] == 1.0
    p = stats.shifted_pvalues(np.full(8, -2.0), 1.0, "wilcoxon")
    assert p["refuted"] == pytest.approx(0.5 ** 8) and p["pass"] == 1.0
    p = stats.shifted_pvalues(np.full(8, 0.25), 1.0, "sign")  # inside (-1, 1): both TOST halves 0.5**8
    assert p["negligible"] == pytest.approx(0.5 ** 8) and p["pass"] == 1.0 and p["refuted"] == 1.0
    assert stats.shifted_pvalues(np.zeros(8), 0.0, "sign") == {"pass": 1.0, "refuted": 1.0, "negligible": 1.0}
    assert stats.smallest_p(8) == 0.5 ** 8


def test_one_sided_p_drops_ties_and_handles_infinite_members():
    assert stats.one_sided_p(np.zeros(5), "wilcoxon") == 1.0
    assert stats.one_sided_p(np.array([0.0, 0.0, 1.0, 2.0, 3.0]), "sign") == pytest.approx(0.125)
    assert stats.one_sided_p(np.array([np.inf, 1.0, 2.0]), "wilcoxon") == pytest.approx(0.125)  # sign test


def test_deterministic_inequality_by_member():
    def kinds(d, m=1.0):
        return stats.verdict(stats.shifted_pvalues(np.asarray(d, float), m, "inequality"), 0.05)

    assert kinds([1.0, 3.0]) == "pass"            # every member by at least min_effect
    assert kinds([1.0, -1.0]) == "refuted"        # one member worse by min_effect
    assert kinds([0.0, 0.5, -0.9]) == "negligible"
    assert kinds([0.5, 2.0]) == "inconclusive"
    assert kinds([0.0], m=0.0) == "inconclusive"  # a tie never passes nor refutes
    assert kinds([]) == "inconclusive"              # no member left to judge: no verdict
    empty = stats.shifted_pvalues(np.array([]), 1.0, "wilcoxon")
    assert empty == {"pass": 1.0, "refuted": 1.0, "negligible": 1.0}


@pytest.mark.parametrize("test", ["wilcoxon", "sign"])
def test_too_few_members_cannot_reach_a_verdict(test):
    better, worse = _pair(4, shift=2.0)  # a perfect improvement, but 0.5**4 > 0.05
    assert case([stats.paired_cell("a", better, worse, "lower", test, 0.05, 0.5)]) == "inconclusive"
    assert case([stats.paired_cell("a", worse, better, "lower", test, 0.05, 0.5)]) == "inconclusive"
    better, worse = _pair(8, shift=2.0)
    assert case([stats.paired_cell("a", better, worse, "lower", test, 0.05, 0.5)]) == "pass"
    assert case([stats.paired_cell("a", worse, better, "lower", test, 0.05, 0.5)]) == "refuted"


def test_negligible_is_a_true_but_small_effect_not_a_reversal():
    tiny = stats.paired_cell("a", *_pair(20, shift=0.1, noise=0.01), "lower", "wilcoxon", 0.05, 0.5)
    assert tiny.p["negligible"] < 1e-4 and case([tiny]) == "negligible"
    assert tiny.effect > 0  # better, by less than what matters


def test_noisy_effect_is_inconclusive_and_interval_is_seeded():
    better, worse = _pair(10, shift=0.3, noise=1.0, seed=4)
    a = stats.paired_cell("a", better, worse, "lower", "wilcoxon", 0.05, 0.2)
    b = stats.paired_cell("a", better, worse, "lower", "wilcoxon", 0.05, 0.2)
    assert case([a]) == "inconclusive" and (a.low, a.high) == (b.low, b.high) and a.low < a.effect < a.high


def test_direction_higher_flips_the_sign():
    better, worse = _pair(20, shift=1.0)
    lower = stats.paired_cell("a", better, worse, "lower", "wilcoxon", 0.05, 0.5)
    higher = stats.paired_cell("a", worse, better, "higher", "wilcoxon", 0.05, 0.5)
    assert lower.effect == pytest.approx(higher.effect) and lower.effect > 0.5


def test_case_combines_cells():
    good = stats.Cell("good", 1, 1, 1, 8, {"pass": 0.01, "refuted": 1.0, "negligible": 1.0})
    small = stats.Cell("small", 0, 0, 0, 8, {"pass": 0.9, "refuted": 0.9, "negligible": 0.02})
    bad = stats.Cell("bad", -1, -1, -1, 8, {"pass": 1.0, "refuted": 0.01, "negligible": 1.0})
    assert stats.case_pvalues([good, good]) == {"pass": 0.01, "refuted": 1.0, "negligible": 1.0}
    assert stats.case_pvalues([good, small]) == {"pass": 0.9, "refuted": 1.0, "negligible": 0.04}
    assert stats.case_pvalues([good, bad, small])["refuted"] == pytest.approx(0.03)
    assert case([good, small]) == "negligible" and case([good, bad]) == "refuted"
    assert stats.case_pvalues([]) == {"refuted": 1.0, "pass": 1.0, "negligible": 1.0}


def test_diverged_members_are_worst_and_both_diverged_tie():
    both = np.full(3, np.inf)
    assert stats.improvement(both, both, "lower").tolist() == [0.0] * 3
    assert stats.improvement(np.array([1.0]), np.array([np.inf]), "lower")[0] == np.inf


def test_share_over_members():
    assert case([stats.share_cell("s", np.ones(8), "higher", 0.5, 0.05, 0.0)]) == "pass"
    assert case([stats.share_cell("s", np.zeros(8), "higher", 0.5, 0.05, 0.0)]) == "refuted"
    assert case([stats.share_cell("s", np.ones(8), "lower", 0.5, 0.05, 0.0)]) == "refuted"
    assert case([stats.share_cell("s", np.ones(4), "higher", 0.5, 0.05, 0.0)]) == "inconclusive"
    cell = stats.share_cell("s", np.array([0.9, 0.8, 1.0, 0.7]), "higher", 0.5, 0.05, 0.0)
    assert cell.effect == pytest.approx(0.85) and cell.n == 4


def test_within_band():
    rng = np.random.default_rng(5)
    assert case([stats.within_cell("w", rng.normal(20, 0.5, 10), 20.0, 5.0, 0.05)]) == "pass"
    assert case([stats.within_cell("w", rng.normal(40, 0.5, 10), 20.0, 5.0, 0.05)]) == "refuted"
    assert case([stats.within_cell("w", rng.normal(0, 0.5, 10), 20.0, 5.0, 0.05)]) == "refuted"
    edge = 25.0 + np.linspace(-3.0, 3.0, 15)  # centred on the band edge
    assert case([stats.within_cell("w", edge, 20.0, 5.0, 0.05)]) == "inconclusive"
    assert stats.within_cell("w", np.array([22.0]), 20.0, 5.0, 0.05).effect == 2.0


def test_critical_difference_by_hand():
    # Demsar (2006): q_0.05 for k = 3 is 2.343; CD = 2.343 sqrt(3 * 4 / (6 * 10))
    assert stats.critical_difference(3, 10, 0.05) == pytest.approx(2.343 * math.sqrt(12 / 60), abs=2e-3)
    assert stats.critical_difference(4, 8, 0.05) == pytest.approx(2.569 * math.sqrt(20 / 48), abs=2e-3)


def _ranking(n: int, shifts: list[float], seed: int = 0) -> pd.DataFrame:
    rng = np.random.default_rng(seed)
    base = rng.normal(10, 2, n)
    return pd.DataFrame({f"m{i}": base + s + rng.normal(0, 0.2, n) for i, s in enumerate(shifts)})


def _rank_verdict(frame, pairs, posthoc="conover", min_effect=0.5):
    r = stats.friedman(frame, "lower", posthoc)
    return case(stats.ranking_cells(r, frame, pairs, "lower", 0.05, min_effect))


@pytest.mark.parametrize("posthoc", ["conover", "nemenyi"])
def test_friedman_ranking(posthoc):
    frame = _ranking(12, [0.0, 1.0, 2.0])
    assert _rank_verdict(frame, [("m0", "m1"), ("m0", "m2"), ("m1", "m2")], posthoc) == "pass"
    assert _rank_verdict(frame, [("m2", "m0")], posthoc) == "refuted"
    tie = _ranking(12, [0.0, 0.0, 0.0])
    assert _rank_verdict(tie, [("m0", "m1")], posthoc) in ("inconclusive", "negligible")
    assert _rank_verdict(_ranking(2, [0.0, 1.0, 2.0]), [("m0", "m1")], posthoc) == "inconclusive"


def test_friedman_blocks_and_cliques():
    r = stats.friedman(_ranking(12, [0.0, 5.0, 10.0]), "lower")
    assert r.blocks == 12 and list(r.mean_ranks) == [1.0, 2.0, 3.0]
    assert r.cd == pytest.approx(stats.critical_difference(3, 12, 0.05))
    assert stats.cliques(r, 0.05) == []  # every pair differs
    frame = _ranking(12, [0.0, 0.0, 5.0], seed=2)
    groups = stats.cliques(stats.friedman(frame, "lower"), 0.05)
    assert groups == [sorted(["m0", "m1"], key=lambda m: stats.friedman(frame, "lower").mean_ranks[m])]
    perfect = pd.DataFrame({f"m{i}": np.arange(8.0) + 5 * i for i in range(4)})
    r = stats.friedman(perfect, "lower", "conover")  # Conover's statistic is 0/0 here
    assert r.posthoc.loc["m0", "m3"] == 0.0 and r.posthoc.loc["m0", "m0"] == 1.0
    assert stats.cliques(r, 0.05) == []
    one = stats.friedman(_ranking(1, [0.0, 1.0, 2.0]), "lower")
    assert one.p == 1.0 and one.blocks == 1
