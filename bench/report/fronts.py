"""Report of the tracking-effort fronts: figures, matched-effort Table 2, hypervolume, dominance, box edges.

``python -m bench.report.fronts [--fronts conf/gains/fronts] [--out results/reference/fronts]``
reads the frozen fronts (data only, nothing is simulated) and writes, per
plant, ``fronts_<plant>.png`` and the tables ``matched_effort``,
``hypervolume``, ``dominance`` and ``edges`` (CSV, and Markdown for
``docs/tuning.md``).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from bench.results import atomic_write, write_table, write_text
from bench.tune.edges import edge_rows
from bench.tune.matched import PLANTS, load_fronts, matched_effort_table, paper_table
from bench.tune.pareto import coverage, dominated_by_front, hypervolume
from bench.tune.selection import F1, F2, FRONTS_DIR, MATCHED_EFFORTS

OUT = Path("results/reference/fronts")
"""Where the committed report of the fronts lives (relative to the working directory)."""

TABLE2_PAIRS = (("proposed", "proposed"), ("proposed", "pd"), ("alos", "tsmc"), ("alos", "adrc"))
"""The paper's Table 2 pairs (the rows of the Markdown matched-effort table)."""

Fronts = dict[tuple[str, str, str], dict[str, Any]]


def _tuning_points(front: dict[str, Any]) -> np.ndarray:
    return np.array([[p["tuning"][F1], p["tuning"][F2]] for p in front["points"]], float).reshape(-1, 2)


def _eval_points(front: dict[str, Any]) -> np.ndarray:
    return np.array([[p["evaluation"]["depth_aae_cm"] or np.nan, p["evaluation"]["slew_deg_s"] or np.nan]
                     for p in front["points"]], float).reshape(-1, 2)


def _seed_points(front: dict[str, Any]) -> np.ndarray:
    """``(seeds, points, 2)`` evaluation depth AAE and slew rate of every front point per seed."""
    a = np.array([[np.nan if x is None else x for x in p["evaluation"]["seeds_depth_aae_cm"]]
                  for p in front["points"]], float)
    s = np.array([[np.nan if x is None else x for x in p["evaluation"]["seeds_slew_deg_s"]]
                  for p in front["points"]], float)
    return np.stack([a.T, s.T], axis=-1)


def _paper(front: dict[str, Any], kind: str) -> np.ndarray:
    p = front["paper"]
    if kind == "tuning":
        return np.array([p["tuning"][F1], p["tuning"][F2]], float)
    ev = p["evaluation"]
    return np.array([ev["depth_aae_cm"] or np.nan, ev["slew_deg_s"] or np.nan], float)


def hypervolume_table(fronts: Fronts) -> pd.DataFrame:
    """Per pair: hypervolume (% of the reference box) per restart and per evaluation seed; paper dominance."""
    rows = []
    for (plant, g, c), f in fronts.items():
        hv_restarts = np.array([r["hypervolume"] for r in f["restarts"]], float)
        seeds = _seed_points(f) if f["points"] else np.empty((0, 0, 2))
        hv_seeds = np.array([hypervolume(s) for s in seeds], float)
        tp, ep = _tuning_points(f), _eval_points(f)
        paper_t, paper_e = _paper(f, "tuning"), _paper(f, "evaluation")
        rows.append({
            "plant": plant, "guidance": g, "controller": c, "points": len(f["points"]),
            "hv_tuning": hypervolume(tp), "hv_restart_min": hv_restarts.min(),
            "hv_restart_mean": hv_restarts.mean(), "hv_restart_max": hv_restarts.max(),
            "hv_eval_mean": hv_seeds.mean() if len(hv_seeds) else np.nan,
            "hv_eval_lo": np.percentile(hv_seeds, 2.5) if len(hv_seeds) else np.nan,
            "hv_eval_hi": np.percentile(hv_seeds, 97.5) if len(hv_seeds) else np.nan,
            "paper_f1": paper_t[0], "paper_f2": paper_t[1],
            "paper_violation": f["paper"]["tuning"]["violation"],
            "paper_dominated_by_tuning": (dominated_by_front(paper_t, tp) if np.isfinite(paper_t).all()
                                          else None),
            "paper_dominated_by_eval": (dominated_by_front(paper_e, ep) if np.isfinite(paper_e).all()
                                        else None),
        })
    return pd.DataFrame(rows)  # the reference box is 10 cm x 10 deg/s = 100: areas are % of it


def dominance_table(fronts: Fronts) -> pd.DataFrame:
    """Per pair: share of its front (tuning objectives) dominated by the other pairs' fronts of its plant."""
    rows = []
    for (plant, g, c), f in fronts.items():
        mine = _tuning_points(f)
        others = {k: _tuning_points(v) for k, v in fronts.items() if k[0] == plant and k != (plant, g, c)}
        union = np.concatenate([*others.values(), np.empty((0, 2))])
        best = max(others, key=lambda k: coverage(others[k], mine), default=None) if len(mine) else None
        rows.append({"plant": plant, "guidance": g, "controller": c,
                     "dominated_share": coverage(union, mine) if len(mine) else np.nan,
                     "most_dominating_pair": f"{best[1]}-{best[2]}" if best else "",
                     "its_share": coverage(others[best], mine) if best else np.nan})
    return pd.DataFrame(rows)


def edges_table(fronts: Fronts) -> pd.DataFrame:
    """Every parameter at a box edge on a front: how many points, at which selection levels, the decision."""
    rows = [{"plant": plant, "guidance": g, "controller": c, **row}
            for (plant, g, c), f in fronts.items() for row in edge_rows(f, g, c)]
    return pd.DataFrame(rows)


def timing_table(fronts: Fronts) -> pd.DataFrame:
    """Per pair: the search's wall time, the time simulating (search and evaluation), the budget, the date."""
    rows = []
    for (plant, g, c), f in fronts.items():
        p = f["provenance"]
        rows.append({"plant": plant, "guidance": g, "controller": c, "budget": p["budget_simulations"],
                     "search_wall_s": p["wall_seconds"], "sim_s": p["simulation_seconds"], "date": p["date"],
                     "command": p["command"]})
    return pd.DataFrame(rows)


def timing_markdown(t: pd.DataFrame) -> str:
    """One line: how many fronts, their median and range of wall time, and the share simulating."""
    return (f"{len(t)} fronts, budget {int(t.budget.iloc[0])} simulations each: search wall time per pair "
            f"median {t.search_wall_s.median():.0f} s, from {t.search_wall_s.min():.0f} s to "
            f"{t.search_wall_s.max():.0f} s, {t.search_wall_s.sum():.0f} s in all; time simulating, search "
            f"and evaluation together, {t.sim_s.sum():.0f} s (the evaluation's wall time is not recorded "
            "apart, so the two are not a share).")


def status_markdown(fronts: Fronts) -> str:
    """Which matrix pairs have a front on each plant, and which use the labelled single-cost fallback."""
    from bench.tune.driver import matrix_pairs

    lines = []
    for plant in PLANTS:
        have = [f"{g}-{c}" for g, c in matrix_pairs() if (plant, g, c) in fronts]
        missing = [f"{g}-{c}" for g, c in matrix_pairs() if (plant, g, c) not in fronts]
        lines.append(f"- **{plant}**: fronts for {len(have)} of {len(have) + len(missing)} pairs"
                     + (f"; no front yet (gains=tuned uses the labelled single-cost fallback): "
                        f"{', '.join(missing)}" if missing else "") + ".")
    return "\n".join(lines)


def _pm(mean: Any, std: Any, digits: int = 3) -> str:
    if mean is None or not np.isfinite(mean):
        return "diverged"
    return f"{mean:.{digits}g} ± {std:.2g}" if std is not None and np.isfinite(std) else f"{mean:.{digits}g}"


MATCHED_COLUMNS = (("depth_aae_cm", "depth AAE [cm]"), ("depth_sde_cm", "depth SDE [cm]"),
                   ("depth_mae_cm", "depth MAE [cm]"), ("pitch_aae_deg", "pitch AAE [deg]"),
                   ("elevator_iaci_deg_s", "elevator IACI [deg s]"),
                   ("elevator_sdci_deg", "elevator SDCI [deg]"),
                   ("slew_deg_s", "slew rate [deg/s]"))
"""Evaluation columns of the Markdown matched-effort table, with their headers."""


def matched_markdown(table: pd.DataFrame, paper: pd.DataFrame, plant: str,
                     pairs: tuple[tuple[str, str], ...] = TABLE2_PAIRS) -> str:
    """Table 2 at matched effort on one plant: the paper row and one row per level for every pair."""
    head = " | ".join(h for _, h in MATCHED_COLUMNS)
    lines = [f"| pair | gains | tuning slew [deg/s] | {head} | converges |",
             "|---|---|---|" + "---|" * len(MATCHED_COLUMNS) + "---|"]
    for g, c in pairs:
        sub = [("paper", paper[(paper.plant == plant) & (paper.guidance == g) & (paper.controller == c)])]
        for lvl in sorted(table.effort_level.unique()):
            t = table[(table.plant == plant) & (table.guidance == g) & (table.controller == c)
                      & (table.effort_level == lvl)]
            met = t.empty or bool(t.level_met.iloc[0])
            sub.append((f"<= {lvl:g} deg/s" + ("" if met else " (not met)"), t))
        for label, t in sub:
            if t.empty:
                lines.append(f"| {g}-{c} | {label} | no front |" + " |" * (len(MATCHED_COLUMNS) + 1))
                continue
            r = t.iloc[0]
            cells = " | ".join(_pm(r[k], r.get(f"{k}_std")) for k, _ in MATCHED_COLUMNS)
            lines.append(f"| {g}-{c} | {label} | {r[F2]:.3g} | {cells} | {int(r.converges)}/10 |")
    return "\n".join(lines)


def hypervolume_markdown(hv: pd.DataFrame, dom: pd.DataFrame) -> str:
    """Hypervolume with its intervals, the paper set's dominance and the cross-pair dominance, per pair."""
    merged = hv.merge(dom, on=["plant", "guidance", "controller"])
    lines = ["| plant | pair | points | HV tuning [%] | HV per restart [%] (min / mean / max) | "
             "HV evaluation [%] (mean, 95 % of seeds) | paper set: tuning (f1, f2) | paper dominated by "
             "(tuning / evaluation) | front dominated by other pairs | most by |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in merged.itertuples():
        paper = ("diverged" if not np.isfinite(r.paper_f1) else f"{r.paper_f1:.3g} cm, {r.paper_f2:.3g} deg/s"
                 + (" (oscillates)" if r.paper_violation else ""))
        dom_t = "-" if r.paper_dominated_by_tuning is None or pd.isna(r.paper_dominated_by_tuning) else \
            f"{int(r.paper_dominated_by_tuning)}"
        dom_e = "-" if r.paper_dominated_by_eval is None or pd.isna(r.paper_dominated_by_eval) else \
            f"{int(r.paper_dominated_by_eval)}"
        lines.append(f"| {r.plant} | {r.guidance}-{r.controller} | {r.points} | {r.hv_tuning:.2f} | "
                     f"{r.hv_restart_min:.2f} / {r.hv_restart_mean:.2f} / {r.hv_restart_max:.2f} | "
                     f"{r.hv_eval_mean:.2f} [{r.hv_eval_lo:.2f}, {r.hv_eval_hi:.2f}] | {paper} | "
                     f"{dom_t} / {dom_e} points | {100 * r.dominated_share:.0f} % | "
                     f"{r.most_dominating_pair} ({100 * r.its_share:.0f} %) |")
    return "\n".join(lines)


def edges_markdown(edges: pd.DataFrame) -> str:
    """Parameters at a box edge on a front, with the rule's decision where a selected set is at it."""
    lines = ["| plant | pair | parameter | edge | points at edge | selected sets at it (levels) | decision |",
             "|---|---|---|---|---|---|---|"]
    for r in edges.itertuples():
        decision = (f"{r.decision}" + (f" to {r.new_edge:g}" if r.decision == "widen" else "")
                    + f": {r.reason}") if r.decision else "-"
        lines.append(f"| {r.plant} | {r.guidance}-{r.controller} | `{r.parameter}` | "
                     f"{r.edge} ({r.box_edge:g}) | "
                     f"{r.points_at_edge}/{r.points} | {r.selected_at_levels or '-'} | {decision} |")
    return "\n".join(lines)


def plot_fronts(fronts: Fronts, plant: str, path: Path) -> None:
    """One figure per plant: every pair's front (tuning, top; evaluation, bottom) with its paper point."""
    from matplotlib import colormaps
    from matplotlib.figure import Figure

    keys = [k for k in fronts if k[0] == plant]
    guidance = list(dict.fromkeys(k[1] for k in keys))
    controllers = list(dict.fromkeys(k[2] for k in keys))
    colours = dict(zip(controllers, colormaps["tab10"].colors, strict=False))
    fig = Figure(figsize=(4.2 * len(guidance), 7.6))
    axes = fig.subplots(2, len(guidance), squeeze=False, sharex=True, sharey=True)
    for col, g in enumerate(guidance):
        for row, kind in enumerate(("tuning", "evaluation")):
            ax = axes[row][col]
            for c in controllers:
                f = fronts.get((plant, g, c))
                if f is None:
                    continue
                pts = _tuning_points(f) if kind == "tuning" else _eval_points(f)
                order = np.argsort(pts[:, 1])
                ax.plot(pts[order, 1], pts[order, 0], "-o", ms=2.5, lw=1, color=colours[c], label=c)
                paper = _paper(f, kind)
                if np.isfinite(paper).all():
                    ax.plot(paper[1], paper[0], "X", ms=9, mec="k", color=colours[c])
            for lvl in MATCHED_EFFORTS:
                ax.axvline(lvl, color="k", lw=0.6, ls=":")
            ax.set(xscale="log", yscale="log", title=f"{g} guidance, {kind}")
            ax.grid(True, which="both", alpha=0.25)
        axes[1][col].set_xlabel("elevator mean slew rate (deg/s)")
    axes[0][0].set_ylabel("tuning set: depth AAE over [35, 100) s (cm)")
    axes[1][0].set_ylabel("evaluation: depth AAE, final 60 s (cm)")
    from matplotlib.lines import Line2D

    handles = [Line2D([], [], color=colours[c], marker="o", ms=3, label=c) for c in controllers]
    handles.append(Line2D([], [], color="grey", marker="X", ms=8, mec="k", ls="", label="paper set"))
    fig.legend(handles=handles, loc="upper center", ncol=len(handles), fontsize=8, title="controller",
               title_fontsize=8, bbox_to_anchor=(0.5, 0.955))
    fig.suptitle(f"{plant}: tracking-effort fronts of every pair (dotted: effort levels 1, 3, 10 deg/s)")
    fig.tight_layout(rect=(0, 0, 1, 0.9))
    atomic_write(path, lambda p: fig.savefig(p, format="png", dpi=100))


def write_report(root: Path = FRONTS_DIR, out: Path = OUT, figures: bool = True) -> dict[str, str]:
    """Write the figures (unless ``figures=False``) and tables of every front under ``root`` to ``out``;
    returns the Markdown tables."""
    fronts = load_fronts(root)
    if not fronts:
        raise ValueError(f"no fronts under {root} (compute them with depthbench-tune --fronts)")
    matched = pd.concat([matched_effort_table(lvl, fronts) for lvl in MATCHED_EFFORTS],
                        ignore_index=True)
    paper = paper_table(fronts)
    hv, dom, edges = hypervolume_table(fronts), dominance_table(fronts), edges_table(fronts)
    timing = timing_table(fronts)
    for name, table in (("matched_effort", matched), ("paper_sets", paper), ("hypervolume", hv),
                        ("dominance", dom), ("edges", edges), ("timing", timing)):
        write_table(table, out / name)
    md = {f"matched_{p}": matched_markdown(matched, paper, p) for p in PLANTS if (matched.plant == p).any()}
    md["hypervolume"] = hypervolume_markdown(hv, dom)
    md["edges"] = edges_markdown(edges) if len(edges) else "No parameter of any front is at a box edge."
    md["timing"] = timing_markdown(timing)
    md["status"] = status_markdown(fronts)
    for name, text in md.items():
        write_text(out / f"{name}.md", text + "\n")
    for plant in PLANTS if figures else ():
        if any(k[0] == plant for k in fronts):
            plot_fronts(fronts, plant, out / f"fronts_{plant}.png")
    return md


def update_docs(path: Path, md: dict[str, str]) -> list[str]:
    """Replace the text between ``<!-- fronts:NAME -->`` and ``<!-- /fronts:NAME -->`` by ``md[NAME]``.

    Returns the names replaced; a marker pair without a table is left as it is.
    """
    import re

    text = Path(path).read_text(encoding="utf-8")
    done = []
    for name, table in md.items():
        pattern = re.compile(rf"(<!-- fronts:{name} -->\n)(?:.*?\n)?(<!-- /fronts:{name} -->)", re.S)
        text, n = pattern.subn(lambda m, t=table: m.group(1) + t + "\n" + m.group(2), text)
        if n:
            done.append(name)
    write_text(path, text)
    return done


def main(argv: list[str] | None = None) -> int:
    """``python -m bench.report.fronts``: write the report of the committed (or given) fronts."""
    parser = argparse.ArgumentParser(prog="python -m bench.report.fronts", description=__doc__.split("\n")[0])
    parser.add_argument("--fronts", type=Path, default=FRONTS_DIR, help="root folder of the fronts")
    parser.add_argument("--out", type=Path, default=OUT, help="folder of the figures and tables")
    parser.add_argument("--docs", type=Path, default=None,
                        help="also put the tables between the <!-- fronts:NAME --> markers of this file")
    args = parser.parse_args(argv)
    try:
        md = write_report(args.fronts, args.out)
        if args.docs is not None:
            print("updated in", args.docs, ":", ", ".join(update_docs(args.docs, md)))
    except (ValueError, OSError) as err:
        print(f"bench.report.fronts: {err}", file=sys.stderr)
        return 2
    print("\n\n".join(md.values()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
