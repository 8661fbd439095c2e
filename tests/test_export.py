"""Export to .mat and HDF5 (bench.export), read back; two sweeps compared (depthbench-report --compare)."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from scipy.io import loadmat
from test_report import SEEDS, write_job

from bench.export import field_name, save_hdf5, save_mat
from bench.report.cli import main as report_main
from bench.trajectory import Trajectory


def small_trajectory() -> Trajectory:
    t = np.array([0.0, 0.05, 0.1])
    signals = {"z": np.array([[0.0, 0.1, 0.2], [0.0, 0.2, np.nan]]),
               "guidance.alpha_hat": np.array([[0.01, 0.02, 0.03], [0.0, -0.01, np.nan]])}
    return Trajectory(t, signals, np.array([0, 1]), np.array(["ok", "diverged"]),
                      ["", "pitch left the envelope"], np.array([np.nan, 0.1]),
                      {"plant": "remus100", "guidance": "proposed", "duration": 0.1,
                       "labels": {"gains": "paper"}, "disturbance_vector": [70.0, 5.0]})


def test_mat_file_loads_back_with_the_same_values(tmp_path):
    traj = small_trajectory()
    table = pd.DataFrame({"signal": ["depth", "pitch"], "metric": ["AAE", "AAE"], "value": [1.5, np.nan]})
    path = save_mat(tmp_path / "runs.mat", trajectory=traj, table=table)
    m = loadmat(path, simplify_cells=True)
    tr = m["trajectory"]
    np.testing.assert_array_equal(tr["t"], [0.0, 0.05, 0.1])
    np.testing.assert_array_equal(tr["z"], traj["z"])  # NaN after divergence kept
    np.testing.assert_array_equal(tr["guidance__alpha_hat"], traj["guidance.alpha_hat"])
    assert list(tr["status"]) == ["ok", "diverged"] and tr["message"][1] == "pitch left the envelope"
    assert tr["meta"]["plant"] == "remus100" and tr["meta"]["labels"] == '{"gains": "paper"}'
    np.testing.assert_array_equal(tr["meta"]["disturbance_vector"], [70.0, 5.0])
    assert list(m["table"]["metric"]) == ["AAE", "AAE"]
    np.testing.assert_array_equal(m["table"]["value"], [1.5, np.nan])


def test_field_names_are_valid_matlab_identifiers():
    assert field_name("guidance.alpha_hat") == "guidance__alpha_hat"
    assert field_name("proposed + pd") == "proposed_pd"
    assert field_name("depth AAE [cm]") == "depth_AAE_cm_"
    assert field_name("2nd") == "x2nd" and len(field_name("a" * 80)) == 63


def test_a_pivoted_table_exports_its_index_as_columns(tmp_path):
    wide = pd.DataFrame({"proposed + pd": [1.0, 2.0]},
                        index=pd.MultiIndex.from_tuples([("depth", "AAE"), ("depth", "SDE")],
                                                        names=["signal", "metric"]))
    m = loadmat(save_mat(tmp_path / "w.mat", table=wide), simplify_cells=True)["table"]
    assert list(m["metric"]) == ["AAE", "SDE"] and list(m["proposed_pd"]) == [1.0, 2.0]


def test_hdf5_holds_the_same_content(tmp_path):
    h5py = pytest.importorskip("h5py")
    traj = small_trajectory()
    path = save_hdf5(tmp_path / "runs.h5", trajectory=traj, table=pd.DataFrame({"x": [1.0], "s": ["a"]}))
    with h5py.File(path) as f:
        alpha = f["trajectory/signals/guidance.alpha_hat"][()]
        np.testing.assert_array_equal(alpha, traj["guidance.alpha_hat"])
        assert [s.decode() for s in f["trajectory/status"][()]] == ["ok", "diverged"]
        assert f["table/s"][0].decode() == "a" and f["table/x"][0] == 1.0


def test_nothing_to_export_is_an_error(tmp_path):
    with pytest.raises(ValueError, match="nothing to export"):
        save_mat(tmp_path / "x.mat")


def test_compare_pairs_matching_rows_seed_by_seed(tmp_path, capsys):
    a, b = tmp_path / "A", tmp_path / "B"
    write_job(a / "0", "proposed", "proposed", 30.0)
    write_job(a / "1", "alos", "adrc", 5.0)
    write_job(b / "0", "proposed", "proposed", 32.0)  # each seed's index k is 2 (1 + k/10) higher
    write_job(b / "1", "proposed", "pd", 40.0)  # no partner in A
    assert report_main([str(a), str(b), "--compare", "--out", str(tmp_path / "cmp")]) == 0
    diff = pd.read_csv(tmp_path / "cmp" / "compare.csv")
    assert set(zip(diff.guidance, diff.controller)) == {("proposed", "proposed")}
    aae = diff[diff["index"] == "depth AAE [cm]"].iloc[0]
    assert aae["B - A mean"] == pytest.approx(2.0) and aae["B - A std"] == pytest.approx(0.0)
    assert aae["pairs"] == SEEDS and aae["B lower"] == 0
    sde = diff[diff["index"] == "depth SDE [cm]"].iloc[0]
    assert sde["B - A mean"] == pytest.approx(2.2)
    page = (tmp_path / "cmp" / "compare.md").read_text()
    assert "A row guidance=alos, controller=adrc" in page and "B row guidance=proposed, controller=pd" in page
    stacked = pd.read_csv(tmp_path / "cmp" / "stacked.csv")
    assert stacked.columns[0] == "sweep" and set(stacked["sweep"]) == {"A", "B"}


def test_compare_needs_two_folders(tmp_path, capsys):
    with pytest.raises(SystemExit) as exc:
        report_main([str(tmp_path), "--compare"])
    assert exc.value.code == 2 and "exactly two folders" in capsys.readouterr().err
