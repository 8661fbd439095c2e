"""Backend selection and the compiled kernels' cache (plants.backend)."""

from __future__ import annotations

import importlib

import pytest

from plants import backend
from plants.vertical import rk4_advance_numpy


def test_stale_cache_is_deleted_only_by_refresh_cache(tmp_path):
    """A changed plants/vertical.py (another stamp) drops the cached kernels; the same one keeps them."""
    cache = tmp_path / "__pycache__"
    cache.mkdir()
    (cache / "kernels.rk4_advance-1.py311.nbi").write_text("index")
    (cache / "kernels.rk4_advance-1.py311.1.nbc").write_text("code")
    (cache / "other.txt").write_text("not numba's")
    (cache / "kernels.vertical.sha256").write_text("an old digest")
    assert backend.refresh_cache(cache) is True
    assert not list(cache.glob("*.nb[ic]"))
    assert (cache / "other.txt").exists()
    assert (cache / "kernels.vertical.sha256").read_text() == backend.source_digest()
    (cache / "kernels.keep-1.py311.nbi").write_text("index")
    assert backend.refresh_cache(cache) is False  # same source: the cache is kept
    assert (cache / "kernels.keep-1.py311.nbi").exists()


def test_importing_deletes_nothing(monkeypatch):
    """Importing plants.backend or plants.kernels never touches the cache; compiled_kernels checks it once."""
    calls = []
    monkeypatch.setattr(backend, "refresh_cache", lambda cache=None: calls.append(cache))
    importlib.reload(importlib.import_module("plants.kernels"))
    assert calls == []
    monkeypatch.setattr(backend, "_checked", set())
    backend.compiled_kernels()
    backend.compiled_kernels()
    assert len(calls) == 1


def test_backend_selection():
    assert backend.rk4_kernel("numpy") is rk4_advance_numpy
    kernels = backend.compiled_kernels()
    assert backend.rk4_kernel("numba") is kernels.rk4_advance
    assert backend.fused_steps(kernels.rk4_advance) is kernels
    assert backend.fused_steps(rk4_advance_numpy) is None
    with pytest.raises(ValueError, match=r"unknown backend 'gpu'; valid ones are 'auto', 'numba', 'numpy'"):
        backend.rk4_kernel("gpu")
