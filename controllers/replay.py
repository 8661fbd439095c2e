"""Open-loop elevator replay from a CSV file, for validating the plant model."""

from __future__ import annotations

import math
import warnings
from pathlib import Path

import numpy as np
import pandas as pd

from bench.plugin import Controller, Observation
from bench.registry import CONTROLLERS

DEFAULT_FILE = Path(__file__).with_name("data") / "elevator_doublet.csv"


def load_elevator_csv(path: str | Path) -> tuple[np.ndarray, np.ndarray]:
    """Read columns ``t`` (s) and ``delta_s`` (rad) and check them."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"replay file {str(path)!r} does not exist")
    frame = pd.read_csv(path)
    missing = {"t", "delta_s"} - set(frame.columns)
    if missing:
        raise ValueError(
            f"replay file {str(path)!r} lacks columns {sorted(missing)}; it needs 't' and 'delta_s'"
        )
    t = frame["t"].to_numpy(float)
    d = frame["delta_s"].to_numpy(float)
    if len(t) == 0 or not (np.all(np.isfinite(t)) and np.all(np.isfinite(d))):
        raise ValueError(f"replay file {str(path)!r} is empty or holds non-finite values")
    if np.any(np.diff(t) <= 0):
        raise ValueError(f"replay file {str(path)!r}: column 't' must be strictly increasing")
    return t, d


@CONTROLLERS.register("replay")
class Replay(Controller):
    """Plays back a logged elevator signal, held constant between samples.

    At control time ``t`` the command is the last sample with ``t_i <= t``
    (the first sample before the file starts), clipped to the elevator limit.
    Measurements are ignored, so the run is the plant's open-loop response.

    Parameters
    ----------
    file : str or None, default None
        CSV with columns ``t`` (s) and ``delta_s`` (rad).  ``None`` plays the
        bundled doublet ``controllers/data/elevator_doublet.csv``.
    relative_to_trim : bool, default True
        Add the trim elevator to the file's values (the bundled doublet is a
        deviation from trim); set false for absolute logged inputs.

    References
    ----------
    Open-loop replay of logged inputs, the standard model-validation test of
    Prestero (2001), chapter 6 (simulation against REMUS field data).
    """

    in_matrix = False  # open loop: not a method to compare in +experiment=matrix

    def __init__(self, file: str | None = None, relative_to_trim: bool = True) -> None:
        self.file = file
        self.relative_to_trim = relative_to_trim

    def reset(self, plant, h: float, batch: int) -> None:
        self.t_, values = load_elevator_csv(DEFAULT_FILE if self.file is None else self.file)
        offset = plant.trim()[1] if self.relative_to_trim else 0.0
        self.values_ = np.clip(values + offset, -plant.delta_max, plant.delta_max)
        self.batch_ = batch
        if np.any(np.abs(values + offset) > plant.delta_max):
            warnings.warn(
                f"replayed elevator exceeds the limit {math.degrees(plant.delta_max):.1f} deg "
                "and is clipped",
                stacklevel=2,
            )

    def step(self, t: float, obs: Observation) -> np.ndarray:
        i = max(int(np.searchsorted(self.t_, t + 1e-12, side="right")) - 1, 0)
        return np.full(self.batch_, self.values_[i])
