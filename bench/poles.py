"""The paper's cascade linearised at trim: state matrices and the pole table.

``python -m bench.poles`` prints, for both plants, the largest real part of
the poles of the pitch loop and of the cascade with the configured proposed
guidance and controller (Qu et al. 2025), at the paper's ``tc = 9`` s and
shorter ones (README, "Linear analysis").  The generic analysis of any
plug-ins is :func:`bench.linear.analyse`.
"""

from __future__ import annotations

import warnings

import numpy as np
from hydra.utils import instantiate

from bench.api import compose_config
from bench.linear import analyse, assemble, closed_matrix, max_real, pitch_loop, plant_jacobian, reset_copy
from controllers.proposed import ProposedController
from guidance.proposed import ProposedGuidance
from plants.plant import VerticalPlane

__all__ = ["TABLE_TC", "cascade_matrix", "main", "max_real_pole", "pitch_loop_matrix", "pole_table"]


def pitch_loop_matrix(plant: VerticalPlane, tc: float, sigma: float | None = None,
                      h: float = 0.05) -> np.ndarray:
    """State matrix ``[w, q, theta, D_hat]`` of the proposed controller (its own law, reset) on the plant."""
    a, b = plant_jacobian(plant)
    ctrl = reset_copy(ProposedController(tc=tc, sigma=sigma), plant, h).linearise()
    return pitch_loop(a, b, ctrl)[0]


def cascade_matrix(plant: VerticalPlane, tc: float, tf: float, lookahead: float,
                   sigma: float | None = None, h: float = 0.05) -> np.ndarray:
    """State matrix ``[w, q, z, theta, alpha_hat, D_hat]`` of the proposed guidance and controller."""
    a, b = plant_jacobian(plant)
    guid = reset_copy(ProposedGuidance(tf=tf, lookahead=lookahead), plant, h).linearise()
    ctrl = reset_copy(ProposedController(tc=tc, sigma=sigma), plant, h).linearise()
    return closed_matrix(assemble(a, b, guid, ctrl))


def max_real_pole(acl: np.ndarray) -> float:
    """Largest real part of the eigenvalues of ``acl`` (positive: unstable)."""
    return max_real(np.linalg.eigvals(acl))


TABLE_TC = (1.0, 2.0, 3.0, 5.0, 9.0)
"""Controller windows of the pole table: the paper's 9 s and shorter ones."""


def pole_table(name: str) -> str:
    """The pole table of plant ``name`` with the configured proposed guidance and controller."""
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
