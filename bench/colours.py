"""One colour per method (guidance + controller), used by every figure depthbench draws.

The report's figures (:mod:`bench.report.figures`), the run and sweep figures
(:mod:`bench.plotting`) and the notebook helper :func:`bench.plot` all take a
method's colour from :func:`method_colour`, so a method looks the same
everywhere.  Several variants of one method in one figure (``tf = 6, 10,
13``) get :func:`variant_colour` shades of it and the line styles of
:data:`STYLES`.
"""

from __future__ import annotations

import numpy as np
from matplotlib import colormaps
from matplotlib.colors import to_rgb

from bench.registry import CONTROLLERS, GUIDANCE

STYLES = ("-", "--", ":", "-.")
"""Line styles of a method's variants, in order."""
HUES = colormaps["tab10"].colors
"""One hue per controller (registry order)."""
SHADE = 0.4
"""How far the guidance laws' shades reach towards black (first law) and white (last law)."""
VARIANT_DARKEN = 0.55
"""How much darker a method's last variant is than its first (:func:`variant_colour`)."""


def method_colour(guidance: str, controller: str) -> tuple[float, float, float]:
    """The colour of a guidance + controller pair, fixed by the registry order.

    The controller picks the hue (tab10, in :data:`CONTROLLERS` order), the
    guidance law its shade, from darker (first registered law) to lighter
    (last), so every built-in pair has its own colour and a controller's rows
    look related.  Names outside the registries get a stable hue from the name.
    """
    g, c = GUIDANCE.names(), CONTROLLERS.names()
    hue = c.index(controller) if controller in c else sum(map(ord, controller))
    base = np.array(to_rgb(HUES[hue % len(HUES)]))
    s = g.index(guidance) / max(len(g) - 1, 1) if guidance in g else 0.5
    if s < 0.5:
        return tuple(base * (1 - SHADE * (1 - 2 * s)))
    return tuple(base + (1 - base) * SHADE * (2 * s - 1))


def variant_colour(colour: tuple[float, float, float], n: int, total: int) -> tuple[float, float, float]:
    """The ``n``-th of ``total`` variants of a method: its colour, darkened step by step.

    The first variant keeps the method's colour, the last is
    :data:`VARIANT_DARKEN` darker, so variants drawn together differ in
    brightness as well as in line style.
    """
    if total <= 1:
        return tuple(colour)
    return tuple(np.asarray(colour) * (1 - VARIANT_DARKEN * n / (total - 1)))
