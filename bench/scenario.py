"""Depth-reference scenarios: what the vehicle is asked to do, and for how long."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

SCENARIO_KINDS = ("step", "staircase", "sine")


class Scenario:
    """A depth reference ``z_ref(t)`` over ``[0, duration)`` and a scoring window.

    The vehicle starts trimmed and level at depth ``z0``.

    Parameters
    ----------
    name : str
        Label (for reports and seeds).
    kind : {"step", "staircase", "sine"}
        ``step``: ``z0 + amplitude`` from ``t_step`` on.
        ``staircase``: ``z0 + levels[i]`` from ``times[i]`` on.
        ``sine``: ``z0 + offset + amplitude sin(2 pi t / period)``.
    duration : float
        Simulated time (s).
    final_window : float
        Length of the final window over which indices are computed (s).
    z0 : float, default 0.0
        Initial depth (m).
    amplitude, t_step, levels, times, offset, period
        Shape parameters of the chosen ``kind``.
    """

    def __init__(
        self,
        name: str = "qu2025_step",
        kind: str = "step",
        duration: float = 120.0,
        final_window: float = 60.0,
        z0: float = 0.0,
        amplitude: float = 2.0,
        t_step: float = 0.0,
        levels: Sequence[float] = (),
        times: Sequence[float] = (),
        offset: float = 0.0,
        period: float = 60.0,
    ) -> None:
        if kind not in SCENARIO_KINDS:
            raise ValueError(f"unknown scenario kind {kind!r}; valid ones are {list(SCENARIO_KINDS)}")
        for label, value in (("duration", duration), ("final_window", final_window)):
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"scenario {label} must be a positive number of seconds, got {value!r}")
        if final_window > duration:
            raise ValueError(
                f"scenario final_window ({final_window} s) is longer than the duration ({duration} s); "
                f"shorten it too, e.g. scenario.final_window={duration / 2:g}"
            )
        for label, value in (("z0", z0), ("amplitude", amplitude), ("offset", offset)):
            if not math.isfinite(value):
                raise ValueError(f"scenario {label} must be a finite number, got {value!r}")
        if not (math.isfinite(t_step) and t_step >= 0):
            raise ValueError(f"scenario t_step must be a finite number >= 0, got {t_step!r}")
        if kind == "sine" and not (math.isfinite(period) and period > 0):
            raise ValueError(f"sine scenario period must be a positive finite number, got {period!r}")
        if kind == "staircase":
            if len(levels) == 0 or len(levels) != len(times):
                raise ValueError("staircase scenario needs equally many levels and times (at least one)")
            if not (np.all(np.isfinite(levels)) and np.all(np.isfinite(times))):
                raise ValueError("staircase levels and times must be finite numbers")
            if np.any(np.diff(times) <= 0) or times[0] < 0:
                raise ValueError("staircase times must be >= 0 and strictly increasing")
        self.name = name
        self.kind = kind
        self.duration = float(duration)
        self.final_window = float(final_window)
        self.z0 = float(z0)
        self.amplitude = float(amplitude)
        self.t_step = float(t_step)
        self.levels = tuple(float(v) for v in levels)
        self.times = tuple(float(v) for v in times)
        self.offset = float(offset)
        self.period = float(period)

    def __repr__(self) -> str:
        return f"Scenario({self.name!r}, kind={self.kind!r}, duration={self.duration})"

    def reference(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Depth reference and its rate at times ``t`` (arrays of the same shape)."""
        t = np.asarray(t, float)
        if self.kind == "step":
            z = self.z0 + np.where(t >= self.t_step, self.amplitude, 0.0)
            return z, np.zeros_like(t)
        if self.kind == "staircase":
            idx = np.searchsorted(np.asarray(self.times), t, side="right") - 1
            levels = np.concatenate([[0.0], self.levels])
            return self.z0 + levels[idx + 1], np.zeros_like(t)
        w = 2.0 * math.pi / self.period
        z = self.z0 + self.offset + self.amplitude * np.sin(w * t)
        return z, self.amplitude * w * np.cos(w * t)

    def step_size(self) -> float:
        """Size of the largest reference change (m), the scale for overshoot and bands."""
        if self.kind == "step":
            return abs(self.amplitude)
        if self.kind == "staircase":
            lv = np.concatenate([[0.0], self.levels])
            return float(np.max(np.abs(np.diff(lv))))
        return abs(self.amplitude)
