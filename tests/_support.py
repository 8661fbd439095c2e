"""Helpers shared by the test modules."""

from __future__ import annotations

import os
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest
from omegaconf import OmegaConf

import plants

PLANT_CONF = Path(__file__).resolve().parents[1] / "conf" / "plant"

SHORT = ["scenario.duration=12", "scenario.final_window=6", "disturbance=none", "plot=false",
         "report_figures=false"]
"""Overrides of a short, cheap run: 12 s without ballast, no figures (a sweep's report: tables only).
The figures have their own tests (tests/test_report.py, tests/test_backend_untouched.py)."""


NUMPY_TWIN = pytest.param("numpy", marks=pytest.mark.slow, id="numpy")
"""The numpy plant backend as a parameter of a numerical-property test, in the slow tier.

A property of the integration or of the engine (RK4's order, convergence, the independent solution,
the saved run, the reference as an oracle) is tested on the compiled backend in the default tier.
The numpy backend computes the same arithmetic; the default tier holds it to the compiled one with
``tests/test_plant.py::test_backends_agree`` (the kernel on the ballast doublet, to 1e-12) and
``tests/test_perf_reference.py::test_engine_backends_agree`` (the noisy closed loop with ballast, to
1e-10), and runs its own batch invariance, whose bit-for-bit SIMD question is the numpy backend's.
Its copies of the property tests (about 20 s, 18 times the compiled backend's) run with ``-m slow``.
"""


def trimmed_plant(name: str = "remus100", **overrides) -> plants.VerticalPlane:
    """A plant from ``conf/plant/<name>.yaml`` with overrides, its trim already computed.

    The trim is done with the 'more than half the elevator range' warning
    silenced (REMUS trims at -8.7 deg of 13.6 deg), so tests see no noise.
    """
    cfg = OmegaConf.to_container(OmegaConf.load(PLANT_CONF / f"{name}.yaml"))
    cfg.pop("_target_")
    cfg.update(overrides)
    plant = plants.make_plant(**cfg)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        plant.trim()
    return plant


def cli(args, cwd, check=True, env: dict[str, str] | None = None) -> subprocess.CompletedProcess:
    """Run ``python -m bench *args`` in ``cwd`` (``env``: extra variables); with ``check``, fail the
    test on a non-zero exit."""
    env = dict(os.environ, HYDRA_FULL_ERROR="0", **(env or {}))
    proc = subprocess.run([sys.executable, "-m", "bench", *args], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=300)
    if check:
        assert proc.returncode == 0, proc.stderr[-3000:]
    return proc


def depthbench(args: list[str], capsys) -> str:
    """Run the command line in this process (``bench.app.main``); return what it printed."""
    from bench.app import main

    main(args)
    return capsys.readouterr().out


def depthbench_exit(args: list[str], capsys) -> tuple[int | str | None, str]:
    """Run the command line in this process where it must exit; its exit code and what it printed on
    stderr (a broken plug-in's exit carries its one-line message as the code, as ``sys.exit`` does)."""
    from bench.app import main

    with pytest.raises(SystemExit) as info:
        main(args)
    return info.value.code, capsys.readouterr().err


def assert_same_run(a, i, b, j):
    """Run ``i`` of trajectory ``a`` is bit-identical to run ``j`` of ``b``."""
    assert a.signals.keys() == b.signals.keys()
    for key in a.signals:
        np.testing.assert_array_equal(a[key][i], b[key][j], err_msg=key)
    assert a.status[i] == b.status[j] and a.message[i] == b.message[j]
    np.testing.assert_array_equal(a.t_fail[i], b.t_fail[j])
    assert a.seeds[i] == b.seeds[j]
