# @package _global_
# A2C + Graph U-Net, CPU budget, with the per-frontier critic Q(G, f) of a2c_ggnn (see there and
# algos/frontier_critic.py). 40 m, 50 trials, seeds 0 / 1: 0.549 / 1.14 and 0.574 / 1.48 (landmark error / max loc.
# uncertainty); the graph-level critic (algo.critic=state algo.update_epochs=1 algo.minibatch_size=0
# collector.frames_per_batch=10 algo.value_estimator=gae) collapsed onto the nearest
# frontier: 0.660 / 2.28 (nearest frontier: 0.675 / 2.20).
defaults:
  - override /algo: a2c
  - override /model: gunet
model: {hidden: 64, layers: 3, normalise_features: true, edge_weight: inverse}
collector: {total_frames: 30000, frames_per_batch: 100}
algo: {gamma: 0.7, critic: frontier, update_epochs: 4, minibatch_size: 50, entropy_coeff: 0.01, critic_coeff: 0.5}
exploration: {p_init: 0.0, p_end: 0.0}
optim: {lr: 3.0e-4}
eval: {interval: 5000}
checkpoint: {interval: 2000}
