"""Fixtures shared by the test modules (helpers that are not fixtures live in ``_support.py``)."""

from __future__ import annotations

import logging

import pytest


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
