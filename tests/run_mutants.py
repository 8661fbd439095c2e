"""Run every mutmut 2.5.1 mutant of one module against a pytest command, one fresh process each.

mutmut's own loop stops on some modules (``ValueError: Attribute Mutant.line is required``, at
mutant 104 of ``bench/claims/stats.py``); this driver uses mutmut's mutation generator only, so the
mutants are numbered as mutmut numbers them (``mutmut show N``).  The module is restored afterwards,
also when the run is interrupted or terminated (SIGINT, SIGTERM; not SIGKILL), and a module that
differs from git's copy is refused, so that a mutant left behind by a killed run is never taken for
the original.  Run it in a copy of the checkout.  Not part of CI (``docs/claims.md``, "Mutation
testing")::

    pip install -e ".[mutation]"
    python tests/run_mutants.py bench/claims/stats.py tests/test_claims_stats.py
    python tests/run_mutants.py bench/tune/pareto.py tests/test_fronts.py -k "hypervolume or dominance"
    python tests/run_mutants.py bench/claims/run.py:116-331 tests/test_claims.py -k "holm or member"

``MODULE:FIRST-LAST`` runs only the mutants on those lines (the others are not counted).

Each line printed is ``number line status source``; the last line counts the survivors.
"""

from __future__ import annotations

import signal
import subprocess
import sys
from pathlib import Path

from mutmut import Context, list_mutations, mutate

TIMEOUT_S = 120.0
"""A mutant whose tests take longer than this (an endless loop) counts as killed."""


def run(module: str, pytest_args: list[str], lines: tuple[int, int] | None = None) -> list[int]:
    """Run the mutants of ``module`` (those on ``lines``, first to last, if given); return the survivors."""
    path = Path(module)
    if subprocess.run(["git", "diff", "--quiet", "HEAD", "--", module]).returncode == 1:
        sys.exit(f"{module} differs from git's HEAD (a mutant left by a killed run?): "
                 f"restore it (git checkout -- {module}) or commit it first")
    source = path.read_text(encoding="utf-8")
    for sig in (signal.SIGINT, signal.SIGTERM):  # background jobs ignore SIGINT unless it is set here
        signal.signal(sig, lambda number, frame: sys.exit(128 + number))
    ids = list_mutations(Context(source=source, filename=module))
    survivors, ran = [], 0
    try:
        for number, mutation_id in enumerate(ids, 1):
            if lines and not lines[0] <= mutation_id.line_number + 1 <= lines[1]:
                continue
            ran += 1
            mutated, _ = mutate(Context(source=source, mutation_id=mutation_id, filename=module))
            path.write_text(mutated, encoding="utf-8")
            command = [sys.executable, "-m", "pytest", "-x", "-q", "-p", "no:cacheprovider", *pytest_args]
            try:
                failed = subprocess.run(command, capture_output=True, timeout=TIMEOUT_S).returncode != 0
            except subprocess.TimeoutExpired:
                failed = True
            if not failed:
                survivors.append(number)
            status = "killed" if failed else "SURVIVED"
            line = (mutation_id.line or "").strip()[:90]
            print(number, mutation_id.line_number + 1, status, line, flush=True)
    finally:
        path.write_text(source, encoding="utf-8")
    print(f"{ran} mutants, {len(survivors)} survived: {survivors}")
    return survivors


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    name, _, span = sys.argv[1].partition(":")
    first, _, last = span.partition("-")
    run(name, sys.argv[2:], (int(first), int(last)) if span else None)
