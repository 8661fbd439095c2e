"""The kernel warm-up of ``conftest.py``, in two halves that share no cached function.

numba keeps one cache index per function: two processes compiling signatures of the same
function could each rewrite that index and lose the other's entry.  The halves therefore
split by function: :func:`integrator_half` compiles everything that integrates the plant
(``command_advance`` and, through it, ``_advance_live``, ``_integrate`` and the RK4 loops;
``rk4_advance``), :func:`sampling_half` the measurement and pitch-sample helpers and the
plug-ins' kernels (``guidance/``, ``controllers/``, ``estimators/``, compiled on import).
The controller runs the first itself and the second in a subprocess at the same time.
"""

from __future__ import annotations

import numpy as np

COMBINATIONS = [(per_run, dtype) for per_run in (False, True) for dtype in (np.float64, np.float32)]
"""Constants type (one vehicle, or per run) and log dtype: every combination the tests use."""


def integrator_half() -> None:
    """``command_advance`` for every combination, and one direct RK4 advance (as the tests call it)."""
    from _support import trimmed_plant

    import plants
    from plants.backend import compiled_kernels

    kernels = compiled_kernels()
    for per_run, dtype in COMBINATIONS:
        kernels.command_advance.typed(per_run, dtype)
    plant = trimmed_plant(backend="numba")
    x0, delta = plant.trim()
    plant.kernel()(np.repeat(x0[:, None], 2, axis=1), np.full(2, delta), 0.0, 0.05, 5, plant.p,
                   plants.Ballast(onset=1.0).pack(plant.params))


def sampling_half() -> None:
    """``measure`` and ``pitch_sample`` for every combination, and the plug-ins' kernels."""
    import controllers.proposed  # noqa: F401  (compiled on import)
    import estimators.differentiator  # noqa: F401
    import guidance.proposed  # noqa: F401
    from plants.backend import compiled_kernels

    kernels = compiled_kernels()
    for per_run, dtype in COMBINATIONS:
        kernels.measure.typed(per_run, dtype)
        kernels.pitch_sample.typed(per_run, dtype)


def closed_loop() -> None:
    """One short closed-loop run, once both halves are done: anything else it needs is compiled here."""
    from _support import trimmed_plant

    import plants
    from bench.scenario import Scenario
    from bench.simulate import simulate
    from controllers.proposed import ProposedController
    from estimators.differentiator import Differentiator
    from guidance.proposed import ProposedGuidance

    simulate(trimmed_plant(backend="numba"), ProposedGuidance(), ProposedController(), Differentiator(),
             Scenario(duration=2.0, final_window=1.0), plants.Sensors(), plants.Ballast(onset=1.0), seeds=2)
