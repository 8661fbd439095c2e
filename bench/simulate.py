"""The public entry point of the engine: :func:`simulate` and the checks of its arguments.

:func:`simulate` validates its arguments, resets copies of the plug-ins, lays
out the log store (:mod:`bench.logs`), splits the batch into blocks and runs
each block's closed loop (:mod:`bench.loop`); runs that leave the
:class:`~bench.envelope.Envelope` are marked diverged (:mod:`bench.envelope`).
The result, a :class:`~bench.trajectory.Trajectory`, carries in its ``meta``
everything :func:`bench.metrics.compute_metrics` needs (the disturbance onset
included), so ``compute_metrics(simulate(...))`` is the table
:func:`bench.run` and the command line report.

Performance notes (figures in ``docs/performance.md``; ``depthbench-perf``
reproduces them):

* Large batches (``B >= 2 * BLOCK_MIN_RUNS``) are split into blocks of runs,
  each with its own plug-in copies, simulated in threads: the compiled
  kernels release the GIL, so one block integrates while another runs its
  numpy plug-ins.  ``DEPTHBENCH_THREADS=1`` keeps one block.
* Every run is computed by the same operations whatever the batch, its split
  or its neighbours: a run's result never depends on the rest of the batch.
* Plug-ins receive fresh arrays every step (views of one array allocated per
  step), so a plug-in may keep references to its inputs.
* ``log`` selects signals, ``log_every`` decimates, ``log_dtype`` may halve
  the memory (:mod:`bench.logs`).
"""

from __future__ import annotations

import copy
import math
import os
import warnings
from collections.abc import Iterable, Mapping, Sequence
from concurrent.futures import ThreadPoolExecutor
from typing import Any

import numpy as np

from bench.envelope import Envelope
from bench.logs import LOG_DTYPES, LOG_PRESETS, METRIC_SIGNALS, Logs, select_signals
from bench.loop import NOISE_CHUNK, Block, Setup, run_block
from bench.metrics import TABLE_COLUMNS
from bench.plugin import Controller, Estimator, Guidance
from bench.scenario import Scenario
from bench.trajectory import CORE_SIGNALS, STATUS_OK, Trajectory
from plants.backend import fused_steps
from plants.disturbances import Ballast, no_disturbance
from plants.plant import VerticalPlane
from plants.sensors import Sensors
from plants.steps import StepConstants

__all__ = ["BLOCK_MIN_RUNS", "LOG_DTYPES", "LOG_PRESETS", "METRIC_SIGNALS", "NOISE_CHUNK", "Envelope",
           "available_threads", "check_windows", "simulate"]

BLOCK_MIN_RUNS = 1024
"""Smallest block of runs simulated by its own thread (batches of at least twice this split).

Smaller blocks lose more to the plug-ins' GIL-held numpy calls than the
threads gain (measured in ``docs/performance.md``)."""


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


def _clone(plugin, runs: slice | None = None, batch: int | None = None):
    """A fresh, unfitted copy with the same hyper-parameters.

    With ``runs``, a hyper-parameter given per run (an array of shape
    ``(batch,)``) is cut to the block of runs ``runs``, so each block's copy
    gets its own runs' values.
    """
    clone = copy.deepcopy(plugin)
    if runs is not None:
        for name, value in clone.get_params().items():
            if isinstance(value, np.ndarray) and value.shape == (batch,):
                setattr(clone, name, value[runs].copy())
    return clone


def _vehicle_constants(plant: VerticalPlane, disturbance: Ballast, scenario: Scenario, envelope: Envelope,
                       h: float, n_sub: int, batch: int) -> tuple[StepConstants, np.ndarray, Any]:
    """The step helpers' constants and the trimmed start ``(x0, delta0)`` of every run.

    With per-run vehicles, actuator or ballast settings (``plant.per_run``,
    ``disturbance.per_run``) the packed coefficients and disturbance are one
    column per run (``(23, B)``, ``(5, B)``), the actuator settings ``(B,)``
    arrays and the start ``(4, B)`` and ``(B,)``: each vehicle trimmed for itself.
    """
    plant.check_batch(batch)
    per_run = plant.per_run or disturbance.per_run
    p = plant.packed()
    dvec = disturbance.pack(plant.flown if plant.vehicles is None else plant.vehicles)
    x0, delta0 = plant.start(scenario.z0)
    rate_step, lag = plant.actuator(h, batch)
    if per_run:
        p, dvec = (np.array(np.broadcast_to(v.reshape(len(v), -1), (len(v), batch)), order="C")
                   for v in (p, dvec))
        rate_step, lag = (np.array(np.broadcast_to(np.asarray(v, float), (batch,)))
                          for v in (rate_step, lag))
        if np.ndim(delta0) == 0:
            x0, delta0 = np.repeat(x0[:, None], batch, axis=1), np.full(batch, delta0)
    constants = StepConstants(
        u=float(plant.u), h=float(h), n_sub=int(n_sub), delta_max=float(plant.delta_max),
        rate_step=rate_step, max_pitch=envelope.max_pitch, max_err=float(envelope.max_depth_error),
        p=np.ascontiguousarray(p, dtype=np.float64), d=np.ascontiguousarray(dvec, dtype=np.float64), lag=lag)
    return constants, x0, delta0


def _block_start(constants: StepConstants, x0: np.ndarray, delta0, lo: int, hi: int) -> tuple:
    """A block's own constants and start when they are per run (else ``None``: the shared ones)."""
    if constants.p.ndim == 1:
        return None, None, None
    cut = {name: np.ascontiguousarray(getattr(constants, name)[..., lo:hi])
           for name in ("p", "d", "rate_step", "lag")}
    return constants._replace(**cut), np.ascontiguousarray(x0[:, lo:hi]), np.array(delta0[lo:hi])


def _onset(dvec: np.ndarray) -> float | None:
    """The disturbance onset (s): the earliest of the runs that take water on; ``None`` without water.

    With per-run onsets the transient indices are judged before the earliest
    one (:func:`bench.metrics.transient_horizon`).
    """
    water = dvec[2] > 0
    return float(np.min(dvec[0][water])) if np.any(water) else None


def available_threads() -> int:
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
    labels: Mapping[str, str] | None = None,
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
    labels : mapping of str to str, optional
        Extra row labels of this run (for example ``{"gains": "tuned"}``),
        recorded in ``meta["labels"]``; :func:`bench.metrics.compute_metrics`
        adds one column per label.  A name may not be one of
        :data:`bench.metrics.TABLE_COLUMNS`.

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
    labels = {} if labels is None else {str(k): str(v) for k, v in dict(labels).items()}
    clash = sorted(set(labels) & set(TABLE_COLUMNS))
    if clash:
        raise ValueError(f"labels {clash} would overwrite metrics table columns; the table already has "
                         f"{list(TABLE_COLUMNS)}")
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
    fused = fused_steps(kernel)
    n_blocks = 1
    if fused is not None:
        n_blocks = max(1, min(available_threads(), batch // BLOCK_MIN_RUNS))
    bounds = [batch * i // n_blocks for i in range(n_blocks + 1)]

    pair = estimator if isinstance(estimator, Sequence) else (estimator, estimator)
    layers = []
    for i in range(n_blocks):
        runs = slice(bounds[i], bounds[i + 1])
        est_z, est_th = _clone(pair[0], runs, batch), _clone(pair[1], runs, batch)
        guid, ctrl = _clone(guidance, runs, batch), _clone(controller, runs, batch)
        if i == 0:
            check_windows((est_z, est_th), ctrl, guid)
        n = bounds[i + 1] - bounds[i]
        with warnings.catch_warnings():
            if i > 0:  # the same resets as block 0's: do not repeat its warnings
                warnings.simplefilter("ignore")
            for layer in (est_z, est_th, guid, ctrl):
                layer.reset(plant, h, n)
        layers.append((est_z, est_th, guid, ctrl))

    constants, x0, delta0 = _vehicle_constants(plant, disturbance, scenario, envelope, h, n_sub, batch)
    dvec = constants.d
    t_grid = h * np.arange(n_steps)
    z_ref_all, z_ref_dot_all = scenario.reference(t_grid)
    setup = Setup(kernel, fused, envelope, constants, n_steps, log_every, x0, delta0, z_ref_all.tolist(),
                  z_ref_dot_all.tolist())

    n_log = (n_steps + log_every - 1) // log_every
    prefixed = (("guidance", 2), ("controller", 3), ("est_depth", 0), ("est_pitch", 1))
    internal_keys = [(f"{prefix}.{name}", index, name) for prefix, index in prefixed
                     for name in layers[0][index].internal_names]
    names = select_signals(log, list(CORE_SIGNALS) + [key for key, _, _ in internal_keys])
    store = np.empty((len(names), n_log, batch), dtype=log_dtype)  # time-major: bench.logs
    signals = {name: store[i].T for i, name in enumerate(names)}
    row_of = {name: i for i, name in enumerate(names)}
    logged: dict[int, list] = {}  # layer index -> [(log row, internal name), ...] (same in every block)
    for key, index, name in internal_keys:
        if key in row_of:
            logged.setdefault(index, []).append((row_of[key], name))

    status = np.full(batch, STATUS_OK, dtype=object)
    t_fail = np.full(batch, np.nan)
    blocks = []
    for i, (lo, hi) in enumerate(zip(bounds[:-1], bounds[1:], strict=True)):
        plan = [(layers[i][index], pairs) for index, pairs in logged.items()]
        blocks.append(Block(lo, hi, *layers[i], sensors.stream(seeds[lo:hi]), Logs(store[:, :, lo:hi], names),
                            plan, status[lo:hi], t_fail[lo:hi], ["stayed within the envelope"] * (hi - lo),
                            *_block_start(constants, x0, delta0, lo, hi)))

    if len(blocks) == 1:
        run_block(setup, blocks[0])
    else:
        with ThreadPoolExecutor(max_workers=len(blocks)) as pool:
            futures = [pool.submit(run_block, setup, blk) for blk in blocks]
            try:
                for future in futures:
                    future.result()
            except BaseException:  # an error in one block or an interrupt: stop the others
                setup.stop.set()
                raise
    message = [m for blk in blocks for m in blk.message]

    meta = {
        "plant": plant.params.name,
        "guidance": guidance.label(),  # the caller's plug-ins: every run's parameters
        "controller": controller.label(),
        "estimator": pair[0].label(),
        "scenario": scenario.name,
        "h": h,
        "dt": plant.dt,
        "log_every": log_every,
        "duration": scenario.duration,
        "final_window": scenario.final_window,
        "step_size": scenario.step_size(),
        "trim_delta": delta0 if np.ndim(delta0) == 0 else np.asarray(delta0).tolist(),
        "u": plant.u,
        "disturbance_vector": dvec.tolist(),
        "disturbance_onset": _onset(dvec),
        "labels": labels,
    }
    t_log = t_grid[::log_every]
    return Trajectory(t_log, signals, seeds, status.astype(str), message, t_fail, meta)
