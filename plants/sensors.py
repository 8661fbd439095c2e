"""Sensor models: depth gauge, pitch angle and pitch-rate gyro with white noise."""

from __future__ import annotations

import math

import numpy as np

CHANNELS = ("depth", "pitch", "gyro")
"""Noise channels, always drawn in this order so that switching one sensor
model leaves the others' realisations unchanged."""


class Sensors:
    """Additive Gaussian measurement noise, one independent stream per run.

    Parameters
    ----------
    depth_std : float, default 0.002
        Depth-gauge noise standard deviation (m); the paper's gauge is better
        than 2 mm (taken as one sigma, ASSUMED).
    pitch_std_deg : float, default 0.5
        Pitch-angle noise standard deviation (deg); the paper's IMU is better
        than 0.5 deg (one sigma, ASSUMED).
    gyro_std_deg_s : float, default 0.1
        Pitch-rate gyro noise standard deviation (deg/s), ASSUMED (typical MEMS).
    ideal : bool, default False
        When true all noise is zero (the ``sensors=ideal`` config).
    seed_base : int, default 2025
        First entropy word of every run's seed; the second is the seed index.

    Notes
    -----
    Common random numbers: run ``i`` with seed index ``s`` draws from
    ``numpy.random.default_rng(SeedSequence([seed_base, s]))`` whatever the
    method or batch, so every method sees the same noise at a given seed.
    """

    def __init__(
        self,
        depth_std: float = 0.002,
        pitch_std_deg: float = 0.5,
        gyro_std_deg_s: float = 0.1,
        ideal: bool = False,
        seed_base: int = 2025,
    ) -> None:
        for name, value in (("depth_std", depth_std), ("pitch_std_deg", pitch_std_deg),
                            ("gyro_std_deg_s", gyro_std_deg_s)):
            if not (math.isfinite(value) and value >= 0):
                raise ValueError(f"sensor {name} must be a finite number >= 0, got {value!r}")
        if isinstance(seed_base, bool) or int(seed_base) != seed_base or seed_base < 0:
            raise ValueError(f"sensor seed_base must be an integer >= 0, got {seed_base!r}")
        self.depth_std = depth_std
        self.pitch_std_deg = pitch_std_deg
        self.gyro_std_deg_s = gyro_std_deg_s
        self.ideal = ideal
        self.seed_base = seed_base

    def __repr__(self) -> str:
        if self.ideal:
            return "Sensors(ideal=True)"
        return (f"Sensors(depth_std={self.depth_std}, pitch_std_deg={self.pitch_std_deg}, "
                f"gyro_std_deg_s={self.gyro_std_deg_s})")

    @property
    def stds(self) -> np.ndarray:
        """Noise standard deviations (SI units, radians), shape ``(3,)``, in the order of :data:`CHANNELS`."""
        if self.ideal:
            return np.zeros(3)
        return np.array([
            self.depth_std,
            math.radians(self.pitch_std_deg),
            math.radians(self.gyro_std_deg_s),
        ])

    def stream(self, seeds: np.ndarray) -> NoiseStream:
        """A chunked noise source for runs with the given seed indices."""
        return NoiseStream(self.stds, self.seed_base, seeds)


class NoiseStream:
    """Draws noise in chunks of control steps for a batch of independent runs.

    Each run owns a generator, and chunks are drawn sequentially from it, so a
    run's noise does not depend on the chunk size or on the other runs.
    :meth:`draw_run_major` is the primitive (the engine calls it); :meth:`draw`
    returns the same draws in another layout, so a subclass that changes the
    noise overrides :meth:`draw_run_major`.
    """

    def __init__(self, stds: np.ndarray, seed_base: int, seeds: np.ndarray) -> None:
        self.stds = np.asarray(stds, float)
        self.active = bool(np.any(self.stds > 0))
        self.batch = len(seeds)
        self._rngs = [
            np.random.default_rng(np.random.SeedSequence([int(seed_base), int(s)])) for s in seeds
        ]

    def draw(self, n_steps: int) -> np.ndarray:
        """Noise for the next ``n_steps`` control steps, shape ``(3, n_steps, B)``."""
        out = np.empty((self.batch, n_steps, 3))
        return np.ascontiguousarray(np.transpose(self.draw_run_major(n_steps, out), (2, 1, 0)))

    def draw_run_major(self, n_steps: int, out: np.ndarray) -> np.ndarray:
        """The same draws as :meth:`draw`, written run-major into ``out[:, :n_steps]``.

        ``out`` has shape ``(B, >= n_steps, 3)`` and is returned; each run's
        generator fills its own contiguous block, which is what the engine reads.
        """
        if out.ndim != 3 or out.shape[0] != self.batch or out.shape[1] < n_steps or out.shape[2] != 3:
            raise ValueError(f"noise buffer of shape {out.shape} does not hold {n_steps} steps of "
                             f"{self.batch} runs x 3 channels")
        block = out[:, :n_steps]
        if not self.active:
            block[...] = 0.0
            return out
        for b, rng in enumerate(self._rngs):
            rng.standard_normal(out=out[b, :n_steps])
        block *= self.stds
        return out
