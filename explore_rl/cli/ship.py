"""``python -m explore_rl.cli.ship RUN_DIR --name NAME [--eval EVAL_DIR ...]``: copy a trained policy and its
config into ``policies/NAME/`` and write its model card (config, commit, wall time, decisions trained,
evaluation results from the given evaluation runs)."""

from __future__ import annotations

import argparse
import json
import shutil
import sys
from pathlib import Path

from ..algos.policy import load_policy
from ..evaluation.summary import summary_markdown
from . import CONF_DIR

POLICIES = Path(CONF_DIR).parent / "policies"


def model_card(name: str, meta: dict, config_text: str, eval_rows: list[dict]) -> str:
    """The Markdown model card."""
    lines = [f"# {name}", "",
             f"- algorithm: `{meta.get('algo')}`; decisions trained: {meta.get('decisions')}; "
             f"updates: {meta.get('updates', '–')}; episodes: {meta.get('episodes', '–')}",
             f"- wall time: {meta.get('wall_s', 'unknown')} s on this project's CPU machine (2 cores, no GPU)",
             f"- commit: `{meta.get('commit', 'unknown')}`" + (f"; {meta['note']}" if meta.get("note") else ""),
             f"- load: `explore_rl.algos.policy.load_policy('policies/{name}/policy.pt')`; evaluate: "
             f"`python -m explore_rl.evaluate planner=policy checkpoint=policies/{name}/policy.pt name={name}`",
             ""]
    if eval_rows:
        lines += ["## Evaluation (the paper's protocol)", "", summary_markdown(eval_rows).split("\n", 4)[-1], ""]
    lines += ["## Training config", "", "```yaml", config_text.strip(), "```", ""]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> None:
    """Entry point."""
    ap = argparse.ArgumentParser(prog="python -m explore_rl.cli.ship", description=__doc__.split("\n")[0])
    ap.add_argument("run", type=Path, help="training run directory (with policy.pt and config.yaml)")
    ap.add_argument("--name", required=True, help="folder name under policies/")
    ap.add_argument("--eval", type=Path, nargs="*", default=[], help="evaluation run directories (summary.json)")
    ap.add_argument("--out", type=Path, default=POLICIES)
    ap.add_argument("--from-checkpoint", action="store_true",
                    help="first write policy.pt from the run's last checkpoint (a run that did not finish)")
    ap.add_argument("--note", default="", help="appended to the model card's note (e.g. how the run ended)")
    args = ap.parse_args(argv)
    try:
        if args.from_checkpoint:
            from ..algos.export import export_policy

            export_policy(args.run)
        _, meta = load_policy(args.run / "policy.pt")
        if args.note:
            meta["note"] = f"{meta['note']}; {args.note}" if meta.get("note") else args.note
        config_text = (args.run / "config.yaml").read_text()
        rows = [r for d in args.eval for r in json.loads((d / "summary.json").read_text())]
    except (FileNotFoundError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        sys.exit(2)
    dest = args.out / args.name
    dest.mkdir(parents=True, exist_ok=True)
    shutil.copy2(args.run / "policy.pt", dest / "policy.pt")
    shutil.copy2(args.run / "config.yaml", dest / "config.yaml")
    (dest / "MODEL_CARD.md").write_text(model_card(args.name, meta, config_text, rows))
    print(f"shipped {dest} ({(dest / 'policy.pt').stat().st_size / 1024:.0f} KiB)")


if __name__ == "__main__":
    main()
