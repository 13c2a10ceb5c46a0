#!/usr/bin/env bash
# The paper's six RL × GNN combinations with the reference hyperparameters (SPEC §7), three seeds each,
# through Hydra's multirun with the parallel joblib launcher (JOBS processes, default 2).
# 1e6 decisions per run: days on a CPU; pass a smaller budget to try it, e.g.
#   launch/train_paper.sh collector.total_frames=100000
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PY:-.venv/bin/python}
"$PY" -m explore_rl.train -m hydra/launcher=joblib hydra.launcher.n_jobs="${JOBS:-2}" \
  experiment=dqn_gcn_paper,dqn_ggnn_paper,dqn_gunet_paper,a2c_gcn_paper,a2c_ggnn_paper,a2c_gunet_paper \
  seed=0,1,2 "$@"
