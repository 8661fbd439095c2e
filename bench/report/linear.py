"""The report's linear-analysis section: closed-loop poles at trim and loop margins per pair.

Computed by ``bench.linear.analyse(plant, guidance, controller)`` from each
job's stored configuration (the plug-ins' configured gains); nothing here
re-derives the linear maths.  When the installed ``bench.linear`` has no
``analyse``, the section says so and lists nothing.
"""

from __future__ import annotations

import dataclasses
import json
import warnings
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from bench.report.data import Job
from bench.targets import instantiate_allowed

LABELS = ("plant", "guidance", "controller")
"""Fields of the analysis that only name its parts (the table has its own columns for them)."""


def analyser() -> Callable[..., Any] | None:
    """``bench.linear.analyse`` when this install has it, else ``None``."""
    from bench import linear

    return getattr(linear, "analyse", None)


def analyse_job(job: Job, analyse: Callable[..., Any]) -> Any:
    """Build the job's plant, guidance and controller from its stored configuration and analyse them."""
    with warnings.catch_warnings():  # REMUS's trim warning is already in the run's log
        warnings.simplefilter("ignore", UserWarning)
        built = {k: instantiate_allowed(k, job.config[k]) for k in ("plant", "guidance", "controller")}
        h = float(job.config.get("h", 0.05))
        return analyse(built["plant"], built["guidance"], built["controller"], h=h)


UNITS = {"open_loop_poles": "1/s", "pitch_poles": "1/s", "cascade_poles": "1/s", "phase_margin": "deg",
         "phase_crossover": "rad/s", "gain_crossover": "rad/s"}
"""Units of the analysis fields this section knows (others are shown without one)."""
STABILITY = ("pitch_stable", "cascade_stable")
"""Properties of the analysis that say whether a loop is stable (shown when present)."""


def fmt_field(value: Any) -> str:
    """One field of the analysis: poles as ``a ± bj`` lists, numbers to 3 figures, ``None`` as n/a."""
    if value is None:
        return "n/a"
    if isinstance(value, bool | np.bool_):
        return "yes" if value else "**no**"
    arr = np.asarray(value)
    if arr.ndim == 1 and arr.size and np.iscomplexobj(arr):
        shown = []
        for p in sorted(arr, key=lambda z: (-z.real, -abs(z.imag))):
            if p.imag < -1e-12:
                continue
            shown.append(f"{p.real:+.3g} ± {abs(p.imag):.3g}j" if abs(p.imag) > 1e-12 else f"{p.real:+.3g}")
        return ", ".join(shown)
    if arr.ndim == 0 and np.issubdtype(arr.dtype, np.number):
        v = float(arr)
        return "none" if np.isnan(v) else "∞" if np.isinf(v) else f"{v:.3g}"
    return str(value)


def _header(name: str) -> str:
    unit = UNITS.get(name)
    return name.replace("_", " ") + (f" [{unit}]" if unit else "")


def _names(job: Job) -> str:
    return " + ".join(job.choices.get(k, "?") for k in LABELS)


def linear_section(jobs: Sequence[Job], analyse: Callable[..., Any] | None = None) -> list[str]:
    """Markdown lines: one table row per distinct (plant, guidance, controller) configuration."""
    analyse = analyse or analyser()
    lines = ["## Linear analysis at trim", ""]
    if analyse is None:
        return lines + ["Not available: this install's `bench.linear` has no `analyse()`.", ""]
    results: dict[str, tuple[Job, Any]] = {}
    failed: dict[str, str] = {}
    for job in jobs:
        if not all(k in job.config for k in ("plant", "guidance", "controller")):
            continue
        key = json.dumps({k: job.config[k] for k in ("plant", "guidance", "controller")}, sort_keys=True,
                         default=str)
        if key in results or key in failed:
            continue
        try:
            results[key] = (job, analyse_job(job, analyse))
        except Exception as exc:  # a stored configuration this install cannot build: say so, go on
            failed[key] = f"{_names(job)}: {type(exc).__name__}: {str(exc).splitlines()[0][:200]}"
    notes = [f"Not analysed: {text}" for text in failed.values()]
    if not results:
        return lines + ["No job has a stored configuration this install can analyse.", "", *notes, ""]
    first = next(iter(results.values()))[1]
    fields = [f.name for f in dataclasses.fields(first) if f.name not in LABELS]
    fields = [f for f in STABILITY if hasattr(first, f)] + fields
    lines += ["Linearised at level trim with exact states, from each method's configured gains "
              "(`bench.linear.analyse`). A pole with a positive real part is an unstable loop; with an "
              "open-loop unstable plant the margins alone do not decide stability, the poles do. "
              "Margins are the pitch loop's (gain margin as a ratio; none: no crossing). n/a: a law of the "
              "pair has no linearisation.", "",
              "| plant | guidance | controller | " + " | ".join(map(_header, fields)) + " |",
              "|" + "---|" * (3 + len(fields))]
    for job, res in results.values():
        label = [job.choices.get(k, "?") for k in LABELS]
        lines.append("| " + " | ".join(label + [fmt_field(getattr(res, f)) for f in fields]) + " |")
    return lines + ["", *[f"- {n}" for n in notes], ""] if notes else lines + [""]
