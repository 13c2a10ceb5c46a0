#!/usr/bin/env bash
# The baseline half of the paper's comparison: the four non-learning planners at all four map sizes.
# 50 trials on 40 m maps, TRIALS_LARGE (default 10) on 60/80/100 m. Reruns resume finished trials.
# Then one merged report: outputs/evaluate/baselines/{summary.md,curves_*m.png,decision_time.png}.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PY:-.venv/bin/python}
PLANNERS=nearest_frontier,random,em,oracle_greedy
"$PY" -m explore_rl.evaluate -m planner=$PLANNERS env.map_size=40 trials="${TRIALS_40:-50}" progress=false
"$PY" -m explore_rl.evaluate -m planner=$PLANNERS env.map_size=60,80,100 trials="${TRIALS_LARGE:-10}" progress=false
"$PY" -m explore_rl.report outputs/evaluate/*_*m --out outputs/evaluate/baselines
