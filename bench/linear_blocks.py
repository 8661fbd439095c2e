"""Linear building blocks that the plug-ins' ``linearise()`` methods return.

A linearisable plug-in returns a continuous-time :class:`control.StateSpace`
from its input error(s) to its output, with named signals (guidance: inputs
``z_e, z_e_dot``, output ``theta_G``; an error-feedback controller: inputs
``theta_e, theta_e_dot``, output ``delta``).  :mod:`bench.linear` closes the
loops with the plant's Jacobian.  This module sits below the plug-ins: it
imports nothing of the project.
"""

from __future__ import annotations

from collections.abc import Sequence

import control
import numpy as np

__all__ = ["ERROR_INPUTS", "GUIDANCE_INPUTS", "error_controller_system", "guidance_system", "state_space"]

GUIDANCE_INPUTS = ("z_e", "z_e_dot")
"""Inputs of a guidance law's linearisation."""
ERROR_INPUTS = ("theta_e", "theta_e_dot")
"""Inputs of an error-feedback controller's linearisation."""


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
