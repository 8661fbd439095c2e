"""Conformance check for per-run hyper-parameters (scalar or one value per run).

:func:`check_per_run_params` is the public check; ``check_plugin`` runs it as
``per_run_params``, and it may be called on any plug-in class.
"""

from __future__ import annotations

import warnings

import numpy as np

from bench.checks.harness import default_plant
from bench.plugin import Controller, Estimator, Guidance
from bench.scenario import Scenario
from bench.simulate import simulate
from bench.trajectory import Trajectory

CHECK_SCENARIO = Scenario(name="per_run_check", kind="step", duration=20.0, final_window=10.0,
                          amplitude=8.0)
"""A short 8 m step: it saturates the elevator, so every parameter (anti-windup too) acts."""

CHECK_SEEDS = (3, 3, 7)
"""Seed indices of the check batch; one repeats (a population evaluated on one seed)."""

FACTORS = (0.8, 1.0, 1.25)
"""Run ``i`` of the check batch uses ``FACTORS[i]`` times the parameter's example value."""


def _partners(cls: type) -> dict:
    """The layers around the plug-in under test: ALOS, ADRC and the plain estimator."""
    from controllers.adrc import ADRC
    from estimators.plain import Plain
    from guidance.alos import ALOS

    layers = {"guidance": ALOS(), "controller": ADRC(), "estimator": Plain()}
    kind = ("guidance" if issubclass(cls, Guidance) else "controller" if issubclass(cls, Controller)
            else "estimator" if issubclass(cls, Estimator) else None)
    if kind is None:
        raise TypeError(f"{cls!r} is not a Guidance, Controller or Estimator subclass")
    return layers | {"kind": kind}


def _simulate(plant, layers: dict, seeds) -> Trajectory:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)  # window-order and trim notes
        return simulate(plant, layers["guidance"], layers["controller"], layers["estimator"],
                        CHECK_SCENARIO, seeds=list(seeds))


def _same_run(a: Trajectory, i: int, b: Trajectory, j: int) -> list[str]:
    """Names of the signals (or outcome fields) where run ``i`` of ``a`` and ``j`` of ``b`` differ."""
    bad = [k for k in a.signals if not np.array_equal(a[k][i], b[k][j], equal_nan=True)]
    if a.status[i] != b.status[j] or not np.array_equal(a.t_fail[i], b.t_fail[j], equal_nan=True):
        bad.append("status")
    return bad


def check_per_run_params(cls: type, plant=None) -> list[str]:
    """Check that every name in ``cls.tunable`` accepts one value per run, bit for bit.

    Every tunable parameter is set to its example value (``cls.tunable``) and
    each in turn varied: a batch of three runs (seed indices
    :data:`CHECK_SEEDS`, one repeated) with the array
    ``FACTORS * cls.tunable[name]`` must equal, bit for bit in every logged
    signal, status and failure time, the three runs simulated alone with the
    scalar values.  The scalar runs must differ from one another (else the
    example value does not reach the loop and the check would prove
    nothing), and an array of the wrong length must raise a ``ValueError``
    naming the parameter.  The other layers are ALOS, ADRC and the plain
    estimator with their defaults, on :data:`CHECK_SCENARIO`.

    Parameters
    ----------
    cls : type
        A Guidance, Controller or Estimator subclass, constructible with keyword
        arguments for its tunable parameters and defaults for the rest.
    plant : VerticalPlane, optional
        The plant; default REMUS 100 (:func:`bench.testing.default_plant`).

    Returns
    -------
    list of str
        The parameters checked.

    Raises
    ------
    AssertionError
        Naming the parameter and what failed.
    """
    plant = default_plant() if plant is None else plant
    partners = _partners(cls)
    kind = partners.pop("kind")
    checked = []
    examples = {k: float(v) for k, v in cls.tunable.items()}
    runs: dict[tuple, Trajectory] = {}

    def run_alone(params: dict[str, float], seed: int) -> Trajectory:
        """The run alone with scalar ``params``, simulated once (factor 1 is the same for every name)."""
        key = (*sorted(params.items()), seed)
        if key not in runs:
            runs[key] = _simulate(plant, partners | {kind: cls(**params)}, [seed])
        return runs[key]

    for name, example in examples.items():
        values = np.array(FACTORS) * example

        def make(value, name=name):
            return cls(**(examples | {name: value}))

        batch = _simulate(plant, partners | {kind: make(values)}, CHECK_SEEDS)
        alone = [run_alone(examples | {name: float(v)}, s) for v, s in zip(values, CHECK_SEEDS, strict=True)]
        for i, single in enumerate(alone):
            diff = _same_run(batch, i, single, 0)
            assert not diff, (f"{cls.__name__}: run {i} of a batch with {name}={values.tolist()} differs "
                              f"from the run alone with {name}={values[i]!r} in {diff}")
        # runs 0 and 1 share a seed: they differ only through the parameter
        assert _same_run(alone[0], 0, alone[1], 0), (
            f"{cls.__name__}: {name}={values[0]!r} and {values[1]!r} give identical runs; choose an "
            f"example value in {cls.__name__}.tunable that changes the closed loop")
        wrong = np.full(len(CHECK_SEEDS) + 1, example)
        try:
            _simulate(plant, partners | {kind: make(wrong)}, CHECK_SEEDS)
        except ValueError as err:
            assert name in str(err), (f"{cls.__name__}: the error for a wrong-length {name} does not "
                                      f"name it: {err}")
        else:
            raise AssertionError(f"{cls.__name__}: an array {name} of length {len(wrong)} for a batch "
                                 f"of {len(CHECK_SEEDS)} runs was accepted")
        checked.append(name)
    return checked
