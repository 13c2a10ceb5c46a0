# @package _global_
# PPO + GG-NN, CPU budget: the reference-style actor, graph-level critic V(G) and GAE, each 200-decision batch used
# for 4 passes of 50. Two runs collapsed onto the nearest frontier like the graph-level A2C (entropy 0.24-0.3 nats,
# nearest-frontier average reward at 6k and 13k decisions, then stopped); the per-frontier critic (a2c_ggnn) learned.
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
