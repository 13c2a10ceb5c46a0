# @package _global_
# DQN + ggnn, CPU budget.
defaults:
  - override /algo: dqn
  - override /model: ggnn
  - override /exploration: mc_dropout
collector: {total_frames: 60000, frames_per_batch: 8}
exploration: {annealing_steps: 40000, hold_steps: 1000}
algo: {target_update_interval: 1500, init_random_frames: 1000}
optim: {lr: 3.0e-4}
