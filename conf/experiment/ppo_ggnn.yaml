# @package _global_
# PPO + GG-NN, CPU budget: the a2c_ggnn parts (actor, critic, GAE) learnt from 4 times per decision.
defaults:
  - override /algo: ppo
  - override /model: ggnn
model: {hidden: 64, layers: 3, normalise_features: true, edge_weight: inverse}
collector: {total_frames: 30000, frames_per_batch: 200}
algo: {gamma: 0.7, gae_lambda: 0.95}
exploration: {p_init: 0.0, p_end: 0.0}
optim: {lr: 3.0e-4}
eval: {interval: 5000}
checkpoint: {interval: 2000}
