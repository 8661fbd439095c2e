"""Vehicle models, parameter sets, sensors and disturbances."""

from plants.disturbances import Ballast
from plants.params import PlantParams
from plants.plant import VerticalPlane
from plants.sensors import Sensors

__all__ = ["Ballast", "PlantParams", "Sensors", "VerticalPlane", "make_plant"]


def make_plant(
    params: dict,
    dt: float = 0.01,
    rate_limit_deg: float | None = None,
    backend: str = "auto",
    servo_tau: float | None = None,
) -> VerticalPlane:
    """Build the vertical-plane plant from a parameter mapping (Hydra target).

    ``rate_limit_deg`` (deg/s) and ``servo_tau`` (s) set the elevator actuator
    (:mod:`plants.actuator`); ``None`` (the default) leaves it out.
    """
    return VerticalPlane(
        PlantParams.from_mapping(dict(params)), dt=dt, rate_limit_deg=rate_limit_deg, backend=backend,
        servo_tau=servo_tau,
    )
