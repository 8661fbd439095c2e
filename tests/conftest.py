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
    """Compile (or load) every kernel the tests use, in two processes at once (``_warm_kernels.py``)."""
    import subprocess
    import sys
    from pathlib import Path

    import _warm_kernels

    other = subprocess.Popen([sys.executable, "-c", "import _warm_kernels; _warm_kernels.sampling_half()"],
                             cwd=Path(__file__).parent, stderr=subprocess.PIPE, text=True)
    try:
        _warm_kernels.integrator_half()
    finally:
        _, err = other.communicate()
    if other.returncode:
        raise RuntimeError(f"compiling the sampling kernels failed:\n{err[-3000:]}")
    _warm_kernels.closed_loop()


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
