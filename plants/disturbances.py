"""External disturbances acting on the vertical-plane model."""

from __future__ import annotations

import math

import numpy as np

from plants.params import PlantParams


class Ballast:
    """Ballast water taken on at a tank ahead of the centre of buoyancy.

    A water mass ``dm(t)`` ramps linearly from zero at ``onset`` to
    ``mass_fraction * m`` at ``onset + fill_time``.  At the tank position
    ``(x_t, z_t)`` from the CB it adds the heave force ``dm g cos(theta)`` and the
    pitch moment ``-dm g (z_t sin(theta) + x_t cos(theta))``, so a forward tank
    pitches the nose down (Prestero 2001 hydrostatics; ``docs/references.md``).

    Parameters
    ----------
    onset : float, default 70.0
        Start of the fill (s).
    fill_time : float, default 5.0
        Duration of the linear fill (s); 0 gives a step.
    mass_fraction : float, default 0.015
        Final water mass as a fraction of the vehicle mass (ASSUMED: no source
        gives a magnitude; 1-3 % keeps the steady elevator need within half
        the limit).
    x_fraction : float, default 0.25
        Tank position forward of the CB as a fraction of the hull length.
    z_tank : float, default 0.0
        Tank position below the CB (m).
    """

    def __init__(
        self,
        onset: float = 70.0,
        fill_time: float = 5.0,
        mass_fraction: float = 0.015,
        x_fraction: float = 0.25,
        z_tank: float = 0.0,
    ) -> None:
        for name, value in (("onset", onset), ("fill_time", fill_time),
                            ("mass_fraction", mass_fraction)):
            if not (math.isfinite(value) and value >= 0):
                raise ValueError(f"ballast {name} must be a finite number >= 0, got {value!r}")
        if mass_fraction > 0.2:
            raise ValueError(
                f"ballast mass_fraction {mass_fraction} exceeds 0.2 (20 % of the vehicle mass)"
            )
        if not (math.isfinite(x_fraction) and abs(x_fraction) <= 0.5):
            raise ValueError(f"ballast x_fraction must lie in [-0.5, 0.5] of the length, got {x_fraction!r}")
        if not math.isfinite(z_tank):
            raise ValueError(f"ballast z_tank must be a finite number (m), got {z_tank!r}")
        self.onset = onset
        self.fill_time = fill_time
        self.mass_fraction = mass_fraction
        self.x_fraction = x_fraction
        self.z_tank = z_tank

    def __repr__(self) -> str:
        return (f"Ballast(onset={self.onset}, fill_time={self.fill_time}, "
                f"mass_fraction={self.mass_fraction}, x_fraction={self.x_fraction})")

    def pack(self, params: PlantParams) -> np.ndarray:
        """Packed vector ``[t_on, t_fill, mass, x, z]`` for the integration kernels."""
        return np.array([
            self.onset,
            self.fill_time,
            self.mass_fraction * params.m,
            self.x_fraction * params.length,
            self.z_tank,
        ])


def no_disturbance() -> Ballast:
    """A ballast disturbance with zero water mass (the ``none`` config)."""
    return Ballast(mass_fraction=0.0)
