"""Linearised closed loops of the paper's cascade at trim: where its poles lie.

Continuous-time, exact-state (``truth``) analysis of Qu et al. (2025)'s
controller (Eqs. 12-13) and guidance (Eqs. 7, 10) on the plant's Jacobian at
level trim, to explain what the simulations show.  Closed-loop states:

- pitch loop: ``[w, q, theta, D_hat]`` with ``theta_G = 0`` (depth does not
  feed back into heave and pitch, so its integrator pole is left out);
- cascade: ``[w, q, z, theta, D_hat, alpha_hat]`` with
  ``theta_G = z_e / L + alpha_hat`` (``atan`` linearised) and ``M_z = -1/U``.

Run ``python -m bench.linear`` for the pole table of both plants.
"""

from __future__ import annotations

import numpy as np

from plants.vertical import VerticalPlane

W, Q, Z, TH = range(4)


def _plant_jacobian(plant: VerticalPlane) -> tuple[np.ndarray, np.ndarray]:
    x0, d0 = plant.trim()
    a, b = plant.linearise(x0, d0)
    return a, b[:, 0]


def pitch_loop_matrix(plant: VerticalPlane, tc: float, sigma: float | None = None) -> np.ndarray:
    """State matrix of the proposed controller regulating pitch on the linearised plant."""
    sigma = 1.0 / tc if sigma is None else sigma
    a, b = _plant_jacobian(plant)
    m_theta = plant.params.pitch_control_inertia()
    # delta = m_theta * (k_th theta + k_q q) + D_hat
    k = np.zeros(5)
    k[TH], k[Q] = -6.0 / tc**2, -4.0 / tc
    acl = np.zeros((5, 5))
    acl[:4, :4] = a
    acl[:4, :] += np.outer(b, m_theta * k + np.eye(5)[4])
    acl[4, :] = sigma * m_theta * k
    keep = [W, Q, TH, 4]
    return acl[np.ix_(keep, keep)]


def cascade_matrix(
    plant: VerticalPlane, tc: float, tf: float, lookahead: float, sigma: float | None = None
) -> np.ndarray:
    """State matrix of the full linearised cascade (proposed guidance and controller)."""
    sigma = 1.0 / tc if sigma is None else sigma
    a, b = _plant_jacobian(plant)
    p = plant.params
    m_theta = p.pitch_control_inertia()
    n = 6
    D, AL = 4, 5
    # z_dot row of the plant (z_e_dot = z_dot for a constant reference), extended
    zdot = np.zeros(n)
    zdot[:4] = a[Z]
    # alpha_hat_dot = (-1/U) (-6 z / tf^2 - 4 z_dot / tf)
    al_dot = np.zeros(n)
    al_dot[Z] += 6.0 / (p.u * tf**2)
    al_dot += 4.0 / (p.u * tf) * zdot
    # theta_G = z / L + alpha_hat, theta_G_dot = z_dot / L + alpha_hat_dot
    th_g = np.zeros(n)
    th_g[Z], th_g[AL] = 1.0 / lookahead, 1.0
    th_g_dot = zdot / lookahead + al_dot
    e = np.eye(n)[TH] - th_g
    e_dot = np.eye(n)[Q] - th_g_dot
    acc = -6.0 / tc**2 * e - 4.0 / tc * e_dot
    delta = m_theta * acc + np.eye(n)[D]
    acl = np.zeros((n, n))
    acl[:4, :4] = a
    acl[:4, :] += np.outer(b, delta)
    acl[D, :] = sigma * m_theta * acc
    acl[AL, :] = al_dot  # z_dot has no direct elevator term, so this row is exact
    return acl


def max_real_pole(acl: np.ndarray) -> float:
    """Largest real part of the eigenvalues (positive: unstable)."""
    return float(np.max(np.linalg.eigvals(acl).real))


def main() -> None:
    """Print the pole table for both plants at the paper's windows and shorter tc."""
    from hydra.utils import instantiate

    from bench.api import compose_config

    for name in ("remus100", "qu_prototype"):
        cfg = compose_config([f"plant={name}"])
        plant = instantiate(cfg.plant)
        print(f"\n{name}: open-loop poles at trim "
              f"{np.round(np.linalg.eigvals(_plant_jacobian(plant)[0]), 3)}")
        print(f"{'tc [s]':>7} {'pitch loop: max Re(pole)':>26} {'cascade tf=10, L=3: max Re(pole)':>34}")
        for tc in (1.0, 2.0, 3.0, 5.0, 9.0):
            pl = max_real_pole(pitch_loop_matrix(plant, tc))
            cs = max_real_pole(cascade_matrix(plant, tc, tf=10.0, lookahead=3.0))
            flag = "" if max(pl, cs) < -1e-9 else "  <- unstable"
            print(f"{tc:7.1f} {pl:26.3f} {cs:34.3f}{flag}")


if __name__ == "__main__":
    main()
