"""Tracking-effort fronts: Pareto tools, objectives, selection rule, restarts, fallbacks and the report."""

from __future__ import annotations

import dataclasses
import math
import re
import warnings
from pathlib import Path

import numpy as np
import pytest
import yaml

from bench.api import compose_config
from bench.config_check import ConfigError
from bench.gains import SINGLE_COST_DIR, load_tuned, tuned_path
from bench.tune.edges import PHYSICAL_BOUNDS, box_of, decide, edge_rows, edge_side, widened_boxes
from bench.tune.objectives import slew_rate
from bench.tune.pareto import coverage, dominated_by_front, dominates, hypervolume, nondominated
from bench.tune.selection import FRONTS_DIR, front_path, load_front, select
from bench.tune.space import Box, boxes_for

# -- Pareto tools ----------------------------------------------------------------------------------


def test_nondominated_keeps_the_front_once_and_drops_nan_rows():
    p = np.array([[1, 5], [5, 1], [3, 3], [4, 4], [1, 5], [np.nan, 0], [0.5, 9]])
    assert nondominated(p).tolist() == [True, True, True, False, False, False, True]
    # dominated with a tie in one objective: (1, 6) by (1, 5), (7, 2) by (5, 2)
    assert nondominated(np.array([[1, 6], [1, 5], [5, 2], [7, 2]])).tolist() == [False, True, True, False]


def test_hypervolume_of_a_hand_computed_staircase():
    # strips against (10, 10): (10 - 1) x (10 - 5) = 45 and (10 - 5) x (5 - 1) = 20
    assert hypervolume([[1, 5], [5, 1]]) == 65.0
    assert hypervolume([[1, 5], [5, 1], [6, 6], [20, 0.1]]) == 65.0  # dominated and outside points: nothing
    assert hypervolume(np.empty((0, 2))) == 0.0
    # another reference: (10 - 1) x (20 - 5) = 135 and (10 - 5) x (5 - 1) = 20
    assert hypervolume([[1, 5], [5, 1]], reference=(10.0, 20.0)) == 155.0


def test_dominance_and_coverage():
    assert dominates([1, 1], [1, 2]) and not dominates([1, 2], [1, 2]) and not dominates([0, 3], [1, 2])
    front = np.array([[1, 1], [0.5, 3]])
    assert dominated_by_front([2, 3], front) == 2
    assert coverage(front, np.array([[2, 3], [0.1, 0.1]])) == 0.5
    # an equal point does not dominate; NaN neither dominates nor is dominated; an empty front covers nothing
    assert dominated_by_front([1, 1], front) == 0 and dominated_by_front([np.nan, 9], front) == 0
    assert dominated_by_front([2, 3], [[np.nan, 0], [1, 1]]) == 1
    assert coverage(front, np.array([[np.nan, 9], [1, 3], [1, 1]])) == pytest.approx(1 / 3)
    assert coverage(np.empty((0, 2)), np.array([[5, 5]])) == 0.0
    assert np.isnan(coverage(front, np.empty((0, 2))))


# -- objectives --------------------------------------------------------------------------------------


def test_slew_rate_counts_the_step_into_the_window():
    delta = np.array([[0.0, 1.0, 3.0, 3.0]])
    mask = np.array([False, True, True, True])
    # |1 - 0| + |3 - 1| + |3 - 3| = 3 over 3 instants of 0.5 s
    assert slew_rate(delta, mask, 0.5).tolist() == [2.0]


# -- selection rule ----------------------------------------------------------------------------------

def _front(points: list[tuple[float, float]], g: str = "alos", c: str = "adrc") -> dict:
    def point(i: int, f1: float, f2: float) -> dict:
        ev = {"depth_aae_cm": f1 / 2, "slew_deg_s": f2, "ok": 10, "converges": 10,
              "seeds_depth_aae_cm": [f1 / 2] * 10, "seeds_slew_deg_s": [f2] * 10}
        values = {"guidance": {}, "controller": {}}
        for box in boxes_for(g, c):  # inside every box, different per point
            values[box.group][box.name] = float(box.value(np.array(0.3 + 0.1 * i if i < 5 else 0.5)))
        return {**values,
                "tuning": {"f1_depth_aae_cm": f1, "f2_slew_deg_s": f2, "violation": 0.0}, "evaluation": ev}

    paper = point(99, 6.0, 20.0)
    return {"plant": "remus100", "guidance": g, "controller": c,
            "points": [point(i, *p) for i, p in enumerate(points)],
            "paper": {"tuning": paper["tuning"], "evaluation": paper["evaluation"]},
            "restarts": [{"seed": 0, "sims": 10, "hypervolume": 1.0, "front": []},
                         {"seed": 1, "sims": 10, "hypervolume": 3.0, "front": []}],
            "provenance": {"date": "today", "command": "test", "code_version": {}, "budget_simulations": 20,
                           "wall_seconds": 2.0, "simulation_seconds": 1.5}}


POINTS = [(10.0, 0.5), (5.0, 2.0), (2.0, 8.0), (1.0, 30.0)]


@pytest.mark.parametrize(("level", "index", "met"),
                         [(3, 1, True), (1, 0, True), (0.1, 0, False), (100, 3, True), (8.0, 2, True)])
def test_select_least_tracking_error_at_or_below_the_effort_level(level, index, met):
    chosen = select(_front(POINTS), level)
    assert (chosen["index"], chosen["level_met"], chosen["effort_level"]) == (index, met, level)
    assert chosen["controller"]["wc"] == _front(POINTS)["points"][index]["controller"]["wc"]


def test_select_refuses_a_bad_level_and_an_empty_front():
    with pytest.raises(ValueError, match="positive number"):
        select(_front(POINTS), 0)
    with pytest.raises(ValueError, match="front of remus100 alos-adrc has no feasible point"):
        select(_front([]), 3)


def test_a_front_is_data_and_is_checked(tmp_path):
    path = tmp_path / "f.yaml"
    path.write_text("points: []\n")
    with pytest.raises(ValueError, match="must hold the keys"):
        load_front(path)
    with pytest.raises(FileNotFoundError, match="depthbench-tune --fronts"):
        load_front(tmp_path / "missing.yaml")
    path.write_text("points: []\npaper: {}\nprovenance: {}\n")  # exactly the three keys: a front
    assert load_front(path) == {"points": [], "paper": {}, "provenance": {}}


# -- box edges ---------------------------------------------------------------------------------------

def test_edge_rule_widens_within_the_physical_bound_or_calls_the_edge_physical():
    wc, ratio, ki = box_of("controller", "adrc", "wc"), box_of("controller", "adrc", "wo_ratio"), \
        box_of("controller", "pid", "ki")
    assert edge_side(wc, 9.9) == "high" and edge_side(wc, 1.0) is None and edge_side(ratio, 2.0) == "low"
    assert decide("adrc", wc, "high")["decision"] == "physical"
    assert decide("adrc", ratio, "low")["decision"] == "widen"
    assert decide("adrc", ratio, "low")["new_edge"] == 1.0  # a decade down would pass the bound of 1
    assert decide("pid", ki, "low")["new_edge"] == pytest.approx(ki.low / 10)


def test_widening_follows_the_selected_sets_and_happens_once():
    front = _front(POINTS)  # alos-adrc; the 3 deg/s selection is point 1
    front["points"][1]["controller"]["wo_ratio"] = 2.0  # the box's low edge (2 - 20, log)
    front["points"][3]["controller"]["wc"] = 10.0  # high edge of wc, but no level selects point 3
    front["points"][2]["controller"]["wc"] = 10.0  # ... and point 2 (10 deg/s) reaches it: physical
    assert widened_boxes(front, "alos", "adrc") == {"controller.wo_ratio": (1.0, 20.0)}
    rows = {(r["parameter"], r["edge"]): r for r in edge_rows(front, "alos", "adrc")}
    assert rows[("controller.wc", "high")]["decision"] == "physical"
    assert rows[("controller.wc", "high")]["points_at_edge"] == 2
    # the re-run searched wo_ratio in 1 - 20; a point at 1 is at the (physical) edge of that box
    front["provenance"]["search_boxes"] = {"controller.wo_ratio": [1.0, 20.0, "log"]}
    front["provenance"]["widened"] = {"controller.wo_ratio": {"from": [2.0, 20.0], "to": [1.0, 20.0]}}
    assert widened_boxes(front, "alos", "adrc") == {}
    assert "controller.wo_ratio" not in {r["parameter"] for r in edge_rows(front, "alos", "adrc")}
    front["points"][1]["controller"]["wo_ratio"] = 1.0
    row = next(r for r in edge_rows(front, "alos", "adrc") if r["parameter"] == "controller.wo_ratio")
    assert (row["edge"], row["box_edge"], row["decision"]) == ("low", 1.0, "widened once")



def test_edge_rule_by_hand_on_constructed_boxes():
    linear = Box("controller", "kp", 50.0, 150.0, False, "rad/rad", "a constructed linear box")
    # 2 % of the range from either edge, exactly, is at that edge
    sides = [edge_side(linear, v) for v in (52.0, 148.0, 100.0)]
    assert sides == ["low", "high", None]
    # a linear box widens by a fifth of its range: 50 - 20 and 150 + 20 (PD's kp is bounded by 0 and inf)
    assert decide("pd", linear, "low")["new_edge"] == 30.0
    assert decide("pd", linear, "high")["new_edge"] == 170.0
    # a log box by a decade, up or down, up to the physical bound; an edge at the bound is physical
    ratio = box_of("controller", "adrc", "wo_ratio")  # 2 - 20, bound (1, inf)
    reason = PHYSICAL_BOUNDS[("adrc", "wo_ratio")][2]
    assert decide("adrc", ratio, "high") == {"decision": "widen", "new_edge": 200.0, "reason": reason}
    at_bound = dataclasses.replace(ratio, low=1.0)
    assert decide("adrc", at_bound, "low") == {"decision": "physical", "new_edge": 1.0, "reason": reason}
    wc = box_of("controller", "adrc", "wc")  # 0.1 - 10, bound (0, 10)
    assert decide("adrc", wc, "high") == {"decision": "physical", "new_edge": 10.0,
                                          "reason": PHYSICAL_BOUNDS[("adrc", "wc")][2]}


def test_edge_rows_by_hand():
    front = _front(POINTS)  # alos-adrc; the levels 1, 3 and 10 deg/s select points 0, 1 and 2
    front["points"][1]["controller"]["wo_ratio"] = 20.0  # high edge, selected at 3 deg/s
    front["points"][1]["guidance"]["gamma"] = 1.0  # high edge of the guidance's gamma ...
    front["points"][2]["guidance"]["gamma"] = 1.0  # ... also selected at 10 deg/s
    front["points"][3]["controller"]["wc"] = 0.1  # low edge, on a point no level selects
    rows = {(r["parameter"], r["edge"]): r for r in edge_rows(front, "alos", "adrc")}
    assert set(rows) == {("controller.wo_ratio", "high"), ("guidance.gamma", "high"),
                         ("controller.wc", "low")}
    assert rows[("controller.wo_ratio", "high")] == {
        "parameter": "controller.wo_ratio", "edge": "high", "box_edge": 20.0, "points_at_edge": 1,
        "points": 4, "selected_at_levels": "3", "decision": "widen", "new_edge": 200.0,
        "reason": PHYSICAL_BOUNDS[("adrc", "wo_ratio")][2]}
    gamma = rows[("guidance.gamma", "high")]
    assert (gamma["selected_at_levels"], gamma["points_at_edge"], gamma["new_edge"]) == ("3 10", 2, 10.0)
    unselected = rows[("controller.wc", "low")]
    assert {k: unselected[k] for k in ("selected_at_levels", "decision", "new_edge", "reason")} == {
        "selected_at_levels": "", "decision": "", "new_edge": None, "reason": "no selected set at this edge"}
    assert widened_boxes(front, "alos", "adrc") == {"controller.wo_ratio": (2.0, 200.0),
                                                    "guidance.gamma": (1e-4, 10.0)}
    front["provenance"]["widened"] = {"controller.wo_ratio": {"from": [2.0, 20.0], "to": [2.0, 200.0]}}
    once = next(r for r in edge_rows(front, "alos", "adrc") if r["parameter"] == "controller.wo_ratio")
    assert {k: once[k] for k in ("decision", "new_edge", "reason")} == {
        "decision": "widened once", "new_edge": None,
        "reason": "the rule widens once; this front was searched in widened boxes"}


# the rows of docs/tuning.md's "Physical bounds of the edge rule" (fixed before any front was seen)
DOCUMENTED_BOUNDS = [
    [("proposed", "tf")],
    [(law, "lookahead") for law in ("proposed", "los", "ilos", "alos")],
    [("ilos", "kappa"), ("alos", "gamma"), ("proposed", "sigma"), ("pd", "kp"), ("pd", "kd"), ("pid", "kp"),
     ("pid", "ki"), ("pid", "kd"), ("tsmc", "beta"), ("tsmc", "k"), ("tsmc", "phi")],
    [("proposed", "tc")],
    [("adrc", "wc")],
    [("adrc", "wo_ratio")],
]


def _bounds(text: str) -> tuple[float, float]:
    """``"0.5 - 120 s"``, ``"> 0"``, ``"<= 10 rad/s"``, ``">= 1"`` as (low, high)."""
    number = r"([0-9.]+)"
    if m := re.fullmatch(rf"{number} - {number}.*", text):
        return float(m[1]), float(m[2])
    if m := re.fullmatch(rf"<= {number}.*", text):
        return 0.0, float(m[1])
    m = re.fullmatch(rf">=? {number}.*", text)
    return float(m[1]), math.inf


def test_physical_bounds_are_the_documented_ones():
    docs = (Path(__file__).resolve().parents[1] / "docs" / "tuning.md").read_text()
    table = docs.split("### Physical bounds of the edge rule")[1].split("###")[0]
    cells = [line.split("|")[2].strip() for line in table.splitlines() if line.startswith("| ")][1:]
    assert len(cells) == len(DOCUMENTED_BOUNDS)
    documented = {key: _bounds(cell) for cell, keys in zip(cells, DOCUMENTED_BOUNDS) for key in keys}
    assert {key: bound[:2] for key, bound in PHYSICAL_BOUNDS.items()} == documented

# -- restarts ----------------------------------------------------------------------------------------

@pytest.mark.slow
def test_restarts_in_lock_step_equal_a_restart_alone():
    from bench.tune.moo import run_restarts
    from bench.tune.search import TUNING_SCENARIO, Problem

    def problem() -> Problem:
        return Problem.from_config("remus100", "los", "pd", TUNING_SCENARIO)

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        both = run_restarts(problem(), (0, 1), population=6, generations=2)
        alone = run_restarts(problem(), (1,), population=6, generations=2)
    assert both[1].sims == alone[0].sims == 2 * 6 * 2
    for a, b in zip(both[1].evaluated, alone[0].evaluated, strict=True):
        assert np.array_equal(a.u, b.u) and np.array_equal(a.scores, b.scores, equal_nan=True)
    assert not np.array_equal(both[0].evaluated[0].u, both[1].evaluated[0].u)  # the seeds differ


# -- gains=tuned -------------------------------------------------------------------------------------

def test_tuned_effort_needs_gains_tuned_and_a_number():
    with pytest.raises(ConfigError, match="needs gains=tuned"):
        compose_config(["guidance=alos", "controller=adrc", "tuned_effort=3"])
    with pytest.raises(ConfigError, match="tuned_effort must be a number"):
        compose_config(["gains=tuned", "guidance=alos", "controller=adrc", "tuned_effort=fast"])


def test_tuned_effort_selects_from_the_committed_front():
    front = load_front(front_path("remus100", "proposed", "proposed"))
    for level in (1.0, 10.0):
        point = select(front, level)
        cfg = compose_config(["gains=tuned", "tuned_effort=" + str(level)])
        assert cfg.controller.tc == point["controller"]["tc"] and cfg.guidance.tf == point["guidance"]["tf"]
        assert cfg.gain_set.kind == "front selection" and cfg.gain_set.provenance.effort_level_deg_s == level


def test_every_pair_has_a_labelled_tuned_set():
    from bench.tune.driver import PLANTS, matrix_pairs

    for plant in PLANTS:
        for g, c in matrix_pairs():
            data = load_tuned(tuned_path(plant, g, c))
            kind = data["provenance"]["kind"]
            has_front = front_path(plant, g, c).is_file()
            assert kind == ("front selection" if has_front else "single-cost set (fallback: no front)")
            if has_front:
                assert data["controller"] == select(load_front(front_path(plant, g, c)))["controller"]
            else:
                single = load_tuned(tuned_path(plant, g, c, SINGLE_COST_DIR))
                assert data["controller"] == single["controller"]


def test_fallbacks_copy_the_single_cost_set_only_where_no_front_exists(tmp_path):
    from bench.tune.front_run import write_fallbacks

    fronts = tmp_path / "fronts"
    path = front_path("remus100", "alos", "adrc", fronts)
    path.parent.mkdir(parents=True)
    path.write_text(yaml.safe_dump(_front(POINTS)))
    written = write_fallbacks(["remus100"], [("alos", "adrc"), ("alos", "pd")], fronts, tmp_path / "tuned")
    assert [p.name for p in written] == ["alos-pd.yaml"]
    data = load_tuned(written[0])
    assert data["provenance"]["kind"] == "single-cost set (fallback: no front)"
    single = load_tuned(tuned_path("remus100", "alos", "pd", SINGLE_COST_DIR))
    assert data["controller"] == single["controller"]


# -- report ------------------------------------------------------------------------------------------

def test_report_of_a_constructed_front(tmp_path):
    from bench.report.fronts import write_report

    fronts = tmp_path / "fronts"
    path = front_path("remus100", "alos", "adrc", fronts)
    path.parent.mkdir(parents=True)
    path.write_text(yaml.safe_dump(_front(POINTS)))
    other = front_path("remus100", "los", "pd", fronts)
    other.write_text(yaml.safe_dump(_front([(1.0, 0.4)], "los", "pd")))
    md = write_report(fronts, tmp_path / "out")
    import pandas as pd

    hv = pd.read_csv(tmp_path / "out" / "hypervolume.csv").set_index("controller").loc["adrc"]
    # tuning points inside (10, 10): (5, 2) and (2, 8): (10-5)(10-2) + (10-2)(2-... ) -> sweep by f1:
    # (2, 8): 8 x 2 = 16; (5, 2): 5 x 6 = 30; total 46
    assert hv.hv_tuning == 46.0 and (hv.hv_restart_min, hv.hv_restart_max) == (1.0, 3.0)
    # evaluation points (f1 / 2, f2): (5, 0.5), (2.5, 2), (1, 8), (0.5, 30): 9 x 2 + 7.5 x 6 + 5 x 1.5 = 70.5
    assert hv.hv_eval_mean == 70.5
    assert hv.paper_dominated_by_tuning == 2  # (6, 20) is dominated by (5, 2) and (2, 8)
    matched = pd.read_csv(tmp_path / "out" / "matched_effort.csv")
    adrc = matched[matched.controller == "adrc"]
    assert adrc.set_index("effort_level")["front_index"].to_dict() == {1.0: 0, 3.0: 1, 10.0: 2}
    assert "| alos-adrc | <= 3 deg/s | 2 | 2.5 |" in md["matched_remus100"]
    assert (tmp_path / "out" / "fronts_remus100.png").stat().st_size > 10_000
    dom = pd.read_csv(tmp_path / "out" / "dominance.csv").set_index("controller")
    # (1, 0.4) dominates all four alos-adrc points; none of them dominates it
    assert dom.loc["adrc", "dominated_share"] == 1.0 and dom.loc["adrc", "most_dominating_pair"] == "los-pd"
    assert dom.loc["pd", "dominated_share"] == 0.0


def test_committed_front_files_are_where_the_selection_looks():
    assert FRONTS_DIR == Path(__file__).resolve().parents[1] / "conf" / "gains" / "fronts"


REPORT_TABLES = ("status", "matched_remus100", "matched_qu_prototype", "hypervolume", "edges", "timing")


def test_committed_report_is_the_committed_fronts_report(tmp_path):
    """results/reference/fronts/ is what python -m bench.report.fronts makes of conf/gains/fronts/ now."""
    from bench.report.fronts import OUT, write_report

    root = Path(__file__).resolve().parents[1]
    md = write_report(FRONTS_DIR, tmp_path, figures=False)  # the figures: the constructed front's test
    assert not list(tmp_path.glob("*.png"))
    for name in REPORT_TABLES:
        assert (root / OUT / f"{name}.md").read_text() == md[name] + "\n", name


@pytest.mark.parametrize("name", REPORT_TABLES)
def test_docs_hold_the_fronts_tables(name):
    from bench.report.fronts import OUT

    root = Path(__file__).resolve().parents[1]
    docs = (root / "docs" / "tuning.md").read_text()
    table = (root / OUT / f"{name}.md").read_text().strip()
    assert f"<!-- fronts:{name} -->\n{table}\n<!-- /fronts:{name} -->" in docs


def test_update_docs_replaces_only_between_markers_and_is_idempotent(tmp_path):
    from bench.report.fronts import update_docs

    doc = tmp_path / "d.md"
    doc.write_text("a\n<!-- fronts:t -->\n<!-- /fronts:t -->\nb\n"
                   "<!-- fronts:u -->\nold\n<!-- /fronts:u -->\n")
    assert update_docs(doc, {"t": "| x |", "u": "new", "v": "none"}) == ["t", "u"]
    once = doc.read_text()
    assert once == ("a\n<!-- fronts:t -->\n| x |\n<!-- /fronts:t -->\nb\n"
                    "<!-- fronts:u -->\nnew\n<!-- /fronts:u -->\n")
    update_docs(doc, {"t": "| x |", "u": "new"})
    assert doc.read_text() == once


def test_a_frozen_front_point_is_reproduced():
    """The tuning objectives recorded for a front point are what the current engine gives (5 digits)."""
    from bench.tune.objectives import SIGNALS, tuning_scores
    from bench.tune.search import TUNING_SCENARIO, Problem

    front = load_front(front_path("remus100", "proposed", "pd"))
    point = front["points"][len(front["points"]) // 2]
    problem = Problem.from_config("remus100", "proposed", "pd", TUNING_SCENARIO)
    values = {g: {k: np.array([v]) for k, v in point[g].items()} for g in ("guidance", "controller")}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        scores = problem.run(values, 1, tuning_scores, SIGNALS)[0]
    f = scores[:, :2].mean(axis=0)
    assert float(f"{f[0]:.5g}") == point["tuning"]["f1_depth_aae_cm"]
    assert float(f"{f[1]:.5g}") == point["tuning"]["f2_slew_deg_s"]
    assert scores[:, 2].sum() == 0.0 == point["tuning"]["violation"]


# -- robust tuning over a population --------------------------------------------------------------------

def test_robust_tuning_runs_every_candidate_on_every_tuning_member():
    from bench.tune.objectives import SIGNALS, tuning_scores
    from bench.tune.search import ROBUST_FIRST_MEMBER, TUNING_SCENARIO, Problem

    nominal = Problem.from_config("remus100", "los", "pd", TUNING_SCENARIO)
    one = Problem.from_config("remus100", "los", "pd", TUNING_SCENARIO, robust=("none", 1))
    two = Problem.from_config("remus100", "los", "pd", TUNING_SCENARIO, robust=("uniform10", 2))
    assert one.robust["members"] == [ROBUST_FIRST_MEMBER] and two.seeds == (1000, 1001, 1000, 1001)
    assert two.vehicles[0] is two.vehicles[1] and two.vehicles[1] != two.vehicles[2]
    paper = {"guidance": {}, "controller": {}}
    base = nominal.run(paper, 1, tuning_scores, SIGNALS)
    assert one.run(paper, 1, tuning_scores, SIGNALS).tolist() == base.tolist()  # the nominal member
    drawn = two.run(paper, 1, tuning_scores, SIGNALS)
    assert drawn.shape == (1, 4, 3) and not np.array_equal(drawn[0, :2], base[0])
    with pytest.raises(ValueError, match="positive integer"):
        Problem.from_config("remus100", "los", "pd", TUNING_SCENARIO, robust=("uniform10", 0))
