"""Backend selection and the compiled kernels' cache (plants.backend)."""

from __future__ import annotations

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


def test_the_kernels_cache_is_checked_once_per_process(tmp_path, monkeypatch):
    """compiled_kernels() drops stale kernels the first time it is called, then leaves the folder to numba."""
    monkeypatch.setattr(backend, "__file__", str(tmp_path / "backend.py"))  # its cache: tmp_path/__pycache__
    monkeypatch.setattr(backend, "_checked", set())
    cache = tmp_path / "__pycache__"
    cache.mkdir()
    kernel, stamp = cache / "kernels.rk4_advance-1.py311.nbi", cache / "kernels.vertical.sha256"
    kernel.write_text("index")
    stamp.write_text("an old digest")
    backend.compiled_kernels()
    assert not kernel.exists() and stamp.read_text() == backend.source_digest()
    kernel.write_text("index")
    stamp.write_text("an old digest")
    backend.compiled_kernels()
    assert kernel.exists()  # the second call did not look again


def test_backend_selection():
    assert backend.rk4_kernel("numpy") is rk4_advance_numpy
    kernels = backend.compiled_kernels()
    assert backend.rk4_kernel("numba") is kernels.rk4_advance
    assert backend.fused_steps(kernels.rk4_advance) is kernels
    assert backend.fused_steps(rk4_advance_numpy) is None
    with pytest.raises(ValueError, match=r"unknown backend 'gpu'; valid ones are 'auto', 'numba', 'numpy'"):
        backend.rk4_kernel("gpu")


def test_a_typed_helper_takes_its_own_signature_only():
    """``fused(per_run, log_dtype)``: the measurement helper for that kind, hand-checked on two runs at
    rest; a float32 log row or one-vehicle constants given to another version raise ``TypeError``
    (the engine's cue to fall back to numpy)."""
    import numpy as np

    from plants.steps import MEASURE_LOG, StepConstants

    kernels = backend.compiled_kernels()
    kt = tuple(StepConstants(u=1.5, h=0.05, n_sub=5, delta_max=0.2, rate_step=np.inf, max_pitch=1.0,
                             max_err=10.0, p=np.zeros(23), d=np.zeros(5), lag=1.0))
    x = np.zeros((4, 2))
    x[2] = [3.0, -2.0]  # depths z
    noise = np.zeros((2, 1, 3))
    noise[:, 0, 0] = [0.5, 0.0]  # depth noise of run 0
    out, slots = np.zeros((13, 2)), np.full(len(MEASURE_LOG), -1, dtype=np.int64)
    slots[0] = 0  # log z in row 0
    row = np.zeros((1, 2))
    measure = kernels.fused(False, np.float64).measure
    measure(x, noise, 0, 0.0, 1.0, 0.25, kt, out, row, slots)
    assert out[0].tolist() == [1.0, 1.0] and out[2].tolist() == [3.5, -2.0]  # z_ref; z + noise
    assert out[5].tolist() == [2.5, -3.0] and out[6].tolist() == [2.0, -3.0]  # z_meas - z_ref; z - z_ref
    assert out[7].tolist() == [-0.25, -0.25]  # z_dot - z_ref_dot, at rest
    assert row[0].tolist() == [3.0, -2.0]
    with pytest.raises(TypeError):
        measure(x, noise, 0, 0.0, 1.0, 0.25, kt, out, row.astype(np.float32), slots)
    with pytest.raises(TypeError):
        kernels.fused(True, np.float64).measure(x, noise, 0, 0.0, 1.0, 0.25, kt, out, row, slots)
