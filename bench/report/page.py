"""The report page, ``report.md``: tables and figures with what produced them."""

from __future__ import annotations

import json
import warnings
from collections.abc import Sequence
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from bench.report.data import Job
from bench.report.linear import linear_section
from bench.targets import instantiate_allowed
from bench.yamldata import load_data

SETUP_GROUPS = ("plant", "scenario", "disturbance", "sensors")
METHOD_GROUPS = ("guidance", "controller", "estimator")


def provenance(group: str, choice: str) -> list[str]:
    """The comment lines of ``conf/<group>/<choice>.yaml`` (the documented gain provenance).

    Whole-line comments without their ``#``; lines with an inline comment as
    they are (the file's default value and its note).
    """
    try:
        text = resources.files("conf").joinpath(group, f"{choice}.yaml").read_text()
    except (FileNotFoundError, OSError):
        return []
    notes = []
    for line in text.splitlines():
        code, hash_, comment = line.partition("#")
        if not hash_:
            continue
        if code.strip():  # an inline comment: keep its line (the file's default with its note)
            notes.append(line.strip())
        elif not comment.startswith(" @package"):
            notes.append(comment[1:] if comment.startswith(" ") else comment)
    return notes


def tuned_provenance(job: Job) -> str:
    """The ``provenance:`` of the tuned gain set a job used (``gains=tuned``), else ``""``.

    Read from this install's ``conf/gains/tuned/<plant>/<guidance>-<controller>.yaml``.
    """
    if str(job.config.get("gains", "paper")) != "tuned":
        return ""
    from bench.gains import TUNED_DIR, tuned_path

    plant = job.param("plant.params.name") or job.choices.get("plant")
    path = tuned_path(str(plant), str(job.choices.get("guidance")), str(job.choices.get("controller")))
    try:
        text = path.read_text()
    except OSError:
        return f"{path.relative_to(TUNED_DIR.parents[2])} is not in this install"
    value = (load_data(text) or {}).get("provenance", "")
    return value if isinstance(value, str) else yaml.safe_dump(value, sort_keys=False).strip()


def _params(node: dict[str, Any]) -> str:
    return ", ".join(f"`{k} = {v}`" for k, v in node.items() if k != "_target_" and not isinstance(v, dict))


def _unique(values: Sequence[str]) -> list[str]:
    return list(dict.fromkeys(values))


def setup_section(jobs: Sequence[Job]) -> list[str]:
    """Plant, scenario, disturbance, sensors, seeds and control period of the jobs."""
    lines = ["## Setup", ""]
    for group in SETUP_GROUPS:
        choices = _unique([j.choices.get(group, "?") for j in jobs])
        lines.append(f"- **{group}**: {', '.join(f'`{c}`' for c in choices)}")
        for choice in choices:
            job = next(j for j in jobs if j.choices.get(group, "?") == choice)
            node = job.config.get(group) or {}
            if group == "plant":
                node = {k: v for k, v in node.items() if k != "params"}
            lines.append(f"  - `{choice}`: {_params(node)}")
            notes = provenance(group, choice)
            if notes:
                lines += ["", f"    From `conf/{group}/{choice}.yaml`:", "", "    ```text",
                          *[f"    {n}" for n in notes], "    ```", ""]
    seeds = _unique([str(j.config.get("seeds", "?")) for j in jobs])
    h = _unique([str(j.config.get("h", "?")) for j in jobs])
    lines += [f"- **seeds**: {', '.join(seeds)} per job (seed indices 0..n-1, common random numbers)",
              f"- **control period h**: {', '.join(h)} s", ""]
    return lines


def methods_section(jobs: Sequence[Job]) -> list[str]:
    """Every method's configured gains (as run) and their documented provenance."""
    lines = ["## Methods, gains and their provenance", ""]
    done: set[tuple[str, str, str]] = set()
    cited: set[tuple[str, str]] = set()  # each config file's provenance is shown once
    tuned_cited: set[str] = set()
    for group in METHOD_GROUPS:
        for job in jobs:
            choice = job.choices.get(group, "?")
            node = job.config.get(group) or {}
            key = (group, choice, json.dumps(node, sort_keys=True, default=str))
            if key in done:
                continue
            done.add(key)
            lines.append(f"### {group} `{choice}` ({node.get('_target_', '?')})")
            lines.append("")
            lines.append(f"As run: {_params(node)}.")
            for plant_name, plant_node in _unique_plants(jobs, group, node):
                gains = derived_gains(plant_node, node, job, group)
                lines.append(f"Derived in `reset()` on {plant_name} (SI units, angles in rad): {gains}.")
            tuned = tuned_provenance(job) if group != "estimator" else ""
            if tuned and tuned in tuned_cited:
                lines.append("Tuned gain set (`gains=tuned`); its provenance is given above.")
            elif tuned:
                tuned_cited.add(tuned)
                lines += ["", "Tuned gain set (`gains=tuned`); its provenance:", "", "```text", tuned, "```"]
            notes = provenance(group, choice)
            if notes and (group, choice) in cited:
                lines.append(f"Provenance: `conf/{group}/{choice}.yaml`, quoted above.")
            elif notes:
                cited.add((group, choice))
                lines += ["", f"From `conf/{group}/{choice}.yaml`:", "", "```text", *notes, "```"]
            lines.append("")
    return lines


def _unique_plants(jobs: Sequence[Job], group: str, node: dict[str, Any]) -> list[tuple[str, dict]]:
    """The distinct plants the jobs ran the plug-in configured as ``node`` on."""
    out: dict[str, dict] = {}
    for job in jobs:
        if job.config.get(group) == node and "plant" in job.config:
            name = str(job.param("plant.params.name") or job.choices.get("plant"))
            out.setdefault(name, job.config["plant"])
    return list(out.items())


def derived_gains(plant_node: dict[str, Any], node: dict[str, Any], job: Job, group: str) -> str:
    """The scalar attributes a plug-in derives in ``reset`` (names ending in ``_``) on one plant.

    These are the gains computed from the plant (``M_theta``, ``b0``, the
    bandwidth rule's ``kp``); per-run states are arrays and are not listed.
    """
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)
            plant = instantiate_allowed("plant", plant_node)  # stored data: allowlisted targets only
            plugin = instantiate_allowed(group, node)
            plugin.reset(plant, float(job.config.get("h", 0.05)), 1)
    except Exception as exc:  # a report never fails on this: it says what went wrong
        return f"not available ({type(exc).__name__}: {exc})"
    items = [(k, v) for k, v in sorted(vars(plugin).items())
             if k.endswith("_") and not k.startswith("_") and k not in ("batch_", "h_")
             and isinstance(v, int | float | np.floating) and not isinstance(v, bool)]
    return ", ".join(f"`{k} = {float(v):.4g}`" for k, v in items) or "nothing"


def versions_section(jobs: Sequence[Job]) -> list[str]:
    """Package versions and git commits recorded by the jobs."""
    lines = ["## Versions", ""]
    seen = _unique([json.dumps(j.versions, sort_keys=True) for j in jobs if j.versions])
    for text in seen:
        v = json.loads(text)
        commit = v.get("git_commit") or "unknown"
        dirty = " (uncommitted changes)" if v.get("git_dirty") else ""
        lines.append(f"- git commit `{commit}`{dirty}; Python {v.get('python')}; " + ", ".join(
            f"{k} {val}" for k, val in v.items() if k not in ("python", "platform", "git_commit",
                                                              "git_dirty") and val))
    if not seen:
        lines.append("- no versions.json stored")
    return lines + [""]


def verdicts_section(jobs: Sequence[Job]) -> list[str]:
    """What each verdict that occurs in the jobs means, one line each."""
    from bench.console import verdict_lines

    verdicts = [str(v) for j in jobs if "verdict" in j.metrics
                for v in j.metrics.drop_duplicates("run")["verdict"]]
    env = next((j.config["envelope"] for j in jobs if isinstance(j.config.get("envelope"), dict)), {})
    lines = verdict_lines(verdicts, float(env.get("max_pitch_deg", 80.0)),
                          float(env.get("max_depth_error", 50.0)))
    return ["## Verdicts (per seed)", "", *["- " + " ".join(line.split()) for line in lines], ""]


def render(title: str, command: str, jobs: Sequence[Job], table_md: str,
           figures: Sequence[Path], out: Path, linear: bool = True) -> str:
    """The whole ``report.md`` (``command``: what produced it, quoted on the page).

    The answer first (Table 2, the verdicts in words, the figures), then how it
    was obtained (linear analysis, setup, each method's gains and provenance,
    versions).  ``report.html`` beside it is the same page in one file.
    """
    lines = [f"# {title}", "",
             f"{len(jobs)} jobs, built from stored results by `{command}` (the report step simulates "
             "nothing). The same page as one file with its figures: [report.html](report.html).", ""]
    lines += ["## Table 2 (final-window indices)", "",
              "Files: [table.md](table.md), [table.tex](table.tex) (booktabs), [table.csv](table.csv).", "",
              table_md, ""]
    lines += verdicts_section(jobs)
    lines += ["## Figures", ""]
    for fig in figures:
        if fig.suffix == ".png":
            rel = fig.relative_to(out)
            pdf = f" ([PDF]({rel.with_suffix('.pdf')}))" if fig.with_suffix(".pdf") in figures else ""
            lines += [f"![{fig.stem}]({rel}){pdf}", ""]
    if linear:
        lines += linear_section(jobs)
    lines += setup_section(jobs)
    lines += methods_section(jobs)
    lines += versions_section(jobs)
    return "\n".join(lines)
