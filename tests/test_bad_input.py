"""Bad input is refused early with a ValueError whose message names the parameter."""

from __future__ import annotations

import math
import re
import warnings
from pathlib import Path

import numpy as np
import pytest
from omegaconf import OmegaConf

import plants
from bench.registry import CONTROLLERS, ESTIMATORS, GUIDANCE
from bench.scenario import Scenario
from bench.simulate import Envelope, simulate
from controllers.proposed import ProposedController
from estimators.differentiator import Differentiator
from guidance.proposed import ProposedGuidance

CONF = Path(__file__).resolve().parents[1] / "conf" / "plant"
SHORT = dict(duration=1.0, final_window=0.5)


@pytest.fixture(scope="module")
def plant():
    cfg = OmegaConf.to_container(OmegaConf.load(CONF / "remus100.yaml"))
    cfg.pop("_target_")
    p = plants.make_plant(**cfg)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        p.trim()
    return p


def sim(plant, guidance=None, controller=None, estimator=None, scenario=None, **kwargs):
    return simulate(
        plant,
        ProposedGuidance() if guidance is None else guidance,
        ProposedController() if controller is None else controller,
        Differentiator() if estimator is None else estimator,
        Scenario(**SHORT) if scenario is None else scenario,
        **kwargs,
    )


def test_good_input_runs(plant):
    """The baseline call of this module works, so the failures below are the parameter's."""
    assert sim(plant, seeds=2).status.tolist() == ["ok", "ok"]


# --------------------------------------------------------------------------------------
# planning windows (checked when simulate resets the plug-ins)
# --------------------------------------------------------------------------------------
@pytest.mark.parametrize("value", [0.0, -2.0, math.nan, math.inf])
@pytest.mark.parametrize("param", ["td", "tc", "tf"])
def test_bad_windows(plant, param, value):
    layers = {
        "td": dict(estimator=Differentiator(td=value)),
        "tc": dict(controller=ProposedController(tc=value)),
        "tf": dict(guidance=ProposedGuidance(tf=value)),
    }[param]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)  # the window-order warning may come first
        with pytest.raises(ValueError, match=rf"\b{param} must be a positive"):
            sim(plant, **layers)


# --------------------------------------------------------------------------------------
# scenario
# --------------------------------------------------------------------------------------
@pytest.mark.parametrize("kwargs, param", [
    (dict(duration=-10.0, final_window=5.0), "duration"),
    (dict(duration=0.0, final_window=5.0), "duration"),
    (dict(duration=math.nan, final_window=5.0), "duration"),
    (dict(duration=math.inf, final_window=5.0), "duration"),
    (dict(duration=10.0, final_window=-1.0), "final_window"),
    (dict(duration=10.0, final_window=0.0), "final_window"),
    (dict(duration=10.0, final_window=20.0), "final_window"),
    (dict(t_step=-1.0), "t_step"),
    (dict(t_step=math.nan), "t_step"),
    (dict(amplitude=math.nan), "amplitude"),
    (dict(z0=math.inf), "z0"),
    (dict(kind="sine", offset=math.nan), "offset"),
    (dict(kind="sine", period=0.0), "period"),
    (dict(kind="sine", period=math.inf), "period"),
    (dict(kind="staircase"), "levels and times"),
    (dict(kind="staircase", levels=[1.0, 2.0], times=[0.0]), "levels and times"),
    (dict(kind="staircase", levels=[1.0, 2.0], times=[10.0, 5.0]), "times"),
    (dict(kind="staircase", levels=[1.0, 2.0], times=[-1.0, 5.0]), "times"),
    (dict(kind="staircase", levels=[1.0, math.nan], times=[0.0, 5.0]), "levels"),
    (dict(kind="staircase", levels=[1.0], times=[math.nan]), "times"),
])
def test_bad_scenario(kwargs, param):
    with pytest.raises(ValueError, match=re.escape(param)):
        Scenario(**kwargs)


def test_final_window_longer_than_the_duration_says_what_to_set():
    with pytest.raises(ValueError, match=r"final_window \(60.0 s\) is longer than the duration \(30.0 s\); "
                                         r"shorten it too, e.g. scenario.final_window=15"):
        Scenario(duration=30.0)


def test_unknown_scenario_kind():
    with pytest.raises(ValueError, match=r"unknown scenario kind 'ramp'.*'step', 'staircase', 'sine'"):
        Scenario(kind="ramp")


def test_duration_shorter_than_the_period(plant):
    with pytest.raises(ValueError, match="duration 0.01 s is shorter than h"):
        sim(plant, scenario=Scenario(duration=0.01, final_window=0.01), h=0.05)


# --------------------------------------------------------------------------------------
# disturbance and sensors
# --------------------------------------------------------------------------------------
@pytest.mark.parametrize("kwargs, param", [
    (dict(onset=-1.0), "onset"),
    (dict(onset=math.nan), "onset"),
    (dict(fill_time=-5.0), "fill_time"),
    (dict(fill_time=math.inf), "fill_time"),
    (dict(mass_fraction=-0.01), "mass_fraction"),
    (dict(mass_fraction=0.5), "mass_fraction"),
    (dict(x_fraction=0.8), "x_fraction"),
    (dict(x_fraction=math.nan), "x_fraction"),
    (dict(z_tank=math.nan), "z_tank"),
])
def test_bad_ballast(kwargs, param):
    with pytest.raises(ValueError, match=rf"ballast {param}"):
        plants.Ballast(**kwargs)


@pytest.mark.parametrize("kwargs, param", [
    (dict(depth_std=-0.002), "depth_std"),
    (dict(pitch_std_deg=-0.5), "pitch_std_deg"),
    (dict(gyro_std_deg_s=-0.1), "gyro_std_deg_s"),
    (dict(depth_std=math.nan), "depth_std"),
    (dict(pitch_std_deg=math.inf), "pitch_std_deg"),
    (dict(seed_base=-1), "seed_base"),
    (dict(seed_base=2.5), "seed_base"),
])
def test_bad_sensors(kwargs, param):
    with pytest.raises(ValueError, match=rf"sensor {param}"):
        plants.Sensors(**kwargs)


def test_zero_sensor_noise_is_allowed():
    assert not np.any(plants.Sensors(depth_std=0.0, pitch_std_deg=0.0, gyro_std_deg_s=0.0).stds)


# --------------------------------------------------------------------------------------
# envelope
# --------------------------------------------------------------------------------------
@pytest.mark.parametrize("kwargs, param", [
    (dict(max_pitch_deg=0.0), "max_pitch_deg"),
    (dict(max_pitch_deg=-10.0), "max_pitch_deg"),
    (dict(max_pitch_deg=120.0), "max_pitch_deg"),
    (dict(max_pitch_deg=math.nan), "max_pitch_deg"),
    (dict(max_depth_error=0.0), "max_depth_error"),
    (dict(max_depth_error=-5.0), "max_depth_error"),
    (dict(max_depth_error=math.nan), "max_depth_error"),
])
def test_bad_envelope(kwargs, param):
    with pytest.raises(ValueError, match=rf"envelope {param}"):
        Envelope(**kwargs)


# --------------------------------------------------------------------------------------
# registries
# --------------------------------------------------------------------------------------
@pytest.mark.parametrize("registry, kind, known", [
    (GUIDANCE, "guidance", "proposed"),
    (CONTROLLERS, "controller", "replay"),
    (ESTIMATORS, "estimator", "truth"),
])
def test_unknown_registry_name_lists_valid_ones(registry, kind, known):
    with pytest.raises(ValueError, match=rf"unknown {kind} 'nope'; valid ones are \[") as info:
        registry.get("nope")
    message = str(info.value)
    for name in registry.names():
        assert repr(name) in message
    assert known in registry.names() and repr(known) in message
    assert registry.name_of(registry.get(known)) == known  # a valid name resolves
    with pytest.raises(ValueError, match=rf"unknown {kind}"):
        registry.get(None)


# --------------------------------------------------------------------------------------
# simulate arguments
# --------------------------------------------------------------------------------------
@pytest.mark.parametrize("seeds", [[], 0, -3, np.array([], dtype=int), [[1, 2]]])
def test_bad_seeds(plant, seeds):
    with pytest.raises(ValueError, match="seeds must be"):
        sim(plant, seeds=seeds)


@pytest.mark.parametrize("h", [0.0, -0.05, math.nan, math.inf, "0.05"])
def test_bad_control_period(plant, h):
    with pytest.raises(ValueError, match="control period h must be a positive"):
        sim(plant, h=h)


def test_control_period_not_a_multiple_of_dt(plant):
    with pytest.raises(ValueError, match=r"h=0\.055 s must be an integer multiple .* dt=0\.01 s"):
        sim(plant, h=0.055)


@pytest.mark.parametrize("log_every", [0, -1, 1.5])
def test_bad_log_every(plant, log_every):
    with pytest.raises(ValueError, match="log_every must be a positive integer"):
        sim(plant, log_every=log_every)


def test_bad_controller_initial_value(plant):
    for d0 in ("level", math.nan):
        with pytest.raises(ValueError, match="initial elevator d0"):
            sim(plant, controller=ProposedController(d0=d0))


def test_bad_plant_parameter_type():
    values = OmegaConf.to_container(OmegaConf.load(CONF / "remus100.yaml"))["params"]
    values["Iyy"] = "heavy"
    with pytest.raises(ValueError, match="plant parameter 'Iyy' must be a number"):
        plants.PlantParams.from_mapping(values)


# --------------------------------------------------------------------------------------
# replay files
# --------------------------------------------------------------------------------------
@pytest.mark.parametrize("text, match", [
    ("time,delta_s\n0,0\n", r"lacks columns \['t'\]"),
    ("t,delta\n0,0\n", r"lacks columns \['delta_s'\]"),
    ("t,delta_s\n", "empty"),
    ("t,delta_s\n0,0\n1,nan\n", "non-finite"),
    ("t,delta_s\n0,0\n1,0.1\n1,0.2\n", "strictly increasing"),
])
def test_bad_replay_file(tmp_path, text, match):
    from controllers.replay import load_elevator_csv

    path = tmp_path / "input.csv"
    path.write_text(text)
    with pytest.raises(ValueError, match=match):
        load_elevator_csv(path)


def test_missing_replay_file(tmp_path):
    from controllers.replay import load_elevator_csv

    with pytest.raises(FileNotFoundError, match="does not exist"):
        load_elevator_csv(tmp_path / "nope.csv")


# --------------------------------------------------------------------------------------
# the command line's catalogue of usage errors (docs/errors.md): one line, exit code 2,
# nothing written
# --------------------------------------------------------------------------------------
REPLAY = ["controller=replay", "scenario.duration=30", "scenario.final_window=10", "disturbance=none"]
BAD_REPLAY_FILES = {
    "no_columns": "time,delta_s\n0,0\n30,0\n",
    "nan": "t,delta_s\n0,0\n1,nan\n30,0\n",
    "not_increasing": "t,delta_s\n0,0\n2,0.1\n1,0.2\n30,0\n",
    "short": "t,delta_s\n0,0\n10,0.01\n",
    "empty": "t,delta_s\n",
}
CATALOGUE = [
    # wrong names: the valid ones are listed
    ("guidance=nosuchlaw", r"guidance=nosuchlaw: no such option .*'alos'.*'ilos'.*'los'.*'proposed'"),
    ("plant=nosuch", r"plant=nosuch: no such option .*'qu_prototype'.*'remus100'"),
    ("controller=nosuch", r"controller=nosuch: no such option .*'adrc'.*'tsmc'"),
    ("estimator=nosuch", r"estimator=nosuch: no such option .*'plain'.*'proposed'.*'truth'"),
    ("scenario=nosuch", r"scenario=nosuch: no such option .*'qu2025_step'"),
    ("disturbance=nosuch", r"disturbance=nosuch: no such option .*'ballast'.*'none'"),
    ("sensors=nosuch", r"sensors=nosuch: no such option .*'ideal'.*'noisy'"),
    ("guidance.tff=3", r"guidance.tff: no such key"),
    ("log=some", r"log='some' is not a valid choice; valid ones are \['all', 'metrics', 'none'\]"),
    ("+experiment=nosuch", r"experiment=nosuch: no such option .*'matrix'.*'table2'"),
    ("guidance.tf=[1,", r"cannot parse the override 'guidance.tf=\[1,': no viable alternative"),
    # impossible values and wrong types
    ("seeds=0", r"seeds must be an integer >= 1 .*got 0"),
    ("seeds=-3", r"seeds must be an integer >= 1 .*got -3"),
    ("seeds=abc", r"seeds must be an integer >= 1 .*got 'abc'"),
    ("seeds=2.5", r"seeds must be an integer >= 1 .*got 2.5"),
    ("h=0", r"h must be a positive finite number .*got 0"),
    ("h=-0.05", r"h must be a positive finite number .*got -0.05"),
    ("h=abc", r"h must be a positive number .*got 'abc'"),
    ("h=0.055", r"h: control period h=0.055 s must be an integer multiple of the plant sub-step"),
    ("log_every=0", r"log_every must be an integer >= 1"),
    ("scenario.duration=0", r"scenario duration must be a positive number of seconds, got 0"),
    ("scenario.duration=-5", r"scenario duration must be a positive number of seconds, got -5"),
    ("scenario.duration=abc", r"scenario.duration must be a number, got 'abc'"),
    ("scenario.final_window=0", r"scenario final_window must be a positive number of seconds, got 0"),
    ("scenario.final_window=-1", r"scenario final_window must be a positive number of seconds, got -1"),
    ("scenario.final_window=200", r"scenario final_window \(200 s\) is longer than the duration"),
    ("scenario.final_window=0.02", r"scenario.final_window \(0.02 s\) is shorter than one control period"),
    ("scenario.duration=0.02 scenario.final_window=0.02",
     r"scenario.duration \(0.02 s\) is shorter than one control period"),
    ("disturbance.onset=-1", r"ballast onset must be a finite number >= 0, got -1"),
    ("disturbance.onset=130", r"disturbance.onset \(130 s\) is not inside the run .*disturbance=none"),
    ("disturbance.fill_time=-5", r"ballast fill_time must be a finite number >= 0"),
    ("disturbance.mass_fraction=0.5", r"ballast mass_fraction 0.5 exceeds 0.2"),
    ("sensors.depth_std=-0.002", r"sensor depth_std must be a finite number >= 0, got -0.002"),
    ("sensors.pitch_std_deg=abc", r"sensors.pitch_std_deg must be a number, got 'abc'"),
    ("guidance.tf=-1", r"proposed guidance: tf must be a positive finite number, got -1"),
    ("guidance.tf=0", r"proposed guidance: tf must be a positive finite number, got 0"),
    ("guidance.tf=abc", r"guidance.tf must be a number, got 'abc'"),
    ("controller.tc=-9", r"tc must be a positive finite number, got -9"),
    ("controller=pd controller.kp=abc", r"controller.kp must be a number, got 'abc'"),
    ("controller=replay controller.relative_to_trim=maybe",
     r"controller.relative_to_trim must be true or false, got 'maybe'"),
    ("estimator.td=0", r"td must be a positive finite number, got 0"),
    ("plant.params.delta_max_deg=0", r"plant parameter 'delta_max_deg' must be positive, got 0"),
    ("plant.params.delta_max_deg=-13.6", r"plant parameter 'delta_max_deg' must be positive, got -13.6"),
    ("plant.rate_limit_deg=-1", r"elevator rate limit must be positive"),
    ("plant.dt=0", r"plant sub-step dt must be a positive number of seconds, got 0"),
    ("envelope.max_pitch_deg=0", r"envelope max_pitch_deg must lie in \(0, 90\], got 0"),
    ("plot=maybe", r"plot must be true or false, got 'maybe'"),
    # sweeps: every job is checked before the first one runs
    ("-m guidance=los,nosuch", r"guidance=nosuch: no such option .*'alos'"),
    ("-m guidance.tf=6,-1", r"tf must be a positive finite number, got -1 \[job 1: guidance.tf=-1"),
    # malformed replay files
    ("controller.file=missing.csv", r"controller.file: replay file '.*missing.csv' does not exist"),
    ("controller.file=no_columns.csv", r"controller.file: replay file .* lacks columns \['t'\]"),
    ("controller.file=nan.csv", r"controller.file: replay file .* holds non-finite values"),
    ("controller.file=not_increasing.csv", r"controller.file: .*column 't' must be strictly increasing"),
    ("controller.file=short.csv", r"controller.file: replay file .* ends at t = 10 s, before the run's last"),
    ("controller.file=empty.csv", r"controller.file: replay file .* is empty"),
    # sizes: the memory a job needs, decimation and floating point
    ("controller.tc=1e-300", r"controller: a parameter is too small or too large for floating point "
                             r"\(ZeroDivisionError in reset: float division by zero\)"),
    ("log_every=100000", r"log_every=100000: no logged instant falls in the scoring window \[60, 120\) s "
                         r"\(the last is t = 0 s\), so nothing could be scored; use log_every <= 2399"),
    ("seeds=100000000", r"seeds=100000000, .*log=all \(26 signals\), log_every=1, log_dtype=float64: the job "
                        r"needs 50.6 TiB .*of memory available; use log=metrics \(17.5 TiB\), "
                        r"log_dtype=float32 \(27.9 TiB\), at most \d+ seeds per job"),
    ("scenario.duration=1e9", r"scenario.duration=1e\+09 s at h=0.05 s \(20000000000 instants\).* needs "
                              r"[\d.]+ TiB \([\d.]+ TiB of logs, 1.7 TiB of time grid\).*; "
                              r"shorten scenario.duration"),
    ("log_dtype=float16",
     r"log_dtype='float16' is not a valid choice; valid ones are \['float64', 'float32'\]"),
    # data is data: the _target_ allowlist (bench/targets.py), names that are not file names
    ("envelope._target_=builtins.open", r"envelope._target_='builtins.open' is not allowed: .*"
                                        r"valid ones here are \['bench.envelope.Envelope'\]"),
    ("controller._target_=os.system",
     r"controller._target_='os.system' is not allowed: .*'controllers.adrc.ADRC'"),
    ("gains=tuned plant.params.name=../../..",
     r"gains=tuned: plant.params.name='../../..' is not a plain name"),
]
"""``(command-line arguments, expected message)``: the catalogue of ``docs/errors.md``."""


def run_main(args: list[str], tmp_path: Path, monkeypatch) -> SystemExit:
    """Run ``depthbench *args`` in this process (2 seeds unless ``args`` say); return its exit."""
    from bench.app import main

    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv("HYDRA_FULL_ERROR", raising=False)
    for name, text in BAD_REPLAY_FILES.items():
        (tmp_path / f"{name}.csv").write_text(text)
    if any(a.startswith("controller.file=") for a in args):
        args = [*REPLAY, *args]
    if not any(a.startswith("seeds=") for a in args):
        args = [*args, "seeds=2"]
    with pytest.raises(SystemExit) as info:
        main([*args, f"results_dir={tmp_path / 'results'}", f"hydra.sweep.dir={tmp_path / 'results/sweep'}"])
    return info.value


@pytest.mark.usefixtures("restore_logging")
@pytest.mark.parametrize("args, message", CATALOGUE, ids=[c[0] for c in CATALOGUE])
def test_cli_usage_error(tmp_path, monkeypatch, capsys, args, message):
    """Each case: exit code 2, a one- or two-line message naming the field, no traceback, no folder."""
    exit_ = run_main(args.split(), tmp_path, monkeypatch)
    err = capsys.readouterr().err
    lines = [line for line in err.splitlines() if line.startswith("depthbench: error:")]
    assert exit_.code == 2, err
    assert len(lines) == 1 and re.search(message, lines[0]), err
    after = err[err.index("depthbench: error:"):].splitlines()
    assert len(after) <= 2 and "Traceback" not in err
    assert not (tmp_path / "results").exists()  # nothing that looks like a run (or a sweep)


def test_the_catalogue_has_at_least_30_cases_and_docs_list_them():
    doc = (Path(__file__).resolve().parents[1] / "docs" / "errors.md").read_text()
    assert len(CATALOGUE) >= 30
    missing = [args for args, _ in CATALOGUE if f"`{args}`" not in doc]
    assert not missing, f"docs/errors.md does not list {missing}"


@pytest.mark.usefixtures("restore_logging")
@pytest.mark.parametrize("multirun", [False, True])
def test_an_output_folder_below_a_file_is_a_usage_error(tmp_path, monkeypatch, capsys, multirun):
    """results_dir (or the sweep folder) under a file: exit 2 and one line, not Hydra's traceback."""
    from bench.app import main

    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv("HYDRA_FULL_ERROR", raising=False)
    (tmp_path / "a_file").write_text("")
    args = ["seeds=1", "scenario.duration=5", "scenario.final_window=2", "disturbance=none",
            f"results_dir={tmp_path / 'a_file' / 'results'}"]
    with pytest.raises(SystemExit) as info:
        main(["-m", *args] if multirun else args)
    err = capsys.readouterr().err
    key = "hydra.sweep.dir" if multirun else "results_dir"
    assert info.value.code == 2 and "Traceback" not in err
    blocker = re.escape(str(tmp_path / "a_file"))
    assert re.fullmatch(rf"depthbench: error: {re.escape(key)}=\S+: {blocker} is a file, not a folder\n",
                        err[err.index("depthbench: error:"):]), err


@pytest.mark.parametrize("how", ["--debug", "HYDRA_FULL_ERROR"])
def test_debug_shows_the_traceback(tmp_path, monkeypatch, how):
    from bench.app import main
    from bench.config_check import ConfigError

    monkeypatch.chdir(tmp_path)
    args = ["seeds=0", f"results_dir={tmp_path}"]
    if how == "--debug":
        args.append("--debug")
    else:
        monkeypatch.setenv("HYDRA_FULL_ERROR", "1")
    with pytest.raises(ConfigError, match="seeds must be"):
        main(args)


def test_a_good_run_still_runs_after_the_check(tmp_path, monkeypatch, capsys):
    from bench.app import main

    monkeypatch.chdir(tmp_path)
    main(["seeds=1", "scenario.duration=2", "scenario.final_window=1", "disturbance=none", "plot=false",
          f"results_dir={tmp_path}"])
    run = next((tmp_path / "runs").iterdir())
    assert (run / "done.json").exists() and "files in" in capsys.readouterr().out


@pytest.mark.parametrize("overrides, seeds, match", [
    ([], 0, "seeds must be"),
    (["scenario.final_window=0.01"], 1, "shorter than one control period"),
    (["scenario.duration=30", "scenario.final_window=10"], 1, "disturbance.onset"),
])
def test_the_python_api_runs_the_same_checks(overrides, seeds, match):
    import bench
    from bench.config_check import ConfigError

    with pytest.raises(ConfigError, match=match):
        bench.run(seeds=seeds, overrides=overrides)


# --------------------------------------------------------------------------------------
# settings that used to crash inside the metrics: they work now
# --------------------------------------------------------------------------------------
RUN = ["scenario.duration=12", "scenario.final_window=6"]


def test_log_none_gives_status_rows():
    import bench

    traj, table = bench.run(seeds=3, overrides=[*RUN, "disturbance=none", "log=none"])
    assert not traj.signals and list(traj.status) == ["ok"] * 3
    assert len(table) == 3 and set(table.signal) == {"run"} and set(table.metric) == {"status"}
    assert table["value"].isna().all() and set(table["verdict"]) == {"unscored"}


def test_a_disturbance_from_the_start_is_scored():
    import bench

    _, table = bench.run(seeds=2, overrides=[*RUN, "disturbance.onset=0"])
    indices = table[table.metric.isin(["AAE", "SDE", "MAE", "IACI", "SDCI"])]
    assert len(indices) == 2 * 8 and np.isfinite(indices["value"]).all()
    transient = table[table.metric.isin(["overshoot", "settling_time", "estimator", "ordered"])]
    assert transient["value"].isna().all()  # nothing undisturbed to judge


def test_the_checks_agree_with_the_simulation():
    from bench.config_check import LOG_CHOICES
    from bench.metrics import NEEDED_SIGNALS
    from bench.simulate import LOG_PRESETS, METRIC_SIGNALS

    assert set(NEEDED_SIGNALS) == set(METRIC_SIGNALS)  # status rows exactly when these are missing
    assert set(LOG_CHOICES) == set(LOG_PRESETS)


# --------------------------------------------------------------------------------------
# the memory estimate (bench/memory.py)
# --------------------------------------------------------------------------------------
def test_the_log_estimate_is_the_simulation_store():
    """The logs part of the estimate is what ``simulate`` allocates (26 signals of the default cascade)."""
    from bench.api import build, compose_config
    from bench.memory import SCORING_COPIES, job_bytes, signal_names

    parts = build(compose_config(["scenario.duration=4", "scenario.final_window=2"]))
    names = signal_names(parts, "all")
    traj = simulate(parts["plant"], parts["guidance"], parts["controller"], parts["estimator"],
                    parts["scenario"], seeds=3, log_every=2)
    assert sorted(names) == sorted(traj.signals) and len(names) == 26
    stored = sum(v.nbytes for v in traj.signals.values())
    assert stored == 26 * 40 * 3 * 8  # 80 instants, every 2nd logged
    logs, grid = job_bytes(len(names), 3, 80, 2, 8)
    assert logs == stored + SCORING_COPIES * 40 * 3 * 8 and grid == 96 * 80


def test_memory_problem_gives_the_numbers_and_the_remedies():
    from bench.api import build, compose_config
    from bench.memory import memory_problem

    parts = build(compose_config())
    gib = 1024 ** 3
    assert memory_problem(parts, 10, 0.05, "all", 1, "float64", available=gib) is None
    # 1000 seeds x 2400 instants x (26 x 8 + 24) bytes = 556.8e6 bytes = 531.0 MiB
    text = memory_problem(parts, 1000, 0.05, "all", 1, "float64", available=256 * 1024 ** 2)
    assert text == ("seeds=1000, scenario.duration=120 s at h=0.05 s (2400 instants), log=all (26 signals), "
                    "log_every=1, log_dtype=float64: the job needs 531.2 MiB (531.0 MiB of logs, "
                    "225.0 KiB of time grid), more than the 256.0 MiB of memory available; "
                    "use log=metrics (183.3 MiB), log_dtype=float32 (293.2 MiB), log_every=3 (177.2 MiB), "
                    "at most 481 seeds per job")


def test_a_binary_claims_file_is_a_usage_error(tmp_path, capsys):
    from bench.claims import cli

    path = tmp_path / "claims.yaml"
    path.write_bytes(b"claims:\n\xff\xfe\x00binary")
    assert cli.main([str(path), "--out", str(tmp_path / "out")]) == 2
    err = [line for line in capsys.readouterr().err.splitlines() if "error" in line]
    assert err == [f"depthbench-claims: error: {path}: not a text file (byte 8 is not UTF-8); a claims file "
                   "is YAML text (docs/claims.md)"]
    assert not (tmp_path / "out").exists()


@pytest.mark.usefixtures("restore_logging")
@pytest.mark.parametrize("multirun", [False, True])
def test_an_empty_results_dir_is_refused(tmp_path, monkeypatch, capsys, multirun):
    """``results_dir=`` would write to ``/runs`` or ``/multirun`` at the file system's root."""
    from bench.app import main

    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv("HYDRA_FULL_ERROR", raising=False)
    with pytest.raises(SystemExit) as info:
        main([*(["-m", "guidance=los,alos"] if multirun else []), "results_dir=", "seeds=1"])
    assert info.value.code == 2
    assert capsys.readouterr().err.strip().splitlines()[-1] == (
        "depthbench: error: results_dir is empty: give a folder (an empty one would write to the file "
        "system's root, /runs or /multirun)")
    assert not Path("/runs").exists() and not Path("/multirun").exists()


@pytest.mark.usefixtures("restore_logging")
def test_a_launcher_with_no_workers_is_refused(tmp_path, monkeypatch, capsys):
    pytest.importorskip("hydra_plugins.hydra_joblib_launcher")
    from bench.app import main

    monkeypatch.chdir(tmp_path)
    with pytest.raises(SystemExit) as info:
        main(["-m", "guidance=los,alos", "seeds=1", "hydra/launcher=joblib", "hydra.launcher.n_jobs=0",
              f"hydra.sweep.dir={tmp_path / 'sweep'}"])
    assert info.value.code == 2
    assert capsys.readouterr().err.strip().splitlines()[-1] == (
        "depthbench: error: hydra.launcher.n_jobs must be a non-zero integer (the number of parallel jobs; "
        "-1 = one per core), got 0")
    assert not (tmp_path / "sweep").exists()


PERF_DURATION = ("argument --duration: a finite number of seconds >= 0.2 expected (the half-length run's "
                 "scoring window, a quarter of it, must hold one control period h = 0.05 s), got ")


@pytest.mark.parametrize("args, message", [
    (["--duration", "inf"], PERF_DURATION + "'inf'"),
    (["--duration", "0.001"], PERF_DURATION + "'0.001'"),
    (["--json", "{tmp}"], "argument --json: '{tmp}' is a folder; give a file name such as '{tmp}/perf.json'"),
    (["--json", "{tmp}/no/such/x.json"], "argument --json: folder '{tmp}/no/such' does not exist"),
])
def test_perf_arguments_are_checked_before_measuring(tmp_path, capsys, args, message):
    from benchmarks.perf import main

    with pytest.raises(SystemExit) as info:
        main([a.format(tmp=tmp_path) for a in args])
    assert info.value.code == 2
    assert capsys.readouterr().err.strip().splitlines() == [
        "depthbench-perf: error: " + message.format(tmp=tmp_path)]
