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
