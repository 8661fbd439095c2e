"""Exact-state estimator for ablations."""

from __future__ import annotations

import numpy as np

from bench.plugin import ChannelSample, Estimator
from bench.registry import ESTIMATORS


@ESTIMATORS.register("truth")
class Truth(Estimator):
    """Returns the noise-free signal and its exact rate (an oracle, not a filter).

    For the depth error the rate is ``z_dot - z_ref_dot`` from the plant state;
    for the pitch error it is ``q - d(theta_G)/dt`` with the reference rate taken
    as the backward difference of ``theta_G`` over one control period, the only
    causal value a loop can know.  Use it to separate estimation effects from
    guidance and control effects.

    References
    ----------
    Oracle baseline common in benchmark ablations (e.g. safe-control-gym,
    Yuan et al. 2022, IEEE RA-L); no estimator of the paper.
    """

    def __init__(self) -> None:
        pass

    def reset(self, plant, h: float, batch: int) -> None:
        """Nothing to derive or allocate: the truth has no state."""

    def step(self, t: float, sample: ChannelSample) -> tuple[np.ndarray, np.ndarray]:
        return sample.y_true, sample.ydot_true
