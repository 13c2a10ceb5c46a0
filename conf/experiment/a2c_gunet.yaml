# @package _global_
# A2C + gunet, CPU budget (normalised inputs; 40-decision rollouts as the reference).
defaults:
  - override /algo: a2c
  - override /model: gunet
model: {hidden: 64, layers: 3, normalise_features: true, edge_weight: inverse}
collector: {total_frames: 30000, frames_per_batch: 10}
algo: {gamma: 0.7, value_estimator: gae, gae_lambda: 0.95, entropy_coeff: 0.01, critic_coeff: 0.5}
exploration: {p_init: 0.0, p_end: 0.0}
optim: {lr: 3.0e-4}
eval: {interval: 5000}
checkpoint: {interval: 2000}
