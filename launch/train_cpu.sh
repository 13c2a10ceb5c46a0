#!/usr/bin/env bash
# The three shipped policies with the repository's CPU configs (40 m maps), each then evaluated on the
# paper's protocol (50 trials at 40 m). Policies land in runs/<experiment>/policy.pt.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PY:-.venv/bin/python}
for exp in dqn_gcn a2c_ggnn supervised_gcn; do
  "$PY" -m explore_rl.train experiment=$exp run_dir=runs/$exp logger.progress=false "$@"
  "$PY" -m explore_rl.evaluate planner=policy checkpoint=runs/$exp/policy.pt name=$exp trials=50 progress=false
done
