"""Report figures (PNG and PDF), sized for one column of a paper (3.5 in wide).

One colour per method (guidance + controller), fixed by the registry order
(:func:`bench.colours.method_colour`), so a method keeps its colour in every
figure of every report; rows of one method that differ in another column
(``tf = 6, 10, 13``) get shades of that colour and differ in line style.  Time series
come from each job's ``bands.parquet`` (minimum, median and maximum over
seeds per instant, written by ``bench/app.py``) and ``preview.parquet``
(seed 0); index plots from the report's results table.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import matplotlib
import numpy as np
import pandas as pd
from matplotlib.axes import Axes
from matplotlib.colors import LogNorm
from matplotlib.figure import Figure
from matplotlib.patches import Rectangle

from bench.colours import STYLES, method_colour, variant_colour
from bench.registry import CONTROLLERS, GUIDANCE
from bench.report.data import FORMATS, Job
from bench.report.tables import INDEX_COLUMNS
from bench.results import atomic_write

COLUMN_WIDTH = 3.5
"""Figure width (in): one column of a two-column paper."""
FONT = {"font.size": 7, "axes.labelsize": 7, "axes.titlesize": 7, "legend.fontsize": 6,
        "xtick.labelsize": 6, "ytick.labelsize": 6, "lines.linewidth": 1.0}
def _subplots(nrows: int, ncols: int, figsize: tuple[float, float], **kw) -> tuple[Figure, np.ndarray]:
    """A figure and its grid of axes, made without :mod:`matplotlib.pyplot`.

    The figure is a plain :class:`matplotlib.figure.Figure`: it does not touch the
    backend or pyplot's list of open figures, and is freed when no longer referenced.
    ``kw`` goes to :meth:`matplotlib.figure.Figure.subplots` (``sharex``, ``squeeze``).
    """
    fig = Figure(figsize=figsize)
    return fig, fig.subplots(nrows, ncols, **kw)


def save(fig: Figure, stem: Path, formats: Sequence[str] = FORMATS) -> list[Path]:
    """Write ``stem.<format>`` for each of ``formats`` atomically."""
    return [atomic_write(stem.with_suffix(f".{fmt}"), lambda p, f=fmt: fig.savefig(p, dpi=300, format=f))
            for fmt in formats]


class Row:
    """One report row for plotting: its label, colour, line style and stored signals."""

    def __init__(self, job: Job, values: dict[str, str], keys: Sequence[str], style: str,
                 variant: tuple[int, int] = (0, 1)) -> None:
        self.path = job.path
        self.values = values
        extra = [f"{k.split('.')[-1]}={values[k]}" for k in keys if k not in ("guidance", "controller",
                                                                            "plant")]
        self.label = f"{values['guidance']} + {values['controller']}" + (
            f" ({', '.join(extra)})" if extra else "")
        self.colour = variant_colour(method_colour(values["guidance"], values["controller"]), *variant)
        self.style = style
        self.plant = values.get("plant", "")
        self.meta = job.meta
        self._cache: dict[str, pd.DataFrame | None] = {}

    def bands(self) -> pd.DataFrame | None:
        """The job's per-instant seed spread, or ``None`` when it has none (older or failed jobs)."""
        return self._read("bands.parquet")

    def preview(self) -> pd.DataFrame | None:
        """Seed 0's main signals, or ``None``."""
        return self._read("preview.parquet")

    def _read(self, name: str) -> pd.DataFrame | None:
        if name not in self._cache:
            f = self.path / name
            self._cache[name] = pd.read_parquet(f) if f.exists() else None
        return self._cache[name]


def plot_rows(results: pd.DataFrame, keys: Sequence[str], jobs: Sequence[Job]) -> list[Row]:
    """A :class:`Row` per report row (``jobs[i]`` is row ``i``'s job)."""
    first = results.groupby("row", sort=True).first()
    found = []
    for i, r in first.iterrows():
        values = {k: str(r[f"key:{k}"]) for k in keys}
        values.setdefault("plant", str(r["plant"]))
        found.append((int(i), values, (values["guidance"], values["controller"], values["plant"])))
    total = {m: sum(1 for *_, other in found if other == m) for *_, m in found}
    rows, seen = [], {}
    for i, values, method in found:
        n = seen[method] = seen.get(method, -1) + 1
        rows.append(Row(jobs[i], values, keys, STYLES[n % len(STYLES)], (n, total[method])))
    return rows


def _shade(ax: Axes, meta: dict) -> None:
    if not meta:
        return
    end = meta["duration"]
    ax.axvspan(end - meta["final_window"], end, color="0.9", zorder=0, lw=0)
    onset = meta.get("disturbance_onset")
    if onset is not None and np.isfinite(onset):
        fill = (meta.get("disturbance_vector") or [onset, 0.0])[1]
        ax.axvspan(onset, onset + fill, color="tab:red", alpha=0.15, zorder=0, lw=0)
        ax.axvline(onset, color="tab:red", lw=0.5, alpha=0.6)


TIME_PANELS = (("depth (m)", "z", 1.0), ("pitch (deg)", "theta", np.degrees(1.0)),
               ("elevator (deg)", "delta_s", np.degrees(1.0)))
LAYER_PANELS = TIME_PANELS + (("alpha_hat (deg)", "guidance.alpha_hat", np.degrees(1.0)),
                              ("D_hat (deg)", "controller.D_hat", np.degrees(1.0)))


SMOOTH_ABOVE = 2
"""With more rows than this, the elevator panel shows each row's median as a moving mean, no band:
sensor noise makes the elevator's per-instant spread a band that hides every other row."""
SMOOTH_WINDOW = 1.0
"""The elevator panel's moving-mean window (s), centred."""


def moving_mean(t: pd.Series, v: pd.Series, window: float = SMOOTH_WINDOW) -> np.ndarray:
    """Centred moving mean of ``v`` over ``window`` seconds (fewer samples at the ends)."""
    dt = float(np.median(np.diff(t))) if len(t) > 1 else window
    n = max(int(round(window / dt)), 1)
    return pd.Series(np.asarray(v, float)).rolling(n, center=True, min_periods=1).mean().to_numpy()


def time_figure(rows: Sequence[Row], panels: Sequence[tuple[str, str, float]], title: str,
                stem: Path, formats: Sequence[str] = FORMATS) -> list[Path]:
    """Signals against time, one colour per method: median over seeds, min-max band shaded.

    With more than :data:`SMOOTH_ABOVE` rows the elevator panel shows a
    :data:`SMOOTH_WINDOW` moving mean of each median instead (its label says so).
    """
    rows = [r for r in rows if r.bands() is not None]
    if not rows:
        return []
    with matplotlib.rc_context(FONT):
        fig, axes = _subplots(len(panels), 1, figsize=(COLUMN_WIDTH, 1.2 * len(panels) + 0.9),
                                 sharex=True)
        smooth = len(rows) > SMOOTH_ABOVE
        for r in rows:
            b = r.bands()
            for ax, (_, key, scale) in zip(axes, panels):
                if f"{key}:median" not in b:
                    continue
                median = b[f"{key}:median"] * scale
                if key == "delta_s" and smooth:
                    ax.plot(b["t"], moving_mean(b["t"], median), color=r.colour, ls=r.style, lw=0.8)
                    continue
                ax.fill_between(b["t"], b[f"{key}:min"] * scale, b[f"{key}:max"] * scale,
                                color=r.colour, alpha=0.25, lw=0, rasterized=True)
                ax.plot(b["t"], median, color=r.colour, ls=r.style,
                        lw=0.5 if key == "delta_s" else 1.0, label=r.label if key == "z" else None)
        first = rows[0].bands()
        axes[0].plot(first["t"], first["z_ref:median"], "k--", lw=0.7, label="reference")
        axes[0].invert_yaxis()
        for ax, (ylabel, key, _) in zip(axes, panels):
            smoothed = key == "delta_s" and smooth
            ax.set_ylabel(f"{ylabel}\n{SMOOTH_WINDOW:g} s mean" if smoothed else ylabel)
            _shade(ax, rows[0].meta)
            ax.grid(alpha=0.3, lw=0.4)
        axes[-1].set_xlabel("time (s)")
        axes[0].set_title(title)
        fig.legend(*axes[0].get_legend_handles_labels(), loc="lower center", ncol=2, frameon=False)
        fig.tight_layout(rect=(0, 0.04 + 0.025 * ((len(rows) + 2) // 2), 1, 1))
        return save(fig, stem, formats)


def differentiator_figure(row: Row, stem: Path, formats: Sequence[str] = FORMATS) -> list[Path]:
    """Seed 0: measured and estimated depth error against the truth, and the estimated rate."""
    p = row.preview()
    if p is None or not {"z_meas", "z_e_hat", "z_e_dot_hat"} <= set(p.columns):
        return []
    t = p["t"].to_numpy()
    ze = (p["z"] - p["z_ref"]).to_numpy()
    rate = np.gradient(ze, t)
    with matplotlib.rc_context(FONT):
        fig, axes = _subplots(2, 1, figsize=(COLUMN_WIDTH, 3.6), sharex=True)
        axes[0].plot(t, (p["z_meas"] - p["z"]) * 1000, color="0.6", lw=0.4, label="measured - true")
        axes[0].plot(t, (p["z_e_hat"] - ze) * 1000, color=row.colour, label="estimated - true")
        axes[0].set_ylabel("depth error (mm)")
        axes[1].plot(t, rate, "k", lw=0.7, label="true (derivative of z_e)")
        axes[1].plot(t, p["z_e_dot_hat"], color=row.colour, ls="--", label="estimated")
        axes[1].set_ylabel("depth-error rate (m/s)")
        axes[1].set_xlabel("time (s)")
        fig.suptitle(f"differentiator (seed 0)\n{row.plant}: {row.label}", fontsize=7)
        for ax in axes:
            ax.legend(loc="lower left", bbox_to_anchor=(0, 1.0), ncol=2, frameon=False, borderaxespad=0.1)
            ax.grid(alpha=0.3, lw=0.4)
            _shade(ax, row.meta)
        fig.tight_layout()
        return save(fig, stem, formats)


def heatmaps(table: pd.DataFrame, out: Path, formats: Sequence[str] = FORMATS) -> list[Path]:
    """The matrix experiment: one figure per index, guidance × controller, one panel per plant.

    Cells show the mean over seeds (log colour scale); a cell whose seeds do
    not all converge is hatched and labelled with a dagger.
    """
    sim = table[~table["source"].str.startswith("paper")]
    plants = list(dict.fromkeys(sim["_plant"]))
    guid = [g for g in GUIDANCE.names() if g in set(sim["guidance"])]
    ctrl = [c for c in CONTROLLERS.names() if c in set(sim["controller"])]
    guid += sorted(set(sim["guidance"]) - set(guid))
    ctrl += sorted(set(sim["controller"]) - set(ctrl))
    written: list[Path] = []
    for name, unit in INDEX_COLUMNS:
        with matplotlib.rc_context(FONT):
            fig, axes = _subplots(len(plants), 1, figsize=(COLUMN_WIDTH, 1.6 * len(plants) + 0.6),
                                     squeeze=False)
            values = sim[f"{name} mean"].to_numpy(float)
            pos = values[np.isfinite(values) & (values > 0)]
            norm = LogNorm(pos.min(), pos.max()) if pos.size and pos.min() < pos.max() else None
            for ax, plant in zip(axes[:, 0], plants):
                grid = np.full((len(guid), len(ctrl)), np.nan)
                flag = np.zeros_like(grid, dtype=bool)
                for _, r in sim[sim["_plant"] == plant].iterrows():
                    i, j = guid.index(r["guidance"]), ctrl.index(r["controller"])
                    grid[i, j], flag[i, j] = r[f"{name} mean"], r["flag"]
                im = ax.imshow(np.ma.masked_invalid(grid), cmap="viridis", norm=norm, aspect="auto")
                for i in range(len(guid)):
                    for j in range(len(ctrl)):
                        text = "div." if np.isnan(grid[i, j]) else f"{grid[i, j]:.3g}"
                        if flag[i, j]:
                            ax.add_patch(Rectangle((j - 0.5, i - 0.5), 1, 1, fill=False, hatch="///",
                                                       ec="w", lw=0))
                            text += "†"
                        ax.text(j, i, text, ha="center", va="center", fontsize=5.5, color="k",
                                bbox={"boxstyle": "round,pad=0.1", "fc": "w", "alpha": 0.7, "lw": 0})
                ax.set_xticks(range(len(ctrl)), ctrl)
                ax.set_yticks(range(len(guid)), guid)
                ax.set_ylabel(f"{plant}\nguidance")
                fig.colorbar(im, ax=ax, label=f"{name} [{unit}]")
            axes[-1, 0].set_xlabel("controller")
            axes[0, 0].set_title(f"{name} [{unit}], mean over seeds († / hatched: not all converge)")
            fig.tight_layout()
            written += save(fig, out / f"heatmap_{name.replace(' ', '_')}", formats)
    return written


def is_matrix(table: pd.DataFrame) -> bool:
    """Whether the simulated rows hold every guidance × controller pair (at least 2 × 2) per plant."""
    sim = table[table["source"] != "paper (experiment)"]
    g, c = sim["guidance"].nunique(), sim["controller"].nunique()
    pairs = sim.groupby("_plant")[["guidance", "controller"]].apply(lambda f: len(f.drop_duplicates()))
    return g > 1 and c > 1 and bool((pairs == g * c).all())


def seed_spread(results: pd.DataFrame, rows: Sequence[Row], stem: Path,
                formats: Sequence[str] = FORMATS) -> list[Path]:
    """Every seed's value of each Table 2 index, one strip per row (coloured by method)."""
    from bench.metrics import HEADLINE

    rank = {p: k for k, p in enumerate(dict.fromkeys(r.plant for r in rows))}
    order = sorted(range(len(rows)), key=lambda i: (rank[rows[i].plant], i))
    n = len(rows)
    width = COLUMN_WIDTH if n <= 12 else 2 * COLUMN_WIDTH
    with matplotlib.rc_context(FONT):
        fig, axes = _subplots(4, 2, figsize=(width, 6.5), sharex=True)
        for ax, (signal, metric, unit) in zip(axes.flat, HEADLINE):
            sel = results[(results["signal"] == signal) & (results["metric"] == metric)]
            for x, i in enumerate(order):
                r = rows[i]
                v = sel.loc[sel["row"] == i, "value"].to_numpy(float)
                v = v[np.isfinite(v)]
                jitter = (np.arange(v.size) / max(v.size - 1, 1) - 0.5) * 0.5
                ax.scatter(x + jitter, v, s=4, color=r.colour, marker="o" if r.style == "-" else "^",
                           lw=0)
            ax.set_ylabel(f"{signal} {metric} [{unit}]")
            ax.grid(alpha=0.3, lw=0.4)
        for ax in axes[-1]:
            ax.set_xticks(range(n), [f"{rows[i].label}, {rows[i].plant}" for i in order], rotation=90,
                          fontsize=5)
        fig.suptitle("every seed's index (final window)", fontsize=7)
        fig.tight_layout()
        return save(fig, stem, formats)


def all_figures(results: pd.DataFrame, table: pd.DataFrame, keys: Sequence[str], jobs: Sequence[Job],
                out: Path, formats: Sequence[str] = FORMATS) -> list[Path]:
    """Every figure the rows support: Fig. 4 and Fig. 3 styles, differentiator, heat maps, spread.

    ``table`` is ``summary(results)`` (:mod:`bench.report.tables`), which the report has already built.
    """
    rows = plot_rows(results, keys, jobs)
    written: list[Path] = []
    plants = list(dict.fromkeys(r.plant for r in rows))
    for plant in plants:
        mine = [r for r in rows if r.plant == plant]
        suffix = f"_{plant}" if len(plants) > 1 else ""
        if len(mine) <= 8:
            written += time_figure(mine, TIME_PANELS, f"{plant}: median over seeds, band: min-max",
                                   out / f"fig4_time{suffix}", formats)
            layered = [r for r in mine if (b := r.bands()) is not None and "guidance.alpha_hat:median" in b]
            if layered:
                written += time_figure(layered, LAYER_PANELS, f"{plant}: layers (median, band min-max)",
                                       out / f"fig3_layers{suffix}", formats)
        est = [r for r in mine if (p := r.preview()) is not None and "z_e_dot_hat" in p]
        if est:
            written += differentiator_figure(est[0], out / f"differentiator{suffix}", formats)
    if is_matrix(table):
        written += heatmaps(table, out, formats)
    written += seed_spread(results, rows, out / "seed_spread", formats)
    return written
