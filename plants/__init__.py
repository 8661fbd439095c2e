"""Vehicle models, parameter sets, sensors and disturbances."""

from plants.disturbances import Ballast
from plants.params import PlantParams
from plants.sensors import Sensors
from plants.vertical import VerticalPlane

__all__ = ["Ballast", "PlantParams", "Sensors", "VerticalPlane", "make_plant"]


def make_plant(
    params: dict,
    dt: float = 0.01,
    rate_limit_deg: float | None = None,
    backend: str = "auto",
) -> VerticalPlane:
    """Build the vertical-plane plant from a parameter mapping (Hydra target)."""
    return VerticalPlane(
        PlantParams.from_mapping(dict(params)), dt=dt, rate_limit_deg=rate_limit_deg, backend=backend
    )
