"""The behaviour checks: saturation, sign convention, windup, pitch limit, closed loop, per-run values.

Every check takes a :class:`~bench.checks.harness.Context`; see
``docs/plugins.md`` for the table of checks.
"""

from __future__ import annotations

import math
import warnings

import numpy as np

from bench.checks import contract  # noqa: F401  (the contract checks are listed, and run, first)
from bench.checks.harness import BATCH, Context, H, controller_on, guidance_on, is_open_loop
from bench.checks.suite import CheckSkipped, check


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
    (:func:`bench.checks.per_run.check_per_run_params`).
    """
    if not getattr(ctx.cls, "tunable", None):
        raise CheckSkipped("the class declares no tunable parameters (Plugin.tunable)")
    from bench.checks.per_run import check_per_run_params

    check_per_run_params(ctx.cls, ctx.plant)
