"""The contract checks: constructor and parameters, outputs, determinism, batches, resets.

Every check takes a :class:`~bench.checks.harness.Context`; see
``docs/plugins.md`` for the table of checks.
"""

from __future__ import annotations

import inspect
import math
import re
import warnings

import numpy as np

from bench.checks.harness import BATCH, Context, H, assert_close, numeric_params
from bench.checks.suite import PLUGIN_BASES, check


@check("contract")
def check_contract(ctx: Context) -> None:
    """sklearn-style construction: named parameters stored verbatim, nothing derived in ``__init__``."""
    for method in ("reset", "step"):
        if getattr(ctx.cls, method) is getattr(PLUGIN_BASES[ctx.kind], method):
            ctx.fail(f"{ctx.cls.__name__} does not implement {method}()")
    sig = inspect.signature(ctx.cls.__init__)
    for p in list(sig.parameters.values())[1:]:
        if p.kind in (p.VAR_POSITIONAL, p.VAR_KEYWORD):
            ctx.fail(f"__init__ takes *{p.name}: every hyper-parameter must be a named parameter")
        if p.default is p.empty:
            ctx.fail(f"__init__ parameter {p.name!r} has no default (every hyper-parameter needs one)")
    names = ctx.cls.internal_names
    if not (isinstance(names, tuple) and all(isinstance(n, str) for n in names)):
        ctx.fail(f"internal_names must be a tuple of str, got {ctx.cls.internal_names!r}")
    if not isinstance(ctx.cls.in_matrix, bool):
        ctx.fail(f"in_matrix must be a bool, got {ctx.cls.in_matrix!r}")
    obj = ctx.make()
    params = obj.get_params()
    if set(params) != set(ctx.cls.param_names()):
        ctx.fail(f"get_params() returned {sorted(params)}, expected {sorted(ctx.cls.param_names())}")
    for key, value in ctx.params.items():
        if params[key] is not value:
            ctx.fail(f"__init__ must store parameter {key!r} verbatim as self.{key} "
                     f"(got {params[key]!r} for {value!r})")
    derived = sorted(k for k in vars(obj) if k.endswith("_") and not k.startswith("_"))
    if derived:
        ctx.fail(f"__init__ sets {derived}: attributes ending in '_' belong to reset()")
    repr(obj)


@check("references")
def check_references(ctx: Context) -> None:
    """The class docstring has a one-line summary and a numpydoc ``References`` section."""
    doc = inspect.getdoc(ctx.cls) or ""
    if not (doc.splitlines() and doc.splitlines()[0].strip()):
        ctx.fail(f"{ctx.cls.__name__} has no docstring with a one-line summary")
    if not re.search(r"^References\n-{3,}\n\S", doc, flags=re.MULTILINE):
        ctx.fail(f"{ctx.cls.__name__} docstring lacks a numpydoc 'References' section "
                 "(a 'References' line, a dashed underline, then the sources)")


@check("output_shapes")
def check_output_shapes(ctx: Context) -> None:
    """Outputs and internal signals have shape ``(B,)`` for B = 1 and B = 16."""
    n_out = 2 if ctx.kind == "estimator" else 1
    for channel in ctx.channels():
        for batch in (1, BATCH):
            out, internals = ctx.run(ctx.make(), ctx.inputs(batch, n=20), channel)
            assert out.shape == (n_out, batch, 20), f"outputs have shape {out.shape}"
            for key, value in internals.items():
                assert value.shape == (batch, 20), f"internal signal {key!r} has shape {value.shape}"


@check("finite_outputs")
def check_finite_outputs(ctx: Context) -> None:
    """Outputs and internal signals stay finite on the synthetic inputs."""
    for channel in ctx.channels():
        out, internals = ctx.run(ctx.make(), ctx.inputs(BATCH), channel)
        where = f" on the {channel} channel" if channel else ""
        if not np.all(np.isfinite(out)):
            bad = np.argwhere(~np.isfinite(out))[0]
            ctx.fail(f"non-finite output {out[tuple(bad)]}{where} at run {bad[1]}, step {bad[2]}")
        for key, value in internals.items():
            if not np.all(np.isfinite(value)):
                ctx.fail(f"internal signal {key!r} is not finite{where}")


@check("determinism")
def check_determinism(ctx: Context) -> None:
    """Two fresh instances give bit-identical outputs on the same inputs."""
    sig = ctx.inputs(4)
    for channel in ctx.channels():
        out1, int1 = ctx.run(ctx.make(), sig, channel)
        out2, int2 = ctx.run(ctx.make(), sig, channel)
        assert_close(out2, out1, "two identical runs differ")
        for key in int1:
            assert_close(int2[key], int1[key], f"internal {key!r} of two identical runs differs")


@check("batch_invariance")
def check_batch_invariance(ctx: Context) -> None:
    """Run ``i`` of a batch equals the same inputs run alone (to 1e-12)."""
    sig = ctx.inputs(BATCH)
    for channel in ctx.channels():
        out, internals = ctx.run(ctx.make(), sig, channel)
        for i in range(BATCH):
            alone = {k: v[i:i + 1] for k, v in sig.items()}
            out_i, int_i = ctx.run(ctx.make(), alone, channel)
            assert_close(out[:, i:i + 1], out_i, f"run {i} of {BATCH} differs from the run alone", 1e-12)
            for key in internals:
                assert_close(internals[key][i:i + 1], int_i[key],
                             f"internal {key!r} of run {i} differs from the run alone", 1e-12)


@check("reset_restarts")
def check_reset_restarts(ctx: Context) -> None:
    """A second ``reset`` forgets the first run: same inputs, same outputs."""
    sig = ctx.inputs(3)
    for channel in ctx.channels():
        plugin = ctx.make()
        out1, _ = ctx.run(plugin, sig, channel)
        out2, _ = ctx.run(plugin, sig, channel)
        assert_close(out2, out1, "a second reset() did not restart the plug-in: the outputs")


@check("bad_parameters")
def check_bad_parameters(ctx: Context) -> None:
    """NaN, and a negative value, of each numeric hyper-parameter raise ``ValueError`` naming it.

    The negative value is skipped for parameters listed in the class's
    ``signed_params`` and for those whose value is already negative or zero.
    """
    signed = set(getattr(ctx.cls, "signed_params", ()))
    for name in numeric_params(ctx):
        value = ctx.params[name]
        bad = [math.nan]
        if name not in signed and (value is None or value > 0):
            bad.append(-1.0 if value is None else -abs(float(value)))
        for v in bad:
            try:
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore")
                    ctx.make(**{name: v}).reset(ctx.plant, H, 2)
            except ValueError as exc:
                if not re.search(rf"\b{re.escape(name)}\b", str(exc)):
                    ctx.fail(f"{name}={v!r} raised ValueError without naming the parameter: {exc}")
                continue
            except Exception as exc:
                ctx.fail(f"{name}={v!r} raised {type(exc).__name__} ({exc}), expected a ValueError "
                         f"naming {name!r}")
            ctx.fail(f"{name}={v!r} was accepted: construction or reset() must raise a ValueError "
                     f"naming {name!r}")
