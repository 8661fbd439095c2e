"""Public conformance check for guidance laws, controllers and estimators.

Like scikit-learn's ``check_estimator``: :func:`check_plugin` runs every
generic check of depthbench's conformance suite on any plug-in class or
instance, built-in or from another package::

    from bench.testing import check_plugin
    check_plugin(MyController)                # constructor defaults
    check_plugin(MyController(omega=0.3))     # an instance: its parameters are used

A failing check raises :class:`PluginCheckError` (an ``AssertionError``, so
pytest reports it as a test failure) whose message names the check and says
why it failed.  The checks are the list :data:`CHECKS` of named functions, each
taking a :class:`Context`; :func:`check` appends a new one (see its docstring).

The checks drive the plug-in open loop with synthetic inputs (a smooth, noisy
trajectory of every signal; run ``i`` draws from its own generator, so its
inputs do not depend on the batch size), as the closed loop does: a controller
is told the applied (clipped) elevator after every step.  ``closed_loop`` also
runs it in :func:`bench.simulate.simulate` with the built-in defaults for the
other layers.
"""

from __future__ import annotations

import dataclasses
import importlib.resources
import inspect
import math
import re
import warnings
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from bench.plugin import ChannelSample, Controller, Estimator, Guidance, Observation, Plugin

if TYPE_CHECKING:
    from plants.plant import VerticalPlane

H = 0.05
"""Control period (s) of the checks."""
BATCH = 16
"""The larger batch size of the checks (the smaller is 1)."""
N_STEPS = 200
"""Steps of the synthetic input trajectory."""
KINDS = {"guidance": Guidance, "controller": Controller, "estimator": Estimator}
#: channels an estimator is checked on: depth (no rate measurement) and pitch (gyro rate)
CHANNELS = ("depth", "pitch")


class PluginCheckError(AssertionError):
    """A plug-in failed a conformance check; the message names the check and the reason."""

    def __init__(self, check: str, plugin: str, reason: str) -> None:
        super().__init__(f"{plugin} failed check {check!r}: {reason}")
        self.check = check
        self.plugin = plugin
        self.reason = reason


class CheckSkipped(Exception):
    """Raised by a check that does not apply to the plug-in (e.g. sign convention of an open-loop law)."""


@dataclasses.dataclass(frozen=True)
class Check:
    """One named conformance check.

    Attributes
    ----------
    name : str
        Short name, quoted in :class:`PluginCheckError` messages.
    kinds : tuple of str
        The kinds it applies to (``"guidance"``, ``"controller"``, ``"estimator"``).
    func : callable
        ``func(ctx)``: fails with ``AssertionError`` (or :func:`Context.fail`), skips with
        :class:`CheckSkipped`.
    """

    name: str
    kinds: tuple[str, ...]
    func: Callable[[Context], None]


#: every check, run in this order by :func:`check_plugin`
CHECKS: list[Check] = []


def check(name: str, kinds: Iterable[str] = tuple(KINDS)) -> Callable[[Callable], Callable]:
    """Decorator appending ``func(ctx)`` to :data:`CHECKS` under ``name``.

    Example (a check another module adds)::

        @check("my_property", kinds=("controller",))
        def check_my_property(ctx: Context) -> None:
            out, _ = ctx.run(ctx.make(), ctx.inputs(4))
            assert ..., "why it failed"
    """
    kinds = tuple(kinds)
    unknown = set(kinds) - set(KINDS)
    if unknown:
        raise ValueError(f"unknown plug-in kinds {sorted(unknown)}; valid ones are {sorted(KINDS)}")

    def deco(func: Callable[[Context], None]) -> Callable[[Context], None]:
        if any(c.name == name for c in CHECKS):
            raise ValueError(f"a conformance check named {name!r} already exists")
        CHECKS.append(Check(name, kinds, func))
        return func

    return deco


# -- what a check sees ---------------------------------------------------------------------------

@dataclasses.dataclass
class Context:
    """The plug-in under test and helpers to build and drive it.

    Attributes
    ----------
    cls : type
        The plug-in class.
    kind : str
        ``"guidance"``, ``"controller"`` or ``"estimator"``.
    params : dict
        The hyper-parameters every :meth:`make` starts from.
    plant : plants.VerticalPlane
        The plant handed to ``reset`` (trimmed).
    """

    cls: type
    kind: str
    params: dict[str, Any]
    plant: Any

    def make(self, **overrides) -> Plugin:
        """A fresh instance with :attr:`params` updated by ``overrides``."""
        return self.cls(**{**self.params, **overrides})

    def channels(self) -> tuple[str | None, ...]:
        """The channels to drive: both for an estimator, ``(None,)`` otherwise."""
        return CHANNELS if self.kind == "estimator" else (None,)

    def inputs(self, batch: int, n: int = N_STEPS) -> dict[str, np.ndarray]:
        """Synthetic input signals, shape ``(batch, n)`` (see :func:`synthetic_inputs`)."""
        return synthetic_inputs(batch, n)

    def run(self, plugin: Plugin, sig: dict[str, np.ndarray], channel: str | None = None):
        """Reset ``plugin`` for the batch of ``sig`` and feed it every step (see :func:`drive`)."""
        return drive(plugin, self.kind, self.plant, sig, channel)

    def fail(self, reason: str) -> None:
        """Fail the running check with ``reason``."""
        raise AssertionError(reason)


def synthetic_inputs(batch: int, n: int = N_STEPS) -> dict[str, np.ndarray]:
    """A smooth, noisy sample trajectory of every input signal, shape ``(batch, n)``.

    Run ``i`` draws from ``default_rng([12345, i])``, so its inputs do not depend on the batch size.
    """
    t = H * np.arange(n)
    out: dict[str, list[np.ndarray]] = {}
    for i in range(batch):
        rng = np.random.default_rng([12345, i])
        amp_z, amp_th = rng.uniform(0.5, 2.5), rng.uniform(0.05, 0.3)
        w_z, w_th = rng.uniform(0.1, 0.6), rng.uniform(0.3, 1.5)
        ph_z, ph_th = rng.uniform(0, 2 * math.pi, 2)
        decay = np.exp(-t / 15.0)
        z_e = amp_z * decay * np.cos(w_z * t + ph_z)
        z_e_dot = amp_z * decay * (-w_z * np.sin(w_z * t + ph_z) - np.cos(w_z * t + ph_z) / 15.0)
        theta = -0.04 + amp_th * np.sin(w_th * t + ph_th)
        q = amp_th * w_th * np.cos(w_th * t + ph_th)
        theta_ref = np.arctan(z_e / 3.0)
        theta_ref_dot = z_e_dot / 3.0 / (1.0 + (z_e / 3.0) ** 2)
        noise = rng.standard_normal((5, n))
        sig = {
            "z_ref": np.full(n, 2.0), "z_ref_dot": np.zeros(n),
            "z_meas": 2.0 + z_e + 0.002 * noise[0],
            "theta_meas": theta + 0.009 * noise[1],
            "q_meas": q + 0.002 * noise[2],
            "z_e": z_e + 0.002 * noise[3], "z_e_dot": z_e_dot + 0.02 * noise[4],
            "z_e_true": z_e, "z_e_dot_true": z_e_dot,
            "theta_ref": theta_ref,
            "theta_e_true": theta - theta_ref, "theta_e_dot_true": q - theta_ref_dot,
        }
        sig["theta_e"] = sig["theta_meas"] - theta_ref
        sig["theta_e_dot"] = sig["q_meas"] - theta_ref_dot
        for key, value in sig.items():
            out.setdefault(key, []).append(value)
    return {k: np.stack(v) for k, v in out.items()}


def observation(sig: dict[str, np.ndarray], k: int) -> Observation:
    """The :class:`Observation` at step ``k`` of ``sig`` (every field filled)."""
    obs = Observation(k * H, sig["z_meas"][:, k].copy(), sig["theta_meas"][:, k].copy(),
                      sig["q_meas"][:, k].copy(), sig["z_ref"][:, k].copy(), sig["z_ref_dot"][:, k].copy())
    obs.z_e, obs.z_e_dot = sig["z_e"][:, k].copy(), sig["z_e_dot"][:, k].copy()
    obs.theta_ref = sig["theta_ref"][:, k].copy()
    obs.theta_e, obs.theta_e_dot = sig["theta_e"][:, k].copy(), sig["theta_e_dot"][:, k].copy()
    return obs


def channel_sample(sig: dict[str, np.ndarray], k: int, channel: str) -> ChannelSample:
    """The :class:`ChannelSample` of ``channel`` (``"depth"`` or ``"pitch"``) at step ``k``."""
    if channel == "depth":
        return ChannelSample(sig["z_e"][:, k].copy(), sig["z_e_true"][:, k].copy(),
                             sig["z_e_dot_true"][:, k].copy())
    return ChannelSample(sig["theta_e"][:, k].copy(), sig["theta_e_true"][:, k].copy(),
                         sig["theta_e_dot_true"][:, k].copy(), sig["theta_e_dot"][:, k].copy())


def _as_output(value: Any, batch: int, what: str) -> np.ndarray:
    arr = np.array(value, dtype=float, copy=True)
    if arr.shape != (batch,):
        raise AssertionError(f"{what} has shape {arr.shape}, expected ({batch},) for a batch of {batch}")
    return arr


def drive(plugin: Plugin, kind: str, plant, sig: dict[str, np.ndarray], channel: str | None = None):
    """Reset ``plugin`` for the batch of ``sig`` and feed every step.

    Returns the outputs, shape ``(n_outputs, B, n)`` (two for an estimator: the
    estimate and its rate), and the internals, ``{name: (B, n)}``.  Fails when
    an output or an internal signal does not have shape ``(B,)``.
    """
    batch, n = sig["z_e"].shape
    plugin.reset(plant, H, batch)
    outputs, internals = [], {name: [] for name in plugin.internal_names}
    for k in range(n):
        if kind == "estimator":
            res = plugin.step(k * H, channel_sample(sig, k, channel))
            if not (isinstance(res, tuple) and len(res) == 2):
                raise AssertionError(f"step must return a tuple (y_hat, y_dot_hat), got {type(res).__name__}")
            res = tuple(_as_output(r, batch, f"step output {i}") for i, r in enumerate(res))
        else:
            res = (_as_output(plugin.step(k * H, observation(sig, k)), batch, "step output"),)
            if kind == "controller":  # as the loop does: report the applied elevator
                plugin.applied(np.clip(res[0], -plant.delta_max, plant.delta_max))
        outputs.append(np.stack(res))
        state = plugin.internals()
        if sorted(state) != sorted(plugin.internal_names):
            raise AssertionError(f"internals() returned {sorted(state)}, but internal_names are "
                                 f"{sorted(plugin.internal_names)}")
        for name in plugin.internal_names:
            internals[name].append(_as_output(state[name], batch, f"internal signal {name!r}"))
    return np.stack(outputs, axis=-1), {k: np.stack(v, axis=-1) for k, v in internals.items()}


def controller_on(plant, ctrl: Controller, theta_e: np.ndarray, theta_e_dot: np.ndarray | None = None):
    """Drive an already reset controller with a pitch-error sequence ``(B, n)``; return its commands.

    The measured pitch is the trim pitch plus the error and the reference the trim pitch,
    so that error-based and reference-based controllers see the same situation.
    """
    batch, n = theta_e.shape
    theta_e_dot = np.zeros_like(theta_e) if theta_e_dot is None else theta_e_dot
    th0 = plant.trim()[0][3]
    cmds = np.empty((batch, n))
    for k in range(n):
        ref = np.full(batch, th0)
        obs = Observation(k * H, np.zeros(batch), ref + theta_e[:, k], theta_e_dot[:, k],
                          np.zeros(batch), np.zeros(batch))
        obs.z_e, obs.z_e_dot = np.zeros(batch), np.zeros(batch)
        obs.theta_ref = ref
        obs.theta_e, obs.theta_e_dot = theta_e[:, k].copy(), theta_e_dot[:, k].copy()
        cmds[:, k] = _as_output(ctrl.step(k * H, obs), batch, "step output")
        ctrl.applied(np.clip(cmds[:, k], -plant.delta_max, plant.delta_max))
    return cmds


def guidance_on(plant, guid: Guidance, z_e: np.ndarray) -> np.ndarray:
    """Reset a guidance law and drive it with a depth-error sequence ``(B, n)`` at rest; return theta_G."""
    batch, n = z_e.shape
    guid.reset(plant, H, batch)
    out = np.empty((batch, n))
    for k in range(n):
        obs = Observation(k * H, 2.0 + z_e[:, k], np.zeros(batch), np.zeros(batch),
                          np.full(batch, 2.0), np.zeros(batch))
        obs.z_e, obs.z_e_dot = z_e[:, k].copy(), np.zeros(batch)
        out[:, k] = _as_output(guid.step(k * H, obs), batch, "step output")
    return out


def is_open_loop(ctx: Context) -> bool:
    """True when a controller's command does not depend on its inputs (e.g. ``replay``)."""
    a, b = ctx.make(), ctx.make()
    a.reset(ctx.plant, H, 1)
    b.reset(ctx.plant, H, 1)
    n = 40
    return bool(np.array_equal(controller_on(ctx.plant, a, np.full((1, n), 0.3)),
                               controller_on(ctx.plant, b, np.full((1, n), -0.3))))


# -- the checks ----------------------------------------------------------------------------------

@check("contract")
def check_contract(ctx: Context) -> None:
    """sklearn-style construction: named parameters stored verbatim, nothing derived in ``__init__``."""
    for method in ("reset", "step"):
        if getattr(ctx.cls, method) is getattr(KINDS[ctx.kind], method):
            ctx.fail(f"{ctx.cls.__name__} does not implement {method}()")
    sig = inspect.signature(ctx.cls.__init__)
    for p in list(sig.parameters.values())[1:]:
        if p.kind in (p.VAR_POSITIONAL, p.VAR_KEYWORD):
            ctx.fail(f"__init__ takes *{p.name}: every hyper-parameter must be a named parameter")
        if p.default is p.empty:
            ctx.fail(f"__init__ parameter {p.name!r} has no default (every hyper-parameter needs one)")
    names = ctx.cls.internal_names
    if not (isinstance(names, tuple) and all(isinstance(n, str) for n in names)):
        ctx.fail(f"internal_names must be a tuple of str, got {ctx.cls.internal_names!r}")
    if not isinstance(ctx.cls.in_matrix, bool):
        ctx.fail(f"in_matrix must be a bool, got {ctx.cls.in_matrix!r}")
    obj = ctx.make()
    params = obj.get_params()
    if set(params) != set(ctx.cls.param_names()):
        ctx.fail(f"get_params() returned {sorted(params)}, expected {sorted(ctx.cls.param_names())}")
    for key, value in ctx.params.items():
        if params[key] is not value:
            ctx.fail(f"__init__ must store parameter {key!r} verbatim as self.{key} "
                     f"(got {params[key]!r} for {value!r})")
    derived = sorted(k for k in vars(obj) if k.endswith("_") and not k.startswith("_"))
    if derived:
        ctx.fail(f"__init__ sets {derived}: attributes ending in '_' belong to reset()")
    repr(obj)


@check("references")
def check_references(ctx: Context) -> None:
    """The class docstring has a one-line summary and a numpydoc ``References`` section."""
    doc = inspect.getdoc(ctx.cls) or ""
    if not (doc.splitlines() and doc.splitlines()[0].strip()):
        ctx.fail(f"{ctx.cls.__name__} has no docstring with a one-line summary")
    if not re.search(r"^References\n-{3,}\n\S", doc, flags=re.MULTILINE):
        ctx.fail(f"{ctx.cls.__name__} docstring lacks a numpydoc 'References' section "
                 "(a 'References' line, a dashed underline, then the sources)")


@check("output_shapes")
def check_output_shapes(ctx: Context) -> None:
    """Outputs and internal signals have shape ``(B,)`` for B = 1 and B = 16."""
    n_out = 2 if ctx.kind == "estimator" else 1
    for channel in ctx.channels():
        for batch in (1, BATCH):
            out, internals = ctx.run(ctx.make(), ctx.inputs(batch, n=20), channel)
            assert out.shape == (n_out, batch, 20), f"outputs have shape {out.shape}"
            for key, value in internals.items():
                assert value.shape == (batch, 20), f"internal signal {key!r} has shape {value.shape}"


@check("finite_outputs")
def check_finite_outputs(ctx: Context) -> None:
    """Outputs and internal signals stay finite on the synthetic inputs."""
    for channel in ctx.channels():
        out, internals = ctx.run(ctx.make(), ctx.inputs(BATCH), channel)
        where = f" on the {channel} channel" if channel else ""
        if not np.all(np.isfinite(out)):
            bad = np.argwhere(~np.isfinite(out))[0]
            ctx.fail(f"non-finite output {out[tuple(bad)]}{where} at run {bad[1]}, step {bad[2]}")
        for key, value in internals.items():
            if not np.all(np.isfinite(value)):
                ctx.fail(f"internal signal {key!r} is not finite{where}")


def assert_close(actual: np.ndarray, desired: np.ndarray, what: str, tol: float = 0.0) -> None:
    """Fail with a one-line message when ``|actual - desired| > tol (1 + |desired|)`` anywhere."""
    diff = np.abs(np.asarray(actual, dtype=float) - np.asarray(desired, dtype=float))
    bad = ~(diff <= tol * (1.0 + np.abs(desired)))
    if np.any(bad):
        first = tuple(int(i) for i in np.argwhere(bad)[0])
        raise AssertionError(f"{what}: they differ by up to {np.nanmax(diff):.3g} (first at index {first})")


@check("determinism")
def check_determinism(ctx: Context) -> None:
    """Two fresh instances give bit-identical outputs on the same inputs."""
    sig = ctx.inputs(4)
    for channel in ctx.channels():
        out1, int1 = ctx.run(ctx.make(), sig, channel)
        out2, int2 = ctx.run(ctx.make(), sig, channel)
        assert_close(out2, out1, "two identical runs differ")
        for key in int1:
            assert_close(int2[key], int1[key], f"internal {key!r} of two identical runs differs")


@check("batch_invariance")
def check_batch_invariance(ctx: Context) -> None:
    """Run ``i`` of a batch equals the same inputs run alone (to 1e-12)."""
    sig = ctx.inputs(BATCH)
    for channel in ctx.channels():
        out, internals = ctx.run(ctx.make(), sig, channel)
        for i in range(BATCH):
            alone = {k: v[i:i + 1] for k, v in sig.items()}
            out_i, int_i = ctx.run(ctx.make(), alone, channel)
            assert_close(out[:, i:i + 1], out_i, f"run {i} of {BATCH} differs from the run alone", 1e-12)
            for key in internals:
                assert_close(internals[key][i:i + 1], int_i[key],
                             f"internal {key!r} of run {i} differs from the run alone", 1e-12)


@check("reset_restarts")
def check_reset_restarts(ctx: Context) -> None:
    """A second ``reset`` forgets the first run: same inputs, same outputs."""
    sig = ctx.inputs(3)
    for channel in ctx.channels():
        plugin = ctx.make()
        out1, _ = ctx.run(plugin, sig, channel)
        out2, _ = ctx.run(plugin, sig, channel)
        assert_close(out2, out1, "a second reset() did not restart the plug-in: the outputs")


def numeric_params(ctx: Context) -> list[str]:
    """Hyper-parameters that are real numbers (or ``None`` standing for a computed number)."""
    sig = inspect.signature(ctx.cls.__init__)
    names = []
    for name, value in ctx.params.items():
        if isinstance(value, bool | np.bool_):
            continue
        if isinstance(value, int | float | np.integer | np.floating):
            names.append(name)
        elif value is None and re.search(r"\b(float|int)\b", str(sig.parameters[name].annotation)):
            names.append(name)
    return names


@check("bad_parameters")
def check_bad_parameters(ctx: Context) -> None:
    """NaN, and a negative value, of each numeric hyper-parameter raise ``ValueError`` naming it.

    The negative value is skipped for parameters listed in the class's
    ``signed_params`` and for those whose value is already negative or zero.
    """
    signed = set(getattr(ctx.cls, "signed_params", ()))
    for name in numeric_params(ctx):
        value = ctx.params[name]
        bad = [math.nan]
        if name not in signed and (value is None or value > 0):
            bad.append(-1.0 if value is None else -abs(float(value)))
        for v in bad:
            try:
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore")
                    ctx.make(**{name: v}).reset(ctx.plant, H, 2)
            except ValueError as exc:
                if not re.search(rf"\b{re.escape(name)}\b", str(exc)):
                    ctx.fail(f"{name}={v!r} raised ValueError without naming the parameter: {exc}")
                continue
            except Exception as exc:
                ctx.fail(f"{name}={v!r} raised {type(exc).__name__} ({exc}), expected a ValueError "
                         f"naming {name!r}")
            ctx.fail(f"{name}={v!r} was accepted: construction or reset() must raise a ValueError "
                     f"naming {name!r}")


@check("saturation", kinds=("controller",))
def check_saturation(ctx: Context) -> None:
    """Commands stay finite and within ``+-plant.delta_max`` for errors from 1e-3 to 1e3."""
    rng = np.random.default_rng(7)
    ctrl = ctx.make()
    ctrl.reset(ctx.plant, H, BATCH)
    e = rng.choice([-1.0, 1.0], (BATCH, 300)) * 10.0 ** rng.uniform(-3, 3, (BATCH, 300))
    ed = rng.choice([-1.0, 1.0], (BATCH, 300)) * 10.0 ** rng.uniform(-3, 3, (BATCH, 300))
    cmds = controller_on(ctx.plant, ctrl, e, ed)
    assert np.all(np.isfinite(cmds)), "a command is not finite"
    worst = float(np.max(np.abs(cmds)))
    assert worst <= ctx.plant.delta_max, (
        f"|command| reaches {worst:.4g} rad, beyond the elevator limit {ctx.plant.delta_max:.4g} rad")


@check("sign_convention", kinds=("guidance", "controller"))
def check_sign_convention(ctx: Context) -> None:
    """Check the sign conventions of a guidance law or a controller.

    Guidance: too deep (z_e > 0) gives nose up, compensation pushing the same way.
    Controller: a nose-up error (theta_e > 0) commands more positive (nose-down) elevator.
    """
    if ctx.kind == "guidance":
        out = guidance_on(ctx.plant, ctx.make(), np.array([[0.5] * 400, [-0.5] * 400]))
        assert out[0, 0] > 0 > out[1, 0], (
            f"z_e = +0.5 m gave theta_G = {out[0, 0]:.4g}, z_e = -0.5 m gave {out[1, 0]:.4g}: "
            "too deep (z_e > 0) must give nose up (theta_G > 0)")
        assert np.all(np.diff(out[0]) >= -1e-15), "a persistent z_e > 0 must not lower theta_G"
        assert np.all(np.diff(out[1]) <= 1e-15), "a persistent z_e < 0 must not raise theta_G"
        return
    if is_open_loop(ctx):
        raise CheckSkipped("open-loop controller: its command ignores the error")
    ctrl = ctx.make()
    ctrl.reset(ctx.plant, H, 2)
    cmd = controller_on(ctx.plant, ctrl, np.array([[0.05], [-0.05]]))
    assert cmd[0, 0] > cmd[1, 0], (
        f"theta_e = +0.05 rad gave {cmd[0, 0]:.4g} rad, -0.05 rad gave {cmd[1, 0]:.4g} rad: a nose-up "
        "error must command a more positive (nose-down) elevator")


@check("no_windup", kinds=("controller",))
def check_no_windup(ctx: Context) -> None:
    """After 60 s pinned at +delta_max, an error reversal frees the command within 5 s.

    The error is huge (100 rad) so that even low-gain laws saturate; an integrator
    without anti-windup would hold the command at the limit for tens of seconds.
    """
    if is_open_loop(ctx):
        raise CheckSkipped("open-loop controller: nothing to wind up")
    n_sat, n_free = 1200, 100
    ctrl = ctx.make()
    ctrl.reset(ctx.plant, H, 1)
    e = np.concatenate([np.full(n_sat, 100.0), np.full(n_free, -100.0)])[None, :]
    cmds = controller_on(ctx.plant, ctrl, e)[0]
    at_limit = ctx.plant.delta_max * (1.0 - 1e-9)
    assert np.all(cmds[n_sat - 100:n_sat] >= at_limit), "a huge nose-up error should saturate the elevator"
    assert np.any(cmds[n_sat:] < at_limit), f"the command stayed saturated {n_free} steps after the reversal"
    assert cmds[-1] < 0, "the command should follow the reversed error"


@check("pitch_limit", kinds=("guidance",))
def check_pitch_limit(ctx: Context) -> None:
    """A guidance law with a ``theta_max_deg`` parameter keeps ``|theta_G|`` within it."""
    if "theta_max_deg" not in ctx.cls.param_names():
        raise CheckSkipped("no theta_max_deg parameter")
    out = guidance_on(ctx.plant, ctx.make(theta_max_deg=10.0), np.array([[50.0] * 200, [-50.0] * 200]))
    worst = float(np.max(np.abs(out)))
    assert worst <= math.radians(10.0) + 1e-15, f"|theta_G| reaches {math.degrees(worst):.4g} deg of 10 deg"


@check("closed_loop")
def check_closed_loop(ctx: Context) -> None:
    """A 20 s, 2-seed closed-loop run with ideal sensors gives the same result for both seeds.

    The other layers are the built-in defaults.  Both runs must end the same way with bit-identical
    signals (no hidden randomness), and every signal must be finite in a run that ended ``ok``.
    """
    from bench.registry import CONTROLLERS, ESTIMATORS, GUIDANCE
    from bench.scenario import Scenario
    from bench.simulate import simulate
    from bench.trajectory import STATUS_OK
    from plants.sensors import Sensors

    parts = {"guidance": GUIDANCE.get("proposed")(), "controller": CONTROLLERS.get("proposed")(),
             "estimator": ESTIMATORS.get("proposed")()}
    parts[ctx.kind] = ctx.make()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        traj = simulate(ctx.plant, parts["guidance"], parts["controller"], parts["estimator"],
                        Scenario(duration=20.0, final_window=10.0), sensors=Sensors(ideal=True), seeds=2)
    assert traj.status.shape == (2,), f"status has shape {traj.status.shape}"
    # ideal sensors and no disturbance: the seed must not matter (no hidden randomness)
    assert traj.status[0] == traj.status[1], f"the two seeds end differently: {list(traj.status)}"
    for name, values in traj.signals.items():
        assert np.array_equal(values[0], values[1], equal_nan=True), (
            f"signal {name!r} differs between two seeds with ideal sensors (hidden randomness?)")
        if traj.status[0] == STATUS_OK:
            assert np.all(np.isfinite(values)), f"signal {name!r} is not finite in a run that ended ok"


@check("per_run_params")
def check_per_run(ctx: Context) -> None:
    """Check that each parameter in ``cls.tunable`` accepts one value per run.

    Run ``i`` of an array-parameter batch equals the scalar run alone, bit for bit
    (:func:`bench.tune.checks.check_per_run_params`).
    """
    if not getattr(ctx.cls, "tunable", None):
        raise CheckSkipped("the class declares no tunable parameters (Plugin.tunable)")
    from bench.tune.checks import check_per_run_params

    check_per_run_params(ctx.cls, ctx.plant)


# -- running them --------------------------------------------------------------------------------

def default_plant():
    """REMUS 100 from depthbench's ``conf/plant/remus100.yaml``, trimmed."""
    from hydra.utils import instantiate
    from omegaconf import OmegaConf

    text = (importlib.resources.files("conf") / "plant" / "remus100.yaml").read_text()
    plant = instantiate(OmegaConf.create(text))
    with warnings.catch_warnings():  # REMUS trims at -8.7 deg of 13.6 deg (warned elsewhere)
        warnings.simplefilter("ignore", UserWarning)
        plant.trim()
    return plant


def kind_of(cls: type) -> str:
    """``"guidance"``, ``"controller"`` or ``"estimator"`` from the base class."""
    for kind, base in KINDS.items():
        if isinstance(cls, type) and issubclass(cls, base):
            return kind
    raise PluginCheckError("contract", repr(cls), "not a subclass of bench.plugin.Guidance, "
                           "bench.plugin.Controller or bench.plugin.Estimator")


DOCUMENTATION_CHECKS = ("references",)
"""Checks of a plug-in's documentation, not of its behaviour: ``check_plugin(strict=False)`` reports
their failures instead of raising (an experiment in a notebook has no References section yet)."""


def check_plugin(cls_or_instance: type | Plugin, plant: VerticalPlane | None = None,
                 checks: Iterable[str] | None = None, strict: bool = True) -> dict[str, str]:
    """Run every conformance check of :data:`CHECKS` on a plug-in class or instance.

    Parameters
    ----------
    cls_or_instance : type or Plugin
        A class (checked with its constructor defaults) or an instance (checked
        with its parameters: each check builds fresh instances from them).
    plant : plants.VerticalPlane, optional
        The plant for ``reset``; default REMUS 100 (``conf/plant/remus100.yaml``).
    checks : iterable of str, optional
        Run only these checks (names in :data:`CHECKS`); default all.
    strict : bool
        ``False`` for experiments: a failing documentation check
        (:data:`DOCUMENTATION_CHECKS`, e.g. no numpydoc References section) is
        reported as ``"failed (strict=False): <reason>"`` instead of raising;
        every behavioural check still raises.  Registered and shipped plug-ins
        are checked with ``strict=True``.

    Returns
    -------
    dict
        ``{check name: "passed" | "skipped: <reason>" | "failed (strict=False): <reason>"}`` for
        the checks that apply to the kind.

    Raises
    ------
    PluginCheckError
        At the first failing check, naming it and the reason.
    """
    cls = cls_or_instance if isinstance(cls_or_instance, type) else type(cls_or_instance)
    kind = kind_of(cls)
    label = f"{kind} {cls.__module__}.{cls.__qualname__}"
    try:
        params = cls().get_params() if cls_or_instance is cls else cls_or_instance.get_params()
    except Exception as exc:
        raise PluginCheckError("contract", label, f"cannot build it or read its parameters: "
                               f"{type(exc).__name__}: {exc}") from None
    wanted = None if checks is None else list(checks)
    known = [c.name for c in CHECKS]
    if wanted is not None and set(wanted) - set(known):
        raise ValueError(f"unknown checks {sorted(set(wanted) - set(known))}; valid ones are {known}")
    ctx = Context(cls, kind, params, default_plant() if plant is None else plant)
    results: dict[str, str] = {}
    for c in CHECKS:
        if kind not in c.kinds or (wanted is not None and c.name not in wanted):
            continue
        try:
            c.func(ctx)
        except CheckSkipped as skip:
            results[c.name] = f"skipped: {skip}"
            continue
        except AssertionError as exc:
            reason = str(exc).strip() or "assertion failed"
            if not strict and c.name in DOCUMENTATION_CHECKS:
                results[c.name] = f"failed (strict=False): {reason}"
                continue
            raise PluginCheckError(c.name, label, reason) from None
        except Exception as exc:
            raise PluginCheckError(c.name, label, f"raised {type(exc).__name__}: {exc}") from None
        results[c.name] = "passed"
    return results


def config_file(kind: str, name: str) -> Path:
    """The yaml config file of a registered plug-in.

    ``conf/<kind>/<name>.yaml`` of depthbench or of a plug-in package's config
    package (entry-point group ``depthbench.conf``), searched in the order of
    Hydra's search path (:func:`hydra_plugins.depthbench_searchpath.depthbench_searchpath.config_packages`).
    """
    from hydra_plugins.depthbench_searchpath.depthbench_searchpath import config_packages

    packages = ["conf", *(package for _, package in config_packages())]
    for package in packages:
        try:
            path = Path(str(importlib.resources.files(package) / kind / f"{name}.yaml"))
        except ModuleNotFoundError:
            continue
        if path.is_file():
            return path
    raise FileNotFoundError(f"no config file {kind}/{name}.yaml in the config packages {packages}")
