"""Parameter sets of the vertical-plane vehicle model.

The symbols follow Prestero (2001): body axes x forward and z down, origin at
the centre of buoyancy (CB), hydrodynamic derivatives in SI units.  A parameter
set is an immutable :class:`PlantParams`; :meth:`PlantParams.vector` packs it in
the fixed order :data:`FIELDS` used by the integration kernels.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from typing import Any

import numpy as np

G = 9.81
"""Gravitational acceleration (m/s^2) used for the ballast-water weight."""

FIELDS: tuple[str, ...] = (
    "m", "W", "B", "Iyy", "xg", "zg", "xb", "zb",
    "Zwd", "Zqd", "Mwd", "Mqd",
    "Zww", "Zqq", "Mww", "Mqq",
    "Zuw", "Zuq", "Muw", "Muq",
    "Zuuds", "Muuds", "u",
)
"""Order of the packed parameter vector (see :meth:`PlantParams.vector`)."""


@dataclasses.dataclass(frozen=True)
class PlantParams:
    """Coefficients of the coupled heave-pitch model (Prestero 2001 form).

    Parameters
    ----------
    name : str
        Label of the parameter set (for reports).
    m, W, B : float
        Mass (kg), weight (N) and buoyancy (N).
    Iyy : float
        Pitch moment of inertia about the CB (kg m^2).
    xg, zg, xb, zb : float
        Centre of gravity and of buoyancy in body axes from the CB (m).
    Zwd, Zqd, Mwd, Mqd : float
        Added-mass derivatives (kg, kg m, kg m, kg m^2).
    Zww, Zqq, Mww, Mqq : float
        Cross-flow (quadratic) damping derivatives.
    Zuw, Zuq, Muw, Muq : float
        Body and fin lift derivatives (the Munk moment is in ``Muw``).
    Zuuds, Muuds : float
        Stern-plane force and moment derivatives (per rad, times ``u**2``).
    u : float
        Surge speed held by the propeller (m/s).
    delta_max_deg : float
        Elevator (stern plane) deflection limit (deg).
    length, diameter : float
        Hull dimensions (m), used for the ballast-tank position and reports.
    """

    name: str
    m: float
    W: float
    B: float
    Iyy: float
    xg: float
    zg: float
    xb: float
    zb: float
    Zwd: float
    Zqd: float
    Mwd: float
    Mqd: float
    Zww: float
    Zqq: float
    Mww: float
    Mqq: float
    Zuw: float
    Zuq: float
    Muw: float
    Muq: float
    Zuuds: float
    Muuds: float
    u: float
    delta_max_deg: float
    length: float
    diameter: float

    def __post_init__(self) -> None:
        for f in dataclasses.fields(self):
            if f.name == "name":
                continue
            value = getattr(self, f.name)
            if not isinstance(value, (int, float)) or not math.isfinite(value):
                raise ValueError(f"plant parameter {f.name!r} must be a finite number, got {value!r}")
        for positive in ("m", "W", "B", "Iyy", "u", "delta_max_deg", "length", "diameter"):
            if getattr(self, positive) <= 0:
                raise ValueError(
                    f"plant parameter {positive!r} must be positive, got {getattr(self, positive)!r}"
                )
        if self.m - self.Zwd <= 0 or self.Iyy - self.Mqd <= 0:
            raise ValueError("the rigid-body plus added mass and inertia must be positive")
        if self.mass_matrix_det() <= 0:
            raise ValueError("the heave-pitch mass matrix is not positive definite")

    @classmethod
    def from_mapping(cls, values: Mapping[str, Any]) -> PlantParams:
        """Build a parameter set from a mapping, naming unknown or missing keys."""
        names = {f.name for f in dataclasses.fields(cls)}
        unknown = sorted(set(values) - names)
        missing = sorted(names - set(values))
        if unknown:
            raise ValueError(f"unknown plant parameters {unknown}; valid ones are {sorted(names)}")
        if missing:
            raise ValueError(f"missing plant parameters {missing}")
        converted = {}
        for k, v in values.items():
            try:
                converted[k] = v if k == "name" else float(v)
            except (TypeError, ValueError):
                raise ValueError(f"plant parameter {k!r} must be a number, got {v!r}") from None
        return cls(**converted)

    @property
    def delta_max(self) -> float:
        """Elevator limit in radians."""
        return math.radians(self.delta_max_deg)

    def mass_matrix(self) -> np.ndarray:
        """The 2 x 2 heave-pitch mass matrix (rigid body plus added mass)."""
        return np.array(
            [
                [self.m - self.Zwd, -(self.m * self.xg + self.Zqd)],
                [-(self.m * self.xg + self.Mwd), self.Iyy - self.Mqd],
            ]
        )

    def mass_matrix_det(self) -> float:
        """Determinant of :meth:`mass_matrix`."""
        a = self.mass_matrix()
        return float(a[0, 0] * a[1, 1] - a[0, 1] * a[1, 0])

    def vector(self) -> np.ndarray:
        """Pack the model coefficients in the order of :data:`FIELDS`."""
        return np.array([getattr(self, f) for f in FIELDS], dtype=float)

    def pitch_control_inertia(self) -> float:
        """``M_theta = (Iyy - Mqd) / (Muuds u^2)`` (rad per rad/s^2), the model gain of Qu (11)."""
        return (self.Iyy - self.Mqd) / (self.Muuds * self.u**2)

    def pitch_input_gain(self) -> float:
        """``b = d(q_dot)/d(delta_s)`` (rad/s^2 per rad) from the mass-matrix inverse."""
        a = self.mass_matrix()
        det = self.mass_matrix_det()
        z_d = self.Zuuds * self.u**2
        m_d = self.Muuds * self.u**2
        return float((-a[1, 0] * z_d + a[0, 0] * m_d) / det)
