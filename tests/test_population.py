"""Populations: members drawn from their own seeds, per-run vehicles bit for bit, trims, failures."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from bench.api import build, compose_config
from bench.population import load_population, member_means, run_population
from bench.simulate import simulate
from plants.disturbances import Ballast
from plants.plant import TrimError, VerticalPlane, member_trim
from plants.vertical import trim

SHORT = ["scenario.duration=8", "scenario.final_window=4", "disturbance.onset=2", "disturbance.fill_time=1"]


@pytest.fixture(scope="module")
def parts():
    return build(compose_config(["guidance=alos", "controller=adrc", *SHORT]))


def test_members_do_not_depend_on_size_or_split(parts):
    """Common random numbers: member i is the same in a population of 5 or 50, or drawn alone."""
    nominal = parts["plant"].params
    small = load_population("robustness", size=5).members(nominal)
    large = load_population("robustness", size=50).members(nominal, ids=[3, 4])
    assert small[3] == large[0] and small[4] == large[1]
    assert small[0].vehicle != small[1].vehicle  # different members are different vehicles


def test_none_population_is_the_nominal_member(parts):
    pop = load_population("none")
    assert pop.is_nominal
    (m,) = pop.members(parts["plant"].params)
    assert m.vehicle == parts["plant"].params and m.drawn["net_buoyancy"] == pytest.approx(7.0)


def test_net_buoyancy_is_one_quantity(parts):
    """W stays as published; B moves so that B - W is scaled within +-20 %."""
    nominal = parts["plant"].params
    for m in load_population("uniform20", size=20).members(nominal):
        assert m.vehicle.W == nominal.W
        assert 0.8 * 7.0 - 1e-12 <= m.vehicle.B - m.vehicle.W <= 1.2 * 7.0 + 1e-12


def test_fossen_form_variant(parts):
    """The Fossen-form member: no Munk moment, no quadratic pitch damping, neutrally buoyant, level trim."""
    pop = load_population("variants")
    fossen = [m for m in pop.members(parts["plant"].params) if m.drawn["variant_form"] == "fossen"]
    assert fossen and all(m.drawn["variant_Mqq"] == "n/a" for m in fossen)
    v = fossen[0].vehicle
    assert (v.Muw, v.Mqq, v.W - v.B) == (0.0, 0.0, 0.0)
    x0, d0 = member_trim(v)
    assert d0 == 0.0 and np.all(x0 == 0.0)


def test_converged_trims_are_accepted(parts):
    """Every member of a +-20 % population trims (the solver's 'xtol too small' flag on converged
    solutions used to make about a quarter of them raise)."""
    nominal = parts["plant"].params
    for m in load_population("uniform20", size=60).members(nominal):
        x0, d0 = trim(m.vehicle)
        assert abs(d0) <= nominal.delta_max


def test_untrimmable_member_is_a_status_row(parts):
    """A member whose buoyancy the elevator cannot hold is recorded as trim_failed, not a crash."""
    spec = {"name": "heavy", "size": 3, "seed": 1, "vehicle": {"net_buoyancy": {"spread": 30.0}}}
    pop = load_population(spec)
    members = pop.members(parts["plant"].params)
    failing = []
    for m in members:
        try:
            member_trim(m.vehicle)
        except TrimError:
            failing.append(m.id)
    assert failing, "the constructed population should hold an untrimmable member"
    _, table = run_population(parts, pop, log="metrics")
    rows = table[table["member"].isin(failing)]
    assert set(rows["status"]) == {"trim_failed"} and rows["value"].isna().all()
    assert set(table["member"]) == {0, 1, 2}


def test_population_run_equals_scalar_runs_bit_for_bit(parts):
    """Run i of a population batch is the fixed-vehicle run of its own vehicle, ballast and actuator."""
    pop = load_population("robustness", size=4)
    trajs, table = run_population(parts, pop, log="all")
    (traj,) = trajs
    base = parts["plant"]
    for i, m in enumerate(pop.members(base.params)):
        alone = VerticalPlane(base.params, base.dt, m.actuator["rate_limit_deg"], base.backend,
                              m.actuator["servo_tau"], vehicles=m.vehicle)
        b = parts["disturbance"]
        dist = Ballast(b.onset, b.fill_time, m.ballast["mass_fraction"], m.ballast["x_fraction"], b.z_tank)
        one = simulate(alone, parts["guidance"], parts["controller"], parts["estimator"], parts["scenario"],
                       sensors=parts["sensors"], disturbance=dist, seeds=[m.id], envelope=parts["envelope"])
        for name in ("z", "theta", "q", "w", "delta_s", "delta_cmd"):
            assert np.array_equal(one[name][0], traj[name][i], equal_nan=True), (i, name)
    assert set(table["member"]) == {0, 1, 2, 3}
    assert {"member_Mqq", "member_variant_Mqq", "member_net_buoyancy"} <= set(table.columns)


def test_per_run_vehicles_log_in_float32_as_the_float64_log_rounded(parts):
    """Per-run vehicles logged in float32 (their own compiled version): the float64 values, rounded."""
    base = parts["plant"]
    members = load_population("robustness", size=3).members(base.params)
    batch = VerticalPlane(base.params, base.dt, vehicles=[m.vehicle for m in members])
    args = (batch, parts["guidance"], parts["controller"], parts["estimator"], parts["scenario"])
    kw = dict(sensors=parts["sensors"], disturbance=parts["disturbance"], seeds=[0, 1, 2], log="metrics")
    f64, f32 = simulate(*args, **kw), simulate(*args, **kw, log_dtype=np.float32)
    for name in ("z", "theta", "delta_s"):
        assert f32[name].dtype == np.float32
        assert np.array_equal(f32[name], f64[name].astype(np.float32), equal_nan=True), name


def test_actuator_lag_and_rate_limit():
    """The servo moves lag x the gap, at most rate x h per period (hand-computed first steps)."""
    from plants.actuator import lag_factor, rate_step

    assert lag_factor(None, 0.05) == 1.0 and rate_step(None, 0.05) == math.inf
    assert lag_factor(0.1, 0.05) == pytest.approx(1 - math.exp(-0.5))
    assert rate_step(30.0, 0.05) == pytest.approx(math.radians(1.5))


def test_member_means_aggregates_seeds_within_a_member():
    table = pd.DataFrame({
        "plant": "p", "guidance": "g", "controller": "c", "estimator": "e",
        "member": [0, 0, 1, 1], "signal": "depth", "metric": "AAE", "unit": "cm",
        "value": [1.0, 3.0, 5.0, 100.0], "status": ["ok", "ok", "ok", "diverged"],
    })
    out = member_means(table)
    assert out["value"].tolist() == [2.0, 5.0]
    assert out["seeds"].tolist() == [2, 2] and out["seeds_ok"].tolist() == [2, 1]


def test_member_means_keep_methods_apart_in_the_order_they_come():
    # one method per row pair, each differing from the first in one column (the last has no estimator);
    # member 1 comes before member 0; each pair's seeds are 2k and 2k + 2, so the mean is 2k + 1
    methods = [("p", "g", "c", "e"), ("p2", "g", "c", "e"), ("p", "g2", "c", "e"), ("p", "g", "c2", "e"),
               ("p", "g", "c", "e2"), ("p", "g", "c", None)]
    rows = [(*m, member, 2.0 * k + seed) for k, m in enumerate(methods)
            for member in (1, 0) for seed in (0.0, 2.0)]
    table = pd.DataFrame(rows, columns=["plant", "guidance", "controller", "estimator", "member", "value"])
    table = table.assign(signal="depth", metric="AAE", unit="cm", status="ok")
    out = member_means(table)
    assert out["value"].tolist() == [1.0, 1.0, 3.0, 3.0, 5.0, 5.0, 7.0, 7.0, 9.0, 9.0, 11.0, 11.0]
    assert out["member"].tolist() == [1, 0] * 6 and out["seeds"].tolist() == [2] * 12
    # a column named in `by` but absent from the table is not a grouping: e, e2 and None pool
    pooled = member_means(table.drop(columns="estimator"))
    assert pooled["value"].tolist() == [7.0, 7.0, 3.0, 3.0, 5.0, 5.0, 7.0, 7.0]


def test_chunks_together_equal_the_whole(parts):
    """A population split into jobs (chunks) gives the same rows as one job."""
    whole = run_population(parts, load_population("uniform20", size=5), log="metrics")[1]
    spec = {"name": "uniform20", "size": 5}
    pieces = [run_population(parts, load_population({**_spec("uniform20"), **spec, "chunks": 2, "chunk": c}),
                             log="metrics")[1] for c in (0, 1)]
    joined = pd.concat(pieces, ignore_index=True)
    key = ["member", "signal", "metric"]
    a = whole.sort_values(key).reset_index(drop=True)
    b = joined.sort_values(key).reset_index(drop=True)
    assert sorted(set(pieces[0]["member"])) == [0, 1] and sorted(set(pieces[1]["member"])) == [2, 3, 4]
    assert a["value"].equals(b["value"]) and a["verdict"].equals(b["verdict"])


def _spec(name):
    from omegaconf import OmegaConf

    from bench.population.members import POP_DIR

    return OmegaConf.to_container(OmegaConf.load(POP_DIR / f"{name}.yaml"))


def test_robustness_summary_and_flips_on_constructed_rows():
    """Shares in members, worst 5 % and ranking flips, hand-computed on four members."""
    from bench.population.robustness import flips, summary

    rows = pd.DataFrame({
        "plant": "p", "gains": "paper", "member_variant_Mqq": "adjusted",
        "pair": ["A"] * 4 + ["B"] * 4, "member": [0, 1, 2, 3] * 2,
        "depth_AAE_cm": [1.0, 2.0, 3.0, np.nan, 2.0, 1.0, 4.0, 5.0],
        "verdict": ["converges", "converges", "offset", "diverged", "converges", "converges", "converges",
                    "offset"],
    })
    s = summary(rows).set_index("pair")
    assert s.loc["A", "N"] == 4 and s.loc["A", "stabilised"] == 0.75 and s.loc["A", "converged"] == 0.5
    assert s.loc["B", "converged"] == 0.75 and s.loc["A", "median_AAE_cm"] == 2.0
    f = flips(rows).set_index("pair")
    # A is best on members 0 and 2, B on 1 and 3 (A diverged there); medians: A 2.0 < B 3.0
    assert f.loc["A", "best_on"] == 0.5 and f.loc["A", "overall_best"] and f.loc["A", "flip_share"] == 0.5


def test_design_member_flies_gains_designed_on_the_members_own_model(parts):
    """design: member: each member runs with its controllers designed on its own model."""
    spec = {"name": "own", "size": 2, "seed": 3, "design": "member",
            "vehicle": {"uniform": {"spread": 0.3, "coefficients": ["Muuds", "Iyy"]}}}
    pop = load_population(spec)
    trajs, _ = run_population(parts, pop, log="all")
    for traj, m in zip(trajs, pop.members(parts["plant"].params)):
        own = VerticalPlane(m.vehicle, parts["plant"].dt, backend=parts["plant"].backend)
        one = simulate(own, parts["guidance"], parts["controller"], parts["estimator"], parts["scenario"],
                       sensors=parts["sensors"], disturbance=parts["disturbance"], seeds=[m.id],
                       envelope=parts["envelope"])
        assert np.array_equal(one["delta_s"][0], traj["delta_s"][0], equal_nan=True)


def test_memory_estimate_counts_the_members_not_the_seeds():
    """A population job's estimate is members x seeds_per_member runs (the job's ``seeds`` do not count)."""
    import dataclasses

    from bench.memory import memory_problem

    parts = build(compose_config())  # 120 s, log=all: 26 signals, 2400 instants, 232 bytes per run-instant
    mib = 1024 ** 2
    pop = load_population("uniform20", size=1000)  # one seed per member: 1000 runs, 531.2 MiB as 1000 seeds
    assert memory_problem(parts, 10, 0.05, "all", 1, "float64", available=256 * mib) is None
    text = memory_problem(parts, 10, 0.05, "all", 1, "float64", available=256 * mib, population=pop)
    assert text.startswith("population 'uniform20': 1000 members x 1 seeds_per_member = 1000 runs, "
                           "scenario.duration=120 s")
    assert "needs 531.2 MiB" in text and text.endswith("population.chunks=3 (at most 481 members per job)")
    # 2 seeds per member, half the members in this job (chunk 0 of 2): again 1000 runs
    half = dataclasses.replace(pop, seeds_per_member=2, chunks=2, chunk=0)
    assert "500 members x 2 seeds_per_member = 1000 runs" in memory_problem(
        parts, 10, 0.05, "all", 1, "float64", available=256 * mib, population=half)
    # 100 members x 1 seed (53.1 MiB) fit
    assert memory_problem(parts, 10**6, 0.05, "all", 1, "float64", available=256 * mib,
                          population=load_population("uniform20", size=100)) is None


def test_robustness_rows_state_members_and_resume(tmp_path):
    """The robustness run announces N in members, numbers its configurations and resumes from its parts."""
    from bench.population.robustness import member_rows

    lines: list[str] = []
    kwargs = dict(size=2, plants=("remus100",), gains=("paper",), pairs=(("alos", "adrc"),),
                  echo=lines.append, parts_dir=tmp_path)
    first = member_rows(**kwargs)
    assert lines[0] == ("robustness: 2 members (N counts members; 1 seed per member) x 1 configurations "
                        "(1 plants x 1 gain sets x 1 pairs)")
    assert lines[1].startswith("[1/1] remus100      gains=paper  alos+adrc: N = 2 members, ")
    again = member_rows(**kwargs)
    assert lines[3] == f"[1/1] remus100-paper-alos+adrc: 2 members (read back from {tmp_path})"
    pd.testing.assert_frame_equal(first, again)


def test_verdict_map_has_one_row_per_plant_and_gain_set(tmp_path):
    """verdict_map.png: a row of panels (pairs + best pair) per plant x gain set (3.2 x 3.3 in, 100 dpi)."""
    import matplotlib.image

    from bench.population.robustness import figures

    rows = pd.DataFrame([
        {"plant": plant, "gains": gain, "pair": pair, "member": m, "member_variant_Mqq": "adjusted",
         "member_Mqq": -188.0 * (1 + 0.1 * m), "member_Muw": 24.0, "verdict": "converges",
         "depth_AAE_cm": 1.0 + m + (pair == "B")}
        for plant in ("p1", "p2") for gain in ("paper", "tuned") for pair in ("A", "B") for m in range(3)])
    figures(rows, tmp_path)
    height, width = matplotlib.image.imread(tmp_path / "verdict_map.png").shape[:2]
    assert (height, width) == (round(3.2 * 4 * 100), round(3.3 * 3 * 100))
