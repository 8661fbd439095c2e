"""docs/results.md's tables and the README's headline are the committed reference reports'
(results/reference/<name>/)."""

from __future__ import annotations

import pandas as pd

from bench.report.reference import (
    EXPERIMENTS,
    README,
    REFERENCE,
    RESULTS_PAGE,
    marker,
    readme_block,
    sync_readme,
    sync_results_page,
)
from bench.report.tables import summary


def test_generated_pages_match_the_committed_results():
    for path, sync in ((RESULTS_PAGE, sync_results_page), (README, sync_readme)):
        text = path.read_text()
        assert sync(text) == text, (
            f"{path.name}'s generated blocks disagree with results/reference/: run python -m "
            "bench.report.reference --readme-only (or the whole command to rerun the sweeps)")


def test_every_reference_is_committed_with_its_report():
    for name in EXPERIMENTS:
        folder = REFERENCE / name
        for part in ("results.parquet", "table.md", "table.tex", "table.csv", "report.md", "seed_spread.png"):
            assert (folder / part).is_file(), folder / part
        results = pd.read_parquet(folder / "results.parquet")
        assert results["seed"].nunique() == 10 and set(results["plant"]) == {"remus100", "qu_prototype"}
        assert readme_block(name, results).strip()


def test_a_changed_result_breaks_the_sync(tmp_path):
    """The README check can fail: one changed value in the stored results changes a README block."""
    for name in EXPERIMENTS:
        (tmp_path / name).mkdir()
        results = pd.read_parquet(REFERENCE / name / "results.parquet")
        if name == "table2":
            sel = (results["signal"] == "depth") & (results["metric"] == "AAE")
            results.loc[sel, "value"] *= 2.0
        results.to_parquet(tmp_path / name / "results.parquet")
    text = RESULTS_PAGE.read_text()
    changed = sync_results_page(text, reference=tmp_path)
    assert changed != text
    old, new = marker("table2").search(text).group(2), marker("table2").search(changed).group(2)
    assert old != new and summary(results)["depth AAE mean"].notna().any()
    readme = README.read_text()
    headline = marker("headline").search(sync_readme(readme, reference=tmp_path)).group(2)
    assert headline != marker("headline").search(readme).group(2)
