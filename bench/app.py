"""The Hydra application behind the ``depthbench`` command (also ``python -m bench``).

compose -> instantiate -> simulate -> score -> write.  A job that fails
records a status row instead of taking a sweep down.
"""

from __future__ import annotations

import contextlib
import importlib.util
import json
import logging
import os
import re
import shutil
import sys
import traceback
from collections.abc import Sequence
from pathlib import Path

import hydra
import numpy as np
import pandas as pd
from hydra.core.hydra_config import HydraConfig
from hydra.types import RunMode
from omegaconf import DictConfig

from bench.api import Job, check_config, chooses, compose_config, execute, prepare, resolved_yaml, take_job
from bench.config_check import ConfigError, check_output_folder
from bench.console import closing_note, quiet_warnings, step_progress
from bench.helptext import HELP_FLAGS, register_resolver
from bench.jobstore import (
    MARKER,
    STAGING_PREFIX,
    WRITE_ERRORS,
    config_hash,
    job_key,
    note_write_error,
    publish,
    staging,
    sweep_label,
    why_recompute,
    withdraw,
)
from bench.metrics import summarise
from bench.plugin_configs import store_plugin_configs
from bench.registry import PluginError
from bench.results import write_table, write_text, write_versions
from bench.tables import summary_text

log = logging.getLogger("depthbench")

PREVIEW_SIGNALS = ("z", "z_ref", "theta", "theta_ref", "delta_s", "alpha",
                   "guidance.alpha_hat", "controller.D_hat", "z_meas", "z_e_hat", "z_e_dot_hat")
BAND_SIGNALS = ("z", "z_ref", "theta", "theta_ref", "delta_s", "guidance.alpha_hat", "controller.D_hat")
"""Signals whose per-instant spread over seeds a job stores (``bands.parquet``, for report figures)."""


def job_label(hc) -> str:
    """The job's override string (``default`` for a plain run); in a sweep, the unique label its
    sweeper recorded (``jobs.json``: ``-m seeds=2,3`` gives ``seeds=2`` and ``seeds=3``)."""
    if hc.mode == RunMode.MULTIRUN:
        label = sweep_label(Path(hc.sweep.dir), int(hc.job.num))
        if label is not None:
            return label
    return hc.job.override_dirname or "default"


def run_job(job: Job, out: Path, label: str, progress: bool = False) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Run one prepared job, write its files under ``out``; return its metrics table and summary.

    ``out`` is a staging folder (:func:`bench.jobstore.staging`): the caller
    publishes its files when the job is done.  With ``progress``, a bar over
    the simulation's steps shows on an interactive stderr (a single run; a
    sweep has its own bar of jobs).
    """
    cfg = job.cfg
    write_text(out / "config_resolved.yaml", resolved_yaml(cfg))
    write_versions(out / "versions.json")
    sim = job.simulation
    runs = len(sim.seeds)
    with step_progress(runs * sim.setup.n_steps, f"simulating {runs} runs x {sim.setup.n_steps} steps",
                       enabled=progress and job.population is None) as tick:
        sim.setup.tick = tick
        traj, table = execute(job)
    if isinstance(traj, list):  # a population: its first batch stands for the figures
        traj = traj[0]
    table["job"] = label
    write_table(table, out / "metrics")
    summary = summarise(table, by=["job"])
    write_table(summary, out / "summary")
    meta = traj.info.to_dict() | {"job": label}
    write_text(out / "meta.json", json.dumps(meta, indent=2, default=float) + "\n")
    # seed 0's main signals, for the sweep figure (bench.callbacks); internal, so parquet only
    preview = traj.run(0)
    preview.signals = {k: v for k, v in preview.signals.items() if k in PREVIEW_SIGNALS}
    write_table(preview.to_frame(), out / "preview", csv=False)
    write_table(seed_bands(traj, BAND_SIGNALS), out / "bands", csv=False)
    if cfg.save_trajectory:
        write_table(traj.to_frame(), out / "trajectory")
    if cfg.plot and preview.signals:
        from bench.plotting import plot_runs

        info = traj.info
        title = (f"{info.plant}: guidance {info.guidance}, controller {info.controller}, "
                 f"estimator {info.estimator}\n({traj.batch} seeds, seed 0 drawn; shaded: scoring window)")
        plot_runs([traj], None, out / "figure.png", title=title)
    if cfg.controller._target_ == "controllers.replay.Replay":
        report_replay(cfg, traj, job.parts["plant"], out)
    return table, summary


def seed_bands(traj, signals: tuple[str, ...]) -> pd.DataFrame:
    """Per-instant minimum, median and maximum over seeds of ``signals`` (those logged), SI units.

    Columns ``t`` and ``<signal>:min``, ``<signal>:median``, ``<signal>:max``; a
    run's values after it diverged are ``NaN`` and left out (an instant where
    every run has diverged is ``NaN``).
    """
    cols: dict[str, np.ndarray] = {"t": traj.t}
    for key in signals:
        if key in traj.signals:
            lo, mid, hi = _min_median_max(np.asarray(traj.signals[key], dtype=float))
            cols[f"{key}:min"], cols[f"{key}:median"], cols[f"{key}:max"] = lo, mid, hi
    return pd.DataFrame(cols)


def _min_median_max(v: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Column-wise minimum, median and maximum of ``v`` (shape ``(B, n)``) ignoring NaN.

    One sort along the runs (NaN sort last) instead of ``numpy.nanquantile``,
    which took most of a sweep job's time; the median interpolates as numpy's
    default (linear) quantile does.  A column of NaN only gives NaN.
    """
    s = np.sort(v, axis=0)
    k = np.sum(~np.isnan(v), axis=0)
    cols = np.arange(v.shape[1])
    last = np.maximum(k - 1, 0)
    below, above = s[last // 2, cols], s[np.minimum(k // 2, last), cols]  # the middle pair
    lo, hi = s[0, cols], s[last, cols]
    mid = above - (above - below) * 0.5
    empty = k == 0
    return (np.where(empty, np.nan, lo), np.where(empty, np.nan, mid), np.where(empty, np.nan, hi))


def report_replay(cfg: DictConfig, traj, plant, out: Path) -> None:
    """For replay runs: compare with the independent integration and print the sub-step study."""
    from bench.model_validation import replay_check, substep_convergence

    def at(dt: float):
        c = cfg.copy()
        c.plant.dt = dt
        job = prepare(c, seeds=[0], log_every=1, log="all")
        return execute(job)[0], job.parts["plant"]

    if traj.status[0] != "ok":
        print(f"\nreplay check skipped: the open-loop run {traj.message[0]}")
        return
    # the check needs the full state of run 0: re-run only if the job did not log it
    ref_traj = traj if {"w", "q", "theta"} <= traj.signals.keys() else at(plant.dt)[0]
    err, _, _ = replay_check(ref_traj, plant)
    print(f"\nreplay check: max |z_engine - z_independent| = {err:.3e} m over "
          f"{ref_traj.t[-1]:.1f} s at dt = {plant.dt} s (independent DOP853, rtol = atol = 1e-12)")

    h = float(cfg.h)
    table = substep_convergence(at, [h, h / 2, h / 4, h / 8])
    write_table(table, out / "replay_convergence")
    print("sub-step convergence against the same independent solution:")
    print(table.to_string(index=False, float_format=lambda v: f"{v:.3g}"))
    print("order_smooth: over the stretch before w or q first changes sign, where the model is smooth\n"
          "and RK4 shows its fourth order. Over the whole run the order is irregular: w|w| and q|q|\n"
          "have a discontinuous second derivative at zero (see docs/inside.md, 'Numerics').")


def print_summary(table: pd.DataFrame, label: str, summary: pd.DataFrame | None = None) -> None:
    """Print the per-index summary of one job (``summary``: its ``summarise(table, by=["job"])``)."""
    s = summarise(table) if summary is None else summary.drop(columns="job")
    s = s[s["signal"].isin(["depth", "pitch", "elevator", "convergence"])]
    s = s.assign(note=s["note"].where(s["note"] != "never", ""))  # the numbers say "never" already
    runs = table.drop_duplicates("run")
    first = runs.iloc[0]
    print(f"\n{first['plant']} | guidance {first['guidance']} | controller {first['controller']} | "
          f"estimator {first['estimator']} | scenario {first['scenario']} | job {label}")
    print(f"runs ok: {int((runs['status'] == 'ok').sum())}/{len(runs)}; verdicts: "
          + ", ".join(f"{k} {v}" for k, v in runs["verdict"].value_counts().items()))
    for msg in runs.loc[runs["status"] != "ok", "message"].unique():
        print(f"  diverged: {msg}")
    if s.empty:
        print("(no indices: log=none keeps no signals, only each run's status)")
        return
    print(summary_text(s).to_string(index=False))
    print("(indices over the final window; times 'never' = the band was not held for 5 s "
          "before the disturbance onset)")


def error_row(label: str, exc: BaseException) -> pd.DataFrame:
    """A one-row table recording a failed job (the sweep goes on)."""
    return pd.DataFrame([{
        "run": 0, "seed": -1, "status": "error", "message": f"{type(exc).__name__}: {exc}",
        "t_fail": np.nan, "signal": "job", "metric": "error", "unit": "", "value": np.nan,
        "plant": "", "guidance": "", "controller": "", "estimator": "", "scenario": "",
        "verdict": "error", "job": label,
    }])


def task(cfg: DictConfig) -> None:
    """One job of the app: check, skip if cached, run into a staging folder, publish.

    A usage error (:class:`~bench.config_check.ConfigError`) of a single run
    propagates to :func:`main` (exit code 2) after removing the run folder
    Hydra made for it; in a sweep it is recorded as the job's ``error`` row,
    like any other failure of a job.  A job whose folder holds a finished
    result with the same key is skipped unless ``force=true``.  The warning settings of
    :func:`bench.console.quiet_warnings` are set here too: a launcher's worker processes
    (joblib, submitit) run this function, not :func:`main`.
    """
    quiet_warnings()
    hc = HydraConfig.get()
    out = Path(hc.runtime.output_dir)
    label = job_label(hc)
    multirun = hc.mode == RunMode.MULTIRUN
    verbose = int(cfg.get("verbose", 0))
    console_logging(verbose)
    try:
        key = job_key(cfg)
        if reuse(cfg, out, label, key, quiet=multirun and verbose < 1):
            return
        withdraw(out)
        job = take_job(cfg)  # checked and prepared once (before Hydra started, or by the sweeper)
    except ConfigError as exc:
        if not multirun:
            discard_run_dir(out)
            raise
        record_failure(out, label, key, exc)
        return
    with staging(out) as tmp:
        try:
            table, summary = run_job(job, tmp, label, progress=not multirun and verbose >= 0)
        except KeyboardInterrupt:
            if not multirun:  # the staging folder goes with the context; Hydra's files with this
                discard_run_dir(out, staging_too=True)
            raise
        except Exception as exc:
            if not multirun:
                raise
            record_failure(out, label, key, exc)
            return
        publish(tmp, out, key, "ok", label, config_hash(cfg))
    if verbose >= 1:
        print_summary(table, label, summary)
        print(f"\nresults written to {out}")
    elif not multirun:
        envelope = (float(cfg.envelope.max_pitch_deg), float(cfg.envelope.max_depth_error))
        print("\n" + closing_note(out, "run", envelope))


def console_logging(verbose: int) -> None:
    """Below ``verbose=2`` the console shows warnings and errors only; the job's ``app.log`` keeps all."""
    level = logging.INFO if verbose >= 2 else logging.WARNING
    for handler in logging.getLogger().handlers:
        if isinstance(handler, logging.StreamHandler) and not isinstance(handler, logging.FileHandler):
            handler.setLevel(level)


def reuse(cfg: DictConfig, out: Path, label: str, key: str, quiet: bool = False) -> bool:
    """Whether the job's folder holds its intact result (then it is skipped); else say why it runs again.

    Reused only when the marker says ``ok`` with this key and every file it
    lists has the recorded size and SHA-256 (:func:`bench.jobstore.why_recompute`).
    A folder that held a result is recomputed with its reason printed
    (``force=true``, configuration or code changed, a file missing or damaged).
    ``quiet`` (a sweep below ``verbose=1``): a reused job is not announced on the console.
    """
    reason = "force=true" if cfg.get("force", False) else why_recompute(out, key, config_hash(cfg))
    if reason is None:
        (out / MARKER).touch()  # confirmed by this sweep (its progress bar counts it)
        log.info("job %s: already finished with this configuration and code (cached; force=true "
                 "recomputes)", label)
        if not quiet:
            print(f"\njob {label}: cached result in {out} (force=true recomputes)")
        return True
    if (out / MARKER).exists():
        log.info("job %s: recomputing: %s", label, reason)
        print(f"\njob {label}: recomputing the result in {out}: {reason}")
    return False


def record_failure(out: Path, label: str, key: str, exc: BaseException) -> None:
    """Publish a failed job's ``error`` row and traceback, with an ``error`` marker (never cached)."""
    log.error("job %s failed: %s", label, exc)
    try:
        with staging(out) as tmp:
            write_text(tmp / "error.txt", traceback.format_exc())
            write_table(error_row(label, exc), tmp / "metrics")
            publish(tmp, out, key, "error", label)
    except OSError as write_error:  # a full disk: the job stays unfinished (no marker), the sweep goes on
        text = note_write_error(f"job {label}: its failure could not be recorded", write_error)
        log.error("%s; it is rerun next time", text)


def discard_run_dir(out: Path, staging_too: bool = False) -> None:
    """Remove the folder Hydra made for a run refused as a usage error, if it holds only Hydra's files
    (and, with ``staging_too``, staging folders: an interrupted run's)."""
    hydra_files = [out / ".hydra", *out.glob("*.log")]
    if staging_too:
        hydra_files += list(out.glob(f"{STAGING_PREFIX}*"))
    if any(p not in hydra_files for p in out.iterdir()):
        return
    for p in hydra_files:
        if p.is_dir():
            shutil.rmtree(p, ignore_errors=True)
        else:
            p.unlink(missing_ok=True)
    with contextlib.suppress(OSError):
        out.rmdir()


app = hydra.main(version_base="1.3", config_path="pkg://conf", config_name="config")(task)
"""The Hydra application (see ``conf/config.yaml``)."""


SWEEPER_PLUGIN = "hydra_plugins.depthbench_sweeper"
"""depthbench's Hydra sweeper (``conf/hydra/sweeper/depthbench.yaml``): composes each job once."""


def sweeper_fallback(argv: list[str]) -> list[str]:
    """The extra override ``hydra/sweeper=basic`` when depthbench's sweeper plug-in cannot be imported.

    That happens with an editable install made before the plug-in existed; Hydra's
    basic sweeper gives the same results, only composing each job's configuration
    twice.  Nothing is added when the plug-in is there or ``argv`` chooses a sweeper.
    """
    if chooses(argv, "hydra/sweeper"):
        return []
    try:
        if importlib.util.find_spec(SWEEPER_PLUGIN) is not None:
            return []
    except ImportError:  # no hydra_plugins package at all
        pass
    if any(a in ("-m", "--multirun") for a in argv):
        print(f"depthbench: the sweeper plug-in {SWEEPER_PLUGIN} is not importable (an install older "
              "than it?), so Hydra's basic sweeper runs the sweep; reinstall depthbench "
              "(pip install -e .) to compose each job once.", file=sys.stderr)
    return ["hydra/sweeper=basic"]


HELP_PAGE = "hydra/help=depthbench"
"""The override that selects depthbench's ``--help`` page (``conf/hydra/help/depthbench.yaml``)."""


def help_page(argv: list[str]) -> list[str]:
    """``[HELP_PAGE]`` when ``argv`` asks for ``--help`` and chooses no help page itself, else ``[]``.

    The page is not in ``conf/config.yaml``'s defaults: its template is one
    long string of interpolations, which OmegaConf parses again at each
    step of every composition (10.7 % of a composition's Python calls,
    551,560 against 492,158, measured on 2026-12-18), for a page that only
    ``--help`` shows.
    """
    if not any(a in HELP_FLAGS for a in argv) or chooses(argv, "hydra/help"):
        return []
    return [HELP_PAGE]


HYDRA_FLAGS_WITHOUT_RUN = ("help", "hydra_help", "version", "cfg", "info", "shell_completion",
                           "experimental_rerun")
"""Hydra command-line flags after which no job runs (nothing to check beforehand)."""


def main(argv: Sequence[str] | None = None) -> None:
    """Console-script entry point: the app, with usage errors as one line and exit code 2.

    A single run's configuration is composed and checked
    (:func:`bench.api.check_config`) before Hydra creates its run
    folder; a sweep's jobs are all checked by depthbench's sweeper before the
    first one starts.  Usage errors (an unknown config option or key, a value
    out of range, a malformed file) print ``depthbench: error: ...`` and exit
    with code 2; ``--debug`` or ``HYDRA_FULL_ERROR=1`` shows the traceback.
    A broken or clashing installed plug-in is reported in one line naming its
    package, with exit code 1 (the installation, not the command, is wrong).
    """
    try:
        store_plugin_configs()  # loads every plug-in; one without a config file gets its constructor's
    except PluginError as exc:
        sys.exit(f"depthbench: {exc}")
    register_resolver()
    quiet_warnings()
    args = list(sys.argv[1:] if argv is None else argv)
    debug = "--debug" in args or os.environ.get("HYDRA_FULL_ERROR") == "1"
    args = [a for a in args if a != "--debug"]
    args += sweeper_fallback(args) + help_page(args)
    sys.argv = [sys.argv[0], *args]
    previous = os.environ.get("HYDRA_FULL_ERROR")
    os.environ["HYDRA_FULL_ERROR"] = "1"  # Hydra raises instead of printing: errors are handled here
    try:
        precheck(args)
        WRITE_ERRORS.clear()
        app()
        if WRITE_ERRORS:  # written around (the sweep went on): still not what was asked
            more = f" (and {len(WRITE_ERRORS) - 1} more write errors)" if len(WRITE_ERRORS) > 1 else ""
            print(f"depthbench: error: {WRITE_ERRORS[0]}{more}", file=sys.stderr)
            sys.exit(2)
    except KeyboardInterrupt as exc:
        if debug:
            raise
        print(f"depthbench: {interrupted_message(exc)}", file=sys.stderr)
        sys.exit(130)
    except Exception as exc:
        message = usage_message(exc)  # Hydra's MissingConfigException is an OSError too: asked first
        if message is None and isinstance(exc, OSError):
            message = one_line_os_error(exc)
        if debug or message is None:
            raise
        print(f"depthbench: error: {message}", file=sys.stderr)
        sys.exit(2)
    finally:
        if previous is None:
            os.environ.pop("HYDRA_FULL_ERROR", None)
        else:
            os.environ["HYDRA_FULL_ERROR"] = previous


def precheck(args: Sequence[str]) -> None:
    """Compose and check a single run's configuration before Hydra makes its run folder.

    Sweeps are checked job by job by depthbench's sweeper; runs with Hydra's
    informational flags (``--cfg``, ``--help``, ...) or another config
    source are left to Hydra.
    """
    from hydra._internal.utils import get_args_parser

    parsed, _ = get_args_parser().parse_known_args(list(args))
    if parsed.multirun or parsed.config_path or parsed.config_name or parsed.config_dir:
        return
    if any(getattr(parsed, flag, None) for flag in HYDRA_FLAGS_WITHOUT_RUN):
        return
    overrides = [o for o in parsed.overrides if not re.match(r"[+~]*hydra[./]", o)]
    cfg = compose_config(overrides)
    check_output_folder(cfg.results_dir, "results_dir")  # before Hydra creates the run folder in it
    check_config(cfg)


def interrupted_message(exc: BaseException) -> str:
    """The one line printed on Ctrl-C: what was kept and how to resume."""
    sweep_dir = getattr(exc, "sweep_dir", None)
    if sweep_dir is None:
        return ("interrupted (Ctrl-C): nothing of this run was published (its folder is removed); "
                "run the command again to start it over")
    return (f"interrupted (Ctrl-C): the finished jobs are kept in {sweep_dir}, the unfinished ones left "
            f"nothing; resume with the same command and hydra.sweep.dir={sweep_dir} (finished jobs are "
            "skipped)")


def one_line_os_error(exc: OSError) -> str:
    """An OSError in one line: ``No space left on device: /path`` (its reason, then its file)."""
    reason = exc.strerror or (str(exc).strip().splitlines() or [type(exc).__name__])[0]
    return f"{reason}: {exc.filename}" if exc.filename else reason


def usage_message(exc: BaseException) -> str | None:
    """A one-line message for a usage error, or ``None`` for anything else (a bug: traceback)."""
    from hydra.errors import HydraException
    from omegaconf.errors import OmegaConfBaseException

    if isinstance(exc, ConfigError):
        return str(exc)
    if not isinstance(exc, (HydraException, OmegaConfBaseException)):
        return None
    cause = exc.__cause__
    text = str(exc) + ("\n" + str(cause) if cause is not None else "")
    missing = re.search(r"Could not find '([^']+)/([^']+)'", text)
    if missing:
        group, option = missing.groups()
        options = re.findall(r"^\t(\S+)$", text, flags=re.MULTILINE)
        valid = f"; valid ones are {options}" if options else ""
        return f"{group}={option}: no such option in config group '{group}'{valid}"
    key = re.search(r"Could not override '([^']+)'", text)
    if key and "not in struct" in text:
        name = key.group(1)
        return (f"{name}: no such key in the configuration (check the spelling, or add a new key "
                f"with +{name}=...)")
    first = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
    if getattr(exc, "override", None):  # Hydra's OverrideParseException
        return f"cannot parse the override {exc.override!r}: {first}"
    if cause is not None and str(cause).strip():
        first += f": {str(cause).strip().splitlines()[0]}"
    return first


__all__ = ["app", "main", "task"]
