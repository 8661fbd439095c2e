"""The tuning cost: one documented formula for every guidance x controller pair.

For one run of duration ``T`` sampled every ``h`` (``n`` samples):

.. math::

    J = \\underbrace{\\frac{1}{n}\\sum_k |z_k - z_{ref,k}|}_{\\text{depth IAE} / T}
      + w_{rate} \\underbrace{\\frac{1}{n h}\\sum_k |\\delta_k - \\delta_{k-1}|}_{\\text{mean elevator rate}}
      + w_{sat} \\underbrace{\\frac{1}{n}\\#\\{k: |\\delta_k| \\ge \\delta_{max}\\}}_{\\text{time saturated}}

in metres, and ``J = DIVERGED_COST`` for a run that left the envelope.  A
candidate's cost is the mean of ``J`` over the tuning seeds.  The weights
were fixed before any tuning ran:

* ``W_RATE = 0.573 m s/rad``: a mean elevator rate of 1 deg/s costs as much as
  1 cm of mean depth error.  A limit cycle of +-5 deg every 10 s costs about
  2 cm; an elevator that chatters between its limits every step costs metres,
  so noise-amplifying gains lose.
* ``W_SAT = 0.2 m``: saturated 10 % of the time costs 2 cm.  Saturating during
  a 3 m step is legitimate, living at the limit is not.
* ``DIVERGED_COST = 100 m``: above any bounded run (the envelope allows 50 m
  of depth error), so one diverged seed outweighs any bounded candidate.
"""

from __future__ import annotations

import math

import numpy as np

from bench.trajectory import STATUS_OK, Trajectory

W_RATE = 0.01 / math.radians(1.0)
"""Weight of the mean elevator rate (m per rad/s): 1 deg/s costs 1 cm."""

W_SAT = 0.2
"""Weight of the fraction of time at the elevator limit (m)."""

DIVERGED_COST = 100.0
"""Cost of a run that left the envelope (m)."""

SIGNALS = ("z", "z_ref", "delta_s")
"""The logged signals the cost reads (``simulate(log=SIGNALS)``)."""


def describe() -> dict[str, object]:
    """The cost's formula and weights, for the provenance of a tuned set."""
    return {
        "formula": "mean|z - z_ref| + w_rate * mean|d(delta)/dt| + w_sat * (time at the elevator limit) / T;"
                   " diverged: fixed; mean over the tuning seeds",
        "unit": "m",
        "w_rate_m_s_per_rad": W_RATE,
        "w_sat_m": W_SAT,
        "diverged_cost_m": DIVERGED_COST,
    }


def run_costs(traj: Trajectory, delta_max: float) -> np.ndarray:
    """Cost ``J`` of every run of a trajectory logged with at least :data:`SIGNALS` (shape ``(B,)``)."""
    h = traj.info.dt_log
    err = np.abs(traj["z"] - traj["z_ref"]).mean(axis=1)
    delta = traj["delta_s"]
    rate = np.abs(np.diff(delta, axis=1)).sum(axis=1) / (delta.shape[1] * h)
    saturated = (np.abs(delta) >= delta_max * (1.0 - 1e-12)).mean(axis=1)
    cost = err + W_RATE * rate + W_SAT * saturated
    bad = (np.asarray(traj.status) != STATUS_OK) | ~np.isfinite(cost)
    return np.where(bad, DIVERGED_COST, cost)
