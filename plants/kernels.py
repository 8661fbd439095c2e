"""Compiled (numba) kernels: the RK4 plant step and the closed loop's fused helpers.

The model's equations have one source, :func:`plants.vertical.rhs_sc`, which
the numpy path calls with numpy's sine and cosine and these kernels with
:func:`_sincos` (within 2 ulp of numpy's), so both paths evaluate the same
formulas; tests check that they agree to round-off.  Importing this module raises
``ImportError`` when numba is unavailable, and the plant falls back to numpy
(and :func:`bench.simulate.simulate` to the numpy twins of the step helpers,
:class:`plants.steps.NumpySteps`).  Load it through
:func:`plants.backend.compiled_kernels`, which first checks numba's on-disk
cache against the inlined sources (importing this module deletes nothing).

Every kernel applies the same IEEE operations to each run (column), whatever
the batch size, the position of the run or the thread that computes it: the
RK4 loop is vectorised over runs, and a run in a SIMD lane gets exactly the
arithmetic of one in the scalar remainder, since no fast-math flags are set
(so no reassociation and no fused multiply-adds).  A run's result therefore
never depends on the rest of the batch (batch invariance holds bit for bit;
tested with batches that put runs in lanes and in the remainder).

Besides :func:`rk4_advance`, the plant's public kernel, three helpers fuse the
engine's per-step glue, which in numpy costs a dozen array calls each (see
:mod:`bench.simulate`):

* :func:`measure`: noisy measurements, the depth reference, the depth
  channel's sample;
* :func:`pitch_sample`: the pitch channel's sample once the guidance has run;
* :func:`command_advance`: saturation and rate limit of the command, then RK4
  over one control period and the envelope test (:func:`advance_checked`
  without the command part).

They also write the engine's logged signals into the current row of the log
store, and release the GIL (``nogil``), so that blocks of runs can be
simulated in threads.  Each is typed for one kind of constants (one vehicle
per batch, or one per run) and one log dtype, and compiled when a simulation
first asks for that combination (:func:`fused`), so a first run after
installing compiles only what it uses.
"""

from __future__ import annotations

import math
from typing import Any, NamedTuple

import numba
import numpy as np
from numba.core import types
from numba.extending import overload

from plants import vertical
from plants.steps import COMMAND_LOG, MEASURE_LOG, PITCH_LOG, PITCH_ROW, StepConstants
from plants.typed import typed_by

_rhs_sc = numba.njit(cache=True, inline="always")(vertical.rhs_sc)
_ballast = numba.njit(cache=True, inline="always")(vertical.ballast_mass)

# -- sine and cosine that vectorise -------------------------------------------------------
#
# libm's sin and cos are calls, which keep LLVM from vectorising the RK4 loop over runs;
# they were most of its cost.  This pair is straight-line arithmetic: Cody-Waite reduction
# by pi/2 (three-part constant: 33 + 33 + 53 bits, so j * PIO2_1 and j * PIO2_2 are exact
# for |j| < 2**20, i.e. |x| < 1.6e6 rad), then Taylor polynomials to degree 17 (sine) and 18
# (cosine) on |r| <= pi/4, whose truncation errors are below 1e-19.  Within 2 ulp of numpy's
# (tested); the quadrant is chosen with selects, not branches.  NaN, inf and |x| beyond
# SINCOS_MAX (where the reduction stops being exact) give NaN, so a pitch angle that large
# fails the envelope as non-finite instead of getting a wrong sine.  The sign of a zero is
# not kept (sin(-0.0) = +0.0).  tests/test_plant.py derives the constants again from
# Machin's formula.

PIO2_1 = float.fromhex("0x1.921fb54400000p+0")
"""pi/2 rounded to 33 significant bits."""
PIO2_2 = float.fromhex("0x1.0b4611a600000p-34")
"""The next 33 bits of pi/2."""
PIO2_3 = float.fromhex("0x1.3198a2e037073p-69")
"""The rest of pi/2, to double precision."""
TWO_OVER_PI = float.fromhex("0x1.45f306dc9c883p-1")
"""2/pi to double precision."""
SINCOS_MAX = 2.0**20 * PIO2_1
"""Largest |x| (rad) :func:`_sincos` reduces exactly (about 1.65e6); beyond it, NaN."""
_SIN = tuple((-1) ** k / math.factorial(2 * k + 1) for k in range(1, 9))  # z^3 ... z^17
_COS = tuple((-1) ** k / math.factorial(2 * k) for k in range(2, 10))  # z^4 ... z^18


@numba.njit(cache=True, inline="always")
def _sincos(x):
    """``(sin(x), cos(x))`` within 2 ulp of numpy's, branch-free (see the notes above)."""
    x = x if abs(x) <= SINCOS_MAX else np.nan
    j = np.floor(x * TWO_OVER_PI + 0.5)
    r = ((x - j * PIO2_1) - j * PIO2_2) - j * PIO2_3
    r2 = r * r
    s1, s2, s3, s4, s5, s6, s7, s8 = _SIN
    c2, c3, c4, c5, c6, c7, c8, c9 = _COS
    sin_r = r + r * r2 * (s1 + r2 * (s2 + r2 * (s3 + r2 * (s4 + r2 * (s5 + r2 * (s6 + r2 * (
        s7 + r2 * s8)))))))
    cos_r = (1.0 - 0.5 * r2) + r2 * r2 * (c2 + r2 * (c3 + r2 * (c4 + r2 * (c5 + r2 * (c6 + r2 * (
        c7 + r2 * (c8 + r2 * c9)))))))
    n = j - 4.0 * np.floor(0.25 * j)  # quadrant 0..3
    odd = (n == 1.0) | (n == 3.0)
    s = cos_r if odd else sin_r
    c = sin_r if odd else cos_r
    return (-s if n >= 2.0 else s), (-c if (n == 1.0) | (n == 2.0) else c)


@numba.njit(cache=True, nogil=True)
def sincos(x):
    """Elementwise :func:`_sincos` of a 1-D array: ``(sin(x), cos(x))``."""
    s = np.empty_like(x)
    c = np.empty_like(x)
    for i in range(x.shape[0]):
        s[i], c[i] = _sincos(x[i])
    return s, c


@numba.njit(cache=True, inline="always")
def _rhs(w, q, th, de, dm, p, d):
    """The model's derivatives with the vectorisable sine and cosine."""
    s, c = _sincos(th)
    return _rhs_sc(w, q, s, c, de, dm, p, d)


@numba.njit(cache=True, inline="always")
def _log(row, slot, b, value):
    """Write ``value`` to row ``slot`` of the log row, run ``b``, when the signal is logged (slot >= 0)."""
    if slot >= 0:
        row[slot, b] = value


@numba.njit(cache=True, inline="always")
def _consts(p, d):
    """The packed parameters and disturbance as tuples (registers, not memory)."""
    return ((p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7], p[8], p[9], p[10], p[11], p[12],
             p[13], p[14], p[15], p[16], p[17], p[18], p[19], p[20], p[21], p[22]),
            (d[0], d[1], d[2], d[3], d[4]))


@numba.njit(cache=True, inline="always")
def _rk4_step(w, q, z, th, de, dm1, dm2, dm4, dt, p, d):
    """One classical RK4 sub-step of one run from ``(w, q, z, th)``, elevator ``de`` held.

    ``dm1``, ``dm2``, ``dm4`` are the ballast water at the stage times ``t``,
    ``t + dt/2`` and ``t + dt``; ``p`` and ``d`` that run's coefficients and
    disturbance as tuples.  The one copy of the RK4 stages, inlined into both
    loops below.
    """
    half = 0.5 * dt
    sixth = dt / 6.0
    k1w, k1q, k1z, k1t = _rhs(w, q, th, de, dm1, p, d)
    k2w, k2q, k2z, k2t = _rhs(w + half * k1w, q + half * k1q, th + half * k1t, de, dm2, p, d)
    k3w, k3q, k3z, k3t = _rhs(w + half * k2w, q + half * k2q, th + half * k2t, de, dm2, p, d)
    k4w, k4q, k4z, k4t = _rhs(w + dt * k3w, q + dt * k3q, th + dt * k3t, de, dm4, p, d)
    return (w + sixth * (k1w + 2.0 * k2w + 2.0 * k3w + k4w),
            q + sixth * (k1q + 2.0 * k2q + 2.0 * k3q + k4q),
            z + sixth * (k1z + 2.0 * k2z + 2.0 * k3z + k4z),
            th + sixth * (k1t + 2.0 * k2t + 2.0 * k3t + k4t))


@numba.njit(cache=True)
def _rk4_runs(x, delta, t0, dt, n_sub, p, d):
    """``n_sub`` RK4 sub-steps of every run (column) of ``x``, elevator ``delta`` held.

    The loop over runs is innermost and straight-line, so LLVM vectorises it
    (several runs per SIMD instruction; a run's arithmetic is the same in a
    vector lane as in the scalar remainder, so results do not depend on the
    batch).  ``p`` and ``d`` are the tuples of :func:`_consts`: loaded once
    instead of from memory in every stage.  The ballast water depends on time
    only and is evaluated once per stage time for all runs.
    """
    half = 0.5 * dt
    for i in range(n_sub):
        t = t0 + i * dt
        dm1 = _ballast(t, d[0], d[1], d[2])
        dm2 = _ballast(t + half, d[0], d[1], d[2])
        dm4 = _ballast(t + dt, d[0], d[1], d[2])
        for b in range(x.shape[1]):
            x[0, b], x[1, b], x[2, b], x[3, b] = _rk4_step(x[0, b], x[1, b], x[2, b], x[3, b], delta[b],
                                                           dm1, dm2, dm4, dt, p, d)


@numba.njit(cache=True, error_model="numpy")
def _rk4_runs_pr(x, delta, t0, dt, n_sub, p, d):
    """:func:`_rk4_runs` with one vehicle per run: ``p`` is ``(23, B)``, ``d`` ``(5, B)``.

    The same operations per run as :func:`_rk4_runs` with that run's
    coefficients (so run ``b`` gets the bits of a fixed-vehicle batch of its
    own vehicle); the coefficients are read per run and sub-step, and the
    ballast water per run and stage.  ``error_model="numpy"``: with per-run
    coefficients the divisions (the mass matrix's determinant, the ballast
    ramp) happen inside the loop over runs, and Python's error model would
    test each for a zero divisor and raise, an early exit that keeps LLVM
    from vectorising the loop (4-6x slower).  The quotients are the same IEEE
    operations either way; a zero divisor gives inf or NaN, which the
    envelope test records as a failed run.
    """
    half = 0.5 * dt
    for i in range(n_sub):
        t = t0 + i * dt
        for b in range(x.shape[1]):
            pb = (p[0, b], p[1, b], p[2, b], p[3, b], p[4, b], p[5, b], p[6, b], p[7, b], p[8, b],
                  p[9, b], p[10, b], p[11, b], p[12, b], p[13, b], p[14, b], p[15, b], p[16, b],
                  p[17, b], p[18, b], p[19, b], p[20, b], p[21, b], p[22, b])
            db = (d[0, b], d[1, b], d[2, b], d[3, b], d[4, b])
            x[0, b], x[1, b], x[2, b], x[3, b] = _rk4_step(
                x[0, b], x[1, b], x[2, b], x[3, b], delta[b], _ballast(t, db[0], db[1], db[2]),
                _ballast(t + half, db[0], db[1], db[2]), _ballast(t + dt, db[0], db[1], db[2]), dt, pb, db)


# -- dispatch on one vehicle (1-D packed vectors) or one per run (2-D) --------------------

def _integrate(x, delta, t0, dt, n_sub, p, d):
    """RK4 sub-steps of every run: :func:`_rk4_runs` (one vehicle) or :func:`_rk4_runs_pr` (per run)."""
    raise NotImplementedError("compiled only")  # pragma: no cover - typed by the overload below


@overload(_integrate, inline="always")
def _integrate_typed(x, delta, t0, dt, n_sub, p, d):
    if p.ndim == 1:
        def fixed(x, delta, t0, dt, n_sub, p, d):
            pt, dd = _consts(p, d)
            _rk4_runs(x, delta, t0, dt, n_sub, pt, dd)
        return fixed

    def per_run(x, delta, t0, dt, n_sub, p, d):
        _rk4_runs_pr(x, delta, t0, dt, n_sub, p, d)
    return per_run


def _water(t, d, b):
    """Ballast water (kg) of run ``b`` at time ``t``: ``d`` one vector ``(5,)`` or one column per run."""
    raise NotImplementedError("compiled only")  # pragma: no cover


@overload(_water, inline="always")
def _water_typed(t, d, b):
    if d.ndim == 1:
        return lambda t, d, b: _ballast(t, d[0], d[1], d[2])
    return lambda t, d, b: _ballast(t, d[0, b], d[1, b], d[2, b])


def _at(v, b):
    """``v`` for a float, ``v[b]`` for a per-run array."""
    raise NotImplementedError("compiled only")  # pragma: no cover


@overload(_at, inline="always")
def _at_typed(v, b):
    if isinstance(v, types.Array):
        return lambda v, b: v[b]
    return lambda v, b: v


@numba.njit(cache=True, nogil=True)
def rk4_advance(x, delta, t0, h, n_sub, p, d):
    """Advance states ``x`` (shape ``(4, B)``) over one control period, in place.

    ``n_sub`` RK4 sub-steps of ``h / n_sub`` with ``delta`` (shape ``(B,)``)
    held constant; ballast water evaluated at every stage time.  ``p`` and
    ``d`` are one vehicle's packed vectors, or ``(23, B)`` and ``(5, B)``:
    one vehicle per run.
    """
    _integrate(x, delta, t0, h / n_sub, n_sub, p, d)
    return x


# -- fused helpers of the closed loop (bench.loop) ----------------------------------------
#
# Arguments that come from plug-ins are typed float64 1-D of any layout, with fixed
# signatures: an array of another dtype, read-only or not an array raises TypeError, and a
# wrong length makes the kernel return -1 before writing anything; the engine then falls
# back to numpy for that step (plants.steps.NumpySteps, the numpy twins).  The simulation's
# constants (limits, period, envelope, packed plant parameters and disturbance) come as the
# plain tuple ``kt`` of a plants.steps.StepConstants record's fields (``tuple(k)``), which
# each kernel names again (``k = StepConstants(*kt)``, free in compiled code): numba finds
# a plain tuple's type from a C-level fingerprint, but a named tuple's in Python, field by
# field (about 4 us a call, most of a compiled helper's cost at B = 1).
# A logging row ``row`` (float64 or float32, shape (n, B)) receives signal ``i`` of the
# kernel's list (plants.steps.MEASURE_LOG, PITCH_LOG, COMMAND_LOG) in row ``slots[i]`` when
# that is >= 0.
#
# Each helper has four signatures (one vehicle or one per run, times a float64 or float32
# log), and each takes seconds to compile.  They are compiled when a simulation first needs
# them (:func:`fused`: a default run compiles one of the four), and then come from numba's
# on-disk cache like every kernel here.

__all__ = ["COMMAND_LOG", "MEASURE_LOG", "PITCH_LOG", "PITCH_ROW", "Fused", "StepConstants",
           "advance_checked", "command_advance", "fused", "measure", "pitch_sample", "rk4_advance", "sincos"]

_t = numba.types
_F8 = _t.float64
_V = _F8[:]  # plug-in arrays: any layout
_C = _F8[::1]  # engine-owned vectors: contiguous
_M = _F8[:, ::1]
_S = _t.int64[::1]
_BOOL = _t.boolean[::1]
_K1 = numba.typeof(tuple(StepConstants(0.0, 0.0, 0, 0.0, 0.0, 0.0, 0.0, np.zeros(1), np.zeros(1), 1.0)))
_K2 = numba.typeof(tuple(StepConstants(0.0, 0.0, 0, 0.0, np.zeros(1), 0.0, 0.0, np.zeros((1, 1)),
                                       np.zeros((1, 1)), np.ones(1))))
_ROWS = {np.dtype(np.float64): _F8[:, :], np.dtype(np.float32): _t.float32[:, :]}  # the log row, any layout


_CONSTANTS = {False: _K1, True: _K2}


def _typed(make):
    """Decorator: the function as a :class:`~plants.typed.Typed` helper with signatures ``make(k, row)``."""
    return typed_by(make, _CONSTANTS, _ROWS)


@_typed(lambda k, row: _t.void(_M, _F8[:, :, ::1], _t.int64, _F8, _F8, _F8, k, _M, row, _S))
def measure(x, noise, c, t, z_ref, z_ref_dot, kt, out, row, slots):
    """Measurements and the depth channel's sample at control instant ``t``.

    ``x`` is ``(4, B)`` ``[w, q, z, theta]``; ``noise`` a run-major chunk
    ``(B, n, 3)`` (depth, pitch, gyro) of which step ``c`` is used; ``out``
    ``(8, B)`` receives ``z_ref, z_ref_dot, z_meas, theta_meas, q_meas`` and the
    depth-error sample ``z_meas - z_ref``, ``z - z_ref``, ``z_dot - z_ref_dot``.
    Logs :data:`MEASURE_LOG` (``alpha = atan2(w, u)`` with ``u = k.u``; the
    ballast water at time ``t`` from the packed disturbance ``k.d``).
    """
    k = StepConstants(*kt)
    u = k.u
    d = k.d
    log_water = slots[9] >= 0
    for b in range(x.shape[1]):
        w = x[0, b]
        q = x[1, b]
        z = x[2, b]
        th = x[3, b]
        z_meas = z + noise[b, c, 0]
        th_meas = th + noise[b, c, 1]
        q_meas = q + noise[b, c, 2]
        out[0, b] = z_ref
        out[1, b] = z_ref_dot
        out[2, b] = z_meas
        out[3, b] = th_meas
        out[4, b] = q_meas
        out[5, b] = z_meas - z_ref
        out[6, b] = z - z_ref
        sth, cth = _sincos(th)
        z_dot = -u * sth + w * cth
        out[7, b] = z_dot - z_ref_dot
        _log(row, slots[0], b, z)
        _log(row, slots[1], b, z_ref)
        _log(row, slots[2], b, th)
        _log(row, slots[3], b, w)
        _log(row, slots[4], b, q)
        _log(row, slots[5], b, z_meas)
        _log(row, slots[6], b, th_meas)
        _log(row, slots[7], b, q_meas)
        if slots[8] >= 0:
            row[slots[8], b] = np.arctan2(w, u)
        if log_water:
            row[slots[9], b] = _water(t, d, b)


@_typed(lambda k, row: _t.int64(_M, _V, _V, _t.boolean, k, _M, row, _S, _V, _V))
def pitch_sample(x, theta_ref, theta_ref_prev, first, kt, out, row, slots, z_e, z_e_dot):
    """The pitch channel's sample once the guidance has given ``theta_ref``.

    ``x`` is the state ``(4, B)``; ``out`` ``(n, B)`` holds :func:`measure`'s
    rows (the measured pitch and gyro rate in rows 3 and 4).  Rows
    :data:`PITCH_ROW` to ``PITCH_ROW + 3`` of ``out`` receive
    ``theta_meas - theta_ref``, ``theta - theta_ref``, ``q - theta_ref_dot`` and
    ``q_meas - theta_ref_dot``, with ``theta_ref_dot`` the backward difference
    ``(theta_ref - theta_ref_prev) / k.h`` (zero when ``first``).  Logs
    :data:`PITCH_LOG`.  Returns 0, or -1 (nothing written) when a plug-in
    array does not have ``B`` elements.
    """
    nb = out.shape[1]
    if (theta_ref.shape[0] != nb or theta_ref_prev.shape[0] != nb or z_e.shape[0] != nb
            or z_e_dot.shape[0] != nb):
        return -1
    h = StepConstants(*kt).h
    for b in range(nb):
        ref = theta_ref[b]
        rate = 0.0 if first else (ref - theta_ref_prev[b]) / h
        out[PITCH_ROW, b] = out[3, b] - ref
        out[PITCH_ROW + 1, b] = x[3, b] - ref
        out[PITCH_ROW + 2, b] = x[1, b] - rate
        out[PITCH_ROW + 3, b] = out[4, b] - rate
        _log(row, slots[0], b, ref)
        _log(row, slots[1], b, z_e[b])
        _log(row, slots[2], b, z_e_dot[b])
    return 0


@numba.njit(cache=True, inline="always")
def _clip(v, lo, hi):
    """``numpy.clip`` on a float: ``nan`` passes through."""
    if v != v:
        return v
    if v < lo:
        return lo
    if v > hi:
        return hi
    return v


@numba.njit(cache=True)
def _advance_live(x, delta, t0, z_ref, k, alive, bad):
    """RK4 over one period, then the envelope test; returns the number of runs that just failed.

    Failed runs are NaN (set by the engine) and stay NaN, so every column is
    integrated: a branch per run would stop the vectorisation.
    """
    n_sub = k.n_sub
    _integrate(x, delta, t0, k.h / n_sub, n_sub, k.p, k.d)
    max_pitch = k.max_pitch
    max_err = k.max_err
    n_bad = 0
    for b in range(x.shape[1]):
        th = x[3, b]
        ok = (math.isfinite(x[0, b]) and math.isfinite(x[1, b]) and math.isfinite(x[2, b])
              and math.isfinite(th) and abs(th) <= max_pitch and abs(x[2, b] - z_ref) <= max_err)
        failed = alive[b] and not ok
        bad[b] = failed
        n_bad += failed
    return n_bad


@_typed(lambda k, row: _t.int64(_M, _V, _C, _C, _V, _V, _F8, _F8, k, _BOOL, _BOOL, row, _S))
def command_advance(x, cmd, delta_prev, delta, th_e, th_e_dot, t0, z_ref, kt, alive, bad, row, slots):
    """Elevator from the command, logging, RK4 over one period and the envelope test.

    ``delta[b]`` = ``cmd[b]`` clipped to ``+-k.delta_max``, then the actuator
    (:mod:`plants.actuator`): from ``delta_prev[b]`` a move of ``k.lag`` times
    the gap, at most ``k.rate_step`` (either per run or one value); logs
    :data:`COMMAND_LOG`; then as :func:`advance_checked`.  Returns the number
    of runs that just failed, or -1 (nothing written) on a length mismatch.
    """
    nb = x.shape[1]
    if cmd.shape[0] != nb or th_e.shape[0] != nb or th_e_dot.shape[0] != nb:
        return -1
    k = StepConstants(*kt)
    delta_max = k.delta_max
    for b in range(nb):
        # saturation and actuator, written out here: an inlined helper costs ~20 % speed
        v = _clip(cmd[b], -delta_max, delta_max)
        rate_step = _at(k.rate_step, b)
        lag = _at(k.lag, b)
        if lag < 1.0 or rate_step < np.inf:
            move = v - delta_prev[b]
            if lag < 1.0:
                move = lag * move
            if rate_step < np.inf:
                move = _clip(move, -rate_step, rate_step)
            v = delta_prev[b] + move
        delta[b] = v
        _log(row, slots[0], b, v)
        _log(row, slots[1], b, cmd[b])
        _log(row, slots[2], b, th_e[b])
        _log(row, slots[3], b, th_e_dot[b])
    return _advance_live(x, delta, t0, z_ref, k, alive, bad)


@numba.njit(cache=True, nogil=True)
def advance_checked(x, delta, t0, z_ref, kt, alive, bad):
    """RK4 over one control period, then the envelope test.

    Every column is integrated (no branch per run, so the loop vectorises):
    the engine keeps failed runs at NaN, which stays NaN, and ``alive[b]``
    only decides whether run ``b`` can fail now.  ``bad[b]`` is set for a live
    run whose new state is non-finite, pitched beyond ``k.max_pitch`` or off
    the reference ``z_ref`` by more than ``k.max_err``; returns the number of
    such runs.
    """
    return _advance_live(x, delta, t0, z_ref, StepConstants(*kt), alive, bad)


class Fused(NamedTuple):
    """The closed loop's compiled helpers for one constants type and log dtype (:func:`fused`)."""

    measure: Any
    pitch_sample: Any
    command_advance: Any
    advance_checked: Any


def fused(per_run: bool, log_dtype=np.float64) -> Fused:
    """The fused helpers for one vehicle per batch (``per_run=False``) or per run, and the log's dtype.

    Compiles the three typed helpers for that combination when a process
    first asks for it (or loads them from numba's cache).
    """
    return Fused(measure.typed(per_run, log_dtype), pitch_sample.typed(per_run, log_dtype),
                 command_advance.typed(per_run, log_dtype), advance_checked)
