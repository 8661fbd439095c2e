"""The batched closed loop: plant, sensors, estimators, guidance and controller.

Performance notes (figures in ``docs/performance.md``; ``depthbench-perf``
reproduces them):

* With the numba plant kernel the per-step glue runs in three compiled calls
  between the plug-ins (:func:`plants.kernels.measure`,
  :func:`plants.kernels.pitch_sample`, :func:`plants.kernels.command_advance`):
  measurements, channel samples, saturation, logging of the engine's signals,
  RK4 over the period and the envelope test.  Their numpy twins
  (:class:`plants.steps.NumpySteps`, same arguments) serve the one loop for
  other kernels (the numpy backend, or a plant subclass with its own kernel),
  and take over a step whose plug-in output is not a float64 array of length
  ``B``.  Both compute the same operations run by run, so results agree to
  round-off.
* Large batches (``B >= 2 * BLOCK_MIN_RUNS``) are split into blocks of runs,
  each with its own plug-in copies, simulated in threads: the compiled
  kernels release the GIL, so one block integrates while another runs its
  numpy plug-ins.  ``DEPTHBENCH_THREADS=1`` keeps one block.
* Every run is computed by the same operations whatever the batch, its split
  or its neighbours: a run's result never depends on the rest of the batch.
* Plug-ins receive fresh arrays every step, as before (views of one array
  allocated per step), so a plug-in may keep references to its inputs.
* Logs are preallocated time-major, ``(signal, instant, run)``, and written
  in place by the kernels; the returned ``(B, n)`` arrays are transposed
  views (Fortran-ordered).  ``log`` selects signals, ``log_every``
  decimates, ``log_dtype`` may halve the memory.
"""

from __future__ import annotations

import copy
import dataclasses
import math
import os
import threading
import warnings
from collections.abc import Iterable, Sequence
from concurrent.futures import ThreadPoolExecutor
from typing import Any

import numpy as np

from bench.plugin import ChannelSample, Controller, Estimator, Guidance, Observation
from bench.scenario import Scenario
from bench.trajectory import CORE_SIGNALS, STATUS_DIVERGED, STATUS_OK, Trajectory
from plants.disturbances import Ballast, no_disturbance
from plants.sensors import Sensors
from plants.steps import COMMAND_LOG, MEASURE_LOG, PITCH_LOG, NumpySteps
from plants.vertical import VerticalPlane

NOISE_CHUNK = 64
"""Control steps of noise drawn at a time (does not change the realisation).

The chunk is run-major, so each step reads one row per run from a different
place: 64 steps keep a chunk of 1000 runs in 1.5 MB (few TLB misses) at a
small cost in generator calls; 256 made the measurement kernel 1.5-3x slower."""

METRIC_SIGNALS = ("z", "z_ref", "theta", "theta_ref", "delta_s", "z_e_hat", "theta_e_hat")
"""The signals :func:`bench.metrics.compute_metrics` reads (``log="metrics"``)."""

LOG_PRESETS = {"all": None, "metrics": METRIC_SIGNALS, "none": ()}
"""Named signal selections for ``simulate(log=...)`` (``None`` = every signal)."""

LOG_DTYPES = (np.dtype(np.float64), np.dtype(np.float32))
"""The storage types ``simulate(log_dtype=...)`` accepts."""

BLOCK_MIN_RUNS = 1024
"""Smallest block of runs simulated by its own thread (batches of at least twice this split).

Smaller blocks lose more to the plug-ins' GIL-held numpy calls than the
threads gain (measured in ``docs/performance.md``)."""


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


def check_windows(
    estimator: Estimator | Sequence[Estimator], controller: Controller, guidance: Guidance
) -> None:
    """Warn when the planning windows break the paper's ordering ``td < tc < tf``.

    Only the plug-ins that have such a window (attributes ``td``, ``tc``,
    ``tf``) take part; with a pair of estimators the larger ``td`` counts.
    Windows may be per-run arrays; the warning fires if any run breaks the
    order.  The ordering is a recommendation, not a requirement (the paper
    itself runs ``tf = 6 < tc = 9``).
    """
    estimators = estimator if isinstance(estimator, Sequence) else (estimator,)
    tds = [np.max(e.td) for e in estimators if getattr(e, "td", None) is not None]
    windows = [("td", max(tds) if tds else None), ("tc", getattr(controller, "tc", None)),
               ("tf", getattr(guidance, "tf", None))]
    present = [(n, v) for n, v in windows if v is not None]
    for (n1, v1), (n2, v2) in zip(present, present[1:]):
        if not np.all(np.asarray(v1) < np.asarray(v2)):
            warnings.warn(
                f"planning windows break td < tc < tf: {n1} = {v1} s is not below {n2} = {v2} s "
                "(legal, but the layers no longer converge in sequence)",
                stacklevel=3,
            )


def _clone(plugin):
    """A fresh, unfitted copy with the same hyper-parameters."""
    return copy.deepcopy(plugin)



def _fused_kernels(kernel):
    """The compiled step helpers when ``kernel`` is the numba RK4 kernel, else ``None``."""
    try:
        from plants import kernels
    except ImportError:
        return None
    return kernels if kernel is kernels.rk4_advance else None


def _available_threads() -> int:
    """Threads for blocks of runs: ``DEPTHBENCH_THREADS``, else the usable cores."""
    env = os.environ.get("DEPTHBENCH_THREADS")
    if env:
        try:
            return max(1, int(env))
        except ValueError:
            raise ValueError(f"DEPTHBENCH_THREADS must be a positive integer, got {env!r}") from None
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not Linux
        return os.cpu_count() or 1


def _select_signals(log, available: list[str]) -> list[str]:
    """Resolve ``simulate(log=...)`` to logged names, in the canonical order."""
    if log is None:
        return list(available)
    if isinstance(log, str):
        if log not in LOG_PRESETS:
            raise ValueError(
                f"unknown log preset {log!r}; valid ones are {sorted(LOG_PRESETS)} "
                "or a sequence of signal names"
            )
        wanted = LOG_PRESETS[log]
        if wanted is None:
            return list(available)
    else:
        wanted = list(log)
    unknown = sorted({str(n) for n in wanted} - set(available))
    if unknown:
        raise ValueError(f"cannot log unknown signals {unknown}; valid ones are {available}")
    wanted = set(wanted)
    return [n for n in available if n in wanted]


class _Logs:
    """The logs of a block of runs: time-major rows of one store, written in place.

    ``store`` has shape ``(n_signals, n_log, b)`` (a view of the batch's
    store); row ``j``, ``store[:, j, :]``, receives instant ``j`` of every
    signal, contiguous over the runs, straight from the kernels and the
    plug-ins.  The returned ``(B, n_log)`` arrays are transposed views of the
    store, so nothing is copied or transposed.  ``spare`` is a float64 row
    the kernels get at instants that are not logged (they write nothing).
    """

    def __init__(self, store: np.ndarray, names: Sequence[str]) -> None:
        self.store = store
        self.slot = {name: i for i, name in enumerate(names)}
        self.spare = np.empty((1, store.shape[2]))

    def slots(self, names: Sequence[str]) -> np.ndarray:
        """Rows of ``names`` in the store (-1 for a signal that is not logged)."""
        return np.array([self.slot.get(n, -1) for n in names], dtype=np.int64)

    def row(self, j: int) -> np.ndarray:
        return self.store[:, j, :]

    def finish(self, j_end: int) -> None:
        """Instants never reached (every run failed before them) become NaN."""
        self.store[:, j_end:, :] = np.nan


@dataclasses.dataclass
class _Setup:
    """What every block of runs shares (read only)."""

    plant: VerticalPlane
    kernel: Any
    fused: Any
    envelope: Envelope
    h: float
    n_sub: int
    n_steps: int
    log_every: int
    p: np.ndarray
    dvec: np.ndarray
    x0: np.ndarray
    delta0: float
    z_ref_list: list
    z_ref_dot_list: list
    stop: threading.Event = dataclasses.field(default_factory=threading.Event)

    def initial_state(self, batch: int) -> np.ndarray:
        """The trimmed start for ``batch`` runs, C-contiguous ``(4, batch)``."""
        return np.ascontiguousarray(np.repeat(self.x0[:, None], batch, axis=1), dtype=np.float64)

    def limits(self) -> tuple[float, ...]:
        """``u, delta_max, rate_step, max_pitch, max_err, t_on, t_fill, water`` as floats."""
        plant, env, d = self.plant, self.envelope, self.dvec
        rate = plant.rate_limit_deg
        return (plant.u, plant.delta_max, math.inf if rate is None else math.radians(rate) * self.h,
                math.radians(env.max_pitch_deg), env.max_depth_error,
                float(d[0]), float(d[1]), float(d[2]))


@dataclasses.dataclass
class _Block:
    """Runs ``lo .. hi - 1``: their plug-ins, noise, outcome and log rows."""

    lo: int
    hi: int
    est_z: Estimator
    est_th: Estimator
    guidance: Guidance
    controller: Controller
    noise: Any
    logs: _Logs
    internal_plan: list
    status: np.ndarray
    t_fail: np.ndarray
    message: list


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
    log: str | Iterable[str] | None = None,
    log_dtype=np.float64,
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
    log : None, str or iterable of str, default None
        Signals to record: ``None`` or ``"all"``: every core signal and plug-in
        internal; ``"metrics"``: only :data:`METRIC_SIGNALS` (what
        :func:`bench.metrics.compute_metrics` reads); ``"none"``: nothing
        (status, message and failure times only); or a sequence of names from
        :data:`bench.trajectory.CORE_SIGNALS` and the ``guidance.<name>``-style
        internals.  The selection never changes the simulation itself.
    log_dtype : numpy.float64 or numpy.float32, default float64
        Storage type of the logs; ``float32`` halves their memory (values are
        computed in float64 and rounded when stored, a relative 6e-8).

    Returns
    -------
    Trajectory
        Logged signals (``(B, n)`` arrays: views of one time-major store, so
        Fortran-ordered), per-run status, message and failure time.

    Notes
    -----
    Log memory is ``itemsize * B * ceil(n_steps / log_every)`` bytes per
    signal: at ``B = 10000`` over 2400 steps the 24 signals of the proposed
    cascade take 4.6 GB in float64, the 7 metric signals 1.3 GB, or 0.67 GB
    in float32.  Batches of at least ``2 * BLOCK_MIN_RUNS`` runs are simulated
    as blocks in threads (see the module notes); each block gets its own
    copies of the plug-ins, reset for its number of runs.
    """
    if not (isinstance(h, (int, float)) and math.isfinite(h) and h > 0):
        raise ValueError(f"control period h must be a positive number of seconds, got {h!r}")
    if int(log_every) != log_every or log_every < 1:
        raise ValueError(f"log_every must be a positive integer, got {log_every!r}")
    log_every = int(log_every)
    try:
        log_dtype = np.dtype(log_dtype)
    except TypeError:
        raise ValueError(f"log_dtype must be float64 or float32, got {log_dtype!r}") from None
    if log_dtype not in LOG_DTYPES:  # the compiled kernels write the logs in these two types
        raise ValueError(f"log_dtype must be float64 or float32, got {log_dtype}")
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

    kernel = plant.kernel()
    fused = _fused_kernels(kernel)
    n_blocks = 1
    if fused is not None:
        n_blocks = max(1, min(_available_threads(), batch // BLOCK_MIN_RUNS))
    bounds = [batch * i // n_blocks for i in range(n_blocks + 1)]

    pair = estimator if isinstance(estimator, Sequence) else (estimator, estimator)
    layers = []
    for i in range(n_blocks):
        est_z, est_th = _clone(pair[0]), _clone(pair[1])
        guid, ctrl = _clone(guidance), _clone(controller)
        if i == 0:
            check_windows((est_z, est_th), ctrl, guid)
        n = bounds[i + 1] - bounds[i]
        with warnings.catch_warnings():
            if i > 0:  # the same resets as block 0's: do not repeat its warnings
                warnings.simplefilter("ignore")
            for layer in (est_z, est_th, guid, ctrl):
                layer.reset(plant, h, n)
        layers.append((est_z, est_th, guid, ctrl))

    dvec = disturbance.pack(plant.params)
    x0, delta0 = plant.trim(scenario.z0)
    t_grid = h * np.arange(n_steps)
    z_ref_all, z_ref_dot_all = scenario.reference(t_grid)
    setup = _Setup(plant, kernel, fused, envelope, h, n_sub, n_steps, log_every, plant.p, dvec, x0,
                   delta0, z_ref_all.tolist(), z_ref_dot_all.tolist())

    n_log = (n_steps + log_every - 1) // log_every
    est_z, est_th, guid, ctrl = layers[0]
    prefixed = (("guidance", 2), ("controller", 3), ("est_depth", 0), ("est_pitch", 1))
    internal_keys = [(f"{prefix}.{name}", index, name) for prefix, index in prefixed
                     for name in layers[0][index].internal_names]
    names = _select_signals(log, list(CORE_SIGNALS) + [key for key, _, _ in internal_keys])
    store = np.empty((len(names), n_log, batch), dtype=log_dtype)  # time-major: see _Logs
    signals = {name: store[i].T for i, name in enumerate(names)}

    status = np.full(batch, STATUS_OK, dtype=object)
    t_fail = np.full(batch, np.nan)
    blocks = []
    for i, (lo, hi) in enumerate(zip(bounds[:-1], bounds[1:], strict=True)):
        logs = _Logs(store[:, :, lo:hi], names)
        plan = []
        for index in (2, 3, 0, 1):  # guidance, controller, est_depth, est_pitch
            pairs = [(logs.slot[key], name) for key, idx, name in internal_keys
                     if idx == index and key in logs.slot]
            if pairs:
                plan.append((layers[i][index], pairs))
        blocks.append(_Block(lo, hi, *layers[i], sensors.stream(seeds[lo:hi]), logs, plan,
                             status[lo:hi], t_fail[lo:hi], ["stayed within the envelope"] * (hi - lo)))

    if len(blocks) == 1:
        _run_block(setup, blocks[0])
    else:
        with ThreadPoolExecutor(max_workers=len(blocks)) as pool:
            futures = [pool.submit(_run_block, setup, blk) for blk in blocks]
            try:
                for future in futures:
                    future.result()
            except BaseException:  # an error in one block or an interrupt: stop the others
                setup.stop.set()
                raise
    message = [m for blk in blocks for m in blk.message]

    meta = {
        "plant": plant.params.name,
        "guidance": guid.label(),
        "controller": ctrl.label(),
        "estimator": est_z.label(),
        "scenario": scenario.name,
        "h": h,
        "dt": plant.dt,
        "log_every": log_every,
        "duration": scenario.duration,
        "final_window": scenario.final_window,
        "step_size": scenario.step_size(),
        "trim_delta": delta0,
        "u": plant.u,
    }
    t_log = t_grid[::log_every]
    return Trajectory(t_log, signals, seeds, status.astype(str), message, t_fail, meta)


def _run_block(setup: _Setup, blk: _Block) -> None:
    """Simulate one block of runs to the end (or until all its runs failed)."""
    # errstate is per thread (context): set it in the thread that computes
    with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
        _loop(setup, blk)


def _loop(setup: _Setup, blk: _Block) -> None:
    """The closed loop of one block, with the compiled step helpers or their numpy twins.

    ``steps`` is :mod:`plants.kernels` for the compiled RK4 kernel, else
    :class:`plants.steps.NumpySteps`; a step whose plug-in outputs do not fit
    the compiled signatures is done by the numpy twins (see the module notes).
    """
    envelope, h, n_sub, n_steps, log_every = (setup.envelope, setup.h, setup.n_sub, setup.n_steps,
                                              setup.log_every)
    p, dvec = setup.p, setup.dvec
    z_ref_list, z_ref_dot_list = setup.z_ref_list, setup.z_ref_dot_list
    est_z, est_th, guidance, controller = blk.est_z, blk.est_th, blk.guidance, blk.controller
    notify = type(controller).applied is not Controller.applied  # only call an overridden hook
    logs, internal_plan, noise = blk.logs, blk.internal_plan, blk.noise
    status, t_fail, message = blk.status, blk.t_fail, blk.message
    batch = blk.hi - blk.lo
    logging = bool(logs.slot)

    x = setup.initial_state(batch)
    xq, xth = x[1], x[3]  # views: every kernel advances x in place
    u, delta_max, rate_step, max_pitch, max_err, t_on, t_fill, water = setup.limits()

    alive = np.ones(batch, dtype=bool)
    dead = None  # mask of the failed runs, once there are any
    bad = np.zeros(batch, dtype=bool)
    delta = np.full(batch, setup.delta0)
    theta_ref_prev = None
    j = -1

    twins = NumpySteps(setup.kernel)
    steps = setup.fused or twins
    measure, pitch_sample = steps.measure, steps.pitch_sample
    command_advance, advance = steps.command_advance, steps.advance_checked
    m_slots, p_slots, c_slots = logs.slots(MEASURE_LOG), logs.slots(PITCH_LOG), logs.slots(COMMAND_LOG)
    m_none, p_none, c_none = (np.full(len(s), -1, dtype=np.int64) for s in (m_slots, p_slots, c_slots))
    row0 = logs.spare
    noise_buf = np.zeros((batch, min(NOISE_CHUNK, n_steps), 3))
    chunk = noise_buf
    stop = setup.stop

    for k in range(n_steps):
        t = k * h
        c = k % NOISE_CHUNK
        if c == 0:
            if stop.is_set():  # another block failed: give up
                return
            chunk = _draw_run_major(noise, min(NOISE_CHUNK, n_steps - k), noise_buf)
        z_ref_k = z_ref_list[k]
        lg = logging and k % log_every == 0
        if lg:
            j = k // log_every
            row = logs.row(j)
            sl_m, sl_p, sl_c = m_slots, p_slots, c_slots
        else:
            row, sl_m, sl_p, sl_c = row0, m_none, p_none, c_none

        # one fresh array per step for every engine-made signal a plug-in sees (views of it)
        m = np.empty((13, batch))
        measure(x, chunk, c, z_ref_k, z_ref_dot_list[k], u, m, row, sl_m, t, t_on, t_fill, water)
        (z_ref, z_ref_dot, z_meas, th_meas, q_meas, y_z, y_z_true, ydot_z_true,
         s_y, s_true, s_rate, s_meas, new) = m
        obs = Observation(t, z_meas, th_meas, q_meas, z_ref, z_ref_dot)
        z_e, z_e_dot = obs.z_e, obs.z_e_dot = est_z.step(t, ChannelSample(y_z, y_z_true, ydot_z_true))
        theta_ref = guidance.step(t, obs)

        first = theta_ref_prev is None
        prev = theta_ref if first else theta_ref_prev
        try:
            ok = pitch_sample(xth, xq, th_meas, q_meas, theta_ref, prev, h, first, m, row, sl_p,
                              z_e, z_e_dot) == 0
        except TypeError:  # a plug-in output that is not a float64 array
            ok = False
        if not ok:
            twins.pitch_sample(xth, xq, th_meas, q_meas, theta_ref, prev, h, first, m, row, sl_p,
                               z_e, z_e_dot)
        theta_ref_prev = theta_ref
        obs.theta_ref = theta_ref
        th_e, th_e_dot = obs.theta_e, obs.theta_e_dot = est_th.step(
            t, ChannelSample(s_y, s_true, s_rate, s_meas))
        cmd = controller.step(t, obs)

        try:
            n_bad = command_advance(x, cmd, delta, delta_max, rate_step, new, row, sl_c, th_e, th_e_dot,
                                    t, h, n_sub, p, dvec, alive, z_ref_k, max_pitch, max_err, bad)
        except TypeError:
            n_bad = -1
        if n_bad < 0:  # numpy for this step's command, then the kernel's advance
            twins.command(cmd, delta, delta_max, rate_step, new, row, sl_c, th_e, th_e_dot)
            n_bad = advance(x, new, t, h, n_sub, p, dvec, alive, z_ref_k, max_pitch, max_err, bad)
        delta = new
        if notify:
            controller.applied(delta)

        if lg:
            for layer, pairs in internal_plan:
                state = layer.internals()
                for s, name in pairs:
                    row[s] = state[name]
            if dead is not None:
                row[:, dead] = np.nan
        if n_bad:
            dead = _record_failures(x, bad, alive, status, t_fail, message, z_ref_k, t + h, envelope)
            if not np.any(alive):
                break
    if logging:
        logs.finish(j + 1)


def _draw_run_major(noise, n: int, out: np.ndarray) -> np.ndarray:
    """The next ``n`` steps of noise in run-major layout: ``out[b, i, channel]``.

    A stream with ``draw_run_major`` (:class:`plants.sensors.NoiseStream`)
    fills ``out`` itself, one contiguous block per run; any other stream is
    drawn with its ``draw`` and transposed.
    """
    if hasattr(noise, "draw_run_major"):
        return noise.draw_run_major(n, out)
    out[:, :n] = np.transpose(noise.draw(n), (2, 1, 0))
    return out


def _record_failures(x, bad, alive, status, t_fail, message, z_ref, t, envelope) -> np.ndarray:
    """Mark the runs in ``bad`` diverged at ``t``, set their state to NaN; returns ``~alive``."""
    for b in np.flatnonzero(bad):
        status[b] = STATUS_DIVERGED
        t_fail[b] = t
        message[b] = _failure_reason(x[:, b], z_ref, t, envelope)
    alive &= ~bad
    dead = ~alive
    x[:, dead] = np.nan
    return dead


def _failure_reason(xb: np.ndarray, z_ref: float, t: float, env: Envelope) -> str:
    if not np.all(np.isfinite(xb)):
        return f"state became non-finite at t = {t:.2f} s"
    if abs(xb[3]) > math.radians(env.max_pitch_deg):
        return (f"|pitch| = {math.degrees(abs(xb[3])):.1f} deg exceeded "
                f"{env.max_pitch_deg} deg at t = {t:.2f} s")
    return (f"|depth error| = {abs(xb[2] - z_ref):.1f} m exceeded "
            f"{env.max_depth_error} m at t = {t:.2f} s")
