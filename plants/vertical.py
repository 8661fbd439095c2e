"""Vertical-plane (heave-pitch) model of a torpedo AUV and its integrator.

The model is Prestero's (2001) coupled heave-pitch subset with the origin at
the centre of buoyancy and the surge speed ``u`` held constant:

.. math::

    \\begin{bmatrix} m - Z_{\\dot w} & -(m x_g + Z_{\\dot q}) \\\\
    -(m x_g + M_{\\dot w}) & I_{yy} - M_{\\dot q} \\end{bmatrix}
    \\begin{bmatrix} \\dot w \\\\ \\dot q \\end{bmatrix} =
    \\begin{bmatrix} Z \\\\ M \\end{bmatrix},
    \\quad \\dot z = -u \\sin\\theta + w \\cos\\theta, \\quad \\dot\\theta = q

with ``Z`` and ``M`` as in ``docs/references.md`` (the model; including the small
``m zg q^2`` and ``-m zg w q`` terms that Qu et al. 2025, Eqs. 5-6, omit).
Decision on the hydrostatic FLAG: everything is derived about the CB, so the
restoring moment is ``-(zg W - zb B) sin(theta) - (xg W - xb B) cos(theta)``.

State vector per run: ``[w, q, z, theta]``.  Integration is classical RK4 at a
fixed sub-step ``dt`` with the elevator held constant (zero-order hold) over
each control period ``h``; the ballast disturbance is a known function of time
and is evaluated at every RK4 stage.
"""

from __future__ import annotations

import math
import numbers
import warnings

import numpy as np
from scipy import optimize

from plants.params import G, PlantParams

_WARNED_TRIM: set = set()

DIST_FIELDS = ("t_on", "t_fill", "mass", "x", "z")
"""Order of the packed ballast-disturbance vector."""


def ballast_mass(t, t_on, t_fill, mass):
    """Water mass (kg) in the ballast tank at time ``t``: a linear fill ramp."""
    if t_fill > 0.0:
        frac = min(max((t - t_on) / t_fill, 0.0), 1.0)
    else:
        frac = 1.0 if t >= t_on else 0.0
    return mass * frac


def rhs(w, q, z, th, delta, dm, p, d):
    """Time derivatives ``(w_dot, q_dot, z_dot, theta_dot)`` of the model.

    Works elementwise on floats and on numpy arrays of equal shape; the
    numpy path integrates with it.  ``z`` does not enter the equations.

    Parameters
    ----------
    w, q, z, th : float or ndarray
        Heave velocity (m/s), pitch rate (rad/s), depth (m, down) and pitch (rad).
    delta : float or ndarray
        Applied elevator (rad); positive gives a nose-down moment.
    dm : float
        Ballast water mass (kg).
    p : ndarray
        Packed parameters in the order of :data:`plants.params.FIELDS`.
    d : ndarray
        Packed disturbance in the order of :data:`DIST_FIELDS`.
    """
    return rhs_sc(w, q, np.sin(th), np.cos(th), delta, dm, p, d)


def rhs_sc(w, q, s, c, delta, dm, p, d):
    """:func:`rhs` given ``s = sin(theta)`` and ``c = cos(theta)``.

    The one source of the equations: :func:`rhs` calls it with numpy's sine
    and cosine, the compiled kernel (:mod:`plants.kernels`) with its own
    vectorisable ones.
    """
    m = p[0]
    W = p[1]
    B = p[2]
    Iyy = p[3]
    xg = p[4]
    zg = p[5]
    xb = p[6]
    zb = p[7]
    a11 = m - p[8]
    a12 = -(m * xg + p[9])
    a21 = -(m * xg + p[10])
    a22 = Iyy - p[11]
    u = p[22]
    wa = w * np.abs(w)
    qa = q * np.abs(q)
    uu = u * u
    wdm = dm * G
    Z = (
        (W - B + wdm) * c
        + p[12] * wa
        + p[13] * qa
        + p[16] * u * w
        + (p[17] + m) * u * q
        + m * zg * q * q
        + p[20] * uu * delta
    )
    M = (
        -(zg * W - zb * B) * s
        - (xg * W - xb * B) * c
        + p[14] * wa
        + p[15] * qa
        + (p[19] - m * xg) * u * q
        + p[18] * u * w
        - m * zg * w * q
        + p[21] * uu * delta
        - wdm * (d[4] * s + d[3] * c)
    )
    inv_det = 1.0 / (a11 * a22 - a12 * a21)  # the inverse mass matrix, without a division per run
    w_dot = (a22 * inv_det) * Z - (a12 * inv_det) * M
    q_dot = (a11 * inv_det) * M - (a21 * inv_det) * Z
    z_dot = -u * s + w * c
    return w_dot, q_dot, z_dot, q


def rk4_advance_numpy(x, delta, t0, h, n_sub, p, d):
    """Advance states ``x`` (shape ``(4, B)``) over one control period, in place.

    Pure-numpy reference path of :func:`plants.kernels.rk4_advance`.
    ``n_sub`` RK4 sub-steps of ``h / n_sub`` with ``delta`` held constant.
    """
    dt = h / n_sub
    w, q, z, th = x[0].copy(), x[1].copy(), x[2].copy(), x[3].copy()
    for i in range(n_sub):
        t = t0 + i * dt
        dm1 = ballast_mass(t, d[0], d[1], d[2])
        dm2 = ballast_mass(t + 0.5 * dt, d[0], d[1], d[2])
        dm4 = ballast_mass(t + dt, d[0], d[1], d[2])
        k1 = rhs(w, q, z, th, delta, dm1, p, d)
        k2 = rhs(w + 0.5 * dt * k1[0], q + 0.5 * dt * k1[1], z + 0.5 * dt * k1[2],
                 th + 0.5 * dt * k1[3], delta, dm2, p, d)
        k3 = rhs(w + 0.5 * dt * k2[0], q + 0.5 * dt * k2[1], z + 0.5 * dt * k2[2],
                 th + 0.5 * dt * k2[3], delta, dm2, p, d)
        k4 = rhs(w + dt * k3[0], q + dt * k3[1], z + dt * k3[2], th + dt * k3[3], delta, dm4, p, d)
        sixth = dt / 6.0
        w = w + sixth * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0])
        q = q + sixth * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1])
        z = z + sixth * (k1[2] + 2.0 * k2[2] + 2.0 * k3[2] + k4[2])
        th = th + sixth * (k1[3] + 2.0 * k2[3] + 2.0 * k3[3] + k4[3])
    x[0], x[1], x[2], x[3] = w, q, z, th
    return x


class VerticalPlane:
    """The shared vehicle model: parameters, integrator settings and trim.

    Parameters
    ----------
    params : PlantParams
        Coefficient set (``remus100`` or ``qu_prototype`` configs).
    dt : float, default 0.01
        RK4 sub-step (s).  The control period must be an integer multiple.
    rate_limit_deg : float or None, default None
        Optional elevator slew-rate limit (deg/s), applied per control period.
    backend : {"auto", "numba", "numpy"}, default "auto"
        Integration kernel; ``auto`` uses numba when it is importable.
    """

    def __init__(
        self,
        params: PlantParams,
        dt: float = 0.01,
        rate_limit_deg: float | None = None,
        backend: str = "auto",
    ) -> None:
        if not (isinstance(dt, (int, float)) and math.isfinite(dt) and dt > 0):
            raise ValueError(f"plant sub-step dt must be a positive number of seconds, got {dt!r}")
        if rate_limit_deg is not None and not rate_limit_deg > 0:
            raise ValueError(
                f"elevator rate limit must be positive (deg/s) or None, got {rate_limit_deg!r}"
            )
        from plants.backend import BACKENDS

        if backend not in BACKENDS:
            raise ValueError(f"unknown backend {backend!r}; valid ones are 'auto', 'numba', 'numpy'")
        self.params = params
        self.dt = float(dt)
        self.rate_limit_deg = rate_limit_deg
        self.backend = backend
        self.p = params.vector()
        self._trim: tuple[np.ndarray, float] | None = None

    # -- convenience accessors used by plug-ins --------------------------------
    @property
    def delta_max(self) -> float:
        """Elevator limit (rad)."""
        return self.params.delta_max

    @property
    def u(self) -> float:
        """Surge speed (m/s)."""
        return self.params.u

    def __repr__(self) -> str:
        return f"VerticalPlane({self.params.name!r}, dt={self.dt}, backend={self.backend!r})"

    def substeps(self, h: float) -> int:
        """Number of RK4 sub-steps in a control period ``h``; ``h/dt`` must be an integer."""
        if not (isinstance(h, numbers.Real) and math.isfinite(h) and h > 0):
            raise ValueError(f"control period h must be a positive number of seconds, got {h!r}")
        n = round(h / self.dt)
        if n < 1 or abs(n * self.dt - h) > 1e-9 * h:
            raise ValueError(
                f"control period h={h} s must be an integer multiple of the plant sub-step "
                f"dt={self.dt} s"
            )
        return n

    def kernel(self):
        """The RK4 advance function chosen by ``backend`` (:func:`plants.backend.rk4_kernel`)."""
        from plants.backend import rk4_kernel

        return rk4_kernel(self.backend)

    def derivatives(self, x: np.ndarray, delta, t: float = 0.0, dist: np.ndarray | None = None):
        """Evaluate the model derivatives for states ``x`` of shape ``(4, ...)``."""
        d = np.zeros(5) if dist is None else np.asarray(dist, float)
        dm = ballast_mass(t, d[0], d[1], d[2])
        return np.array(rhs(x[0], x[1], x[2], x[3], delta, dm, self.p, d))

    def trim(self, z0: float = 0.0) -> tuple[np.ndarray, float]:
        """Level-flight trim: ``(w, theta, delta_s)`` with ``w_dot = q_dot = z_dot = 0``.

        Returns
        -------
        x0 : ndarray, shape (4,)
            Trimmed state ``[w, 0, z0, theta]``.
        delta0 : float
            Trim elevator (rad).

        Raises
        ------
        RuntimeError
            If no trim exists within the elevator limit.
        """

        if self._trim is not None:
            x0, de = self._trim
            x0 = x0.copy()
            x0[2] = z0
            return x0, de

        def residual(v):
            w, th, de = v
            w_dot, q_dot, z_dot, _ = rhs(w, 0.0, z0, th, de, 0.0, self.p, np.zeros(5))
            return [w_dot, q_dot, z_dot]

        sol = optimize.root(residual, [0.0, 0.0, 0.0], method="hybr", tol=1e-14)
        w, th, de = sol.x
        if not sol.success or np.max(np.abs(residual(sol.x))) > 1e-9:
            raise RuntimeError(f"trim failed for plant {self.params.name!r}: {sol.message}")
        if abs(de) > self.delta_max:
            raise RuntimeError(
                f"trim elevator {math.degrees(de):.2f} deg exceeds the limit "
                f"{self.params.delta_max_deg} deg for plant {self.params.name!r}"
            )
        if abs(de) > 0.5 * self.delta_max and self.params not in _WARNED_TRIM:
            _WARNED_TRIM.add(self.params)  # once per parameter set and process
            warnings.warn(
                f"plant {self.params.name!r}: trim elevator {math.degrees(de):.2f} deg uses more than "
                f"half the elevator range ({self.params.delta_max_deg} deg)",
                stacklevel=2,
            )
        self._trim = (np.array([w, 0.0, z0, th]), float(de))
        return self._trim[0].copy(), float(de)

    def linearise(self, x0: np.ndarray, delta0: float, eps: float = 1e-7):
        """Central-difference Jacobians ``(A, B)`` of the model at ``(x0, delta0)``."""
        x0 = np.asarray(x0, float)
        a = np.zeros((4, 4))
        for j in range(4):
            e = np.zeros(4)
            e[j] = eps
            a[:, j] = (self.derivatives(x0 + e, delta0) - self.derivatives(x0 - e, delta0)) / (2 * eps)
        b = (self.derivatives(x0, delta0 + eps) - self.derivatives(x0, delta0 - eps)) / (2 * eps)
        return a, b.reshape(4, 1)
