# @package _global_
# DQN + GCN, CPU budget (learns within about an hour on 2 cores).
defaults:
  - override /algo: dqn
  - override /model: gcn
  - override /exploration: mc_dropout
collector: {total_frames: 60000, frames_per_batch: 8}
exploration: {annealing_steps: 40000, hold_steps: 1000}
algo: {target_update_interval: 1500, init_random_frames: 1000}
optim: {lr: 3.0e-4}
