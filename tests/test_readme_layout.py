"""The package table of docs/inside.md ("What is inside") lists exactly the modules and sub-packages."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("plants", "estimators", "guidance", "controllers", "bench", "benchmarks", "hydra_plugins")


def table_rows() -> dict[str, str]:
    """``package -> holds`` cells of the package table of ``docs/inside.md`` (before its first section)."""
    text = ROOT.joinpath("docs", "inside.md").read_text()
    section = text.split("\n## ", 1)[0]
    return dict(re.findall(r"^\| `([\w-]+)/` \| (.*) \|$", section, flags=re.MULTILINE))


def modules(package: str) -> set[str]:
    """Module files (``name.py``) and sub-packages (``name/``) directly in ``package``."""
    folder = ROOT / package
    files = {p.name for p in folder.glob("*.py") if p.stem not in ("__init__", "__main__")}
    return files | {f"{p.parent.name}/" for p in folder.glob("*/__init__.py")}


def named(package: str, cell: str) -> set[str]:
    """Files and sub-packages a table cell names (``hydra_plugins`` names its packages without a slash)."""
    names = re.findall(r"`([\w./-]+)`", cell)
    if package == "hydra_plugins":
        names = [f"{n}/" for n in names if "/" not in n and "." not in n]
    return {n for n in names if n.endswith((".py", "/"))}


@pytest.mark.parametrize("package", PACKAGES)
def test_package_table_lists_every_module(package):
    rows = table_rows()
    assert package in rows, f"docs/inside.md's package table has no row for {package}/"
    listed, present = named(package, rows[package]), modules(package)
    assert sorted(present - listed) == [], f"modules of {package}/ missing from the docs/inside.md table"
    assert sorted(listed - present) == [], f"docs/inside.md's table names files {package}/ does not have"
