"""``depthbench-report RESULTS_DIR [RESULTS_DIR ...] [--out DIR]``: rebuild a report from stored results."""

from __future__ import annotations

import argparse
import sys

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
    args = parser.parse_args(argv)
    try:
        out = build_report(args.folders, out=args.out, plots=not args.no_plots)
    except NoResults as exc:
        print(f"depthbench-report: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:  # e.g. --out below a file, or a folder without write permission
        print(f"depthbench-report: cannot write the report: {exc}", file=sys.stderr)
        return 2
    for path in sorted(p for p in out.rglob("*") if p.is_file()):
        print(path)
    print(f"report: {out / 'report.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
