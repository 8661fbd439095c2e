"""The batched closed loop: plant, sensors, estimators, guidance and controller."""

from __future__ import annotations

import copy
import math
import warnings
from collections.abc import Iterable, Sequence

import numpy as np

from bench.plugin import ChannelSample, Controller, Estimator, Guidance, Observation
from bench.scenario import Scenario
from bench.trajectory import CORE_SIGNALS, STATUS_DIVERGED, STATUS_OK, Trajectory
from plants.disturbances import Ballast, no_disturbance
from plants.sensors import Sensors
from plants.vertical import VerticalPlane, ballast_mass

NOISE_CHUNK = 256
"""Control steps of noise drawn at a time (does not change the realisation)."""


class Envelope:
    """Sanity bounds; a run leaving them is marked diverged at that time.

    Parameters
    ----------
    max_pitch_deg : float, default 80.0
        Largest admissible ``|theta|`` (deg).
    max_depth_error : float, default 50.0
        Largest admissible ``|z - z_ref|`` (m).
    """

    def __init__(self, max_pitch_deg: float = 80.0, max_depth_error: float = 50.0) -> None:
        if not (0 < max_pitch_deg <= 90):
            raise ValueError(f"envelope max_pitch_deg must lie in (0, 90], got {max_pitch_deg!r}")
        if not max_depth_error > 0:
            raise ValueError(f"envelope max_depth_error must be positive, got {max_depth_error!r}")
        self.max_pitch_deg = max_pitch_deg
        self.max_depth_error = max_depth_error


def check_windows(estimator: Estimator, controller: Controller, guidance: Guidance) -> None:
    """Warn when the planning windows break the paper's ordering ``td < tc < tf``.

    Only the plug-ins that have such a window (attributes ``td``, ``tc``,
    ``tf``) take part; the ordering is a recommendation, not a requirement
    (the paper itself runs ``tf = 6 < tc = 9``).
    """
    windows = [(n, getattr(p, n, None)) for n, p in
               (("td", estimator), ("tc", controller), ("tf", guidance))]
    present = [(n, v) for n, v in windows if v is not None]
    for (n1, v1), (n2, v2) in zip(present, present[1:]):
        if not v1 < v2:
            warnings.warn(
                f"planning windows break td < tc < tf: {n1} = {v1} s is not below {n2} = {v2} s "
                "(legal, but the layers no longer converge in sequence)",
                stacklevel=3,
            )


def _clone(plugin):
    """A fresh, unfitted copy with the same hyper-parameters."""
    return copy.deepcopy(plugin)


def simulate(
    plant: VerticalPlane,
    guidance: Guidance,
    controller: Controller,
    estimator: Estimator | tuple[Estimator, Estimator],
    scenario: Scenario,
    sensors: Sensors | None = None,
    disturbance: Ballast | None = None,
    seeds: int | Iterable[int] = 10,
    h: float = 0.05,
    log_every: int = 1,
    envelope: Envelope | None = None,
) -> Trajectory:
    """Simulate ``B`` closed-loop runs at once, one per seed index.

    Each control period ``h`` the loop measures (with seeded noise), estimates
    the depth error and its rate, computes the guidance's pitch reference,
    estimates the pitch error and its rate, asks the controller for an
    elevator command, saturates and rate-limits it, logs, and advances the
    plant by ``h / plant.dt`` RK4 sub-steps with the elevator held (ZOH).

    Parameters
    ----------
    plant : VerticalPlane
        The shared vehicle model.
    guidance, controller : Guidance, Controller
        Plug-in instances (reset here; the caller's objects are not modified).
    estimator : Estimator or (Estimator, Estimator)
        One estimator cloned for the depth and pitch channels, or a pair.
    scenario : Scenario
        Reference and duration; the vehicle starts trimmed and level at ``z0``.
    sensors : Sensors, optional
        Measurement noise; default the paper's accuracies.
    disturbance : Ballast, optional
        Ballast water; default none.
    seeds : int or iterable of int, default 10
        Seed indices (``10`` means ``0..9``); one run per index.
    h : float, default 0.05
        Control period (s), an integer multiple of ``plant.dt``.
    log_every : int, default 1
        Log every ``log_every``-th control instant (memory for large batches).
    envelope : Envelope, optional
        Divergence bounds.

    Returns
    -------
    Trajectory
        Logged signals, per-run status, message and failure time.
    """
    if not (isinstance(h, (int, float)) and math.isfinite(h) and h > 0):
        raise ValueError(f"control period h must be a positive number of seconds, got {h!r}")
    if int(log_every) != log_every or log_every < 1:
        raise ValueError(f"log_every must be a positive integer, got {log_every!r}")
    seeds = np.arange(seeds) if isinstance(seeds, (int, np.integer)) else np.asarray(list(seeds))
    if seeds.ndim != 1 or len(seeds) == 0:
        raise ValueError("seeds must be a positive count or a non-empty sequence of integers")
    sensors = Sensors() if sensors is None else sensors
    disturbance = no_disturbance() if disturbance is None else disturbance
    envelope = Envelope() if envelope is None else envelope
    n_sub = plant.substeps(h)
    n_steps = round(scenario.duration / h)
    if n_steps < 1:
        raise ValueError(f"scenario duration {scenario.duration} s is shorter than h = {h} s")
    batch = len(seeds)

    est_z, est_th = (estimator if isinstance(estimator, Sequence) else (estimator, estimator))
    est_z, est_th = _clone(est_z), _clone(est_th)
    guidance, controller = _clone(guidance), _clone(controller)
    check_windows(est_z, controller, guidance)
    for layer in (est_z, est_th, guidance, controller):
        layer.reset(plant, h, batch)

    kernel = plant.kernel()
    p, dvec = plant.p, disturbance.pack(plant.params)
    x0, delta0 = plant.trim(scenario.z0)
    x = np.repeat(x0[:, None], batch, axis=1).copy()
    u = plant.u
    delta_max = plant.delta_max
    rate_step = math.inf if plant.rate_limit_deg is None else math.radians(plant.rate_limit_deg) * h

    t_grid = h * np.arange(n_steps)
    z_ref_all, z_ref_dot_all = scenario.reference(t_grid)
    n_log = (n_steps + log_every - 1) // log_every
    internal_keys = [
        (f"{prefix}.{name}", layer, name)
        for prefix, layer in (("guidance", guidance), ("controller", controller),
                              ("est_depth", est_z), ("est_pitch", est_th))
        for name in layer.internal_names
    ]
    logs = {k: np.full((batch, n_log), np.nan) for k in CORE_SIGNALS}
    logs.update({k: np.full((batch, n_log), np.nan) for k, _, _ in internal_keys})

    noise = sensors.stream(seeds)
    status = np.full(batch, STATUS_OK, dtype=object)
    message = ["stayed within the envelope"] * batch
    t_fail = np.full(batch, np.nan)
    alive = np.ones(batch, dtype=bool)
    max_pitch = math.radians(envelope.max_pitch_deg)
    delta = np.full(batch, delta0)
    theta_ref_prev = None
    chunk = np.empty((3, 0, batch))

    with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
        for k in range(n_steps):
            t = k * h
            c = k % NOISE_CHUNK
            if c == 0:
                chunk = noise.draw(min(NOISE_CHUNK, n_steps - k))
            w, q, z, th = x[0], x[1], x[2], x[3]
            z_ref = np.full(batch, z_ref_all[k])
            z_ref_dot = np.full(batch, z_ref_dot_all[k])
            z_meas = z + chunk[0, c]
            th_meas = th + chunk[1, c]
            q_meas = q + chunk[2, c]
            obs = Observation(t, z_meas, th_meas, q_meas, z_ref, z_ref_dot)

            z_dot = -u * np.sin(th) + w * np.cos(th)
            obs.z_e, obs.z_e_dot = est_z.step(
                t, ChannelSample(z_meas - z_ref, z - z_ref, z_dot - z_ref_dot)
            )
            theta_ref = guidance.step(t, obs)
            theta_ref_dot = (np.zeros(batch) if theta_ref_prev is None
                             else (theta_ref - theta_ref_prev) / h)
            theta_ref_prev = theta_ref
            obs.theta_ref = theta_ref
            obs.theta_e, obs.theta_e_dot = est_th.step(
                t, ChannelSample(th_meas - theta_ref, th - theta_ref, q - theta_ref_dot,
                                 q_meas - theta_ref_dot)
            )
            cmd = controller.step(t, obs)
            target = np.clip(cmd, -delta_max, delta_max)
            if rate_step < math.inf:
                target = delta + np.clip(target - delta, -rate_step, rate_step)
            delta = target

            if k % log_every == 0:
                j = k // log_every
                row = {
                    "z": z, "z_ref": z_ref, "theta": th, "theta_ref": theta_ref,
                    "delta_s": delta, "delta_cmd": cmd, "w": w, "q": q,
                    "z_meas": z_meas, "theta_meas": th_meas, "q_meas": q_meas,
                    "z_e_hat": obs.z_e, "z_e_dot_hat": obs.z_e_dot,
                    "theta_e_hat": obs.theta_e, "theta_e_dot_hat": obs.theta_e_dot,
                    "alpha": np.arctan2(w, u),
                    "ballast_mass": np.full(batch, ballast_mass(t, dvec[0], dvec[1], dvec[2])),
                }
                for key, value in row.items():
                    logs[key][:, j] = value
                for key, layer, name in internal_keys:
                    logs[key][:, j] = layer.internals()[name]
                if not np.all(alive):
                    for key in logs:
                        logs[key][~alive, j] = np.nan

            kernel(x, delta, t, h, n_sub, p, dvec)

            bad = alive & ~(
                np.isfinite(x).all(axis=0)
                & (np.abs(x[3]) <= max_pitch)
                & (np.abs(x[2] - z_ref) <= envelope.max_depth_error)
            )
            if np.any(bad):
                for b in np.flatnonzero(bad):
                    status[b] = STATUS_DIVERGED
                    t_fail[b] = t + h
                    message[b] = _failure_reason(x[:, b], z_ref[b], t + h, envelope)
                alive &= ~bad
                x[:, ~alive] = np.nan
                if not np.any(alive):
                    break

    meta = {
        "plant": plant.params.name,
        "guidance": guidance.label(),
        "controller": controller.label(),
        "estimator": est_z.label(),
        "scenario": scenario.name,
        "h": h,
        "dt": plant.dt,
        "log_every": log_every,
        "duration": scenario.duration,
        "final_window": scenario.final_window,
        "step_size": scenario.step_size(),
        "trim_delta": delta0,
        "u": u,
    }
    t_log = t_grid[::log_every]
    return Trajectory(t_log, logs, seeds, status.astype(str), message, t_fail, meta)


def _failure_reason(xb: np.ndarray, z_ref: float, t: float, env: Envelope) -> str:
    if not np.all(np.isfinite(xb)):
        return f"state became non-finite at t = {t:.2f} s"
    if abs(xb[3]) > math.radians(env.max_pitch_deg):
        return (f"|pitch| = {math.degrees(abs(xb[3])):.1f} deg exceeded "
                f"{env.max_pitch_deg} deg at t = {t:.2f} s")
    return (f"|depth error| = {abs(xb[2] - z_ref):.1f} m exceeded "
            f"{env.max_depth_error} m at t = {t:.2f} s")
