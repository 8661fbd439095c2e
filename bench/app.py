"""The Hydra application behind the ``depthbench`` command (also ``python -m bench``).

compose -> instantiate -> simulate -> score -> write.  A job that fails
records a status row instead of taking a sweep down.
"""

from __future__ import annotations

import importlib.util
import json
import logging
import re
import sys
import traceback
from pathlib import Path

import hydra
import numpy as np
import pandas as pd
from hydra.core.hydra_config import HydraConfig
from hydra.types import RunMode
from omegaconf import DictConfig

from bench.api import build, execute, resolved_yaml
from bench.metrics import summarise
from bench.registry import PluginError, load_all
from bench.results import write_table, write_text, write_versions

log = logging.getLogger("depthbench")

PREVIEW_SIGNALS = ("z", "z_ref", "theta", "theta_ref", "delta_s", "alpha",
                   "guidance.alpha_hat", "controller.D_hat")


def job_label(hc) -> str:
    """The job's override string (``default`` for a plain run)."""
    return hc.job.override_dirname or "default"


def run_job(cfg: DictConfig, out: Path, label: str) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Run one configured job, write its files under ``out``; return its metrics table and summary."""
    parts = build(cfg)  # first: it merges the gain set into cfg
    write_text(out / "config_resolved.yaml", resolved_yaml(cfg))
    write_versions(out / "versions.json")
    traj, table = execute(parts, seeds=range(int(cfg.seeds)), h=float(cfg.h),
                          log_every=int(cfg.log_every), log=str(cfg.log))
    table["job"] = label
    write_table(table, out / "metrics")
    summary = summarise(table, by=["job"])
    write_table(summary, out / "summary")
    meta = dict(traj.meta, job=label)
    write_text(out / "meta.json", json.dumps(meta, indent=2, default=float) + "\n")
    # seed 0's main signals, for the sweep figure (bench.callbacks); internal, so parquet only
    preview = traj.run(0)
    preview.signals = {k: v for k, v in preview.signals.items() if k in PREVIEW_SIGNALS}
    write_table(preview.to_frame(), out / "preview", csv=False)
    if cfg.save_trajectory:
        write_table(traj.to_frame(), out / "trajectory")
    if cfg.plot:
        from bench.plotting import plot_runs

        title = (f"{meta['plant']}: guidance {meta['guidance']}, controller {meta['controller']}, "
                 f"estimator {meta['estimator']} ({traj.batch} seeds; shaded: scoring window)")
        plot_runs([traj], [label], out / "figure.png", title=title)
    if cfg.controller._target_ == "controllers.replay.Replay":
        report_replay(cfg, traj, parts["plant"], out)
    return table, summary


def report_replay(cfg: DictConfig, traj, plant, out: Path) -> None:
    """For replay runs: compare with the independent integration and print the sub-step study."""
    from bench.validate import replay_check, substep_convergence

    def at(dt: float):
        c = cfg.copy()
        c.plant.dt = dt
        parts = build(c)
        tr, _ = execute(parts, seeds=[0], h=float(cfg.h), log_every=1, log="all")
        return tr, parts["plant"]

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
          "have a discontinuous second derivative at zero (see README, 'Numerics').")


def print_summary(table: pd.DataFrame, label: str, summary: pd.DataFrame | None = None) -> None:
    """Print the per-index summary of one job (``summary``: its ``summarise(table, by=["job"])``)."""
    s = summarise(table) if summary is None else summary.drop(columns="job")
    s = s[s["signal"].isin(["depth", "pitch", "elevator", "convergence"])]
    runs = table.drop_duplicates("run")
    first = runs.iloc[0]
    print(f"\n{first['plant']} | guidance {first['guidance']} | controller {first['controller']} | "
          f"estimator {first['estimator']} | scenario {first['scenario']} | job {label}")
    print(f"runs ok: {int((runs['status'] == 'ok').sum())}/{len(runs)}; verdicts: "
          + ", ".join(f"{k} {v}" for k, v in runs["verdict"].value_counts().items()))
    for msg in runs.loc[runs["status"] != "ok", "message"].unique():
        print(f"  diverged: {msg}")
    timing = s["unit"].isin(["s", "1"])
    for col in ("mean", "std", "min", "max"):
        s[col] = [("never" if timing_row else "n/a") if np.isnan(v) else f"{v:.4g}"
                  for v, timing_row in zip(s[col], timing)]
    print(s.to_string(index=False))
    print("(indices over the final window; times 'never' = the band was not held for 5 s "
          "before the disturbance onset)")


def error_row(cfg: DictConfig, label: str, exc: BaseException) -> pd.DataFrame:
    """A one-row table recording a failed job (the sweep goes on)."""
    return pd.DataFrame([{
        "run": 0, "seed": -1, "status": "error", "message": f"{type(exc).__name__}: {exc}",
        "t_fail": np.nan, "signal": "job", "metric": "error", "unit": "", "value": np.nan,
        "plant": "", "guidance": "", "controller": "", "estimator": "", "scenario": "",
        "verdict": "error", "job": label,
    }])


@hydra.main(version_base="1.3", config_path="pkg://conf", config_name="config")
def app(cfg: DictConfig) -> None:
    """Run the configured job (see ``conf/config.yaml``)."""
    hc = HydraConfig.get()
    out = Path(hc.runtime.output_dir)
    label = job_label(hc)
    try:
        table, summary = run_job(cfg, out, label)
    except Exception as exc:
        if hc.mode != RunMode.MULTIRUN:
            raise
        log.error("job %s failed: %s", label, exc)
        write_text(out / "error.txt", traceback.format_exc())
        write_table(error_row(cfg, label, exc), out / "metrics")
        return
    print_summary(table, label, summary)
    print(f"\nresults written to {out}")


SWEEPER_PLUGIN = "hydra_plugins.depthbench_sweeper"
"""depthbench's Hydra sweeper (``conf/hydra/sweeper/depthbench.yaml``): composes each job once."""


def sweeper_fallback(argv: list[str]) -> list[str]:
    """The extra override ``hydra/sweeper=basic`` when depthbench's sweeper plug-in cannot be imported.

    That happens with an editable install made before the plug-in existed; Hydra's
    basic sweeper gives the same results, only composing each job's configuration
    twice.  Nothing is added when the plug-in is there or ``argv`` chooses a sweeper.
    """
    if any(re.match(r"[+~]*hydra/sweeper\b", a) for a in argv):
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


def main() -> None:
    """Console-script entry point."""
    try:
        load_all()  # a broken or clashing installed plug-in: one line naming its package, no traceback
    except PluginError as exc:
        sys.exit(f"depthbench: {exc}")
    sys.argv.extend(sweeper_fallback(sys.argv[1:]))
    app()


__all__ = ["app", "main"]
