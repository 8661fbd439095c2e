"""Export of trajectories and tables to MATLAB ``.mat`` and HDF5, for use outside Python (MSS, MATLAB).

``save_mat(path, trajectory=traj, table=table)`` writes (``scipy.io.savemat``,
MATLAB 5 format, compressed) up to two structs:

``trajectory``
    ``t`` (1 x n, s), one field per signal (B x n, SI units, radians), ``seed``
    and ``t_fail`` (B x 1), ``status`` and ``message`` (cell arrays) and ``meta``
    (a struct of the run's description).  Signal names become MATLAB field
    names: ``guidance.alpha_hat`` is ``guidance__alpha_hat`` (dots as two
    underscores; :func:`field_name`).
``table``
    One field per column of a table (a tidy metrics table, a summary, a
    report's ``results.parquet``): numbers as column vectors, text as cell
    arrays.

``save_hdf5(path, ...)`` writes the same content with ``h5py`` (optional:
``pip install depthbench[export]``): groups ``/trajectory`` (datasets ``t``,
``signals/<name>`` with the original names, ``seed``, ``t_fail``,
``status``, ``message``; ``meta`` as a JSON attribute) and ``/table`` (one
dataset per column, text as UTF-8 strings).  In MATLAB: ``h5read(file,
'/trajectory/signals/z')``.
"""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from bench.results import atomic_write
from bench.trajectory import Trajectory


def field_name(name: str) -> str:
    """A valid MATLAB field name for ``name``: dots as ``__``, other runs of characters as one ``_``.

    At most 63 characters; a name not starting with a letter gets an ``x`` in front
    (``"proposed + pd"`` -> ``proposed_pd``, ``"guidance.alpha_hat"`` -> ``guidance__alpha_hat``).
    """
    out = re.sub(r"[^\w.]+", "_", name.strip()).replace(".", "__")
    if not out or not out[0].isalpha():
        out = "x" + out
    return out[:63]


def _meta(meta: dict[str, Any]) -> dict[str, Any]:
    """The run's description with values MATLAB can hold (numbers, text, number lists)."""
    out = {}
    for key, value in meta.items():
        if isinstance(value, dict):
            value = json.dumps(value)
        elif value is None:
            value = np.nan
        elif isinstance(value, list | tuple):
            value = np.asarray(value, dtype=float) if all(isinstance(v, int | float) for v in value) \
                else json.dumps(value)
        out[field_name(key)] = value
    return out


def _cells(values) -> np.ndarray:
    cells = np.empty((len(values), 1), dtype=object)
    for i, v in enumerate(values):
        cells[i, 0] = str(v)
    return cells


def trajectory_struct(traj: Trajectory) -> dict[str, Any]:
    """The ``trajectory`` struct of :func:`save_mat` (a dict of arrays)."""
    names = [field_name(k) for k in traj.signals]
    if len(set(names)) != len(names):
        raise ValueError(f"signal names collide as MATLAB field names: {sorted(traj.signals)}")
    out: dict[str, Any] = {"t": np.asarray(traj.t, float)[None, :]}
    out.update({field_name(k): np.asarray(v) for k, v in traj.signals.items()})
    out["seed"] = np.asarray(traj.seeds, float)[:, None]
    out["t_fail"] = np.asarray(traj.t_fail, float)[:, None]
    out["status"] = _cells(traj.status)
    out["message"] = _cells(traj.message)
    out["meta"] = _meta(traj.meta)
    return out


def table_struct(table: pd.DataFrame) -> dict[str, Any]:
    """The ``table`` struct of :func:`save_mat`: numeric columns as vectors, others as cell arrays."""
    out: dict[str, Any] = {}
    for col in table.columns:
        name = field_name(str(col))
        if name in out:
            raise ValueError(f"column {col!r} collides with another as the MATLAB field name {name!r}")
        values = table[col]
        is_number = pd.api.types.is_numeric_dtype(values) and not pd.api.types.is_bool_dtype(values)
        out[name] = values.to_numpy(float)[:, None] if is_number else _cells(values)
    return out


def save_mat(path: str | Path, trajectory: Trajectory | None = None,
             table: pd.DataFrame | None = None) -> Path:
    """Write a trajectory and/or a table to a MATLAB ``.mat`` file (see the module docstring).

    Parameters
    ----------
    path : path
        The file to write (atomically); ``.mat`` is the usual suffix.
    trajectory : Trajectory, optional
        What :func:`bench.run` or :func:`bench.simulate` returned.
    table : pandas.DataFrame, optional
        Any table: the tidy metrics table, :func:`bench.summarise`, :func:`bench.pivot`
        (its index is written as columns).

    Returns
    -------
    pathlib.Path
        The file written.  ``scipy.io.loadmat(path, simplify_cells=True)`` reads it back.
    """
    from scipy.io import savemat

    content = _content(trajectory, table)
    data = {}
    if "trajectory" in content:
        data["trajectory"] = trajectory_struct(trajectory)
    if "table" in content:
        data["table"] = table_struct(content["table"])
    return atomic_write(Path(path), lambda p: savemat(p, data, do_compression=True, oned_as="column"))


def _content(trajectory: Trajectory | None, table: pd.DataFrame | None) -> dict[str, Any]:
    if trajectory is None and table is None:
        raise ValueError("nothing to export: give a trajectory, a table or both")
    out: dict[str, Any] = {}
    if trajectory is not None:
        out["trajectory"] = trajectory
    if table is not None:
        flat = table.reset_index() if not isinstance(table.index, pd.RangeIndex) else table
        if isinstance(flat.columns, pd.MultiIndex):
            flat = flat.copy()
            flat.columns = [" ".join(str(p) for p in c if str(p)) for c in flat.columns]
        out["table"] = flat
    return out


def save_hdf5(path: str | Path, trajectory: Trajectory | None = None,
              table: pd.DataFrame | None = None) -> Path:
    """Write a trajectory and/or a table to an HDF5 file (see the module docstring; needs ``h5py``)."""
    try:
        import h5py
    except ImportError:
        raise ImportError("HDF5 export needs h5py: pip install 'depthbench[export]' (or pip install h5py)") \
            from None
    content = _content(trajectory, table)

    def write(p: Path) -> None:
        text = h5py.string_dtype("utf-8")
        with h5py.File(p, "w") as f:
            if "trajectory" in content:
                g = f.create_group("trajectory")
                g.create_dataset("t", data=np.asarray(trajectory.t, float))
                s = g.create_group("signals")
                for k, v in trajectory.signals.items():
                    s.create_dataset(k, data=np.asarray(v), compression="gzip")
                g.create_dataset("seed", data=np.asarray(trajectory.seeds))
                g.create_dataset("t_fail", data=np.asarray(trajectory.t_fail, float))
                g.create_dataset("status", data=[str(x) for x in trajectory.status], dtype=text)
                g.create_dataset("message", data=[str(x) for x in trajectory.message], dtype=text)
                g.attrs["meta"] = json.dumps(trajectory.meta, default=float)
            if "table" in content:
                g = f.create_group("table")
                for col in content["table"].columns:
                    values = content["table"][col]
                    if pd.api.types.is_numeric_dtype(values) and not pd.api.types.is_bool_dtype(values):
                        g.create_dataset(str(col), data=values.to_numpy(float))
                    else:
                        g.create_dataset(str(col), data=values.astype(str).tolist(), dtype=text)

    return atomic_write(Path(path), write)
