# @package _global_
# A2C + GG-NN, CPU budget.
defaults:
  - override /algo: a2c
  - override /model: ggnn
collector: {total_frames: 60000, frames_per_batch: 40}
exploration: {p_init: 0.0, p_end: 0.0}
optim: {lr: 3.0e-4}
