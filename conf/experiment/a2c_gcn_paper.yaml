# @package _global_
# A2C + gcn with the reference hyperparameters (SPEC §7.2): width 1000, lr 1e-5, 40-step returns.
defaults:
  - override /algo: a2c
  - override /model: gcn
model: {hidden: 1000, layers: 2}
collector: {total_frames: 1000000, frames_per_batch: 40}
algo: {gamma: 0.99, value_estimator: nstep, entropy_coeff: 0.01, critic_coeff: 0.25}
exploration: {p_init: 0.0, p_end: 0.0}
optim: {lr: 1.0e-5, grad_clip_value: 0.5, max_grad_norm: 1.0e9}
checkpoint: {interval: 50000}
