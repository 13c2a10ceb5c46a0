"""The main job: evaluate the shipped policies against the baselines on a few seeds with the paper's
protocol, and write one report (``python -m explore_rl.cli.demo [--trials 5] [--out outputs/demo]``)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ..evaluation.protocol import TrialSpec, horizon_for, policy_options, run_protocol
from ..evaluation.report import build_report
from . import CONF_DIR

BASELINES = ("nearest_frontier", "random", "em", "oracle_greedy")


def main(argv: list[str] | None = None) -> None:
    """Entry point."""
    ap = argparse.ArgumentParser(prog="python -m explore_rl.cli.demo", description=__doc__.split("\n")[0])
    ap.add_argument("--trials", type=int, default=5)
    ap.add_argument("--map-size", type=float, default=40.0)
    ap.add_argument("--workers", type=int, default=None)
    ap.add_argument("--out", type=Path, default=Path("outputs/demo"))
    ap.add_argument("--policies", type=Path, nargs="*", default=None,
                    help="policy files (default: every policies/*/policy.pt)")
    args = ap.parse_args(argv)
    if args.trials < 1 or args.map_size <= 0:
        ap.error("--trials must be >= 1 and --map-size > 0")
    policies = args.policies
    if policies is None:
        policies = sorted((Path(CONF_DIR).parent / "policies").glob("*/policy.pt"))
    missing = [p for p in policies if not p.is_file()]
    if missing:
        print(f"error: policy file {missing[0]} does not exist", file=sys.stderr)
        sys.exit(2)
    horizon = horizon_for(args.map_size)
    specs = [TrialSpec(m, args.map_size, s, horizon) for m in BASELINES for s in range(args.trials)]
    options = {p: policy_options(p) for p in policies}  # hashes each policy file once
    specs += [TrialSpec(p.parent.name, args.map_size, s, horizon, options[p], {}, "policy")
              for p in policies for s in range(args.trials)]
    print(f"{len(BASELINES)} baselines + {len(policies)} policies × {args.trials} seeds on {args.map_size:g} m maps")
    trials = run_protocol(specs, args.out, args.workers, resume=True)
    paths = build_report(trials, args.out)
    print(paths["summary_md"].read_text())
    for k, p in paths.items():
        print(f"{k}: {p}")


if __name__ == "__main__":
    main()
