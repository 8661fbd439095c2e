"""A ledger of claims checked against the simulation with statistics (``docs/claims.md``).

>>> from pathlib import Path
>>> from bench.claims import check_file, claims_table, verdict_table, verdict_markdown  # doctest: +SKIP
>>> results = check_file("conf/claims/qu2025.yaml", out=Path("results/claims"))  # doctest: +SKIP
>>> verdict_table(results)  # a DataFrame; verdict_markdown(results) is the page  # doctest: +SKIP
>>> frame, markdown = claims_table()  # check qu2025.yaml and return both  # doctest: +SKIP
>>> frame, markdown = stored_table("results/reference/claims/claims.json")  # no simulation  # doctest: +SKIP
"""

from bench.claims.run import CaseResult, check_file
from bench.claims.schema import Claim, ClaimsFileError, load_claims
from bench.claims.table import (
    claims_table,
    markdown_table,
    stored_table,
    verdict_json,
    verdict_markdown,
    verdict_table,
)

__all__ = ["CaseResult", "Claim", "ClaimsFileError", "check_file", "claims_table", "load_claims",
           "markdown_table", "stored_table", "verdict_json", "verdict_markdown", "verdict_table"]
