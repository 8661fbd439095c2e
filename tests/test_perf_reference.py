"""The optimised engine against the plain-Python reference, the saved pre-optimisation
results, and itself (kernels, blocks of runs, logging options, fallbacks).

The reference (:mod:`benchmarks.plain_loop`) is an independent scalar implementation of
the same closed loop; agreement to 1e-9 over a whole run checks the engine's glue
(sensors, channel samples, saturation, ZOH, RK4 sub-steps, ballast, envelope) as well as
the proposed plug-ins.  ``tests/data/engine_regression.npz`` holds z, theta, theta_ref and
delta_s of a noisy 120 s run with seeds=3 computed by the engine *before* the performance
work (commit e3aca11).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from _support import NUMPY_TWIN, assert_same_run, trimmed_plant

import bench.simulate as engine
import plants
from bench.scenario import Scenario
from bench.simulate import Envelope, simulate
from benchmarks.plain_loop import poly_fit_weights, simulate_reference
from controllers.proposed import ProposedController
from estimators.differentiator import Differentiator, fit_weights
from estimators.truth import Truth
from guidance.proposed import ProposedGuidance

FIXTURE = Path(__file__).with_name("data") / "engine_regression.npz"
METRIC_KEYS = ("z", "theta", "theta_ref", "delta_s")
TOL = 1e-9


def make_plant(backend="auto", **overrides):
    return trimmed_plant("remus100", backend=backend, **overrides)


def cascade(**kw):
    return (ProposedGuidance(**kw.pop("guidance", {})), ProposedController(**kw.pop("controller", {})),
            Differentiator(**kw.pop("estimator", {})))


def assert_close(a, b, keys=None, tol=TOL):
    keys = keys or sorted(set(a.signals) & set(b.signals))
    for key in keys:
        x, y = a[key], b[key]
        assert x.shape == y.shape, key
        np.testing.assert_array_equal(np.isnan(x), np.isnan(y), err_msg=key)
        np.testing.assert_allclose(x, y, rtol=0, atol=tol, err_msg=key)
    assert list(a.status) == list(b.status)
    assert a.message == b.message
    np.testing.assert_array_equal(a.t_fail, b.t_fail)


# --------------------------------------------------------------------------------------
# the reference as an oracle
# --------------------------------------------------------------------------------------
@pytest.mark.parametrize("backend", ["numba", NUMPY_TWIN])
def test_reference_matches_engine_noise_free(backend):
    """Ideal sensors, ballast, 60 s: every logged signal to 1e-9 (the numpy backend's copy: slow tier)."""
    plant = make_plant(backend)
    scen = Scenario(duration=60.0, final_window=30.0)
    args = (plant, *cascade(), scen, plants.Sensors(ideal=True), plants.Ballast(onset=20.0))
    eng = simulate(*args, seeds=1)
    ref = simulate_reference(*args, seeds=1)
    assert eng.signals.keys() == ref.signals.keys()
    assert_close(eng, ref)
    assert np.ptp(eng["z"]) > 1.5 and np.ptp(eng["delta_s"]) > 0.05  # a real manoeuvre


def test_reference_matches_engine_noisy_with_options():
    """Noisy sensors (same streams), rate limit, bounded guidance, a pair of estimators,
    log decimation, two seeds: to 1e-9."""
    plant = make_plant("numba", rate_limit_deg=20.0)
    scen = Scenario(kind="sine", amplitude=2.0, period=30.0, duration=40.0, final_window=20.0)
    guid = ProposedGuidance(alpha_max_deg=15.0, theta_max_deg=30.0)
    est = (Differentiator(), Differentiator(td=1.5, k=6, n_filter=5))
    args = (plant, guid, ProposedController(sigma=0.2), est, scen, plants.Sensors(), plants.Ballast(onset=10))
    eng = simulate(*args, seeds=[3, 8], log_every=3)
    ref = simulate_reference(*args, seeds=[3, 8], log_every=3)
    assert_close(eng, ref)


def test_reference_matches_engine_on_divergence():
    """Runs leaving the envelope: same failure step, message and NaN tail."""
    plant = make_plant("numba")
    args = (plant, *cascade(), Scenario(duration=30.0, final_window=10.0), plants.Sensors(),
            plants.Ballast())
    env = Envelope(max_pitch_deg=14.72)  # some seeds cross it, some do not
    eng = simulate(*args, seeds=8, envelope=env)
    ref = simulate_reference(*args, seeds=8, envelope=env)
    assert 0 < np.sum(eng.status == "diverged") < 8
    assert_close(eng, ref)


def test_reference_fit_weights_agree_with_engine():
    for n, degree in ((10, 2), (10, 1), (5, 1), (3, 2)):
        np.testing.assert_allclose(poly_fit_weights(n, 0.05, degree), fit_weights(n, 0.05, degree),
                                   rtol=1e-9, atol=1e-9)


def test_reference_refuses_other_plugins():
    with pytest.raises(TypeError, match="only the proposed cascade"):
        simulate_reference(make_plant(), ProposedGuidance(), ProposedController(), Truth(),
                           Scenario(duration=1.0, final_window=0.5))


# --------------------------------------------------------------------------------------
# the numpy plant backend against the compiled one (the kernels alone: tests/test_plant.py)
# --------------------------------------------------------------------------------------
def test_engine_backends_agree():
    """Whole closed loop, noisy: compiled step helpers against their numpy twins."""
    args = (*cascade(), Scenario(duration=30.0, final_window=10.0), plants.Sensors(), plants.Ballast(onset=5))
    a = simulate(make_plant("numba"), *args, seeds=3)
    b = simulate(make_plant("numpy"), *args, seeds=3)
    assert_close(a, b, tol=1e-10)


# --------------------------------------------------------------------------------------
# results unchanged by the optimisation
# --------------------------------------------------------------------------------------
@pytest.mark.parametrize("backend", ["auto", NUMPY_TWIN])
def test_results_unchanged_against_saved_run(backend):
    """Noisy 120 s run, seeds=3, ballast: z, theta, theta_ref, delta_s as before, to 1e-9."""
    saved = np.load(FIXTURE)
    tr = simulate(make_plant(backend), *cascade(), Scenario(), plants.Sensors(), plants.Ballast(), seeds=3)
    np.testing.assert_array_equal(tr.t, saved["t"])
    np.testing.assert_array_equal(tr.seeds, saved["seeds"])
    for key in METRIC_KEYS:
        assert tr[key].shape == saved[key].shape
        np.testing.assert_allclose(tr[key], saved[key], rtol=0, atol=TOL, err_msg=key)
    assert np.all(tr.success)


def test_blocks_of_runs_in_threads_change_nothing(monkeypatch):
    """A batch split into blocks simulated in threads equals the unsplit batch, bit for bit,
    including runs that fail (status, message, NaN tails)."""
    monkeypatch.setattr(engine, "BLOCK_MIN_RUNS", 128)  # the split, not the default threshold
    n = 2 * engine.BLOCK_MIN_RUNS + 3
    args = (make_plant(), *cascade(), Scenario(duration=8.0, final_window=4.0), plants.Sensors(),
            plants.Ballast())
    env = Envelope(max_pitch_deg=14.72)  # the pitch peaks near 14.7 deg at about 4 s
    monkeypatch.setenv("DEPTHBENCH_THREADS", "2")
    split = simulate(*args, seeds=n, envelope=env)
    monkeypatch.setenv("DEPTHBENCH_THREADS", "1")
    whole = simulate(*args, seeds=n, envelope=env)
    assert 0 < np.sum(whole.status == "diverged") < n
    for i in range(n):
        assert_same_run(split, i, whole, i)


def test_blocks_get_their_own_runs_per_run_parameters(monkeypatch):
    """With per-run hyper-parameters, each thread block gets its own runs' values: a split batch
    equals the unsplit one, and each run equals its scalar run alone."""
    monkeypatch.setattr(engine, "BLOCK_MIN_RUNS", 128)
    n = 2 * engine.BLOCK_MIN_RUNS + 3
    tf = np.linspace(8.0, 14.0, n)
    args = (make_plant(), ProposedGuidance(tf=tf), ProposedController(), Differentiator(),
            Scenario(duration=4.0, final_window=2.0), plants.Sensors())
    monkeypatch.setenv("DEPTHBENCH_THREADS", "2")
    split = simulate(*args, seeds=n)
    monkeypatch.setenv("DEPTHBENCH_THREADS", "1")
    whole = simulate(*args, seeds=n)
    for i in (0, n // 2, n - 1):
        assert_same_run(split, i, whole, i)
        alone = simulate(make_plant(), ProposedGuidance(tf=float(tf[i])), ProposedController(),
                         Differentiator(), args[4], plants.Sensors(), seeds=[i])
        assert_same_run(split, i, alone, 0)


class FailingController(ProposedController):
    def step(self, t, obs):
        if t >= 0.5:
            raise RuntimeError("controller failed on purpose")
        return super().step(t, obs)


def test_an_error_in_a_block_propagates(monkeypatch):
    monkeypatch.setattr(engine, "BLOCK_MIN_RUNS", 128)
    monkeypatch.setenv("DEPTHBENCH_THREADS", "2")
    with pytest.raises(RuntimeError, match="on purpose"):
        simulate(make_plant(), ProposedGuidance(), FailingController(), Differentiator(),
                 Scenario(duration=2.0, final_window=1.0), seeds=2 * engine.BLOCK_MIN_RUNS)


# --------------------------------------------------------------------------------------
# logging options
# --------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def full_run():
    args = (make_plant(), *cascade(), Scenario(duration=20.0, final_window=10.0), plants.Sensors(),
            plants.Ballast(onset=5.0))
    return args, simulate(*args, seeds=2)


def test_log_selection_does_not_change_results(full_run):
    args, full = full_run
    metrics = simulate(*args, seeds=2, log="metrics")
    assert list(metrics.signals) == list(engine.METRIC_SIGNALS)
    for key in metrics.signals:
        np.testing.assert_array_equal(metrics[key], full[key])
    some = simulate(*args, seeds=2, log=["est_pitch.a_f", "alpha", "z"], log_every=7)
    assert list(some.signals) == ["z", "alpha", "est_pitch.a_f"]
    for key in some.signals:
        np.testing.assert_array_equal(some[key], full[key][:, ::7])
    none = simulate(*args, seeds=2, log="none")
    assert none.signals == {} and list(none.status) == list(full.status)
    f32 = simulate(*args, seeds=2, log="metrics", log_dtype=np.float32)
    assert f32["z"].dtype == np.float32
    np.testing.assert_array_equal(f32["z"], full["z"].astype(np.float32))
    # (B, n) views of the time-major store the kernels write in place
    assert all(v.flags.f_contiguous and v.shape == (2, len(full.t)) for v in full.signals.values())
    def root(a):
        while a.base is not None:
            a = a.base
        return a

    assert root(full["z"]) is root(full["guidance.alpha_hat"])  # views of one store


def test_log_metrics_is_enough_for_the_metrics(full_run):
    from bench.metrics import compute_metrics

    args, full = full_run
    a = compute_metrics(full)
    b = compute_metrics(simulate(*args, seeds=2, log="metrics"))
    np.testing.assert_array_equal(a["value"].to_numpy(), b["value"].to_numpy())


def test_bad_log_options():
    args = (make_plant(), *cascade(), Scenario(duration=1.0, final_window=0.5))
    with pytest.raises(ValueError, match="unknown log preset 'everything'"):
        simulate(*args, log="everything")
    with pytest.raises(ValueError, match=r"cannot log unknown signals \['depth'\]"):
        simulate(*args, log=["z", "depth"])
    for dtype in (np.int32, np.float16, np.longdouble, "not a dtype"):
        with pytest.raises(ValueError, match="log_dtype must be float64 or float32"):
            simulate(*args, log_dtype=dtype)


# --------------------------------------------------------------------------------------
# compiled glue: plug-in outputs it cannot take fall back to numpy
# --------------------------------------------------------------------------------------
class Float32Guidance(ProposedGuidance):
    def step(self, t, obs):
        return super().step(t, obs).astype(np.float32)


class ReadOnlyController(ProposedController):
    def step(self, t, obs):
        return np.broadcast_to(super().step(t, obs), (len(obs.z_meas),))  # a read-only view


class StridedController(ProposedController):
    def step(self, t, obs):
        return np.repeat(super().step(t, obs), 2)[::2]  # float64, not contiguous


@pytest.mark.parametrize("guidance, controller", [
    (Float32Guidance(), ProposedController()),
    (ProposedGuidance(), ReadOnlyController()),
    (ProposedGuidance(), StridedController()),
])
def test_unusual_plugin_outputs(guidance, controller):
    """The fused loop accepts any float64 array and falls back to numpy for the rest:
    it agrees with the numpy twins."""
    args = (guidance, controller, Differentiator(), Scenario(duration=10.0, final_window=5.0),
            plants.Sensors(), plants.Ballast(onset=2.0))
    a = simulate(make_plant("numba"), *args, seeds=2)
    b = simulate(make_plant("numpy"), *args, seeds=2)
    assert_close(a, b, tol=1e-10)


def test_run_major_noise_equals_the_stream():
    """The engine's run-major draws are each run's own generator, drawn in sequence: the
    same numbers as an independent ``default_rng(SeedSequence([2025, seed]))``, and as
    ``draw`` (also for a stream that only has ``draw``)."""
    from bench.loop import draw_run_major as _draw_run_major

    class DrawOnly:
        def __init__(self, stream):
            self.stream = stream

        def draw(self, n):
            return self.stream.draw(n)

    seeds = np.array([4, 0, 9, 2, 7])  # not 3 runs: the channel axis has 3
    sensors = plants.Sensors()
    independent = [np.random.default_rng(np.random.SeedSequence([2025, int(s)])) for s in seeds]
    fast, draws, other = sensors.stream(seeds), sensors.stream(seeds), DrawOnly(sensors.stream(seeds))
    buf, buf2 = np.full((5, 40, 3), np.nan), np.full((5, 40, 3), np.nan)
    for n in (40, 17):
        expected = np.stack([g.standard_normal((n, 3)) * sensors.stds for g in independent])
        np.testing.assert_array_equal(_draw_run_major(fast, n, buf)[:, :n], expected)
        np.testing.assert_array_equal(draws.draw(n), expected.transpose(2, 1, 0))
        np.testing.assert_array_equal(_draw_run_major(other, n, buf2)[:, :n], expected)
    ideal = plants.Sensors(ideal=True).stream(seeds)
    assert not np.any(_draw_run_major(ideal, 17, buf)[:, :17])


def test_perf_quick(tmp_path, capsys):
    """``depthbench-perf --quick`` runs and writes its figures."""
    import json

    from benchmarks.perf import main

    out = tmp_path / "perf.json"
    assert main(["--quick", "--batches", "4", "--duration", "2", "--json", str(out)]) == 0
    text = capsys.readouterr().out
    assert "Throughput" in text and "reference" in text
    figures = json.loads(out.read_text())
    assert set(figures["engine"]) == {"all", "metrics"}
    assert figures["engine"]["all"]["4"]["ok_runs"] == 4
    assert figures["reference"]["1"]["runs_per_s"] > 0  # the plain loop: batch 1 in quick mode
    assert math.isfinite(figures["time_linearity"]) and math.isfinite(figures["time_fixed_s"])
    assert "ms fixed +" in text


@pytest.mark.parametrize("args, message", [
    (["--batches", "abc"], "argument --batches: comma-separated batch sizes >= 1 expected, got 'abc'"),
    (["--batches", "10,-5"], "argument --batches: comma-separated batch sizes >= 1 expected, got '10,-5'"),
    (["--rounds", "0"], "argument --rounds: a positive int expected, got '0'"),
    (["--duration", "x"], "argument --duration: a finite number of seconds >= 0.2 expected (the half-length "
                          "run's scoring window, a quarter of it, must hold one control period h = 0.05 s), "
                          "got 'x'"),
    (["--json", "no_such_dir/perf.json"], "argument --json: folder 'no_such_dir' does not exist"),
])
def test_perf_bad_arguments(capsys, args, message):
    """A bad ``depthbench-perf`` argument: exit 2, its name and value in one line, before any worker."""
    from benchmarks.perf import main

    with pytest.raises(SystemExit) as info:
        main(args)
    assert info.value.code == 2
    assert capsys.readouterr().err.splitlines()[-1] == f"depthbench-perf: error: {message}"
