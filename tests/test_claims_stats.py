"""The statistics of claims on synthetic member values: the four verdicts, Holm, Friedman, cliques."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest
import scipy.stats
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


def test_sign_and_signed_rank_tests_by_hand():
    # seven of eight members improve; the one that does not has the smallest |d| (rank 1)
    d = np.array([1.0, 2.0, 3.0, -0.5, 4.0, 5.0, 6.0, 7.0])
    assert stats.one_sided_p(d, "sign") == pytest.approx(9 / 256)  # P(K >= 7), K ~ Bin(8, 1/2)
    assert stats.one_sided_p(d, "wilcoxon") == pytest.approx(2 / 256)  # W+ = 35; W+ >= 35: {1..8}, {2..8}
    d[0] = np.inf  # a diverged member: no ranks, so the sign test (signed-rank would give 2/256 again)
    assert stats.one_sided_p(d, "wilcoxon") == pytest.approx(9 / 256)


def test_median_interval_by_hand():
    # two members: the resampled medians are 0, 0.5 and 1 with probabilities 1/4, 1/2, 1/4
    assert stats.median_interval(np.array([0.0, 1.0]), 0.05) == (0.5, 0.0, 1.0)
    assert stats.median_interval(np.full(5, 3.0), 0.05) == (3.0, 3.0, 3.0)  # constant: the value itself
    # three members at alpha 0.2 (a 60 % interval): 7/27 of the resampled medians are 0, 13/27 are 1
    # and 7/27 are 2, so the 20th percentile is 0 and the 80th is 2 (at 1 - 3 alpha they would be 1)
    assert stats.median_interval(np.array([0.0, 1.0, 2.0]), 0.2) == (1.0, 0.0, 2.0)
    assert stats.median_interval(np.array([-2.0]), 0.05) == (-2.0, -2.0, -2.0)
    assert np.isnan(stats.median_interval(np.array([]), 0.05)).all()


def test_the_interval_is_scipys_percentile_bootstrap_with_the_documented_seed():
    d = np.random.default_rng(7).normal(1.0, 2.0, 200)  # even: the medians are fine-grained
    ref = scipy.stats.bootstrap((d,), np.median, confidence_level=0.9, n_resamples=2000, method="percentile",
                                rng=np.random.default_rng(2025)).confidence_interval
    assert stats.median_interval(d, 0.05) == (np.median(d), ref.low, ref.high)


def test_a_cell_without_p_values_or_note_is_inconclusive_and_blank():
    cell = stats.Cell("a > b", 1.0, 0.5, 1.5, 8)
    assert cell.verdict(0.05) == "inconclusive" and cell.note == ""
    x = np.arange(8.0)
    assert stats.paired_cell("a", x, x + 1, "lower", "sign", 0.05, 0.5).note == ""
    assert stats.share_cell("s", x / 8, "higher", 0.5, 0.05, 0.0).note == ""
    assert stats.within_cell("w", x, 3.0, 1.0, 0.05).note == ""


def test_deterministic_inequality_by_member():
    def kinds(d, m=1.0):
        return stats.verdict(stats.shifted_pvalues(np.asarray(d, float), m, "inequality"), 0.05)

    assert kinds([1.0, 3.0]) == "pass"            # every member by at least min_effect
    assert kinds([1.0, -1.0]) == "refuted"        # one member worse by min_effect
    assert kinds([0.0, 0.5, -0.9]) == "negligible"
    assert kinds([0.5, 2.0]) == "inconclusive"
    assert kinds([1.0, 0.5]) == "inconclusive"   # an improvement of exactly min_effect is not negligible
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
    # a sign test over members (a signed-rank test would give 2/256: the one short member is closest)
    cell = stats.share_cell("s", np.array([1.0] * 7 + [0.45]), "higher", 0.5, 0.05, 0.0)
    assert cell.p["pass"] == pytest.approx(9 / 256)


def test_within_band():
    rng = np.random.default_rng(5)
    assert case([stats.within_cell("w", rng.normal(20, 0.5, 10), 20.0, 5.0, 0.05)]) == "pass"
    assert case([stats.within_cell("w", rng.normal(40, 0.5, 10), 20.0, 5.0, 0.05)]) == "refuted"
    assert case([stats.within_cell("w", rng.normal(0, 0.5, 10), 20.0, 5.0, 0.05)]) == "refuted"
    edge = 25.0 + np.linspace(-3.0, 3.0, 15)  # centred on the band edge
    assert case([stats.within_cell("w", edge, 20.0, 5.0, 0.05)]) == "inconclusive"
    assert stats.within_cell("w", np.array([22.0]), 20.0, 5.0, 0.05).effect == 2.0
    # eight distinct members above the band: each one-sided signed-rank p is 1/256, doubled for two sides
    above = stats.within_cell("w", 26.0 + np.arange(8.0), 20.0, 5.0, 0.05)
    assert above.p == {"pass": 1.0, "refuted": pytest.approx(2 / 256), "negligible": 1.0}
    inside = stats.within_cell("w", 20.0 + np.linspace(-1, 1, 8), 20.0, 5.0, 0.05)
    assert inside.p["refuted"] == 1.0  # 2 x 1, capped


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
    assert one.cd == stats.critical_difference(3, 1, 0.05)


def test_friedman_by_hand_and_its_degenerate_cases():
    # two blocks, both ranking m0 < m1 < m2: Q = 12 / (n k (k + 1)) sum R_j^2 - 3 n (k + 1)
    # = 12 / 24 (2^2 + 4^2 + 6^2) - 24 = 4, and chi2(2).sf(4) = exp(-2)
    two = stats.friedman(pd.DataFrame({"m0": [1.0, 5.0], "m1": [2.0, 6.0], "m2": [3.0, 7.0]}), "lower")
    assert two.statistic == pytest.approx(4.0) and two.p == pytest.approx(math.exp(-2))
    # every arm equal in every block: no test, p = 1, nothing separated
    flat = stats.friedman(pd.DataFrame({f"m{i}": np.full(6, 2.0) for i in range(3)}), "lower")
    assert (flat.statistic, flat.p) == (0.0, 1.0) and (flat.posthoc == 1.0).all().all()
    assert flat.mean_ranks.tolist() == [2.0, 2.0, 2.0]
    # perfectly concordant with two arms tied in every block: the tied pair is not separated (Conover's
    # 0/0 read as p = 1), the arm with another mean rank is (p = 0)
    tied = pd.DataFrame({"m0": np.arange(8.0), "m1": np.arange(8.0), "m2": np.arange(8.0) + 5})
    r = stats.friedman(tied, "lower")
    assert r.posthoc.loc["m0", "m1"] == 1.0 and r.posthoc.loc["m0", "m2"] == 0.0


def test_friedman_post_hoc_is_conover_by_default():
    frame = _ranking(12, [0.0, 0.3, 0.6], seed=3)
    default = stats.friedman(frame, "lower").posthoc
    pd.testing.assert_frame_equal(default, stats.friedman(frame, "lower", "conover").posthoc)
    assert not default.equals(stats.friedman(frame, "lower", "nemenyi").posthoc)
    assert 0 < default.loc["m0", "m1"] < 1  # a real p-value where the ranks differ


def _hand_ranking(p: float, ranks: dict[str, float], pvals: dict[tuple[str, str], float]) -> stats.Ranking:
    """A ranking with the given Friedman p, mean ranks and symmetric post-hoc p-values (diagonal 1)."""
    names = list(ranks)
    posthoc = pd.DataFrame(1.0, index=names, columns=names)
    for (a, b), value in pvals.items():
        posthoc.loc[a, b] = posthoc.loc[b, a] = value
    return stats.Ranking(p, 0.0, pd.Series(ranks), posthoc, 8, 1.0)


def test_cliques_of_a_hand_made_ranking():
    ranks = {"d": 4.0, "a": 1.0, "c": 3.0, "b": 2.0}  # in mean-rank order: a, b, c, d
    separated = {("a", "c"): 0.01, ("a", "d"): 0.01, ("b", "d"): 0.01}
    # a-b, b-c and c-d are not separated (p >= alpha; exactly alpha counts as not separated)
    r = _hand_ranking(0.001, ranks, {**separated, ("a", "b"): 0.05, ("b", "c"): 0.5, ("c", "d"): 0.3})
    assert stats.cliques(r, 0.05) == [["a", "b"], ["b", "c"], ["c", "d"]]
    # b, c and d together once b-d is not separated either; a-b stays its own clique
    r = _hand_ranking(0.001, ranks, {**separated, ("a", "b"): 0.2, ("b", "c"): 0.5, ("c", "d"): 0.3,
                                     ("b", "d"): 0.06})
    assert stats.cliques(r, 0.05) == [["a", "b"], ["b", "c", "d"]]
    # only the last two arms
    r = _hand_ranking(0.001, ranks, {**separated, ("a", "b"): 0.01, ("b", "c"): 0.01, ("c", "d"): 0.3})
    assert stats.cliques(r, 0.05) == [["c", "d"]]


def test_ranking_cells_take_the_largest_of_friedman_post_hoc_and_signed_rank():
    # a is better than b in all eight members by 2 (signed-rank p = 1/256 beyond min_effect 1)
    data = pd.DataFrame({"a": np.arange(8.0), "b": np.arange(8.0) + 2.0})

    def cell(p, ranks, posthoc, pair=("a", "b")):
        r = _hand_ranking(p, ranks, {("a", "b"): posthoc})
        return stats.ranking_cells(r, data, [pair], "lower", 0.05, 1.0)[0]

    c = cell(0.3, {"a": 1.0, "b": 2.0}, 0.01)  # the Friedman p decides
    assert c.label == "a > b" and c.p["pass"] == 0.3 and c.p["refuted"] == 1.0
    assert c.note == "mean ranks 1.00 and 2.00, post-hoc p = 0.01"
    c = cell(0.001, {"a": 1.0, "b": 2.0}, 0.2)  # the post-hoc p decides
    assert c.p["pass"] == 0.2 and c.p["refuted"] == 1.0
    c = cell(0.001, {"a": 1.0, "b": 2.0}, 0.001)  # the signed-rank p decides
    assert c.p["pass"] == pytest.approx(1 / 256)
    # equal mean ranks: no order, neither kind can be supported by the post-hoc
    c = cell(0.001, {"a": 1.5, "b": 1.5}, 0.001)
    assert c.p["pass"] == 1.0 and c.p["refuted"] == 1.0
    c = cell(0.001, {"a": 1.5, "b": 1.5}, 0.001, pair=("b", "a"))
    assert c.p["pass"] == 1.0 and c.p["refuted"] == 1.0
    # the claim reversed (b > a): refuted by the largest of the three p-values
    c = cell(0.002, {"a": 1.0, "b": 2.0}, 0.02, pair=("b", "a"))
    assert c.p["refuted"] == 0.02 and c.p["pass"] == 1.0
