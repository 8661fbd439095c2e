"""The example notebook (examples/quickstart.ipynb) runs from top to bottom in a fresh kernel."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

nbformat = pytest.importorskip("nbformat")
nbclient = pytest.importorskip("nbclient")

NOTEBOOK = Path(__file__).resolve().parent.parent / "examples" / "quickstart.ipynb"


def test_quickstart_notebook_executes(tmp_path):
    nb = nbformat.read(NOTEBOOK, as_version=4)
    shutil.copy(NOTEBOOK, tmp_path / NOTEBOOK.name)
    nbclient.NotebookClient(nb, timeout=300, kernel_name="python3",
                            resources={"metadata": {"path": str(tmp_path)}}).execute()
    outputs = {i: c.get("outputs", []) for i, c in enumerate(nb.cells) if c.cell_type == "code"}
    errors = [o for out in outputs.values() for o in out if o.get("output_type") == "error"]
    assert not errors
    figure = [o for o in outputs[3] if "image/png" in o.get("data", {})]
    assert figure, "bench.plot(traj) did not display a figure inline"
    assert (tmp_path / "quickstart.mat").is_file()
    checked = outputs[11][0]["data"]["text/plain"]
    assert "failed (strict=False)" in checked and "'output_shapes': 'passed'" in checked
