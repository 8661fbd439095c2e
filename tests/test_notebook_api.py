"""Notebook helpers: bench.plot returns a Figure of the panels with data, bench.pivot, summarise's note."""

from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

import bench
from bench.plotting import job_labels
from bench.tables import summary_text
from bench.trajectory import Trajectory


def _traj(guidance: str, signals: tuple[str, ...], job: str = "default",
          plant: str = "remus100") -> Trajectory:
    t = np.linspace(0.0, 10.0, 21)
    data = {k: np.vstack([np.sin(t), np.cos(t)]) for k in signals}
    return Trajectory(t, data, np.array([0, 1]), np.array(["ok", "ok"]), ["", ""], np.full(2, np.nan),
                      {"plant": plant, "guidance": guidance, "controller": "pd", "scenario": "step",
                       "duration": 10.0, "final_window": 5.0, "job": job})


def test_plot_returns_a_figure_with_only_the_panels_that_have_data():
    los = _traj("los", ("z", "z_ref", "theta", "theta_ref", "delta_s"))
    fig = bench.plot(los)
    assert isinstance(fig, Figure)
    assert [ax.get_ylabel() for ax in fig.axes] == ["depth (m)", "pitch (deg)", "elevator (deg)"]
    both = bench.plot([los, _traj("proposed", ("z", "z_ref", "guidance.alpha_hat"))])
    assert [ax.get_ylabel() for ax in both.axes][-1] == "alpha_hat (deg)" and len(both.axes) == 4
    legend = [t.get_text() for t in both.legends[0].get_texts()]
    assert legend[:2] == ["los + pd", "proposed + pd"]


def test_plants_get_columns():
    fig = bench.plot([_traj("los", ("z",), plant="remus100"), _traj("los", ("z",), plant="qu_prototype")])
    assert [ax.get_title() for ax in fig.axes] == ["remus100", "qu_prototype"]


def test_sweep_labels_name_the_method_and_what_else_differs():
    metas = [{"guidance": "proposed[tf=6.8]", "controller": "pd", "job": "+table2=row2,gains=paper,seeds=3"},
             {"guidance": "alos", "controller": "adrc", "job": "+table2=row4,gains=tuned,seeds=3"}]
    assert job_labels(metas) == ["proposed + pd (gains=paper)", "alos + adrc (gains=tuned)"]
    sweep = [{"guidance": "proposed", "controller": "proposed", "job": f"guidance.tf={v}"} for v in (6, 10)]
    assert job_labels(sweep) == ["proposed + proposed (tf=6)", "proposed + proposed (tf=10)"]


def _table(method: tuple[str, str], aae: list[float], settle: list[float]) -> pd.DataFrame:
    rows = []
    for run, (a, s) in enumerate(zip(aae, settle)):
        common = {"run": run, "seed": run, "status": "ok", "plant": "remus100", "guidance": method[0],
                  "controller": method[1]}
        rows += [{**common, "signal": "depth", "metric": "AAE", "unit": "cm", "value": a},
                 {**common, "signal": "depth", "metric": "settling_time", "unit": "s", "value": s}]
    return pd.DataFrame(rows)


def test_pivot_puts_methods_side_by_side():
    table = pd.concat([_table(("proposed", "proposed"), [2.0, 4.0], [np.nan, np.nan]),
                       _table(("alos[gamma=0.1]", "adrc"), [1.0, 1.0], [20.0, np.nan])])
    wide = bench.pivot(table, indices="all")
    assert list(wide.columns) == ["proposed + proposed", "alos + adrc"]
    assert wide.loc[("depth", "AAE", "cm"), "proposed + proposed"] == 3.0
    assert wide.loc[("depth", "settling_time", "s"), "alos + adrc"] == 20.0
    assert np.isnan(wide.loc[("depth", "settling_time", "s"), "proposed + proposed"])
    assert list(bench.pivot(table, stat="std").loc[("depth", "AAE", "cm")]) == [np.sqrt(2.0), 0.0]


def test_summarise_says_never_as_the_command_line_does():
    s = bench.summarise(pd.concat([_table(("p", "p"), [2.0, 4.0], [np.nan, np.nan]),
                                   _table(("a", "a"), [1.0, 1.0], [20.0, np.nan])]),
                        by=["guidance"])
    notes = dict(zip(zip(s.guidance, s.metric), s.note))
    assert notes == {("p", "AAE"): "", ("p", "settling_time"): "never",
                     ("a", "AAE"): "", ("a", "settling_time"): "never in 1 of 2 runs"}
    text = summary_text(s)
    assert list(text.loc[s.metric == "settling_time", "mean"]) == ["never", "20"]
