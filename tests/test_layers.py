"""The layers of the house and no import cycles (the layers stated in pyproject.toml [tool.importlinter]).

The contracts are ``[tool.importlinter]`` in ``pyproject.toml``:
plants + plug-in base < methods < engine < experiments < command line, each
layer importing only from those below it.  Imports inside functions count:
an import hidden in a function is still a dependency.
"""

from __future__ import annotations

import os
from pathlib import Path

import grimp
from importlinter.cli import lint_imports

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("bench", "plants", "guidance", "controllers", "estimators", "hydra_plugins", "benchmarks")

def own(module: str) -> bool:
    """A module of this project (``hydra_plugins`` also holds installed launchers' plug-ins)."""
    return not module.startswith("hydra_plugins.") or module.split(".")[1].startswith("depthbench_")


def test_layer_contracts_hold(capsys):
    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        code = lint_imports(config_filename="pyproject.toml", no_cache=True)
    finally:
        os.chdir(cwd)
    out = capsys.readouterr().out
    assert code == 0, out[out.find("Broken contracts"):]
    assert "1 kept, 0 broken" in out


def test_no_import_cycles():
    graph = grimp.build_graph(*PACKAGES, cache_dir=None)
    cycles = set()
    for importer in filter(own, graph.modules):
        for imported in filter(own, graph.find_modules_directly_imported_by(importer)):
            back = graph.find_shortest_chain(importer=imported, imported=importer)
            if back is not None:
                cycles.add(frozenset(back))
    assert not cycles, f"import cycles: {[sorted(c) for c in cycles]}"
