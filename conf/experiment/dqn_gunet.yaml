# @package _global_
# DQN + gunet, CPU budget (as dqn_gcn).
defaults:
  - override /algo: dqn
  - override /model: gunet
  - override /exploration: mc_dropout
model: {hidden: 64, layers: 3, normalise_features: true, edge_weight: inverse}
collector: {total_frames: 40000, frames_per_batch: 8}
exploration: {p_init: 0.9, p_end: 0.05, annealing_steps: 25000, hold_steps: 1000}
algo: {target_update_interval: 1000, init_random_frames: 1000, updates_per_batch: 2, batch_size: 64}
optim: {lr: 3.0e-4}
eval: {interval: 5000}
checkpoint: {interval: 2000}
