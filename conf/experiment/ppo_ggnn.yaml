# @package _global_
# PPO + GG-NN, CPU budget: the reference-style actor, graph-level critic V(G) and GAE, each 200-decision batch used
# for 4 passes of 50. It collapses onto the nearest frontier like the graph-level A2C: seed 0, 30 000 decisions
# (821 s), entropy 0.15 nats at the end, 40 m / 50 trials 0.708 / 2.31 (nearest frontier 0.675 / 2.20), the nearest
# frontier in 91 % of its decisions; the per-frontier critic (a2c_ggnn) is what learned.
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
