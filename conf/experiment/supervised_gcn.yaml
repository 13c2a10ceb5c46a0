# @package _global_
# Supervised + GCN (Chen et al. ISRR 2019): imitate the EM planner's choice, binary labels.
defaults:
  - override /algo: supervised
  - override /model: gcn
collector: {total_frames: 6000}
algo: {epochs: 20, batch_size: 64}
optim: {lr: 1.0e-3}
