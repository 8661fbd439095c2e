"""The public entry point of the engine: :func:`simulate` and the checks of its arguments.

:func:`simulate` is :func:`prepare` then :func:`run_prepared`.  :func:`prepare`
validates the arguments, clones and resets the plug-ins (once: the config
pipeline, :func:`bench.api.prepare`, checks a configuration with this same
step and runs what it prepared), splits the batch into blocks and fixes the
log layout (:mod:`bench.logs`); :func:`run_prepared` runs each block's closed
loop (:mod:`bench.loop`); runs that leave the :class:`~bench.envelope.Envelope`
are marked diverged (:mod:`bench.envelope`).  The result, a
:class:`~bench.trajectory.Trajectory`, carries in its
:class:`~bench.trajectory.RunInfo` everything
:func:`bench.metrics.compute_metrics` needs (the disturbance onset included),
so ``compute_metrics(simulate(...))`` is the table :func:`bench.run` and the
command line report.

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
  the memory (:mod:`bench.logs`).  Log memory is ``itemsize * B *
  ceil(n_steps / log_every)`` bytes per signal: at ``B = 10000`` over 2400
  steps the 24 signals of the proposed cascade take 4.6 GB in float64, the 7
  metric signals 1.3 GB, or 0.67 GB in float32.
"""

from __future__ import annotations

import dataclasses
import math
import os
import warnings
from collections.abc import Callable, Iterable, Mapping, Sequence
from concurrent.futures import ThreadPoolExecutor
from typing import Any

import numpy as np

from bench.envelope import Envelope
from bench.logs import LOG_DTYPES, LOG_PRESETS, METRIC_SIGNALS, Logs, select_signals
from bench.loop import NOISE_CHUNK, Block, Setup, run_block
from bench.metrics import TABLE_COLUMNS
from bench.plugin import Controller, Estimator, Guidance
from bench.registry import label
from bench.scenario import Scenario
from bench.trajectory import CORE_SIGNALS, STATUS_OK, RunInfo, Trajectory
from plants.backend import fused_steps
from plants.disturbances import Ballast, no_disturbance
from plants.plant import VerticalPlane
from plants.sensors import Sensors
from plants.steps import StepConstants

__all__ = ["BLOCK_MIN_RUNS", "LOG_DTYPES", "LOG_PRESETS", "METRIC_SIGNALS", "NOISE_CHUNK", "Envelope",
           "Prepared", "available_threads", "check_windows", "prepare", "run_prepared", "simulate"]

BLOCK_MIN_RUNS = 1024
"""Smallest block of runs simulated by its own thread (batches of at least twice this split).

Smaller blocks lose more to the plug-ins' GIL-held numpy calls than the
threads gain (measured in ``docs/performance.md``)."""


def check_windows(
    estimator: Estimator | Sequence[Estimator], controller: Controller, guidance: Guidance,
    stacklevel: int = 3,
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
        below = np.asarray(v1) < np.asarray(v2)
        if not np.all(below):
            bad = below.size - np.count_nonzero(below)
            runs = f" in {bad} of {below.size} runs" if below.size > 1 else ""
            warnings.warn(
                f"planning windows break td < tc < tf{runs}: {_window(n1, v1)} is not below "
                f"{_window(n2, v2)} (legal, but the layers no longer converge in sequence)",
                stacklevel=stacklevel,
            )


def _window(name: str, value) -> str:
    """``tc = 9.0 s``, or for per-run windows their range (a warning states a summary, not an array)."""
    a = np.asarray(value, dtype=float)
    if a.size == 1:
        return f"{name} = {a.item()} s"
    if a.min() == a.max():
        return f"{name} = {a.min():g} s (every run)"
    return f"{name} = {a.min():g} to {a.max():g} s (per run)"


def _clone(plugin, runs: slice, batch: int):
    """:meth:`~bench.plugin.Plugin.clone` for the block of runs ``runs`` of a batch of ``batch``.

    A hyper-parameter given per run (an array of shape ``(batch,)``) is cut
    to the block's runs, so each block's copy gets its own runs' values.
    """
    cut = {name: value[runs] for name, value in plugin.get_params().items()
           if isinstance(value, np.ndarray) and value.shape == (batch,)}
    return plugin.clone(**cut)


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
    return usable_cores()


def usable_cores() -> int:
    """The cores this process may run on (its CPU affinity; the CPU count where there is none)."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not Linux
        return os.cpu_count() or 1


@dataclasses.dataclass
class Prepared:
    """A simulation ready to run (:func:`prepare`): plug-ins reset, constants and log layout fixed.

    ``layers`` holds each block's reset ``(est_z, est_th, guidance,
    controller)``; ``bounds`` the blocks' first runs (and the batch size
    last); ``logged`` maps a layer's index to its logged internals ``[(log
    row, name), ...]``.  :func:`run_prepared` runs it once.
    """

    setup: Setup
    layers: list[tuple[Estimator, Estimator, Guidance, Controller]]
    bounds: list[int]
    seeds: np.ndarray
    sensors: Sensors
    names: list[str]
    logged: dict[int, list[tuple[int, str]]]
    log_dtype: np.dtype
    t_log: np.ndarray
    info: RunInfo
    used: bool = False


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
    """Simulate ``B`` closed-loop runs at once, one per seed index: ``run_prepared(prepare(...))``.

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
        Plug-in instances (cloned and reset; the caller's objects are not modified).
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
        Extra row labels (for example ``{"gains": "tuned"}``), recorded in
        ``info.labels``; :func:`bench.metrics.compute_metrics` adds one column
        per label.  A name may not be one of :data:`bench.metrics.TABLE_COLUMNS`.

    Returns
    -------
    Trajectory
        Logged signals (``(B, n)`` arrays: views of one time-major store, so
        Fortran-ordered), per-run status, message and failure time, and the
        :class:`~bench.trajectory.RunInfo`.  Memory: see the module notes.
    """
    return run_prepared(prepare(plant, guidance, controller, estimator, scenario, sensors, disturbance, seeds,
                                h, log_every, envelope, log, log_dtype, labels, stacklevel=3))


def prepare(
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
    stacklevel: int = 2,
    on_reset_error: Callable[[str, Exception], Exception] | None = None,
    own: bool = False,
) -> Prepared:
    """Check the arguments of :func:`simulate`, clone and reset the plug-ins once, lay out the run.

    The arguments are :func:`simulate`'s; ``stacklevel`` points the
    planning-window warning at the caller's caller.  A plug-in's own check
    in ``reset`` raises here, before anything runs: its ``ValueError``,
    ``TypeError``, ``FileNotFoundError`` or ``ArithmeticError`` as it is, or
    ``on_reset_error(role, exc)`` (``role``: ``"guidance"``, ``"controller"``
    or ``"estimator"``) when given; :func:`bench.api.prepare` makes it a
    usage error naming the group.  With ``own=True`` the plug-ins are the
    caller's to use up: a batch of one block resets them in place instead
    of clones (the config pipeline's, built for this run alone).
    """
    log_every, log_dtype, labels, seeds = _checked_arguments(h, log_every, log_dtype, labels, seeds)
    sensors = Sensors() if sensors is None else sensors
    disturbance = no_disturbance() if disturbance is None else disturbance
    envelope = Envelope() if envelope is None else envelope
    n_sub = plant.substeps(h)
    n_steps = round(scenario.duration / h)
    if n_steps < 1:
        raise ValueError(f"scenario duration {scenario.duration} s is shorter than h = {h} s")
    kernel = plant.kernel()
    kernels = fused_steps(kernel)
    bounds = _block_bounds(len(seeds), kernels is not None)
    pair = estimator if isinstance(estimator, Sequence) else (estimator, estimator)
    layers = _reset_blocks((*pair, guidance, controller), plant, h, bounds, stacklevel + 1, on_reset_error,
                           in_place=own and len(bounds) == 2)

    constants, x0, delta0 = _vehicle_constants(plant, disturbance, scenario, envelope, h, n_sub, len(seeds))
    # typed for these constants (one vehicle or one per run) and log dtype, compiled (or loaded) here:
    # a sweep's check compiles them before any worker runs
    fused = None if kernels is None else kernels.fused(np.ndim(constants.p) == 2, log_dtype)
    dvec = constants.d
    t_grid = h * np.arange(n_steps)
    z_ref_all, z_ref_dot_all = scenario.reference(t_grid)
    setup = Setup(kernel, fused, envelope, constants, n_steps, log_every, x0, delta0, z_ref_all.tolist(),
                  z_ref_dot_all.tolist())
    names, logged = _log_layout(log, layers[0])
    estimators = [label(e) for e in pair]
    info = RunInfo(
        plant=plant.params.name, guidance=label(guidance), controller=label(controller),  # every run's values
        estimator=estimators[0] if estimators[0] == estimators[1] else "+".join(estimators),
        scenario=scenario.name, h=h, dt=plant.dt, log_every=log_every, duration=scenario.duration,
        final_window=scenario.final_window, step_size=scenario.step_size(),
        trim_delta=delta0 if np.ndim(delta0) == 0 else tuple(np.asarray(delta0).tolist()), u=plant.u,
        disturbance_vector=tuple(dvec.tolist()), disturbance_onset=_onset(dvec), labels=labels)
    t_log = t_grid[::log_every]
    return Prepared(setup, layers, bounds, seeds, sensors, names, logged, log_dtype, t_log, info)


def _checked_arguments(h, log_every, log_dtype, labels, seeds) -> tuple[int, np.dtype, dict, np.ndarray]:
    """Check and normalise these arguments of :func:`simulate`; a ``ValueError`` names a wrong one."""
    if not (isinstance(h, (int, float)) and math.isfinite(h) and h > 0):
        raise ValueError(f"control period h must be a positive number of seconds, got {h!r}")
    if int(log_every) != log_every or log_every < 1:
        raise ValueError(f"log_every must be a positive integer, got {log_every!r}")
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
    return int(log_every), log_dtype, labels, seeds


def _block_bounds(batch: int, compiled: bool) -> list[int]:
    """First run of each block and the batch size last (one block unless compiled and large)."""
    n_blocks = max(1, min(available_threads(), batch // BLOCK_MIN_RUNS)) if compiled else 1
    return [batch * i // n_blocks for i in range(n_blocks + 1)]


ROLES = ("estimator", "estimator", "guidance", "controller")
"""The role of each layer of a block, ``(est_z, est_th, guidance, controller)``."""


def _reset_blocks(plugins: tuple, plant: VerticalPlane, h: float, bounds: list[int], stacklevel: int,
                  on_error: Callable[[str, Exception], Exception] | None, in_place: bool) -> list[tuple]:
    """Each block's clones of ``(est_z, est_th, guidance, controller)``, reset for its runs.

    ``in_place`` (one block) resets the plug-ins themselves, cloning only an
    estimator that serves both channels.  The planning windows are checked
    on block 0's reset layers; the other blocks' resets repeat block 0's and
    keep their warnings quiet.
    """
    batch = bounds[-1]
    layers = []
    for i, (lo, hi) in enumerate(zip(bounds[:-1], bounds[1:], strict=True)):
        if in_place:
            est_z, est_th, guidance, controller = plugins
            clones = (est_z, est_th.clone() if est_th is est_z else est_th, guidance, controller)
        else:
            clones = tuple(_clone(p, slice(lo, hi), batch) for p in plugins)
        with warnings.catch_warnings():
            if i > 0:
                warnings.simplefilter("ignore")
            for role, layer in zip(ROLES, clones, strict=True):
                try:
                    layer.reset(plant, h, hi - lo)
                except (ValueError, TypeError, FileNotFoundError, ArithmeticError) as exc:
                    if on_error is None:
                        raise
                    raise on_error(role, exc) from exc
        if i == 0:
            check_windows(clones[:2], clones[3], clones[2], stacklevel=stacklevel + 1)
        layers.append(clones)
    return layers


def _log_layout(log, first: tuple) -> tuple[list[str], dict[int, list[tuple[int, str]]]]:
    """The logged signal names and, per layer index, its logged internals ``[(log row, name), ...]``."""
    prefixed = (("guidance", 2), ("controller", 3), ("est_depth", 0), ("est_pitch", 1))
    internal_keys = [(f"{prefix}.{name}", index, name) for prefix, index in prefixed
                     for name in first[index].internal_names]
    names = select_signals(log, list(CORE_SIGNALS) + [key for key, _, _ in internal_keys])
    row_of = {name: i for i, name in enumerate(names)}
    logged: dict[int, list[tuple[int, str]]] = {}  # the same in every block
    for key, index, name in internal_keys:
        if key in row_of:
            logged.setdefault(index, []).append((row_of[key], name))
    return names, logged


def run_prepared(prep: Prepared) -> Trajectory:
    """Run a :class:`Prepared` simulation (once: its plug-ins' state is used up) and return the trajectory."""
    if prep.used:
        raise RuntimeError("this prepared simulation has already run; prepare it again")
    prep.used = True
    seeds, bounds, setup = prep.seeds, prep.bounds, prep.setup
    batch = len(seeds)
    n_log = (setup.n_steps + setup.log_every - 1) // setup.log_every
    store = np.empty((len(prep.names), n_log, batch), dtype=prep.log_dtype)  # time-major: bench.logs
    status = np.full(batch, STATUS_OK, dtype=object)
    t_fail = np.full(batch, np.nan)
    blocks = []
    for i, (lo, hi) in enumerate(zip(bounds[:-1], bounds[1:], strict=True)):
        plan = [(prep.layers[i][index], pairs) for index, pairs in prep.logged.items()]
        blocks.append(Block(lo, hi, *prep.layers[i], prep.sensors.stream(seeds[lo:hi]),
                            Logs(store[:, :, lo:hi], prep.names), plan, status[lo:hi], t_fail[lo:hi],
                            ["stayed within the envelope"] * (hi - lo),
                            *_block_start(setup.constants, setup.x0, setup.delta0, lo, hi)))
    _run_blocks(setup, blocks)
    message = [m for blk in blocks for m in blk.message]
    signals = {name: store[i].T for i, name in enumerate(prep.names)}
    return Trajectory(prep.t_log, signals, seeds, status.astype(str), message, t_fail, prep.info)


def _run_blocks(setup: Setup, blocks: list[Block]) -> None:
    """Run the blocks, in threads when there are several (an error in one stops the others)."""
    if len(blocks) == 1:
        run_block(setup, blocks[0])
        return
    with ThreadPoolExecutor(max_workers=len(blocks)) as pool:
        futures = [pool.submit(run_block, setup, blk) for blk in blocks]
        try:
            for future in futures:
                future.result()
        except BaseException:  # an error in one block or an interrupt: stop the others
            setup.stop.set()
            raise
