"""Claims files: validation (exit 2), expectations (exit 1), the fast tier of qu2025.yaml (exit 0)."""

from __future__ import annotations

import copy
import json
import re
import subprocess
import sys
import time

import numpy as np
import pandas as pd
import pytest
import yaml

import bench
from bench.claims import claims_table, cli, load_claims, stored_table
from bench.claims.configs import gains_available
from bench.claims.schema import FLAG, METRICS, TIME, VALUE, VERDICT, ClaimsFileError

QU2025 = cli.DEFAULT_FILE

# a cheap deterministic claim: one noiseless 40 s run per arm
BASE = {
    "id": "cheap",
    "sentence": "The proposed cascade tracks depth better than ALOS + ADRC.",
    "source": "test",
    "plants": ["remus100"],
    "gains": ["paper"],
    "scenarios": ["qu2025_step/none"],
    "sensors": "ideal",
    "metric": {"signal": "depth", "index": "AAE"},
    "direction": "lower",
    "methods": ["proposed+proposed+proposed", "alos+adrc+proposed"],
    "test": "inequality",
    "alpha": 0.05,
    "min_effect": 0.5,
    "overrides": ["scenario.duration=40", "scenario.final_window=20"],
    "expected": "pass",
}


def write(tmp_path, claims, name="claims.yaml"):
    path = tmp_path / name
    path.write_text(yaml.safe_dump({"seeds": 4, "claims": claims}, sort_keys=False))
    return path


def run_cli(capsys, *args):
    """The command in this process; one worker unless the test says (the workers' own test: at the end)."""
    args = (*args, "--jobs", 1) if "--jobs" not in args else args
    code = cli.main([str(a) for a in args])
    out = capsys.readouterr()
    return code, out.out, out.err


def test_qu2025_is_valid_and_measured():
    spec = load_claims(QU2025)
    assert len(spec.claims) >= 18
    fast = [c for c in spec.claims if c.fast]
    assert {c.test for c in fast} == {"wilcoxon", "sign", "friedman", "inequality", "share", "within"}
    for claim in spec.claims:
        matched = all(g.startswith("tuned@") for g in claim.gains)  # claims at matched effort
        assert set(claim.plants) == {"remus100", "qu_prototype"}
        assert matched or set(claim.gains) == {"paper", "tuned"}
        assert len(claim.expected) == len(claim.gains) * (1 if claim.pool else 2)
        for (plant, gains), verdict in claim.expected.items():
            assert gains.startswith("tuned") or verdict != "pending", (claim.id, plant, gains)
    assert any(all(g.startswith("tuned@") for g in c.gains) for c in spec.claims)


@pytest.mark.filterwarnings("ignore::UserWarning")  # the trim note of REMUS 100
def test_metric_list_matches_bench_metrics():
    _, table = bench.run(seeds=1, disturbance="none", sensors="ideal",
                         overrides=["scenario.duration=20", "scenario.final_window=10"])
    produced = set(zip(table["signal"], table["metric"]))
    for (signal, index), (unit, kind) in METRICS.items():
        if kind in (VALUE, TIME, FLAG):
            assert (signal, index) in produced
            assert set(table[(table.signal == signal) & (table.metric == index)]["unit"]) == {unit}
    verdicts = {i for (s, i), (_, k) in METRICS.items() if k == VERDICT}
    assert set(table["verdict"]) <= verdicts


@pytest.mark.parametrize("change, words", [
    ({"direction": None}, ["'cheap'", "'direction'", "is missing"]),
    ({"metric": {"signal": "depth", "index": "XYZ"}}, ["'cheap'", "'metric'", "depth.XYZ", "depth.AAE"]),
    ({"methods": ["proposed+pdd+proposed", "alos+adrc+proposed"]},
     ["'cheap'", "'methods'", "'pdd'", "['adrc', 'pd'"]),
    ({"methods": ["proposed+pd", "alos+adrc+proposed"]}, ["'methods'", "guidance+controller+estimator"]),
    ({"alpha": 1.5}, ["'cheap'", "'alpha'", "in (0, 0.5)", "1.5"]),
    ({"alpha": 0}, ["'alpha'", "in (0, 0.5)"]),
    ({"alpha": "0.05"}, ["'alpha'", "finite number"]),
    ({"expected": "passes"}, ["'expected'", "'passes'", "inconclusive"]),
    ({"expected": {"remus100/paper": "pass", "remus100/tuned": "fail"}}, ["'expected'", "remus100/tuned"]),
    ({"scenarios": ["qu2025_step/ballasts"]}, ["'scenarios'", "'ballasts'", "ballast"]),
    ({"scenarios": ["suite:nope"]}, ["'scenarios'", "'nope'", "ranking"]),
    ({"plants": ["remus"]}, ["'plants'", "'remus'", "remus100"]),
    ({"test": "friedman", "sensors": "noisy"}, ["'methods'", "three arms"]),
    ({"test": "wilcoxon"}, ["'test'", "sensors: ideal"]),
    ({"min_efect": 1.0}, ["'min_efect'", "not a claims field"]),
    ({"parameter": {"name": "tf", "values": [6]}}, ["'parameter'", "guidance.tf"]),
    ({"methods": ["proposed+proposed+proposed"], "parameter": {"name": "guidance.tff", "values": [6, 10]}},
     ["'cheap'", "'parameter'", "tff"]),
    ({"overrides": ["scenario.durration=40"]}, ["'cheap'", "'overrides'", "durration"]),
    ({"methods": ["proposed+proposed+proposed", []]}, ["'cheap'", "'methods'", "empty list"]),
    ({"methods": ["proposed+proposed+proposed"], "parameter": {"name": "guidance.tf", "values": [6, []]}},
     ["'cheap'", "'parameter'", "empty list"]),
    ({"expected": "fail"}, ["'expected'", "'fail'", "refuted"]),
    ({"scenarios": [{"name": "x", "scenario": "qu2025_step"}]}, ["'scenarios'", "named entry", "overrides"]),
])
def test_malformed_claim_exits_2_naming_claim_and_field(tmp_path, capsys, change, words):
    claim = copy.deepcopy(BASE)
    for key, value in change.items():
        if value is None:
            claim.pop(key)
        else:
            claim[key] = value
    code, out, err = run_cli(capsys, write(tmp_path, [claim]), "--out", tmp_path / "out")
    assert code == 2 and out == ""
    assert len(err.strip().splitlines()) <= 2 + 1  # the "checking" line and one or two lines of error
    for word in words:
        assert word in err
    assert not (tmp_path / "out").exists()


def test_malformed_file_level(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("claims: [\n")
    code, _, err = run_cli(capsys, bad)
    assert code == 2 and "not valid YAML" in err
    code, _, err = run_cli(capsys, tmp_path / "missing.yaml")
    assert code == 2 and "cannot read" in err
    code, _, err = run_cli(capsys, write(tmp_path, [BASE, BASE]))
    assert code == 2 and "'cheap'" in err and "more than one claim" in err
    with pytest.raises(ClaimsFileError, match="non-empty list 'claims'"):
        load_claims(write(tmp_path, []))


def test_bad_usage_exits_2_without_traceback(tmp_path, capsys):
    proc = subprocess.run([sys.executable, "-m", "bench.claims", "--nope"], capture_output=True, text=True,
                          timeout=120)  # the module's entry point, as a command
    assert proc.returncode == 2 and "Traceback" not in proc.stderr and "--nope" in proc.stderr
    code, _, err = run_cli(capsys, write(tmp_path, [dict(BASE, alpha=2)]))
    assert code == 2 and "Traceback" not in err
    assert "claim 'cheap': field 'alpha'" in err


def test_an_out_below_a_file_exits_2_before_simulating(tmp_path, capsys):
    (tmp_path / "a_file").write_text("")
    path = write(tmp_path, [BASE])
    code, _, err = run_cli(capsys, path, "--out", tmp_path / "a_file" / "claims")
    assert code == 2
    assert err == (f"depthbench-claims: error: --out {tmp_path / 'a_file' / 'claims'}: "
                   f"{tmp_path / 'a_file'} is a file, not a folder\n")


def test_wrong_expectation_exits_1_naming_it(tmp_path, capsys):
    code, _, _ = run_cli(capsys, write(tmp_path, [dict(BASE, expected="pass")]), "--out", tmp_path / "a")
    measured = json.loads((tmp_path / "a" / "claims.json").read_text())[0]["verdict"]
    assert measured in ("pass", "refuted", "negligible", "inconclusive")
    assert code == (0 if measured == "pass" else 1)
    wrong = "refuted" if measured != "refuted" else "pass"
    code, _, err = run_cli(capsys, write(tmp_path, [dict(BASE, expected=wrong)]), "--out", tmp_path / "a")
    assert code == 1 and f"cheap on remus100/gains=paper: expected {wrong}, got {measured}" in err
    assert "differ from the expectation" in err
    assert run_cli(capsys, write(tmp_path, [dict(BASE, expected=measured)]), "--out", tmp_path / "a")[0] == 0


def test_record_writes_the_measured_verdicts_and_the_generated_sentence(tmp_path, capsys):
    path = tmp_path / "claims.yaml"
    text = yaml.safe_dump({"seeds": 2, "claims": [dict(BASE, expected={"remus100/paper": "pending"})]},
                          sort_keys=False).replace("expected:", "# why it is what it is\n  expected:")
    path.write_text(text)
    assert run_cli(capsys, path, "--record", "--out", tmp_path / "o")[0] == 0
    (r,) = json.loads((tmp_path / "o" / "claims.json").read_text())
    after = path.read_text()
    assert f"remus100/paper: {r['verdict']}" in after
    sentence = (f"# why it is what it is Measured (full tier, 2 seeds per member, recorded "
                f"{time.strftime('%Y-%m-%d', time.gmtime())} at ")
    assert sentence in after and f"remus100/paper {r['verdict']} ({r['effect_text']}, N = 1)." in after
    before, _, rest = text.partition("# why it is what it is")
    assert after.startswith(before) and after.endswith(rest.replace("pending", r["verdict"]))
    assert run_cli(capsys, path, "--out", tmp_path / "o")[0] == 0
    assert run_cli(capsys, path, "--record", "--fast")[0] == 2


def test_holm_is_per_claim_not_per_file(tmp_path):
    from bench.claims.run import CaseResult, judge

    one = dict(BASE, id="one")
    two = dict(BASE, id="two", plants=["remus100", "qu_prototype"], gains=["paper", "tuned"],
               expected="pending")
    a, b = load_claims(write(tmp_path, [one, two])).claims
    ps = {"pass": 0.01, "refuted": 1.0, "negligible": 1.0}
    alone = [CaseResult(a, "remus100", "paper", "pass", p=dict(ps))]
    judge(alone)
    crowd = [CaseResult(a, "remus100", "paper", "pass", p=dict(ps))]
    crowd += [CaseResult(b, pl, g, "pending", p={"pass": 1.0, "refuted": 1.0, "negligible": 1.0})
              for pl, g in b.cases()]
    judge(crowd)
    assert alone[0].p_adjusted == crowd[0].p_adjusted and crowd[0].verdict == "pass"
    # a claim's own cases are one family; a case not run (fast tier) counts as p = 1
    part = [CaseResult(b, "remus100", "paper", "pending", p=dict(ps))]
    judge(part)
    assert part[0].p_adjusted["pass"] == pytest.approx(0.04)


def test_claims_table_for_reports(tmp_path, capsys):
    frame, markdown = claims_table([write(tmp_path, [BASE])], out=tmp_path, jobs=1)
    assert list(frame["claim"]) == ["cheap"] and frame.loc[0, "verdict"] in ("pass", "refuted", "negligible",
                                                                          "inconclusive")
    assert markdown.startswith("| claim | plant | gains | source says |") and "cheap" in markdown
    run_cli(capsys, write(tmp_path, [BASE]), "--out", tmp_path)
    stored, stored_md = stored_table(tmp_path / "claims.json")
    pd.testing.assert_frame_equal(stored, frame)
    assert stored_md == markdown


def test_fast_tier_of_qu2025(tmp_path, capsys):
    """The CI tier: one claim of each test kind (Friedman among them), judged as in the full tier."""
    code, out, err = run_cli(capsys, "--fast", "--out", tmp_path)  # its wall time: docs/claims.md
    assert code == 0, err
    results = json.loads((tmp_path / "claims_fast.json").read_text())
    full = json.loads((QU2025.parents[2] / "results/reference/claims/claims.json").read_text())
    full = {(r["claim"], r["plant"], r["gains"]): r["verdict"] for r in full}
    assert all(r["verdict"] == full[(r["claim"], r["plant"], r["gains"])] for r in results)
    fast_ids = {c.id for c in load_claims(QU2025).claims if c.fast}
    assert {r["claim"] for r in results} == fast_ids and {r["plant"] for r in results} == {"remus100"}
    tuned = [r for r in results if r["gains"] == "tuned"]
    if not gains_available():
        assert all(r["verdict"] == "skipped" and "'tuned' is not available" in r["reason"] for r in tuned)
    assert "adjusted p" in out and "as expected" in out


def test_pooled_ranking_is_one_case(tmp_path):
    claim = dict(BASE, test="friedman", sensors="noisy", plants=["remus100", "qu_prototype"], pool="plants",
                 methods=["proposed+proposed+proposed", ["alos+adrc+proposed", "proposed+pd+proposed"]],
                 expected={"remus100+qu_prototype/paper": "refuted"})
    (spec,) = load_claims(write(tmp_path, [claim])).claims
    assert spec.cases() == [("remus100+qu_prototype", "paper")]
    with pytest.raises(ClaimsFileError, match="'pool'.*Friedman"):
        load_claims(write(tmp_path, [dict(claim, test="wilcoxon")]))


def test_reference_output_is_current():
    """The committed full-tier output covers every case of qu2025.yaml with today's expectations."""
    reference = json.loads((QU2025.parents[2] / "results/reference/claims/claims.json").read_text())
    recorded = {(r["claim"], r["plant"], r["gains"]): r for r in reference}
    for claim in load_claims(QU2025).claims:
        for (plant, gains), expected in claim.expected.items():
            r = recorded.get((claim.id, plant, gains))
            if r is None:  # a case added since: not measured yet, until the ledger is regenerated
                assert expected == "pending", (claim.id, plant, gains)
                continue
            assert r["expected"] == expected and r["matches"], (claim.id, plant, gains)


@pytest.mark.slow
def test_full_tier_of_qu2025(tmp_path, capsys):
    code, _, err = run_cli(capsys, "--out", tmp_path)
    assert code == 0, err


def test_stored_runs_are_reused(tmp_path, capsys, monkeypatch):
    path = write(tmp_path, [BASE])
    first = run_cli(capsys, path, "--out", tmp_path / "out")
    assert len(list((tmp_path / "out" / "cache").glob("*.parquet"))) == 2  # one per arm

    def no_simulation(*args, **kwargs):
        raise AssertionError("simulated although the configuration is stored")

    monkeypatch.setattr("bench.claims.run.execute", no_simulation)  # in this process: --jobs 1
    assert run_cli(capsys, path, "--out", tmp_path / "out", "--jobs", "1")[0] == first[0]
    with pytest.raises(AssertionError, match="simulated although"):
        run_cli(capsys, path, "--out", tmp_path / "elsewhere", "--jobs", "1")


def test_docs_tuned_verdict_counts_come_from_the_reference_output():
    """docs/claims.md's count of tuned verdicts is the committed full-tier output's."""
    from collections import Counter
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    rows = json.loads((root / "results" / "reference" / "claims" / "claims.json").read_text())
    count = Counter(r["verdict"] for r in rows if r["gains"] == "tuned")
    text = " ".join((root / "docs" / "claims.md").read_text().split())
    assert (f"{count['pass']} of the {sum(count.values())} tuned cases pass, {count['refuted']} are refuted, "
            f"{count['negligible']} negligible and {count['inconclusive']} inconclusive") in text


def test_member_means_over_seeds_and_population_ids(tmp_path):
    """Seeds are averaged within a member; a table with several member ids gives one value per member."""
    from bench.claims.run import member_values, per_run

    (claim,) = load_claims(write(tmp_path, [dict(BASE, sensors="noisy", test="wilcoxon")])).claims
    rows = [{"run": r, "seed": r, "member": r // 2, "status": "ok", "signal": "depth", "metric": "AAE",
             "value": v, "verdict": "converges", "horizon": 70.0}
            for r, v in enumerate([1.0, 3.0, 10.0, 20.0])]
    table = pd.DataFrame(rows)
    values = member_values(per_run(table, claim), "e")
    assert list(values.index) == ["e#0", "e#1"] and list(values["value"]) == [2.0, 15.0]
    assert list(values["seeds"]) == [2, 2]
    one = member_values(per_run(table.assign(member=0), claim), "e")
    assert list(one.index) == ["e"] and one["value"].iloc[0] == pytest.approx(8.5)
    table.loc[3, "status"] = "diverged"  # a diverged run is the worst value: its member is +inf
    assert member_values(per_run(table, claim), "e")["value"].iloc[1] == np.inf


def test_a_gain_set_at_an_effort_level(tmp_path):
    """``tuned@L`` is ``gains=tuned tuned_effort=L``; anything else after ``@`` is a file error."""
    from bench.claims.configs import arm_overrides

    claim = dict(BASE, gains=["tuned@10", "tuned@2.5"], expected="pending")
    (spec,) = load_claims(write(tmp_path, [claim])).claims
    assert spec.cases() == [("remus100", "tuned@10"), ("remus100", "tuned@2.5")]
    overrides = arm_overrides(spec, "remus100", "tuned@2.5", spec.arms[0], spec.entries[0])
    if gains_available():
        assert overrides[-4:-2] == ["gains=tuned", "tuned_effort=2.5"]
    for bad in ("tuned@", "tuned@0", "tuned@-1", "tuned@x", "paper@3", "tuned@inf"):
        message = f"field 'gains': unknown value '{re.escape(bad)}'.*tuned@L"
        with pytest.raises(ClaimsFileError, match=message):
            load_claims(write(tmp_path, [dict(claim, gains=[bad])]))


def test_worker_processes_give_the_same_verdicts(tmp_path, capsys):
    """The configurations run in two spawned workers judge exactly as all in this process."""
    from bench.claims.run import check_file
    from bench.claims.table import verdict_json

    noisy = dict(BASE, id="noisy", sensors="noisy", test="wilcoxon", expected="inconclusive")
    path = write(tmp_path, [BASE, noisy])
    with pytest.raises(ValueError, match="jobs must be at least 1, got 0"):
        check_file(path, jobs=0)
    code, _, err = run_cli(capsys, path, "--jobs", "0", "--out", tmp_path / "out")
    assert code == 2 and "--jobs must be at least 1, got 0" in err
    serial, parallel = (json.loads(verdict_json(check_file(path, jobs=n))) for n in (1, 2))
    assert serial == parallel and len(serial) == 2
    assert [r["claim"] for r in serial] == ["cheap", "noisy"]


def test_per_run_values_of_each_kind_by_hand(tmp_path):
    """Each kind of metric per run, from a tidy table with other signals and metrics in it, runs reversed."""
    from bench.claims.run import member_values, per_run

    metrics = {("depth", "AAE"): [1.0, 2.0, 3.0, 4.0, 5.0, 6.0],
               ("pitch", "AAE"): [10.0, 20.0, 30.0, 40.0, 50.0, 60.0],
               ("convergence", "controller"): [5.0, np.nan, np.nan, np.nan, 7.0, 9.0],
               ("convergence", "ordered"): [1.0, 0.0, np.nan, 1.0, 1.0, 1.0]}
    verdicts = ["converges", "oscillates", "converges", "converges", "offset", "diverged"]
    rows = [{"run": r, "seed": 10 + r, "member": r // 2, "status": "diverged" if r == 5 else "ok",
             "signal": signal, "metric": metric, "value": values[r], "verdict": verdicts[r], "horizon": 70.0}
            for (signal, metric), values in metrics.items() for r in range(6)]
    table = pd.DataFrame(rows[::-1])

    def claim(signal, index, direction="lower"):
        spec = dict(BASE, metric={"signal": signal, "index": index}, direction=direction)
        if (signal, index) in (("convergence", "ordered"), ("verdict", "converges")):  # per-run flags
            spec.update(test="share", threshold=0.5, sensors="noisy", methods=spec["methods"][:1])
        return load_claims(write(tmp_path, [spec])).claims[0]

    inf = np.inf
    depth = per_run(table, claim("depth", "AAE"))
    assert depth["value"].tolist() == [1.0, 2.0, 3.0, 4.0, 5.0, inf]  # a diverged run is the worst
    assert depth["member"].tolist() == ["0", "0", "1", "1", "2", "2"]
    assert depth["seed"].tolist() == [10, 11, 12, 13, 14, 15] and depth["censored"].tolist() == [False] * 6
    assert per_run(table, claim("depth", "AAE", "higher"))["value"].iloc[5] == -inf
    assert per_run(table.drop(columns="member"), claim("depth", "AAE"))["member"].tolist() == [""] * 6
    # a time never reached is censored at the horizon; a diverged run is not censored, it is the worst
    time = per_run(table, claim("convergence", "controller"))
    assert time["value"].tolist() == [5.0, 70.0, 70.0, 70.0, 7.0, inf]
    assert time["censored"].tolist() == [False, True, True, True, False, False]
    means = member_values(time, "e")
    assert means["value"].tolist() == [37.5, 70.0, inf] and means["never"].tolist() == [False, True, False]
    # a flag: undefined (NaN) is left out of the member's mean; a diverged run does not have it
    flag = per_run(table, claim("convergence", "ordered"))
    np.testing.assert_array_equal(flag["value"], [1.0, 0.0, np.nan, 1.0, 1.0, 0.0])
    means = member_values(flag, "e")
    assert means["value"].tolist() == [0.5, 1.0, 0.5] and means["seeds"].tolist() == [2, 1, 2]
    # a verdict: 1 where the run's verdict is the claimed one
    assert per_run(table, claim("verdict", "converges"))["value"].tolist() == [1.0, 0.0, 1.0, 1.0, 0.0, 0.0]


def test_the_reason_says_why_by_hand(tmp_path):
    """Each branch of a case's reason, on hand-made cells judged alone (Holm over the claim's cases)."""
    from bench.claims.run import CaseResult, judge
    from bench.claims.stats import Cell

    two_plants = {"plants": ["remus100", "qu_prototype"]}
    noisy = dict(BASE, id="noisy", sensors="noisy", test="wilcoxon", **two_plants)
    loose = dict(noisy, id="loose", alpha=0.125)
    exact = dict(BASE, id="exact", **two_plants)
    noisy, loose, exact = load_claims(write(tmp_path, [noisy, loose, exact])).claims

    def reason(claim, n, p, note=""):
        cell = Cell("a > b", 2.5, 1.25, 3.75, n, dict(p), note)
        r = CaseResult(claim, "remus100", "paper", "pass", cells=[cell], p=dict(p))
        judge([r])  # the other plant's case counts as p = 1
        return r.verdict, r.reason

    none = {"pass": 1.0, "refuted": 1.0, "negligible": 1.0}
    what = "a > b: 2.5 [1.25, 3.75], N = {} members"
    assert reason(noisy, 8, {**none, "pass": 0.004}, "2 never converge") == (
        "pass", f"pass by {what.format(8)}; 2 never converge (adjusted p = 0.008)")
    assert reason(exact, 8, {**none, "refuted": 0.0}) == ("refuted", f"refuted by {what.format(8)}")
    assert reason(noisy, 0, none) == ("inconclusive",
                                      f"no member left to compare in any cell ({what.format(0)})")
    empty = CaseResult(noisy, "remus100", "paper", "pass", cells=[], p=dict(none))
    judge([empty])
    assert empty.reason == "no member left to compare in any cell ()"
    # 0.5**5 x 2 cases = 0.0625 >= 0.05; 0.5**4 x 2 = 0.125 >= 0.125 (exactly alpha: still out of reach)
    assert reason(noisy, 5, none)[1] == (
        f"5 member(s) cannot reach alpha = 0.05 after Holm over the claim's 2 case(s) ({what.format(5)})")
    assert reason(loose, 4, none)[1].startswith("4 member(s) cannot reach alpha = 0.125 after Holm")
    # enough members, or a deterministic claim (no p-value floor): the smallest adjusted p is given
    assert reason(noisy, 8, {**none, "pass": 0.3})[1] == (
        f"no verdict reaches alpha = 0.05 (smallest adjusted p = 0.6; {what.format(8)})")
    assert reason(exact, 4, none)[1] == (
        f"no verdict reaches alpha = 0.05 (smallest adjusted p = 1; {what.format(4)})")


def test_paired_cells_leave_out_members_both_arms_never_reach_and_show_the_deciding_cell(tmp_path):
    """Members where both arms never converge (or a value is undefined) are left out, with a note."""
    from bench.claims.run import CaseResult, _paired
    from bench.claims.stats import Cell

    (claim,) = load_claims(write(tmp_path, [dict(BASE, sensors="noisy", test="sign", min_effect=0.0)])).claims
    (better, worse) = (arm.label for arm in claim.arms)
    index = [f"e#{m}" for m in range(5)]
    # member 0: better by 2; 1: both never (left out); 2: only the worse arm never (kept: 70 against 10);
    # 3: undefined in the better arm (left out); 4: better by 1
    values = {better: pd.DataFrame({"value": [1.0, 70.0, 10.0, np.nan, 3.0],
                                    "never": [False, True, False, False, False]}, index=index),
              worse: pd.DataFrame({"value": [3.0, 70.0, 70.0, 5.0, 4.0],
                                   "never": [False, True, True, False, False]}, index=index)}
    (cell,) = _paired(claim, values)
    assert (cell.label, cell.n, cell.effect) == (f"{better} > {worse}", 3, 2.0)  # median of 2, 60, 1
    assert cell.note == "1 member(s) left out: both arms never reach it"
    assert cell.p["pass"] == pytest.approx(0.125)  # three of three improve: 0.5**3
    values[worse].loc["e#1", "never"] = False  # now only the better arm never reaches it: kept, no note
    (cell,) = _paired(claim, values)
    assert (cell.n, cell.note) == (4, "")

    def case(verdict, *cells):
        return CaseResult(claim, "remus100", "paper", "pass", cells=list(cells), verdict=verdict)

    def made(label, n, **p):
        return Cell(label, 0.0, 0.0, 0.0, n, {"pass": 1.0, "refuted": 1.0, "negligible": 1.0, **p})

    strong, weak, empty = made("strong", 8, refuted=0.3), made("weak", 8, refuted=0.01), made("empty", 0)
    strong.p["pass"], weak.p["pass"] = 0.001, 0.2
    assert case("refuted", strong, weak, empty).shown is weak  # the cell that refutes most strongly
    assert case("pass", strong, weak, empty).shown is weak  # the weakest pass: the one that limits it
    assert case("inconclusive", empty).shown is empty and case("inconclusive").shown is None
    assert case("negligible", made("a", 8, negligible=0.3), made("b", 8, negligible=0.02)).shown.label == "b"
    doubtful = Cell("doubtful", 0.0, 0.0, 0.0, 8, {"pass": 0.9, "refuted": 0.2, "negligible": 1.0})
    assert case("refuted", doubtful, weak).shown is weak  # not the weakest pass (doubtful)
    assert case("pass").matches and not case("refuted").matches
    skipped = CaseResult(claim, "remus100", "paper", "pending")
    assert skipped.verdict == "skipped" and skipped.matches and not case("skipped").matches
