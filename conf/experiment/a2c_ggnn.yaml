# @package _global_
# A2C + GG-NN, CPU budget. The critic scores every frontier, Q(G, f) (the paper's V(G) = max_f Q(G, f) family;
# algo.critic=state is the reference code's graph-level V), and the actor learns on all valid frontiers of each
# state; each 100-decision batch is used for 4 passes of 50-decision minibatches; the 5 node features are embedded
# (Linear + ReLU) instead of zero-padded. With the graph-level critic the greedy policy stayed at nearest-frontier
# level (README, "The paper's comparison").
defaults:
  - override /algo: a2c
  - override /model: ggnn
model: {hidden: 64, layers: 3, normalise_features: true, edge_weight: inverse, encode_inputs: true}
collector: {total_frames: 30000, frames_per_batch: 100}
algo: {gamma: 0.7, critic: frontier, update_epochs: 4, minibatch_size: 50, entropy_coeff: 0.01, critic_coeff: 0.5}
exploration: {p_init: 0.0, p_end: 0.0}
optim: {lr: 3.0e-4}
eval: {interval: 5000}
checkpoint: {interval: 2000}
