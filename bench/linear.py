"""Linearised closed loops at trim: poles of the pitch loop and of the cascade, pitch-loop margins.

Continuous-time, exact-state (``truth`` estimator) analysis on the plant's
Jacobian at level trim, to explain what the simulations show.  Every law
comes from the plug-ins themselves: a linearisable plug-in has a
``linearise()`` method (called after ``reset``, so it sees the configured
gains) returning a :class:`control.StateSpace` from its input error(s) to its
output, with named signals:

- guidance: inputs ``z_e, z_e_dot``, output ``theta_G`` (LOS, ILOS, ALOS and
  the proposed law of Qu et al. 2025, Eqs. 7 and 10);
- controller: inputs ``theta_e, theta_e_dot`` (proposed, Qu et al. 2025,
  Eqs. 11-13; PD; PID) or ``theta_ref, theta`` (ADRC), output ``delta`` (the
  elevator's deviation from trim).

Plug-ins without one (TSMC, whose switching surface is not differentiable at
zero error; replay, which ignores its inputs) give ``None`` fields.  Closed
loops (:func:`analyse`):

- pitch loop: plant and controller with ``theta_G = 0``; states ``w, q,
  theta`` and the controller's (depth does not feed back into heave and
  pitch, so its integrator pole is left out).  Its loop transfer function,
  broken at the elevator, gives the gain and phase margins
  (:func:`control.stability_margins`);
- cascade: plant, guidance and controller with a constant depth reference
  (``z_e = z``, ``z_e_dot = z_dot``; ``theta_e = theta - theta_G``,
  ``theta_e_dot = q - d theta_G / dt``).

Run ``python -m bench.linear`` for the pole table of both plants (paper
gains, shorter ``tc``).  See ``docs/references.md`` for the equations.
"""

from __future__ import annotations

import copy
import dataclasses
from collections.abc import Sequence

import control
import numpy as np

from plants.plant import VerticalPlane

__all__ = ["LinearAnalysis", "analyse", "cascade_matrix", "error_controller_system", "guidance_system",
           "max_real_pole", "pitch_loop_matrix", "state_space"]

W, Q, Z, TH = range(4)
GUIDANCE_INPUTS = ("z_e", "z_e_dot")
ERROR_INPUTS = ("theta_e", "theta_e_dot")


# -- building blocks the plug-ins' linearise() methods return --------------------------------------

def state_space(a, b, c, d, states: Sequence[str], inputs: Sequence[str],
                outputs: Sequence[str]) -> control.StateSpace:
    """A continuous-time :class:`control.StateSpace` with named signals (``a = None``: a static gain).

    Raises
    ------
    ValueError
        When a matrix does not have the shape the signal names give, as when a
        gain is one value per run (shape ``(B,)``): a linearisation needs one
        value per gain.
    """
    n, m, k = len(states), len(inputs), len(outputs)
    mats = []
    for name, value, shape in (("A", a, (n, n)), ("B", b, (n, m)), ("C", c, (k, n)), ("D", d, (k, m))):
        value = np.zeros(shape) if value is None else np.asarray(value, dtype=float)
        if value.shape != shape or not np.all(np.isfinite(value)):
            raise ValueError(f"linearisation {name} must be a finite {shape} matrix for states "
                             f"{list(states)}, inputs {list(inputs)} and outputs {list(outputs)}, got "
                             f"shape {value.shape} (per-run gains cannot be linearised: give one value "
                             "per gain)")
        mats.append(value)
    return control.ss(*mats, dt=0, states=list(states) or None, inputs=list(inputs), outputs=list(outputs))


def guidance_system(a, b, c, gain_z_e: float, states: Sequence[str]) -> control.StateSpace:
    """A guidance law's linearisation: ``theta_G = c x + gain_z_e z_e`` (no direct ``z_e_dot`` term)."""
    return state_space(a, b, c, [[gain_z_e, 0.0]], states, GUIDANCE_INPUTS, ["theta_G"])


def error_controller_system(a, b, c, d, states: Sequence[str]) -> control.StateSpace:
    """An error-feedback controller's linearisation, from ``theta_e, theta_e_dot`` to ``delta``."""
    return state_space(a, b, c, d, states, ERROR_INPUTS, ["delta"])


def linearisation(plugin) -> control.StateSpace | None:
    """``plugin.linearise()``, or ``None`` when the plug-in has no linearisation."""
    method = getattr(plugin, "linearise", None)
    return None if method is None else method()


# -- closed loops ---------------------------------------------------------------------------------

@dataclasses.dataclass(frozen=True)
class LinearAnalysis:
    """Poles and margins of the linearised loops at trim (:func:`analyse`).

    Attributes
    ----------
    plant, guidance, controller : str
        Labels of the analysed parts.
    open_loop_poles : ndarray
        Eigenvalues of the plant's Jacobian at trim (1/s).
    pitch_poles : ndarray or None
        Closed-loop poles of the pitch loop; ``None`` without a controller linearisation.
    cascade_poles : ndarray or None
        Closed-loop poles of the cascade; ``None`` when either plug-in has none.
    gain_margin : float or None
        Pitch loop's gain margin (ratio; ``inf`` when the phase never crosses -180 deg).
    phase_margin : float or None
        Pitch loop's phase margin (deg; ``inf`` when the gain never crosses 1).
    phase_crossover, gain_crossover : float or None
        Frequencies (rad/s) of those crossings (NaN when there is none).

    Notes
    -----
    With open-loop unstable poles (REMUS 100 at trim has a pair) the Bode margins
    alone do not decide stability; the closed-loop poles do.
    """

    plant: str
    guidance: str
    controller: str
    open_loop_poles: np.ndarray
    pitch_poles: np.ndarray | None
    cascade_poles: np.ndarray | None
    gain_margin: float | None
    phase_margin: float | None
    phase_crossover: float | None
    gain_crossover: float | None

    @property
    def pitch_stable(self) -> bool | None:
        """Whether every pitch-loop pole has a negative real part (``None``: not analysed)."""
        return None if self.pitch_poles is None else max_real(self.pitch_poles) < 0

    @property
    def cascade_stable(self) -> bool | None:
        """Whether every cascade pole has a negative real part (``None``: not analysed)."""
        return None if self.cascade_poles is None else max_real(self.cascade_poles) < 0


def max_real(poles: np.ndarray) -> float:
    """Largest real part of ``poles`` (positive: unstable)."""
    return float(np.max(np.real(poles)))


def plant_jacobian(plant: VerticalPlane) -> tuple[np.ndarray, np.ndarray]:
    """``(A, b)`` of the plant at level trim: state ``[w, q, z, theta]``, input the elevator."""
    x0, d0 = plant.trim()
    a, b = plant.linearise(x0, d0)
    return a, b[:, 0]


def _reset(plugin, plant: VerticalPlane, h: float):
    """A reset copy (the caller's object is not modified).

    A plug-in given per-run hyper-parameters (arrays, ``bench.perrun``) is reset for
    that many runs, so that :func:`linearisation` reports them as such.
    """
    obj = copy.deepcopy(plugin)
    sizes = [np.size(getattr(obj, name)) for name in getattr(obj, "tunable", {})
             if getattr(obj, name, None) is not None]
    obj.reset(plant, h, max(sizes, default=1))
    return obj


def _assemble(a: np.ndarray, b: np.ndarray, guidance: control.StateSpace | None,
              controller: control.StateSpace) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The loop of plant (``a``, ``b``), optional guidance and controller, open at the elevator.

    Total state ``[w, q, z, theta, guidance states, controller states]``.  Every
    signal is a row vector over it; none depends on the elevator directly (the
    depth rate has no elevator term), so the loop has no algebraic part.

    Returns
    -------
    a_open, b_open, delta
        ``d state / dt = a_open state + b_open delta_in`` and the controller's
        ``delta = delta @ state``: the closed loop is ``a_open + outer(b_open, delta)``.
    """
    if abs(b[Z]) > 0:
        raise ValueError("the depth rate depends on the elevator: the guidance input would be improper")
    ng = 0 if guidance is None else guidance.nstates
    nc = controller.nstates
    n = 4 + ng + nc
    g0, c0 = 4, 4 + ng
    eye = np.eye(n)
    zdot = np.zeros(n)
    zdot[:4] = a[Z]
    theta_g = np.zeros(n)
    theta_g_dot = np.zeros(n)
    a_open = np.zeros((n, n))
    a_open[:4, :4] = a
    if guidance is not None:
        ag, bg, cg, dg = (np.asarray(m) for m in (guidance.A, guidance.B, guidance.C, guidance.D))
        if abs(dg[0, 1]) > 0:
            raise ValueError("a guidance output with a direct z_e_dot term needs z_ddot (not supported)")
        u_g = np.vstack([eye[Z], zdot])  # (2, n): z_e and z_e_dot
        xg = eye[g0:c0]
        a_open[g0:c0] = ag @ xg + bg @ u_g
        theta_g = (cg @ xg + dg @ u_g)[0]
        theta_g_dot = (cg @ a_open[g0:c0])[0] + dg[0, 0] * zdot
    signals = {"theta_e": eye[TH] - theta_g, "theta_e_dot": eye[Q] - theta_g_dot,
               "theta_ref": theta_g, "theta": eye[TH], "q": eye[Q]}
    unknown = sorted(set(controller.input_labels) - set(signals))
    if unknown:
        raise ValueError(f"controller linearisation has unknown inputs {unknown}; valid ones are "
                         f"{sorted(signals)}")
    u_c = np.vstack([signals[name] for name in controller.input_labels])
    xc = eye[c0:]
    ac, bc, cc, dc = (np.asarray(m) for m in (controller.A, controller.B, controller.C, controller.D))
    a_open[c0:] = ac @ xc + bc @ u_c
    b_open = np.zeros(n)
    b_open[:4] = b
    return a_open, b_open, (cc @ xc + dc @ u_c)[0]


def _closed(parts: tuple[np.ndarray, np.ndarray, np.ndarray]) -> np.ndarray:
    a_open, b_open, delta = parts
    return a_open + np.outer(b_open, delta)


def _pitch_loop(a, b, controller: control.StateSpace) -> tuple[np.ndarray, control.StateSpace]:
    """Closed-loop matrix of the pitch loop (depth state dropped) and its loop transfer at the elevator.

    The loop closes with positive feedback of ``delta``, so the negative-feedback
    loop transfer function of the margins is ``L = -delta (sI - a_open)^-1 b_open``.
    """
    a_open, b_open, delta = _assemble(a, b, None, controller)
    keep = [i for i in range(a_open.shape[0]) if i != Z]
    a_open, b_open, delta = a_open[np.ix_(keep, keep)], b_open[keep], delta[keep]
    loop = control.ss(a_open, b_open[:, None], -delta[None, :], [[0.0]], dt=0)
    return _closed((a_open, b_open, delta)), loop


def analyse(plant: VerticalPlane, guidance, controller, h: float = 0.05) -> LinearAnalysis:
    """Poles of the pitch loop and the cascade at trim, and the pitch loop's margins.

    Parameters
    ----------
    plant : VerticalPlane
        The vehicle model (linearised at level trim).
    guidance, controller : Guidance, Controller
        Plug-in instances; copies are reset on ``plant`` (so their configured
        gains are the ones analysed) and asked for their ``linearise()``.
    h : float, default 0.05
        Control period handed to ``reset`` (the analysis itself is continuous-time).

    Returns
    -------
    LinearAnalysis
        ``None`` fields where a plug-in has no linearisation.
    """
    a, b = plant_jacobian(plant)
    guid = linearisation(_reset(guidance, plant, h))
    ctrl = linearisation(_reset(controller, plant, h))
    pitch = cascade = None
    gm = pm = wpc = wgc = None
    if ctrl is not None:
        acl, loop = _pitch_loop(a, b, ctrl)
        pitch = np.linalg.eigvals(acl)
        gm, pm, _, wpc, wgc, _ = (float(v) for v in control.stability_margins(loop))
        if guid is not None:
            cascade = np.linalg.eigvals(_closed(_assemble(a, b, guid, ctrl)))
    return LinearAnalysis(plant.params.name, guidance.label(), controller.label(), np.linalg.eigvals(a),
                          pitch, cascade, gm, pm, wpc, wgc)


# -- the paper's cascade, for the pole table and tests -------------------------------------------

def pitch_loop_matrix(plant: VerticalPlane, tc: float, sigma: float | None = None,
                      h: float = 0.05) -> np.ndarray:
    """State matrix ``[w, q, theta, D_hat]`` of the proposed controller (its own law, reset) on the plant."""
    from controllers.proposed import ProposedController

    a, b = plant_jacobian(plant)
    ctrl = _reset(ProposedController(tc=tc, sigma=sigma), plant, h).linearise()
    return _pitch_loop(a, b, ctrl)[0]


def cascade_matrix(plant: VerticalPlane, tc: float, tf: float, lookahead: float,
                   sigma: float | None = None, h: float = 0.05) -> np.ndarray:
    """State matrix ``[w, q, z, theta, alpha_hat, D_hat]`` of the proposed guidance and controller."""
    from controllers.proposed import ProposedController
    from guidance.proposed import ProposedGuidance

    a, b = plant_jacobian(plant)
    guid = _reset(ProposedGuidance(tf=tf, lookahead=lookahead), plant, h).linearise()
    ctrl = _reset(ProposedController(tc=tc, sigma=sigma), plant, h).linearise()
    return _closed(_assemble(a, b, guid, ctrl))


def max_real_pole(acl: np.ndarray) -> float:
    """Largest real part of the eigenvalues of ``acl`` (positive: unstable)."""
    return max_real(np.linalg.eigvals(acl))


TABLE_TC = (1.0, 2.0, 3.0, 5.0, 9.0)
"""Controller windows of the pole table: the paper's 9 s and shorter ones."""


def pole_table(name: str) -> str:
    """The pole table of plant ``name`` with the configured proposed guidance and controller."""
    import warnings

    from hydra.utils import instantiate

    from bench.api import compose_config

    cfg = compose_config([f"plant={name}", "guidance=proposed", "controller=proposed"])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)  # the trim-elevator notice
        plant = instantiate(cfg.plant)
        plant.trim()
    guidance = instantiate(cfg.guidance)
    lines = [f"\n{name}: open-loop poles at trim {np.round(np.linalg.eigvals(plant_jacobian(plant)[0]), 3)}",
             f"{'tc [s]':>7} {'pitch loop: max Re(pole)':>26} "
             f"{f'cascade tf={guidance.tf:g}, L={guidance.lookahead:g}: max Re(pole)':>34}"]
    for tc in TABLE_TC:
        res = analyse(plant, guidance, instantiate(cfg.controller, tc=tc), h=float(cfg.h))
        pl, cs = max_real(res.pitch_poles), max_real(res.cascade_poles)
        flag = "" if max(pl, cs) < -1e-9 else "  <- unstable"
        lines.append(f"{tc:7.1f} {pl:26.3f} {cs:34.3f}{flag}")
    return "\n".join(lines)


def main() -> None:
    """Print the pole table for both plants at the paper's windows and shorter tc."""
    for name in ("remus100", "qu_prototype"):
        print(pole_table(name))


if __name__ == "__main__":
    main()
