"""Search boxes: the free parameters of every plug-in, each with its range and the reason for it.

One box per parameter, the same on every plant (the boxes are wide enough
for both; a box never depends on a result).  ``log`` boxes are searched
uniformly in ``log10`` (gains spanning decades), the others uniformly.  The
optimiser works in the unit cube; :meth:`Box.value` maps ``u in [0, 1]`` to
the parameter.  ``docs/tuning.md`` shows :func:`markdown_table`, and
``tests/test_tune.py`` checks that the two agree and that every paper default
lies inside its box.

Parameters that are not searched keep their documented defaults: the
structural ones (TSMC's ``p, q``, the differentiator's ``k, n_filter``),
the start-at-trim rule (``bias``, ``d0``), optional limits
(``theta_max_deg``, ``alpha_max_deg``), PID's tracking time (its
``sqrt(Ti Td)`` rule follows the tuned gains) and the estimator (shared by
every pair, so it is not part of a pair's tuning).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np


@dataclasses.dataclass(frozen=True)
class Box:
    """The search range of one parameter.

    Attributes
    ----------
    group : {"guidance", "controller"}
        The layer.
    name : str
        The constructor parameter.
    low, high : float
        The range (``0 < low < high`` for a log box).
    log : bool
        Search ``log10`` uniformly.
    unit : str
        SI unit, for the table.
    reason : str
        Why this range.
    """

    group: str
    name: str
    low: float
    high: float
    log: bool
    unit: str
    reason: str

    def value(self, u: np.ndarray) -> np.ndarray:
        """Parameter values for unit-cube coordinates ``u`` (clipped to ``[0, 1]``)."""
        u = np.clip(np.asarray(u, dtype=float), 0.0, 1.0)
        if self.log:
            lo, hi = math.log10(self.low), math.log10(self.high)
            return 10.0 ** (lo + u * (hi - lo))
        return self.low + u * (self.high - self.low)

    def unit_coordinate(self, value: float) -> float:
        """Inverse of :meth:`value`, clipped to ``[0, 1]`` (a value outside the box maps to its edge)."""
        if self.log:
            lo, hi = math.log10(self.low), math.log10(self.high)
            u = (math.log10(value) - lo) / (hi - lo)
        else:
            u = (value - self.low) / (self.high - self.low)
        return float(np.clip(u, 0.0, 1.0))


_LOOKAHEAD = ("lookahead", 0.5, 20.0, True, "m",
              "a third of the 1.6 m hull to 12 hull lengths; the shared rule's 3 m is inside, and "
              "beyond 20 m the LOS angle is a weak proportional gain on a 2-3 m step")

_KP = ("kp", 1e-3, 100.0, True, "rad/rad")
_KD = ("kd", 1e-3, 30.0, True, "rad s/rad")
"""PD's and PID's proportional and derivative boxes (the same range for both)."""

BOXES: dict[tuple[str, str], tuple[Box, ...]] = {
    ("guidance", "proposed"): (
        Box("guidance", "tf", 1.0, 60.0, True, "s",
            "planning window: 20 control periods to half a run; the paper's 6, 10, 13 s are inside"),
        Box("guidance", *_LOOKAHEAD),
    ),
    ("guidance", "los"): (Box("guidance", *_LOOKAHEAD),),
    ("guidance", "ilos"): (
        Box("guidance", *_LOOKAHEAD),
        Box("guidance", "kappa", 1e-3, 10.0, True, "1",
            "integral gain: two decades either side of the rule's 0.09 (= 0.01 x 3^2)"),
    ),
    ("guidance", "alos"): (
        Box("guidance", *_LOOKAHEAD),
        Box("guidance", "gamma", 1e-4, 1.0, True, "1/(m s)",
            "adaptation gain: two decades either side of the REMUS example's 0.01"),
    ),
    ("controller", "proposed"): (
        Box("controller", "tc", 0.3, 30.0, True, "s",
            "planning window: 6 control periods to 30 s; the paper's 9 s and the linearly stable "
            "tc <= 2-3 s (python -m bench.poles) are inside"),
        Box("controller", "sigma", 1e-3, 10.0, True, "1/s",
            "adaptation gain: not given by the paper; the rule's 1/tc for every tc in the box is inside"),
    ),
    ("controller", "pd"): (
        Box("controller", *_KP,
            "the rule's 0.02-0.05 and Prestero's REMUS 10.3 are inside, a decade of margin on each side"),
        Box("controller", *_KD,
            "the rule's 0.17-0.33 s and Prestero's 2.2 s are inside, a decade of margin"),
    ),
    ("controller", "pid"): (
        Box("controller", *_KP, "as PD's kp"),
        Box("controller", "ki", 1e-5, 100.0, True, "rad/(rad s)",
            "the rule's 0.0017-0.0031 is inside, with two decades below and four above"),
        Box("controller", *_KD, "as PD's kd"),
    ),
    ("controller", "tsmc"): (
        Box("controller", "beta", 1e-3, 10.0, True, "rad^(1-p/q) s^(-p/q)",
            "surface gain: two decades either side of the rule's 0.115"),
        Box("controller", "k", 1e-2, 100.0, True, "rad/s^2",
            "switching gain: the rule's 0.66-1.4 (either elevator limit) is inside, two decades margin"),
        Box("controller", "phi", 1e-3, 100.0, True, "rad",
            "boundary layer: from nearly sign-switching (chatter) to the rule's 8.7-19 rad"),
    ),
    ("controller", "adrc"): (
        Box("controller", "wc", 0.1, 10.0, True, "rad/s",
            "controller bandwidth: a decade either side of the rule's 1.06 rad/s; 10 rad/s is a sixth "
            "of the 63 rad/s Nyquist frequency of the 0.05 s control period"),
        Box("controller", "wo_ratio", 2.0, 20.0, True, "1",
            "observer / controller bandwidth: the literature's 3-10 (Gao 2003) widened; the "
            "ZOH-exact observer is stable at any wo"),
    ),
}
"""Search boxes per (group, registered plug-in name)."""


def boxes_for(guidance: str, controller: str) -> tuple[Box, ...]:
    """The boxes of a pair: the guidance law's, then the controller's."""
    out = []
    for group, name in (("guidance", guidance), ("controller", controller)):
        if (group, name) not in BOXES:
            have = sorted(n for g, n in BOXES if g == group)
            raise ValueError(f"no search box for {group} {name!r}; tunable {group} plug-ins are {have}")
        out.extend(BOXES[(group, name)])
    return tuple(out)


def markdown_table() -> str:
    """Every box as one Markdown table (the one in ``docs/tuning.md``)."""
    lines = ["| layer | plug-in | parameter | range | scale | unit | reason |",
             "|---|---|---|---|---|---|---|"]
    for (group, plugin), boxes in BOXES.items():
        for b in boxes:
            lines.append(f"| {group} | {plugin} | `{b.name}` | {b.low:g} - {b.high:g} | "
                         f"{'log' if b.log else 'linear'} | {b.unit} | {b.reason} |")
    return "\n".join(lines)
