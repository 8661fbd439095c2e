"""The two objectives and the constraint of the tracking-effort fronts (``docs/tuning.md``).

Fixed before any front was computed (docs/tuning.md, "Objectives, constraints and budget"):

* ``f1``, tracking: Table 2's depth AAE (cm) over the scoring window
  ``[WINDOW_START, T)`` of the tuning run, which starts 10 s before the
  ballast onset and holds its response;
* ``f2``, effort: the elevator's mean slew rate ``mean |delta_k - delta_(k-1)| / h``
  (deg/s) over the same window;
* violation: :data:`DIVERGED_VIOLATION` per diverged run, ``1 + std / 10 cm``
  per run the benchmark's verdict rule (:func:`bench.metrics.verdicts`, on
  the scenario's final window) calls "oscillates"; feasible means zero.

:func:`evaluation_indices` gives the Table 2 indices, the slew rate and the
verdict of evaluation runs over the benchmark's final window.
"""

from __future__ import annotations

import numpy as np

from bench.logs import METRIC_SIGNALS
from bench.metrics import error_indices, final_window, input_indices, verdicts
from bench.trajectory import STATUS_OK, Trajectory

WINDOW_START = 35.0
"""Start of the scoring window of the tuning run (s): 10 s before the ballast onset at 45 s."""

DIVERGED_VIOLATION = 100.0
"""Constraint violation of one diverged run (any oscillation scores far less)."""

OSCILLATION_STD_CM = 10.0
"""Scale of the oscillation violation: ``1 + (error std in cm) / 10`` per oscillating run."""

SIGNALS = ("z", "z_ref", "delta_s")
"""The logged signals the tuning objectives read."""

EVAL_SIGNALS = tuple(dict.fromkeys((*METRIC_SIGNALS, *SIGNALS)))
"""The logged signals :func:`evaluation_indices` reads."""

OBJECTIVES = ("f1_depth_aae_cm", "f2_slew_deg_s")
"""Names of the two objectives (columns of a front)."""


def slew_rate(delta: np.ndarray, mask: np.ndarray, dt: float) -> np.ndarray:
    """Mean ``|delta_k - delta_(k-1)| / dt`` over the instants of ``mask`` (rad/s, per row of ``delta``).

    The step into the first instant of the window counts, so that a window of
    ``n`` instants has ``n`` increments.
    """
    idx = np.flatnonzero(mask)
    lo = max(int(idx[0]) - 1, 0)
    d = np.abs(np.diff(delta[:, lo:idx[-1] + 1], axis=1))
    return d.sum(axis=1) / (len(idx) * dt)


def tuning_scores(traj: Trajectory) -> np.ndarray:
    """``(B, 3)``: depth AAE (cm), slew rate (deg/s) over the scoring window, and the violation.

    Diverged runs score NaN objectives (their candidate is infeasible).
    """
    dt = traj.meta["h"] * traj.meta["log_every"]
    win = traj.t >= WINDOW_START - 1e-9
    err = traj["z"] - traj["z_ref"]
    aae = 100.0 * np.abs(err[:, win]).mean(axis=1)
    rate = np.degrees(slew_rate(traj["delta_s"], win, dt))
    verdict = verdicts(traj)
    std_cm = 100.0 * np.nan_to_num(err[:, final_window(traj)].std(axis=1), nan=0.0)
    bad = (np.asarray(traj.status) != STATUS_OK) | ~np.isfinite(aae) | ~np.isfinite(rate)
    violation = np.where(verdict == "oscillates", 1.0 + std_cm / OSCILLATION_STD_CM, 0.0)
    violation = np.where(bad, DIVERGED_VIOLATION, violation)
    return np.stack([np.where(bad, np.nan, aae), np.where(bad, np.nan, rate), violation], axis=1)


EVAL_COLUMNS = ("depth_aae_cm", "depth_sde_cm", "depth_mae_cm", "pitch_aae_deg", "elevator_iaci_deg_s",
                "elevator_sdci_deg", "slew_deg_s", "ok", "converges")
"""Per-run evaluation columns of :func:`evaluation_indices` (``ok`` and ``converges`` are 0/1)."""


def evaluation_indices(traj: Trajectory) -> np.ndarray:
    """``(B, len(EVAL_COLUMNS))``: the Table 2 indices over the final window, slew rate and verdict flags."""
    dt = traj.meta["h"] * traj.meta["log_every"]
    win = final_window(traj)
    depth = error_indices(100.0 * (traj["z"] - traj["z_ref"])[:, win])
    pitch = error_indices(np.degrees(traj["theta"] - traj["theta_ref"])[:, win])
    elev = input_indices(np.degrees(traj["delta_s"][:, win]), dt)
    rate = np.degrees(slew_rate(traj["delta_s"], win, dt))
    ok = np.asarray(traj.status) == STATUS_OK
    out = np.stack([depth["AAE"], depth["SDE"], depth["MAE"], pitch["AAE"], elev["IACI"], elev["SDCI"], rate,
                    ok.astype(float), (verdicts(traj) == "converges").astype(float)], axis=1)
    out[~ok, :-2] = np.nan
    return out
