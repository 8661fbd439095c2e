"""Figures in the style of Qu et al. (2025) Fig. 3: the layers against time."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from bench.results import atomic_write  # noqa: E402
from bench.trajectory import Trajectory  # noqa: E402

PANELS = (
    ("depth (m)", "z"),
    ("pitch (deg)", "theta"),
    ("elevator (deg)", "delta_s"),
    ("alpha_hat (deg)", "guidance.alpha_hat"),
    ("D_hat (deg)", "controller.D_hat"),
)


def _panel_data(traj: Trajectory, key: str) -> np.ndarray | None:
    if key not in traj.signals:
        return None
    v = traj.signals[key]
    return v if key == "z" else np.degrees(v)


def plot_runs(
    trajs: Sequence[Trajectory], labels: Sequence[str], path: str | Path, title: str = ""
) -> Path:
    """Fig. 3-style figure: depth, pitch with its reference, elevator, alpha_hat, D_hat.

    One colour per trajectory: its first seed drawn solid, the other seeds
    thin.  Panels whose signal a method lacks (e.g. ``alpha_hat`` for LOS) are
    left empty for it.
    """
    fig, axes = plt.subplots(len(PANELS), 1, figsize=(8, 11), sharex=True)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i, (traj, label) in enumerate(zip(trajs, labels)):
        c = colours[i % len(colours)]
        for ax, (ylabel, key) in zip(axes, PANELS):
            data = _panel_data(traj, key)
            if data is None:
                continue
            for b in range(1, data.shape[0]):
                ax.plot(traj.t, data[b], color=c, lw=0.4, alpha=0.35)
            ax.plot(traj.t, data[0], color=c, lw=1.3, label=label if key == "z" else None)
            if key == "z" and i == 0:
                ax.plot(traj.t, traj["z_ref"][0], "k--", lw=1.0, label="reference")
            if key == "theta":
                ax.plot(traj.t, np.degrees(traj["theta_ref"][0]), color=c, ls=":", lw=1.0)
            if key == "guidance.alpha_hat" and i == 0:
                ax.plot(traj.t, np.degrees(traj["alpha"][0]), "k:", lw=0.8, label="true alpha")
            ax.set_ylabel(ylabel)
    axes[0].invert_yaxis()
    axes[0].legend(loc="best", fontsize=8)
    axes[3].legend(loc="best", fontsize=8)
    axes[1].set_title("pitch (solid) and its reference theta_G (dotted)", fontsize=9)
    axes[-1].set_xlabel("time (s)")
    info = trajs[0].info
    start = info.duration - info.final_window
    for ax in axes:
        ax.axvspan(start, info.duration, color="0.92", zorder=0)
        ax.grid(alpha=0.3)
    fig.suptitle(title or f"{info.plant}: {info.scenario} "
                 "(shaded: scoring window)", fontsize=10)
    fig.tight_layout()
    out = atomic_write(path, lambda p: fig.savefig(p, dpi=110, format="png"))
    plt.close(fig)
    return out
