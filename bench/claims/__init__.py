"""A ledger of claims checked against the simulation with statistics (``docs/claims.md``).

>>> from pathlib import Path
>>> from bench.claims import check_file, claims_table, verdict_table, verdict_markdown  # doctest: +SKIP
>>> results = check_file("conf/claims/qu2025.yaml", out=Path("results/claims"))  # doctest: +SKIP
>>> verdict_table(results)  # a DataFrame; verdict_markdown(results) is the page  # doctest: +SKIP
>>> frame, markdown = claims_table()  # check qu2025.yaml and return both  # doctest: +SKIP
>>> frame, markdown = stored_table("results/reference/claims/claims.json")  # no simulation  # doctest: +SKIP
"""

from __future__ import annotations

import importlib

_HOME = {"CaseResult": "run", "check_file": "run", "Claim": "schema", "ClaimsFileError": "schema",
         "load_claims": "schema", "claims_table": "table", "markdown_table": "table", "stored_table": "table",
         "verdict_json": "table", "verdict_markdown": "table", "verdict_table": "table"}
"""Each public name's module: imported when the name is first used, so that ``depthbench-claims
--help`` and its usage errors answer before the engine, Hydra and pandas are loaded."""

__all__ = sorted(_HOME)


def __getattr__(name: str):
    if name in _HOME:
        return getattr(importlib.import_module(f"bench.claims.{_HOME[name]}"), name)
    raise AttributeError(f"module 'bench.claims' has no attribute {name!r}")
