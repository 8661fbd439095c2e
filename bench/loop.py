"""The per-step closed loop of one block of runs.

Each control period the loop measures (with seeded noise), estimates the
depth error and its rate, asks the guidance for the pitch reference,
estimates the pitch error and its rate, asks the controller for an elevator
command, saturates and rate-limits it, logs, and advances the plant over the
period with the elevator held; runs that leave the envelope are recorded
(:mod:`bench.envelope`).

With the numba plant kernel the glue between the plug-ins runs in three
compiled calls (:func:`plants.kernels.measure`, :func:`plants.kernels.pitch_sample`,
:func:`plants.kernels.command_advance`).  Their numpy twins
(:class:`plants.steps.NumpySteps`, same arguments) serve the same loop for
other kernels, and take over a step whose plug-in output is not a float64
array of length ``B``.  Both compute the same operations run by run.
:func:`bench.simulate.simulate` builds the :class:`Setup` and the blocks.
"""

from __future__ import annotations

import dataclasses
import threading
from collections.abc import Callable
from typing import Any

import numpy as np

from bench.envelope import Envelope, blank_failed, record_failures
from bench.logs import Logs
from bench.plugin import ChannelSample, Controller, Estimator, Guidance, Observation
from plants.steps import COMMAND_LOG, MEASURE_LOG, PITCH_LOG, NumpySteps, StepConstants

__all__ = ["NOISE_CHUNK", "Block", "Setup", "draw_run_major", "run_block"]

NOISE_CHUNK = 64
"""Control steps of noise drawn at a time (does not change the realisation).

The chunk is run-major, so each step reads one row per run from a different
place: 64 steps keep a chunk of 1000 runs in 1.5 MB (few TLB misses) at a
small cost in generator calls; 256 made the measurement kernel 1.5-3x slower."""


@dataclasses.dataclass
class Setup:
    """What every block of runs shares (read only).

    ``kernel`` is the plant's RK4 advance, ``fused`` the compiled step helpers typed
    for the simulation's constants and log dtype (:func:`plants.kernels.fused`) or
    ``None``; ``constants`` the step helpers'
    :class:`~plants.steps.StepConstants`; ``x0`` and ``delta0`` the trimmed start.
    """

    kernel: Any
    fused: Any
    envelope: Envelope
    constants: StepConstants
    n_steps: int
    log_every: int
    x0: np.ndarray
    delta0: float
    z_ref_list: list
    z_ref_dot_list: list
    stop: threading.Event = dataclasses.field(default_factory=threading.Event)
    tick: Callable[[int], None] | None = None
    """Called with the run-steps of each :data:`NOISE_CHUNK` about to run, from the block's thread (a
    progress bar over ``batch * n_steps``, :func:`bench.console.step_progress`); ``None``: no calls."""

    def initial_state(self, batch: int) -> np.ndarray:
        """The trimmed start for ``batch`` runs, C-contiguous ``(4, batch)``."""
        return np.ascontiguousarray(np.repeat(self.x0[:, None], batch, axis=1), dtype=np.float64)


@dataclasses.dataclass
class Block:
    """Runs ``lo .. hi - 1``: their plug-ins, noise, outcome and log rows.

    ``internal_plan`` lists ``(plug-in, [(log row, internal name), ...])`` for
    the plug-in internals that are logged; ``status``, ``t_fail`` and
    ``message`` are this block's slices of the batch's outcome, written in place.
    ``constants``, ``x0`` and ``delta0``, when set, are this block's own
    (per-run vehicles: its columns of the coefficients, its trims); else the
    :class:`Setup`'s hold for every run.
    """

    lo: int
    hi: int
    est_z: Estimator
    est_th: Estimator
    guidance: Guidance
    controller: Controller
    noise: Any
    logs: Logs
    internal_plan: list
    status: np.ndarray
    t_fail: np.ndarray
    message: list
    constants: StepConstants | None = None
    x0: np.ndarray | None = None
    delta0: np.ndarray | None = None


def run_block(setup: Setup, blk: Block) -> None:
    """Simulate one block of runs to the end (or until all its runs failed)."""
    # errstate is per thread (context): set it in the thread that computes
    with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
        _loop(setup, blk)


def _loop(setup: Setup, blk: Block) -> None:
    """The closed loop of one block, with the compiled step helpers or their numpy twins."""
    k = setup.constants if blk.constants is None else blk.constants
    h, n_steps, log_every = k.h, setup.n_steps, setup.log_every
    kt = tuple(k)  # the helpers take the plain tuple (plants.steps: numba types it faster)
    z_ref_list, z_ref_dot_list = setup.z_ref_list, setup.z_ref_dot_list
    est_z, est_th, guidance, controller = blk.est_z, blk.est_th, blk.guidance, blk.controller
    notify = type(controller).applied is not Controller.applied  # only call an overridden hook
    logs, internal_plan, noise = blk.logs, blk.internal_plan, blk.noise
    batch = blk.hi - blk.lo
    logging = bool(logs.slot)

    x, delta = _start(setup, blk, batch)  # every kernel advances x in place
    alive, bad = np.ones(batch, dtype=bool), np.zeros(batch, dtype=bool)
    dead = theta_ref_prev = None  # dead: mask of the failed runs, once there are any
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
    stop, tick = setup.stop, setup.tick

    for step in range(n_steps):
        t = step * h
        c = step % NOISE_CHUNK
        if c == 0:
            if stop.is_set():  # another block failed: give up
                return
            if tick is not None:  # the chunk about to run
                tick(batch * min(NOISE_CHUNK, n_steps - step))
            chunk = draw_run_major(noise, min(NOISE_CHUNK, n_steps - step), noise_buf)
        z_ref_k = z_ref_list[step]
        lg = logging and step % log_every == 0
        if lg:
            j = step // log_every
            row = logs.row(j)
            sl_m, sl_p, sl_c = m_slots, p_slots, c_slots
        else:
            row, sl_m, sl_p, sl_c = row0, m_none, p_none, c_none

        # one fresh array per step for every engine-made signal a plug-in sees (views, by index: faster than
        # unpacking): z_ref, z_ref_dot, z_meas, theta_meas, q_meas, depth sample 5-7, pitch 8-11, elevator
        m = np.empty((13, batch))
        measure(x, chunk, c, t, z_ref_k, z_ref_dot_list[step], kt, m, row, sl_m)
        obs = Observation(t, m[2], m[3], m[4], m[0], m[1])
        z_e, z_e_dot = obs.z_e, obs.z_e_dot = est_z.step(t, ChannelSample(m[5], m[6], m[7]))
        theta_ref = guidance.step(t, obs)

        first = theta_ref_prev is None
        prev = theta_ref if first else theta_ref_prev
        _pitch_sample(pitch_sample, twins, (x, theta_ref, prev, first, kt, m, row, sl_p, z_e, z_e_dot))
        theta_ref_prev = theta_ref
        obs.theta_ref = theta_ref
        pitch = ChannelSample(m[8], m[9], m[10], m[11])
        th_e, th_e_dot = obs.theta_e, obs.theta_e_dot = est_th.step(t, pitch)
        cmd = controller.step(t, obs)
        new = m[12]

        n_bad = _command_advance(command_advance, twins, advance, (x, cmd, delta, new, th_e, th_e_dot),
                                 (t, z_ref_k, kt, alive, bad, row, sl_c))
        delta = new
        if notify:
            controller.applied(delta)

        if lg:
            _log_internals(row, internal_plan, dead)
        if n_bad:
            dead = record_failures(x, bad, alive, blk.status, blk.t_fail, blk.message, z_ref_k, t + h,
                                   setup.envelope)
            if not np.any(alive):
                break
    if logging:
        logs.finish(j + 1)


def _start(setup: Setup, blk: Block, batch: int) -> tuple[np.ndarray, np.ndarray]:
    """The block's trimmed start: state ``(4, batch)`` (C-contiguous) and elevator ``(batch,)``."""
    x = setup.initial_state(batch) if blk.x0 is None else np.ascontiguousarray(blk.x0, dtype=np.float64)
    delta = np.full(batch, setup.delta0) if blk.delta0 is None else np.array(blk.delta0, dtype=np.float64)
    return x, delta


def _pitch_sample(pitch_sample, twins: NumpySteps, args: tuple) -> None:
    """The pitch-channel sample with the compiled helper, or its numpy twin when it refuses the inputs.

    The compiled helper returns non-zero (or raises ``TypeError``) for a
    guidance output that is not a float64 array of length ``B``.
    """
    try:
        ok = pitch_sample(*args) == 0
    except TypeError:  # a plug-in output that is not a float64 array
        ok = False
    if not ok:
        twins.pitch_sample(*args)


def _command_advance(command_advance, twins: NumpySteps, advance, command: tuple, rest: tuple) -> int:
    """Saturate and rate-limit the command, log it and advance the plant; the number of new failures.

    ``command`` is ``(x, cmd, delta, new, th_e, th_e_dot)`` and ``rest``
    ``(t, z_ref, constants, alive, bad, row, slots)``.  A command the compiled
    helper refuses goes through numpy, then the kernel's checked advance.
    """
    try:
        n_bad = command_advance(*command, *rest)
    except TypeError:
        n_bad = -1
    if n_bad < 0:  # numpy for this step's command, then the kernel's advance
        x, cmd, delta, new, th_e, th_e_dot = command
        t, z_ref_k, kt, alive, bad, row, sl_c = rest
        twins.command(cmd, delta, new, th_e, th_e_dot, kt, row, sl_c)
        n_bad = advance(x, new, t, z_ref_k, kt, alive, bad)
    return n_bad


def _log_internals(row: np.ndarray, internal_plan: list, dead: np.ndarray | None) -> None:
    """Write the logged plug-in internals into this instant's log row; failed runs' values are NaN."""
    for layer, pairs in internal_plan:
        state = layer.internals()
        for s, name in pairs:
            row[s] = state[name]
    if dead is not None:
        blank_failed(row, dead)


def draw_run_major(noise, n: int, out: np.ndarray) -> np.ndarray:
    """The next ``n`` steps of noise in run-major layout: ``out[b, i, channel]``.

    A stream with ``draw_run_major`` (:class:`plants.sensors.NoiseStream`)
    fills ``out`` itself, one contiguous block per run; any other stream is
    drawn with its ``draw`` and transposed.
    """
    if hasattr(noise, "draw_run_major"):
        return noise.draw_run_major(n, out)
    out[:, :n] = np.transpose(noise.draw(n), (2, 1, 0))
    return out
