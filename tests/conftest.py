"""Fixtures shared by the test modules (helpers that are not fixtures live in ``_support.py``)."""

from __future__ import annotations

import logging

import pytest


def pytest_configure(config: pytest.Config) -> None:
    """Under pytest-xdist, the controller fills numba's kernel caches (``plants/__pycache__`` and the
    plug-ins') before the workers start, so no two workers compile and write one at once.

    Every signature the tests use is asked for: a warm cache is only read (about 2 s), and whatever
    is missing (after an edit of a kernel's file, say) is compiled here, once.
    """
    if hasattr(config, "workerinput") or not getattr(config.option, "numprocesses", None):
        return
    from plants import backend

    backend.refresh_cache()  # deletes the kernels compiled from other sources of the inlined files
    _compile_kernels()


def _compile_kernels() -> None:
    """Compile the kernels: the plug-ins' on import, the engine's helpers for all four constants and log
    types, the rest by one short closed-loop run and one direct RK4 advance (as the tests call it)."""
    import numpy as np
    from _support import trimmed_plant

    import plants
    from plants import kernels

    for per_run in (False, True):
        for log_dtype in (np.float64, np.float32):
            kernels.fused(per_run, log_dtype)
    from bench.scenario import Scenario
    from bench.simulate import simulate
    from controllers.proposed import ProposedController
    from estimators.differentiator import Differentiator
    from guidance.proposed import ProposedGuidance

    plant = trimmed_plant(backend="numba")
    ballast = plants.Ballast(onset=1.0)
    simulate(plant, ProposedGuidance(), ProposedController(), Differentiator(),
             Scenario(duration=2.0, final_window=1.0), plants.Sensors(), ballast, seeds=2)
    x0, delta = plant.trim()
    plant.kernel()(np.repeat(x0[:, None], 2, axis=1), np.full(2, delta), 0.0, 0.05, 5, plant.p,
                   ballast.pack(plant.params))


@pytest.fixture
def restore_logging():
    """Hydra's launcher configures the root logger (with a file in the sweep folder): undo it."""
    root = logging.getLogger()
    handlers, level = list(root.handlers), root.level
    yield
    for h in root.handlers:
        if h not in handlers:
            h.close()
    root.handlers[:] = handlers
    root.setLevel(level)


@pytest.fixture
def faulty_controller():
    """``tests/_faulty.FaultyPD`` registered as the controller ``faulty_pd`` for the test's duration.

    Registered, its ``_target_`` (``_faulty.FaultyPD``) passes the allowlist (``bench.targets``)
    like any plug-in registered in code; an unregistered class is refused.
    """
    from _faulty import FaultyPD

    from bench.registry import CONTROLLERS

    CONTROLLERS.register("faulty_pd")(FaultyPD)
    yield FaultyPD
    CONTROLLERS.unregister("faulty_pd")
