"""``python -m explore_rl.report RUN_DIR [RUN_DIR ...] --out DIR``: rebuild tables, summary and plots from
saved trials, merging several runs (e.g. baselines and trained policies) into one comparison."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ..evaluation.report import build_report, merge_runs


def main(argv: list[str] | None = None) -> None:
    """Entry point."""
    ap = argparse.ArgumentParser(prog="python -m explore_rl.report", description=__doc__.split("\n")[0])
    ap.add_argument("runs", type=Path, nargs="+", help="evaluation run directories (each with trials/)")
    ap.add_argument("--out", type=Path, default=None, help="output folder (default: the single run's folder)")
    ap.add_argument("--explored", type=float, default=0.85, help="explored fraction that counts as success")
    args = ap.parse_args(argv)
    if args.out is None and len(args.runs) > 1:
        ap.error("--out is required when merging several runs")
    try:
        trials = merge_runs(args.runs)
        paths = build_report(trials, args.out or args.runs[0], args.explored)
    except (FileNotFoundError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        sys.exit(2)
    print((paths["summary_md"]).read_text())
    for k, p in paths.items():
        print(f"{k}: {p}")


if __name__ == "__main__":
    main()
