"""Figures of trajectories in the style of Qu et al. (2025) Fig. 3: the layers against time.

:func:`plot` returns a :class:`matplotlib.figure.Figure` (a notebook shows it
inline; nothing is written); :func:`plot_runs` saves the same figure to a
file (the run's ``figure.png`` and the sweep's ``sweep_figure.png``).  The
figure is not made through :mod:`matplotlib.pyplot`, so it neither changes the
backend nor stays open in pyplot's list of figures (a notebook shows it once).

Colours are the report's method colours (:func:`bench.colours.method_colour`);
variants of one method (a sweep over ``tf``) get shades of it and other line
styles.  Only panels some trajectory has a signal for are drawn (a LOS run has
no ``alpha_hat``, ``log=metrics`` keeps no estimates), and trajectories of
different plants go into side-by-side columns.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from bench.colours import STYLES, method_colour, variant_colour
from bench.results import atomic_write
from bench.trajectory import Trajectory

PANELS = (
    ("depth (m)", "z"),
    ("pitch (deg)", "theta"),
    ("elevator (deg)", "delta_s"),
    ("alpha_hat (deg)", "guidance.alpha_hat"),
    ("D_hat (deg)", "controller.D_hat"),
)
MAX_SEED_LINES = 20
"""Up to this many seeds each is drawn as a thin line; with more, their min-max band is shaded."""
SMOOTH_ABOVE = 2
"""With more trajectories than this in a column, the elevator panel shows a 1 s moving mean."""
METHOD_KEYS = ("guidance", "controller", "plant", "table2", "experiment")
"""Group choices a label leaves out (the method and plant are named otherwise, a table row by its
method); a parameter of them (``guidance.tf=6``) stays."""
_ITEM = re.compile(r",(?=[+~]?[\w./@-]+=)")


def method_label(meta: dict) -> str:
    """``guidance + controller`` of a trajectory's ``meta`` (names only, without their parameters)."""
    return f"{_name(meta, 'guidance')} + {_name(meta, 'controller')}"


def _name(meta: dict, key: str) -> str:
    """A method's registered name: ``meta`` may hold ``alos[lookahead=1.8,...]`` for a tuned one."""
    return str(meta.get(key, "?")).split("[")[0]


def job_labels(metas: Sequence[dict]) -> list[str]:
    """Readable legend labels for trajectories of a sweep: the method, then what else differs.

    Each job's override string (``meta["job"]``, e.g.
    ``+table2=row1_proposed_proposed,gains=tuned``) is split into items; items
    naming the method or plant (:data:`METHOD_KEYS`) and items every job shares
    are left out, the rest are appended by their last key part
    (``proposed + proposed (gains=tuned)``).
    """
    items = [_items(m.get("job", "")) for m in metas]
    shared = set.intersection(*(set(i.items()) for i in items)) if items else set()
    labels = []
    for meta, its in zip(metas, items):
        extra = [f"{k.split('.')[-1]}={v}" for k, v in its.items() if (k, v) not in shared
                 and k.lstrip("+~") not in METHOD_KEYS]
        labels.append(method_label(meta) + (f" ({', '.join(extra)})" if extra else ""))
    return labels


def _items(override_dirname: str) -> dict[str, str]:
    if not override_dirname or override_dirname == "default":
        return {}
    pairs = (item.split("=", 1) for item in _ITEM.split(override_dirname) if "=" in item)
    return {k: v for k, v in pairs}


def _panel_data(traj: Trajectory, key: str) -> np.ndarray | None:
    if key not in traj.signals:
        return None
    v = np.asarray(traj.signals[key], dtype=float)
    return v if key == "z" else np.degrees(v)


def _moving_mean(t: np.ndarray, v: np.ndarray, window: float = 1.0) -> np.ndarray:
    n = max(int(round(window / float(np.median(np.diff(t))))), 1) if t.size > 1 else 1
    kernel = np.ones(n)
    return np.convolve(v, kernel, "same") / np.convolve(np.ones_like(v), kernel, "same")


def _styles(trajs: Sequence[Trajectory]) -> list[tuple[tuple[float, float, float], str]]:
    methods = [(_name(t.meta, "guidance"), _name(t.meta, "controller"), t.meta.get("plant", ""))
               for t in trajs]
    seen: dict[tuple, int] = {}
    out = []
    for m in methods:
        n = seen[m] = seen.get(m, -1) + 1
        out.append((variant_colour(method_colour(m[0], m[1]), n, methods.count(m)), STYLES[n % len(STYLES)]))
    return out


def _draw(ax, traj: Trajectory, key: str, colour, style: str, smooth: bool) -> bool:
    data = _panel_data(traj, key)
    if data is None:
        return False
    t = traj.t
    if key == "delta_s" and smooth:
        ax.plot(t, _moving_mean(t, data[0]), color=colour, ls=style, lw=0.9)
        return True
    if data.shape[0] > MAX_SEED_LINES:
        ax.fill_between(t, np.nanmin(data, axis=0), np.nanmax(data, axis=0), color=colour, alpha=0.25, lw=0)
    else:
        for b in range(1, data.shape[0]):
            ax.plot(t, data[b], color=colour, ls=style, lw=0.4, alpha=0.35)
    ax.plot(t, data[0], color=colour, ls=style, lw=1.2)
    if key == "theta" and "theta_ref" in traj.signals:
        ax.plot(t, np.degrees(traj["theta_ref"][0]), color=colour, ls=":", lw=0.8)
    return True


def _references(ax, traj: Trajectory, key: str) -> None:
    if key == "z" and "z_ref" in traj.signals:
        ax.plot(traj.t, traj["z_ref"][0], "k--", lw=1.0, label="depth reference")
    if key == "guidance.alpha_hat" and "alpha" in traj.signals:
        ax.plot(traj.t, np.degrees(traj["alpha"][0]), "k:", lw=0.8, label="true alpha")


def plot(trajs: Trajectory | Sequence[Trajectory], labels: Sequence[str] | None = None,
         title: str = "") -> Figure:
    """Fig. 3-style figure of one or more trajectories: depth, pitch, elevator and the estimates.

    Parameters
    ----------
    trajs : Trajectory or sequence of Trajectory
        What :func:`bench.run` or :func:`bench.simulate` returned (all seeds
        are drawn: seed 0 solid, the others thin, or as a min-max band above
        :data:`MAX_SEED_LINES` seeds).
    labels : sequence of str, optional
        Legend labels; by default ``guidance + controller`` plus what else
        differs between the trajectories (:func:`job_labels`).
    title : str, optional
        The figure title; by default the plant(s) and scenario.

    Returns
    -------
    matplotlib.figure.Figure
        Shown inline by a notebook; ``fig.savefig(path)`` writes it.
    """
    _notebook_display()
    trajs = [trajs] if isinstance(trajs, Trajectory) else list(trajs)
    if not trajs:
        raise ValueError("plot: no trajectories given")
    labels = list(labels) if labels is not None else job_labels([t.meta for t in trajs])
    panels = [(y, k) for y, k in PANELS if any(k in t.signals for t in trajs)]
    if not panels:
        raise ValueError("plot: the trajectories hold no signals to draw (log=none keeps none)")
    plants = list(dict.fromkeys(t.meta.get("plant", "") for t in trajs))
    fig = Figure(figsize=(4.2 * len(plants) + 1.0, 2.0 * len(panels) + 1.4), layout="constrained")
    axes = fig.subplots(len(panels), len(plants), sharex="col", squeeze=False)
    handles: dict[str, object] = {}
    for col, plant in enumerate(plants):
        mine = [i for i, t in enumerate(trajs) if t.meta.get("plant", "") == plant]
        styles = _styles([trajs[i] for i in mine])
        for (colour, style), i in zip(styles, mine):
            for row, (_, key) in enumerate(panels):
                if _draw(axes[row, col], trajs[i], key, colour, style, len(mine) > SMOOTH_ABOVE):
                    handles.setdefault(labels[i], axes[row, col].lines[-1])
        _decorate(axes[:, col], trajs[mine[0]], panels, len(mine) > SMOOTH_ABOVE, plant, len(plants) > 1)
        for ax in axes[:, col]:
            for line in ax.get_lines():
                if line.get_label().startswith(("depth reference", "true alpha")):
                    handles.setdefault(line.get_label(), line)
    ncol = max(1, min(2 * len(plants), (len(handles) + 3) // 4))
    fig.legend(list(handles.values()), list(handles.keys()), loc="outside lower center", ncol=ncol,
               fontsize=7, frameon=False)
    meta = trajs[0].meta
    fig.suptitle(title or f"{', '.join(plants)}: {meta.get('scenario', '')} (shaded: scoring window)",
                 fontsize=10)
    return fig


def _decorate(axes, traj: Trajectory, panels, smooth: bool, plant: str, name_plant: bool) -> None:
    for ax, (ylabel, key) in zip(axes, panels):
        _references(ax, traj, key)
        ax.set_ylabel(f"{ylabel}\n1 s moving mean" if key == "delta_s" and smooth else ylabel)
        duration, window = traj.meta.get("duration"), traj.meta.get("final_window")
        if duration is not None and window is not None:
            ax.axvspan(duration - window, duration, color="0.92", zorder=0)
        ax.grid(alpha=0.3)
    if panels[0][1] == "z":
        axes[0].invert_yaxis()
    keys = [k for _, k in panels]
    if "theta" in keys and keys.index("theta") > 0:
        axes[keys.index("theta")].set_title("pitch (solid) and its reference theta_G (dotted)", fontsize=9)
    if name_plant:
        axes[0].set_title(plant, fontsize=10)
    axes[-1].set_xlabel("time (s)")


def _notebook_display() -> None:
    """In an IPython kernel without a figure formatter yet, register the PNG one (as ``%matplotlib
    inline`` does), so the returned Figure shows inline; elsewhere, and when set already, nothing."""
    import sys

    if "IPython" not in sys.modules:
        return
    from IPython import get_ipython

    shell = get_ipython()
    if shell is None or not hasattr(shell, "kernel"):
        return
    if Figure not in shell.display_formatter.formatters["image/png"].type_printers:
        from IPython.core.pylabtools import select_figure_formats

        select_figure_formats(shell, {"png"})


def plot_runs(trajs: Sequence[Trajectory], labels: Sequence[str] | None, path: str | Path,
              title: str = "") -> Path:
    """Save :func:`plot` of ``trajs`` to ``path`` (PNG, written atomically); return the path."""
    fig = plot(trajs, labels, title)
    return atomic_write(path, lambda p: fig.savefig(p, dpi=110, format="png"))
