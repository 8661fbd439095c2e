"""Compiled helpers whose typed versions are compiled when first asked for.

A numba function with explicit signatures compiles all of them when it is
defined.  :class:`Typed` keeps the Python function instead and compiles one
signature per request (:meth:`Typed.typed`), cached on disk by numba like any
``cache=True`` kernel (the cache is keyed on the file that defines the
function).  :mod:`plants.kernels` uses it for the fused step helpers, whose
four versions (one vehicle or one per run, times a float64 or float32 log)
take seconds each to compile.
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Mapping
from typing import Any

import numba
import numpy as np

__all__ = ["Typed", "typed_by"]


class Typed:
    """A helper whose versions are compiled on first request, one per constants kind and log dtype.

    Parameters
    ----------
    py_func : callable
        The Python function (kept uncompiled as :attr:`py_func`).
    make : callable
        ``make(k, row)``: the numba signature for the constants type ``k`` and the log row type ``row``.
    constants : mapping
        The constants type for one vehicle per batch (``False``) and for one per run (``True``).
    rows : mapping
        The log row type of each log dtype.
    """

    def __init__(self, py_func: Callable, make: Callable, constants: Mapping[bool, Any],
                 rows: Mapping[np.dtype, Any]) -> None:
        self.py_func, self.make, self.constants, self.rows = py_func, make, constants, rows
        self.__doc__, self.__name__ = py_func.__doc__, py_func.__name__
        self._compiled: dict[tuple, Any] = {}
        self._lock = threading.Lock()  # blocks of one batch start in threads: one compiles, the others wait

    def typed(self, per_run: bool, log_dtype) -> Any:
        """The compiled helper for one vehicle per batch (``per_run=False``) or per run, and the log's dtype.

        It has that one signature: other argument types raise ``TypeError``.
        """
        key = (bool(per_run), np.dtype(log_dtype))
        with self._lock:
            if key not in self._compiled:
                sig = self.make(self.constants[key[0]], self.rows[key[1]])
                self._compiled[key] = numba.njit([sig], cache=True, nogil=True)(self.py_func)
            return self._compiled[key]


def typed_by(make: Callable, constants: Mapping[bool, Any], rows: Mapping[np.dtype, Any]) -> Callable:
    """Decorator: the function as a :class:`Typed` helper with signatures ``make(k, row)``."""
    return lambda py_func: Typed(py_func, make, constants, rows)
