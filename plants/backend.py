"""Backend selection (numba or numpy) and the compiled kernels' on-disk cache.

:func:`rk4_kernel` resolves a plant's ``backend`` setting to its RK4 advance
function; :func:`fused_steps` gives the closed loop the compiled step helpers
(:mod:`plants.kernels`) when that function is the compiled one, else ``None``
(the loop then uses :class:`plants.steps.NumpySteps`).

The kernel cache
----------------
numba caches the compiled kernels in ``plants/__pycache__`` and keys that
cache on ``plants/kernels.py`` alone, but the kernels inline
:func:`plants.vertical.rhs_sc` and take constants from :mod:`plants.steps`:
an edit there would keep running the old machine code.  :func:`compiled_kernels`,
the one way the project loads :mod:`plants.kernels`, therefore first calls
:func:`refresh_cache`, which compares a SHA-256 stamp of both files' text
(``kernels.vertical.sha256`` beside the cache) and deletes the cached kernels
when it differs.  This is the only place files are deleted, once per process,
and only when the engine is about to compile; importing this module, or
:mod:`plants.kernels`, deletes nothing.
"""

from __future__ import annotations

import hashlib
from pathlib import Path
from types import ModuleType

from plants import steps, vertical
from plants.vertical import rk4_advance_numpy

__all__ = ["BACKENDS", "compiled_kernels", "fused_steps", "refresh_cache", "rk4_kernel"]

BACKENDS = ("auto", "numba", "numpy")
"""Valid values of a plant's ``backend``: numba when importable (``auto``), numba, or numpy."""

_STAMP = "kernels.vertical.sha256"
_checked: set[Path] = set()


def source_digest() -> str:
    """SHA-256 of the sources the compiled kernels inline (``plants/vertical.py``, ``plants/steps.py``)."""
    return hashlib.sha256(b"".join(Path(m.__file__).read_bytes() for m in (vertical, steps))).hexdigest()


def refresh_cache(cache: Path | None = None) -> bool:
    """Delete numba's cached kernels in ``cache`` when the inlined sources changed since they were built.

    Parameters
    ----------
    cache : Path, optional
        The cache folder; default ``plants/__pycache__``.

    Returns
    -------
    bool
        True when stale cache files were deleted (or the stamp was first written).
        A read-only install is left alone (numba then caches elsewhere or not at all).
    """
    cache = Path(__file__).with_name("__pycache__") if cache is None else Path(cache)
    stamp = cache / _STAMP
    digest = source_digest()
    try:
        if stamp.exists() and stamp.read_text() == digest:
            return False
        for f in cache.glob("kernels.*.nb[ic]"):
            f.unlink()
        cache.mkdir(exist_ok=True)
        stamp.write_text(digest)
    except OSError:
        return False
    return True


def compiled_kernels() -> ModuleType:
    """:mod:`plants.kernels`, after :func:`refresh_cache` (once per process).

    Raises
    ------
    ImportError
        When numba is not installed.
    """
    cache = Path(__file__).with_name("__pycache__")
    if cache not in _checked:
        refresh_cache(cache)
        _checked.add(cache)
    from plants import kernels

    return kernels


def rk4_kernel(backend: str):
    """The RK4 advance function ``f(x, delta, t0, h, n_sub, p, d)`` of ``backend`` (see :data:`BACKENDS`).

    ``auto`` falls back to numpy when numba is not installed; ``numba`` then raises ``ImportError``.
    """
    if backend not in BACKENDS:
        raise ValueError(f"unknown backend {backend!r}; valid ones are {', '.join(map(repr, BACKENDS))}")
    if backend == "numpy":
        return rk4_advance_numpy
    try:
        return compiled_kernels().rk4_advance
    except ImportError:
        if backend == "numba":
            raise
        return rk4_advance_numpy


def fused_steps(kernel) -> ModuleType | None:
    """The compiled step helpers when ``kernel`` is the compiled RK4 advance, else ``None``."""
    try:
        kernels = compiled_kernels()
    except ImportError:
        return None
    return kernels if kernel is kernels.rk4_advance else None
