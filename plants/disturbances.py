"""External disturbances acting on the vertical-plane model."""

from __future__ import annotations

from collections.abc import Sequence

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
    Every setting may be a number or an array of shape ``(B,)`` (one per run).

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
            if not np.all(np.isfinite(value) & (np.asarray(value) >= 0)):
                raise ValueError(f"ballast {name} must be a finite number >= 0, got {value!r}")
        if np.any(np.asarray(mass_fraction) > 0.2):
            raise ValueError(
                f"ballast mass_fraction {mass_fraction} exceeds 0.2 (20 % of the vehicle mass)"
            )
        if not np.all(np.isfinite(x_fraction) & (np.abs(x_fraction) <= 0.5)):
            raise ValueError(f"ballast x_fraction must lie in [-0.5, 0.5] of the length, got {x_fraction!r}")
        if not np.all(np.isfinite(z_tank)):
            raise ValueError(f"ballast z_tank must be a finite number (m), got {z_tank!r}")
        settings = (onset, fill_time, mass_fraction, x_fraction, z_tank)
        sizes = {np.size(v) for v in settings if np.ndim(v)}
        if len(sizes) > 1 or any(np.ndim(v) > 1 for v in settings):
            raise ValueError(f"per-run ballast settings must all have one value per run; got sizes "
                             f"{sorted(sizes)}")
        self.onset = onset
        self.fill_time = fill_time
        self.mass_fraction = mass_fraction
        self.x_fraction = x_fraction
        self.z_tank = z_tank

    def __repr__(self) -> str:
        return (f"Ballast(onset={self.onset}, fill_time={self.fill_time}, "
                f"mass_fraction={self.mass_fraction}, x_fraction={self.x_fraction})")

    @property
    def per_run(self) -> bool:
        """Whether any setting is an array (one value per run)."""
        return any(np.ndim(v) for v in (self.onset, self.fill_time, self.mass_fraction, self.x_fraction,
                                         self.z_tank))

    def pack(self, params: PlantParams | Sequence[PlantParams]) -> np.ndarray:
        """Packed vector ``[t_on, t_fill, mass, x, z]`` for the integration kernels.

        With one vehicle and scalar settings, shape ``(5,)``; with per-run
        vehicles (a sequence of parameter sets) or per-run settings, one column
        per run, ``(5, B)`` (C-contiguous): the water mass is the fraction of
        each run's own vehicle mass, the tank position of its own length.
        """
        if isinstance(params, PlantParams) and not self.per_run:
            return np.array([self.onset, self.fill_time, self.mass_fraction * params.m,
                             self.x_fraction * params.length, self.z_tank])
        runs = [params] if isinstance(params, PlantParams) else list(params)
        n = max([len(runs)] + [np.size(v) for v in (self.onset, self.fill_time, self.mass_fraction,
                                                     self.x_fraction, self.z_tank) if np.ndim(v)])
        if len(runs) not in (1, n):
            raise ValueError(f"{len(runs)} vehicles for per-run ballast settings of {n} runs")
        m = np.array([p.m for p in runs], dtype=float)
        length = np.array([p.length for p in runs], dtype=float)
        cols = [self.onset, self.fill_time, np.asarray(self.mass_fraction, float) * m,
                np.asarray(self.x_fraction, float) * length, self.z_tank]
        return np.ascontiguousarray(np.stack([np.broadcast_to(np.asarray(c, float), (n,)) for c in cols]))


def no_disturbance() -> Ballast:
    """A ballast disturbance with zero water mass (the ``none`` config)."""
    return Ballast(mass_fraction=0.0)
