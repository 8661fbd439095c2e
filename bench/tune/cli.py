"""``depthbench-tune``: tune one guidance x controller pair, or every pair of the matrix.

Examples::

    depthbench-tune --plant remus100 --guidance alos --controller adrc
    depthbench-tune --all                  # every matrix pair on both plants (docs/tuning.md)
    depthbench-tune --study                # the honesty checks of docs/tuning.md

Each pair is tuned with the same cost (:mod:`bench.tune.cost`), budget and
optimiser (:mod:`bench.tune.search`) on the tuning scenario, and frozen in
``<out>/<plant>/<guidance>-<controller>.yaml``.

Tuning writes only where asked: by default the sets, tables and figures go
to ``results/tuning/`` (ignored by git), so nothing git tracks changes;
``--write`` regenerates the committed ones (``conf/gains/tuned/`` and
``results/reference/tuning/``); ``--no-write`` (one pair) writes nothing at
all.  Explicit ``--out`` and ``--figures`` win over both defaults.
"""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Sequence
from pathlib import Path

import pandas as pd

from bench.gains import TUNED_DIR
from bench.registry import CONTROLLERS, GUIDANCE, Registry
from bench.results import write_table
from bench.tune.search import (
    GENERATIONS,
    POPULATION,
    TUNING_SCENARIO,
    TUNING_SEEDS,
    Problem,
    TuneResult,
    tune,
)
from bench.tune.space import BOXES

PLANTS = ("remus100", "qu_prototype")
"""The plants of the committed sets."""

FIGURES = Path("results/reference/tuning")
"""Where ``--write`` puts the committed tables and figures (relative to the working directory)."""

SCRATCH = Path("results/tuning")
"""Where tuning writes without ``--write``: ``gains/`` (sets) and the tables and figures (git-ignored)."""


def matrix_names(registry: Registry) -> list[str]:
    """The registry's matrix plug-ins that have search boxes (:data:`bench.tune.space.BOXES`).

    An installed plug-in without boxes in that documented table (such as the example package) is
    left out: it can be run with ``gains=paper`` but has no tuned set.
    """
    group = "guidance" if registry is GUIDANCE else "controller"
    return [n for n in registry.matrix_names() if (group, n) in BOXES]


def matrix_pairs() -> list[tuple[str, str]]:
    """Every guidance x closed-loop controller pair of the matrix."""
    return [(g, c) for g in matrix_names(GUIDANCE) for c in matrix_names(CONTROLLERS)]


def _bar(total: int, desc: str, leave: bool = True):
    """A tqdm bar on a terminal, nothing otherwise."""
    from tqdm import tqdm

    return tqdm(total=total, desc=desc, leave=leave, disable=not sys.stderr.isatty(), file=sys.stderr)


def tune_pair(plant: str, guidance: str, controller: str, seed: int = 0, population: int = POPULATION,
              generations: int = GENERATIONS, leave: bool = True) -> TuneResult:
    """Tune one pair on the tuning scenario with a progress bar."""
    problem = Problem.from_config(plant, guidance, controller, TUNING_SCENARIO)
    with _bar(generations, f"{plant} {guidance}-{controller} seed {seed}", leave) as bar:
        def progress(_generation: int, best: float) -> None:
            bar.update(1)
            bar.set_postfix(best=f"{best:.4f}", sims=problem.sims)

        return tune(problem, seed=seed, population=population, generations=generations, progress=progress)


def history_frame(result: TuneResult, plant: str, guidance: str, controller: str) -> pd.DataFrame:
    """Best cost after every generation, with the best parameters (one row per generation)."""
    p = result.problem
    rows = []
    for sims, best, u in p.snapshots:
        row = {"plant": plant, "guidance": guidance, "controller": controller, "seed": result.seed,
               "sims": sims, "budget_fraction": sims / p.snapshots[-1][0], "best_cost": best}
        for name, box, ui in zip(p.names, p.boxes, u, strict=True):
            row[name] = float(box.value(ui))
        rows.append(row)
    return pd.DataFrame(rows)


def plot_convergence(history: pd.DataFrame, path: Path, title: str) -> None:
    """Best cost against simulations spent, one line per pair and seed, one panel per guidance law."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from bench.results import atomic_write

    groups = list(dict.fromkeys(history["guidance"]))
    fig, axes = plt.subplots(1, len(groups), figsize=(4.2 * len(groups), 3.6), squeeze=False, sharey=True)
    for ax, g in zip(axes[0], groups, strict=True):
        sub = history[history["guidance"] == g]
        for (c, s), line in sub.groupby(["controller", "seed"], sort=False):
            ax.plot(line["sims"], line["best_cost"], label=f"{c}" + (f" (seed {s})" if s else ""))
        ax.set_yscale("log")
        ax.set_title(f"guidance {g}")
        ax.set_xlabel("closed-loop simulations spent")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    axes[0][0].set_ylabel("best cost so far (m)")
    fig.suptitle(title)
    fig.tight_layout()
    atomic_write(path, lambda p: fig.savefig(p, format="png", dpi=110))
    plt.close(fig)


def run_all(plants: Sequence[str], out: Path, figures: Path, population: int, generations: int,
            command: str) -> None:
    """Tune and freeze every matrix pair on every plant; write the histories and convergence plots."""
    from bench.tune.frozen import write_set

    pairs = matrix_pairs()
    start = time.perf_counter()
    sim_seconds = 0.0
    histories, summary = [], []
    with _bar(len(pairs) * len(plants), "pairs") as outer:
        for plant in plants:
            for g, c in pairs:
                result = tune_pair(plant, g, c, population=population, generations=generations, leave=False)
                path, final = write_set(result, plant, g, c, command, root=out)
                sim_seconds += result.problem.sim_seconds  # the re-scoring of the rounded set too
                histories.append(history_frame(result, plant, g, c))
                summary.append({"plant": plant, "guidance": g, "controller": c,
                                "paper_cost": result.paper_cost, "final_cost": final,
                                "sims": result.sims, "wall_s": result.wall_seconds,
                                "sim_s": result.sim_seconds})
                outer.update(1)
                print(f"{plant} {g}-{c}: cost {result.paper_cost:.4f} (paper) -> {final:.4f} (tuned), "
                      f"{result.sims} sims, {result.wall_seconds:.1f} s -> {path}", flush=True)
    wall = time.perf_counter() - start
    history = pd.concat(histories, ignore_index=True)
    write_table(history, figures / "history")
    write_table(pd.DataFrame(summary), figures / "summary")
    for plant in plants:
        plot_convergence(history[history["plant"] == plant], figures / f"convergence_{plant}.png",
                         f"{plant}: best tuning cost against simulations spent (optimiser seed 0)")
    budget = population * generations * len(TUNING_SEEDS)
    print(f"\n{len(summary)} sets in {wall:.0f} s wall time, {sim_seconds:.0f} s simulating "
          f"({100 * sim_seconds / wall:.0f} %); budget {budget} simulations per pair")


def output_folders(parser: argparse.ArgumentParser, args: argparse.Namespace) -> bool:
    """Resolve ``--out`` and ``--figures`` from ``--write`` (in place); ``False`` (told) if one is unusable.

    Checked before minutes of tuning: a folder below a file is refused, and
    ``--no-write`` is for one pair only (the other modes exist to write tables).
    """
    if args.no_write and (args.all or args.study or args.compare):
        parser.error("--no-write tunes one pair only (--all, --study and --compare write tables)")
    args.out = args.out or (TUNED_DIR if args.write else SCRATCH / "gains")
    args.figures = args.figures or (FIGURES if args.write else SCRATCH)
    for flag, folder in (("--out", args.out), ("--figures", args.figures)):
        blocker = next((p for p in (folder, *folder.parents) if p.exists()), None)
        if blocker is not None and not blocker.is_dir():
            print(f"depthbench-tune: {flag} {folder}: {blocker} is a file, not a folder", file=sys.stderr)
            return False
    return True


def main(argv: list[str] | None = None) -> int:
    """Console-script entry point."""
    parser = argparse.ArgumentParser(prog="depthbench-tune", description=__doc__.split("\n")[0])
    parser.add_argument("--plant", default="remus100")
    parser.add_argument("--guidance", default=None)
    parser.add_argument("--controller", default=None)
    parser.add_argument("--all", action="store_true", help="tune every matrix pair on both plants")
    parser.add_argument("--study", action="store_true",
                        help="honesty checks: over-fitting, optimiser seeds, budget curve (docs/tuning.md)")
    parser.add_argument("--compare", type=Path, metavar="SWEEP_DIR",
                        help="tabulate a gains=paper,tuned sweep folder side by side (docs/tuning.md)")
    parser.add_argument("--seed", type=int, default=0, help="optimiser seed (default 0)")
    parser.add_argument("--population", type=int, default=POPULATION)
    parser.add_argument("--generations", type=int, default=GENERATIONS)
    parser.add_argument("--out", type=Path, default=None,
                        help=f"root folder of the tuned sets (default {SCRATCH / 'gains'}; "
                             f"with --write {TUNED_DIR})")
    parser.add_argument("--figures", type=Path, default=None,
                        help=f"folder of tables and figures (default {SCRATCH}; with --write {FIGURES})")
    writes = parser.add_mutually_exclusive_group()
    writes.add_argument("--write", action="store_true",
                        help="regenerate the committed sets, tables and figures (conf/gains/tuned, "
                             "results/reference/tuning)")
    writes.add_argument("--no-write", action="store_true",
                        help="tune one pair and print the result; write no file at all")
    args = parser.parse_args(argv)
    if not output_folders(parser, args):
        return 2
    command = "depthbench-tune " + " ".join(sys.argv[1:] if argv is None else argv)
    try:
        if args.all:
            run_all(PLANTS, args.out, args.figures, args.population, args.generations, command)
        elif args.compare:
            from bench.tune.study import write_comparison

            print(write_comparison(args.compare, args.figures))
        elif args.study:
            from bench.tune.study import run_study

            run_study(args.figures, args.population, args.generations)
        else:
            if not (args.guidance and args.controller):
                parser.error("give --guidance and --controller (or --all, or --study)")
            GUIDANCE.get(args.guidance)  # unknown names list the valid ones
            CONTROLLERS.get(args.controller)
            result = tune_pair(args.plant, args.guidance, args.controller, seed=args.seed,
                               population=args.population, generations=args.generations)
            share = 100 * result.sim_seconds / result.wall_seconds
            print(f"{args.plant} {args.guidance}-{args.controller}: cost {result.paper_cost:.4f} (paper) -> "
                  f"{result.best_cost:.4f} (tuned) after {result.sims} simulations in "
                  f"{result.wall_seconds:.1f} s ({share:.0f} % simulating)")
            print("best:", result.best_values())
            if args.no_write:
                return 0
            hist = history_frame(result, args.plant, args.guidance, args.controller)
            fig = args.figures / f"convergence_{args.plant}_{args.guidance}-{args.controller}.png"
            plot_convergence(hist, fig, f"{args.plant} {args.guidance}-{args.controller}: best cost")
            print(f"convergence plot: {fig}")
            from bench.tune.frozen import write_set

            path, final = write_set(result, args.plant, args.guidance, args.controller, command,
                                    root=args.out)
            print(f"frozen set (rounded, cost {final:.4f}): {path}"
                  + ("" if args.write else " (gains=tuned reads conf/gains/tuned: --write regenerates it)"))
    except (ValueError, OSError) as err:
        from bench.app import usage_message

        print(f"depthbench-tune: {usage_message(err) or err}", file=sys.stderr)  # Hydra's: one line
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
