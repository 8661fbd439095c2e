"""Metrics on hand-computed arrays."""

from __future__ import annotations

import math

import numpy as np
import pytest

from bench.metrics import (
    compute_metrics,
    error_indices,
    headline_table,
    input_indices,
    summarise,
    time_to_stay_within,
    verdicts,
)
from bench.trajectory import CORE_SIGNALS, RunInfo, Trajectory


def make_traj(z_err_cm, delta_deg, status=("ok",), duration=10.0, window=5.0, h=1.0):
    """A one-run trajectory on t = 0, 1, ..., 9 with the given final-window signals."""
    n = int(duration / h)
    t = h * np.arange(n)
    b = len(status)
    sig = {k: np.zeros((b, n)) for k in CORE_SIGNALS}
    sig["z_ref"][:] = 2.0
    sig["z"][:, n - len(z_err_cm):] = 2.0 + np.asarray(z_err_cm) / 100.0
    sig["z"][:, : n - len(z_err_cm)] = 2.0
    sig["delta_s"][:, n - len(delta_deg):] = np.radians(delta_deg)
    sig["theta"][:, n - len(z_err_cm):] = np.radians(np.asarray(z_err_cm))  # pitch error in deg = cm
    info = RunInfo(duration=duration, final_window=window, h=h, log_every=1, step_size=2.0,
                   plant="p", guidance="g", controller="c", estimator="e", scenario="s")
    return Trajectory(t, sig, np.arange(b), np.array(status), ["m"] * b, np.full(b, np.nan), info)


def value(table, signal, metric, run=0):
    sel = table[(table.signal == signal) & (table.metric == metric) & (table.run == run)]
    return float(sel.value.iloc[0])


def test_table2_indices_by_hand():
    traj = make_traj([1.0, -2.0, 3.0, 0.0, -1.0], [1.0, 2.0, -1.0, 0.0, 3.0])
    table = compute_metrics(traj)
    assert value(table, "depth", "AAE") == pytest.approx(1.4)
    assert value(table, "depth", "SDE") == pytest.approx(math.sqrt(14.8 / 5))
    assert value(table, "depth", "MAE") == pytest.approx(3.0)
    assert value(table, "pitch", "AAE") == pytest.approx(1.4)
    assert value(table, "pitch", "MAE") == pytest.approx(3.0)
    assert value(table, "elevator", "IACI") == pytest.approx(7.0)  # deg s with dt = 1 s
    assert value(table, "elevator", "SDCI") == pytest.approx(math.sqrt(2.0))
    units = dict(zip(table.metric + table.signal, table.unit))
    assert units["AAEdepth"] == "cm" and units["IACIelevator"] == "deg s"


def test_window_excludes_earlier_samples():
    # a huge error before the window must not count
    traj = make_traj([0.0] * 5, [0.0] * 5)
    traj.signals["z"][0, 0] = 100.0
    assert value(compute_metrics(traj), "depth", "MAE") == 0.0


def test_error_and_input_indices_shapes():
    e = np.array([[1.0, -1.0], [2.0, 2.0]])
    out = error_indices(e)
    np.testing.assert_allclose(out["AAE"], [1.0, 2.0])
    np.testing.assert_allclose(out["SDE"], [1.0, 0.0])
    out = input_indices(e, dt=0.5)
    np.testing.assert_allclose(out["IACI"], [1.0, 2.0])


def test_time_to_stay_within():
    t = np.arange(20.0)
    err = np.zeros((3, 20))
    err[1, :6] = 1.0          # leaves the band last at t = 5 -> converged at 6
    err[2, 17] = 1.0          # re-enters at 18, less than `hold` before the end -> NaN
    out = time_to_stay_within(t, err, tol=0.5, hold=5.0)
    assert out[0] == 0.0 and out[1] == 6.0 and math.isnan(out[2])
    err[0, -1] = np.nan       # NaN counts as outside
    assert math.isnan(time_to_stay_within(t, err[:1], tol=0.5)[0])


def test_diverged_rows_are_nan_and_verdicts():
    traj = make_traj([1.0] * 5, [1.0] * 5, status=("ok", "diverged"))
    traj.signals["z"][1, 3:] = np.nan
    table = compute_metrics(traj)
    assert math.isnan(value(table, "depth", "AAE", run=1))
    assert value(table, "depth", "AAE", run=0) == pytest.approx(1.0)
    v = verdicts(traj)
    assert v[0] == "converges" and v[1] == "diverged"


def test_verdict_oscillates_and_offset():
    osc = make_traj(30.0 * np.sin(np.arange(30) * 2 * np.pi / 6 + 0.3), [0.0] * 30,
                    duration=40.0, window=30.0)
    assert verdicts(osc)[0] == "oscillates"
    off = make_traj([40.0, 41.0, 42.0, 41.0, 40.0], [0.0] * 5)
    assert verdicts(off)[0] == "offset"


def test_summary_and_headline():
    traj = make_traj([1.0, -2.0, 3.0, 0.0, -1.0], [1.0, 2.0, -1.0, 0.0, 3.0], status=("ok", "ok"))
    table = compute_metrics(traj)
    s = summarise(table)
    row = s[(s.signal == "depth") & (s.metric == "AAE")].iloc[0]
    assert row["mean"] == pytest.approx(1.4) and row["ok_runs"] == 2
    wide = headline_table(table, by=["plant"])
    assert wide["depth AAE [cm]"].iloc[0].startswith("1.4")
    assert wide["ok"].iloc[0] == "2/2"
