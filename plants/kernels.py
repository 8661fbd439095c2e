"""Compiled (numba) RK4 kernel for the vertical-plane model.

The same :func:`plants.vertical.rhs` source is compiled for scalars and looped
over runs, so the numba and numpy paths evaluate identical formulas; tests
check that they agree to round-off.  Importing this module raises
``ImportError`` when numba is unavailable, and the plant falls back to numpy.
"""

from __future__ import annotations

import numba

from plants import vertical

_rhs = numba.njit(cache=True, inline="always")(vertical.rhs)
_ballast = numba.njit(cache=True, inline="always")(vertical.ballast_mass)


@numba.njit(cache=True)
def rk4_advance(x, delta, t0, h, n_sub, p, d):
    """Advance states ``x`` (shape ``(4, B)``) over one control period, in place.

    ``n_sub`` RK4 sub-steps of ``h / n_sub`` with ``delta`` (shape ``(B,)``)
    held constant; ballast water evaluated at every stage time.
    """
    dt = h / n_sub
    half = 0.5 * dt
    sixth = dt / 6.0
    nb = x.shape[1]
    for b in range(nb):
        w = x[0, b]
        q = x[1, b]
        z = x[2, b]
        th = x[3, b]
        de = delta[b]
        for i in range(n_sub):
            t = t0 + i * dt
            dm1 = _ballast(t, d[0], d[1], d[2])
            dm2 = _ballast(t + half, d[0], d[1], d[2])
            dm4 = _ballast(t + dt, d[0], d[1], d[2])
            k1w, k1q, k1z, k1t = _rhs(w, q, z, th, de, dm1, p, d)
            k2w, k2q, k2z, k2t = _rhs(w + half * k1w, q + half * k1q, z + half * k1z,
                                      th + half * k1t, de, dm2, p, d)
            k3w, k3q, k3z, k3t = _rhs(w + half * k2w, q + half * k2q, z + half * k2z,
                                      th + half * k2t, de, dm2, p, d)
            k4w, k4q, k4z, k4t = _rhs(w + dt * k3w, q + dt * k3q, z + dt * k3z,
                                      th + dt * k3t, de, dm4, p, d)
            w = w + sixth * (k1w + 2.0 * k2w + 2.0 * k3w + k4w)
            q = q + sixth * (k1q + 2.0 * k2q + 2.0 * k3q + k4q)
            z = z + sixth * (k1z + 2.0 * k2z + 2.0 * k3z + k4z)
            th = th + sixth * (k1t + 2.0 * k2t + 2.0 * k3t + k4t)
        x[0, b] = w
        x[1, b] = q
        x[2, b] = z
        x[3, b] = th
    return x
