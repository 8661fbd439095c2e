"""``depthbench-claims [FILE ...] [--fast] [--out DIR]``: check claims files against the simulation.

Exit status: 0 when every verdict equals its recorded expectation, 1 when any
differs (each one is named), 2 on a malformed file or bad usage.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path
from typing import TYPE_CHECKING

from bench.claims.schema import DEFAULT_FILE, ClaimsFileError, load_claims

if TYPE_CHECKING:
    from bench.claims.run import CaseResult

PRINTED = ["claim", "plant", "gains", "source says", "N", "effect [interval]", "adjusted p", "verdict",
           "expected"]


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="depthbench-claims", description=__doc__.splitlines()[0])
    p.add_argument("files", nargs="*", type=Path, help=f"claims files (default: {DEFAULT_FILE.name})")
    p.add_argument("--fast", action="store_true",
                   help="only claims marked 'fast: true', with fewer seeds and plants")
    p.add_argument("--record", action="store_true",
                   help="write the measured verdicts into each file's 'expected' mappings and rewrite "
                        "each comment's generated 'Measured (...)' sentence (reread the prose by hand)")
    p.add_argument("--jobs", type=int, default=None, metavar="N",
                   help="worker processes for the configurations (default: the CPUs here; 1: none)")
    p.add_argument("--out", type=Path, default=Path("results/claims"),
                   help="folder for claims.md, claims.json, diagrams and the run cache "
                        "(default: results/claims)")
    return p


def mismatches(results: list[CaseResult]) -> list[str]:
    """One readable line per case whose verdict differs from its expectation."""
    lines = []
    for r in results:
        if r.matches:
            continue
        what = (f"no verdict recorded (pending), measured {r.verdict}: write it in" if r.expected == "pending"
                else f"expected {r.expected}, got {r.verdict}")
        lines.append(f"{r.claim.id} on {r.plant}/gains={r.gains}: {what} ({r.reason})")
    return lines


def _shown(path: Path) -> str:
    """A file name relative to the working directory or the repository when inside it."""
    path = path.resolve()
    for base in (Path.cwd(), DEFAULT_FILE.parents[2]):
        if path.is_relative_to(base):
            return path.relative_to(base).as_posix()
    return str(path)


def main(argv: list[str] | None = None) -> int:
    """Console entry point; returns the exit status."""
    args = _parser().parse_args(argv)
    # the machinery (the engine, Hydra, pandas) is loaded once the command line parses: --help and
    # argparse's usage errors answer at once
    from bench.claims.record import record
    from bench.claims.run import check_file
    from bench.claims.table import verdict_json, verdict_markdown, verdict_table
    from bench.config_check import ConfigError, check_output_folder
    from bench.console import quiet_warnings
    from bench.results import write_text

    quiet_warnings()
    files = args.files or [DEFAULT_FILE]
    try:
        check_output_folder(args.out, "--out")  # found before simulating, not when writing
    except ConfigError as exc:
        print(f"depthbench-claims: error: {exc}", file=sys.stderr)
        return 2
    if args.jobs is not None and args.jobs < 1:
        print(f"depthbench-claims: error: --jobs must be at least 1, got {args.jobs}", file=sys.stderr)
        return 2
    if args.record and args.fast:
        print("depthbench-claims: error: --record writes the full tier's verdicts; drop --fast",
              file=sys.stderr)
        return 2
    start = time.perf_counter()
    results: list[CaseResult] = []
    for path in files:
        print(f"checking {path}{' (fast tier)' if args.fast else ''}", file=sys.stderr)
        try:
            checked = check_file(path, fast=args.fast, out=args.out, jobs=args.jobs,
                                 log=lambda msg: print(msg, file=sys.stderr))
        except ClaimsFileError as exc:
            print(f"depthbench-claims: error: {exc}", file=sys.stderr)
            return 2
        results += checked
        if args.record:
            verdicts, comments = record(path, checked, load_claims(path).seeds)
            print(f"recorded {verdicts} changed verdict(s) and {comments} changed comment(s) in {path}",
                  file=sys.stderr)
            for r in checked:
                r.expected = r.verdict if r.verdict != "skipped" else r.expected
    table = verdict_table(results)
    with_pd = table[PRINTED].to_string(index=False, max_colwidth=48)
    print(with_pd)
    name = "claims_fast" if args.fast else "claims"
    title = f"Claims ({'fast tier' if args.fast else 'full tier'}): {', '.join(_shown(f) for f in files)}"
    write_text(args.out / f"{name}.md", verdict_markdown(results, title))
    write_text(args.out / f"{name}.json", verdict_json(results))
    wrong = mismatches(results)
    print(f"{len(results)} cases, {len(results) - len(wrong)} as expected, "
          f"{sum(r.verdict == 'skipped' for r in results)} skipped; {time.perf_counter() - start:.1f} s; "
          f"wrote {args.out / name}.md and .json")
    if wrong:
        print(f"{len(wrong)} verdict(s) differ from the expectation:", file=sys.stderr)
        for line in wrong:
            print(f"  {line}", file=sys.stderr)
        return 1
    return 0


def cli() -> None:
    """``depthbench-claims`` console script."""
    sys.exit(main())


if __name__ == "__main__":
    cli()
