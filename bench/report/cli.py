"""``depthbench-report RESULTS_DIR [RESULTS_DIR ...] [--out DIR] [--compare] [--export mat,h5]``.

Rebuilds a report from stored results; ``--compare`` compares two sweeps
(:mod:`bench.report.compare`); ``--export`` also writes the report's results
table as ``results.mat`` / ``results.h5`` (:mod:`bench.export`).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from bench.console import quiet_warnings
from bench.report.build import build_report
from bench.report.data import NoResults


def main(argv: list[str] | None = None) -> int:
    """Console-script entry point; exit 2 (one line on stderr) for a folder without readable results
    or an output folder that cannot be written."""
    parser = argparse.ArgumentParser(
        prog="depthbench-report",
        description="Rebuild Table 2-style tables, figures and report.md from stored depthbench "
                    "results (run or sweep folders), without simulating again.")
    parser.add_argument("folders", nargs="+", metavar="RESULTS_DIR", help="run or sweep folder(s)")
    parser.add_argument("--out", help="output folder (default: RESULTS_DIR/report of the first folder)")
    parser.add_argument("--no-plots", action="store_true", help="tables and report page only")
    parser.add_argument("--compare", action="store_true",
                        help="compare exactly two sweeps A B: matched rows, seed-paired differences B - A "
                             "(compare.md, compare.csv, stacked.csv with a sweep column; default --out: "
                             "A/report/compare)")
    parser.add_argument("--robustness", action="store_true",
                        help="robustness report of population jobs (population=robustness: shares stabilised "
                             "and converged in members, ECDF, Mqq x Muw verdict map, ranking flips; "
                             "docs/populations.md); default --out: RESULTS_DIR/report/robustness")
    parser.add_argument("--export", default="", metavar="FORMATS",
                        help="also write the results table as mat, h5 or both (comma-separated): "
                             "results.mat, results.h5 in the output folder")
    parser.add_argument("--open", action="store_true",
                        help="open the report's self-contained HTML page (report.html) in the web browser")
    args = parser.parse_args(argv)
    quiet_warnings()
    formats = [f for f in args.export.split(",") if f]
    if set(formats) - {"mat", "h5"}:
        parser.error(f"--export {args.export}: choose from mat, h5 (comma-separated)")
    if args.compare and len(args.folders) != 2:
        parser.error(f"--compare takes exactly two folders (A B), got {len(args.folders)}")
    try:
        if args.robustness:
            from bench.population.robustness import rows_from_folders, write_report

            try:
                rows = rows_from_folders(args.folders)
            except ValueError as exc:
                raise NoResults(str(exc)) from None
            out = Path(args.out or Path(args.folders[0]) / "report" / "robustness")
            command = "depthbench-report " + " ".join(map(str, args.folders)) + " --robustness"
            write_report(rows, out, command, 0.0)
            print(f"report: {out / 'report.md'}")
            return 0
        if args.compare:
            from bench.report.compare import compare_report

            page = compare_report(args.folders, args.out or Path(args.folders[0]) / "report" / "compare")
            print(f"comparison: {page}")
            return 0
        out = build_report(args.folders, out=args.out, plots=not args.no_plots)
        export_results(out, formats)
    except NoResults as exc:
        print(f"depthbench-report: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:  # e.g. --out below a file, or a folder without write permission
        print(f"depthbench-report: cannot write the report: {exc}", file=sys.stderr)
        return 2
    for path in sorted(p for p in out.rglob("*") if p.is_file()):
        print(path)
    print(f"report: {out / 'report.md'} (one file with its figures: {out / 'report.html'})")
    if args.open:
        import webbrowser

        webbrowser.open((out / "report.html").resolve().as_uri())
    return 0


def export_results(out: Path, formats: list[str]) -> None:
    """Write the report's ``results.parquet`` as ``results.mat`` and/or ``results.h5`` beside it."""
    if not formats:
        return
    import pandas as pd

    from bench import export

    results = pd.read_parquet(out / "results.parquet")
    if "mat" in formats:
        export.save_mat(out / "results.mat", table=results)
    if "h5" in formats:
        export.save_hdf5(out / "results.h5", table=results)


if __name__ == "__main__":
    sys.exit(main())
