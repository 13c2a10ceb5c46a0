#!/usr/bin/env bash
# The learned half of the paper's comparison: every shipped policy (policies/*/policy.pt; trained on 40 m)
# on the protocol at all four sizes (50 trials at 40 m, TRIALS_LARGE at 60/80/100 m), then one report
# with the baselines (run launch/baselines.sh first): outputs/evaluate/comparison/.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PY:-.venv/bin/python}
for policy in policies/*/policy.pt; do
  name=$(basename "$(dirname "$policy")")
  "$PY" -m explore_rl.evaluate planner=policy checkpoint="$policy" name="$name" env.map_size=40 \
    trials="${TRIALS_40:-50}" progress=false
  "$PY" -m explore_rl.evaluate -m planner=policy checkpoint="$policy" name="$name" env.map_size=60,80,100 \
    trials="${TRIALS_LARGE:-10}" progress=false
done
"$PY" -m explore_rl.report outputs/evaluate/*_*m --out outputs/evaluate/comparison
