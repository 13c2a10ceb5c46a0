# @package _global_
# DQN + gunet with the reference hyperparameters (SPEC §7.1): width 1000, lr 1e-5, 1e6 decisions.
defaults:
  - override /algo: dqn
  - override /model: gunet
  - override /exploration: mc_dropout
model: {hidden: 1000, layers: 3}
collector: {total_frames: 1000000, frames_per_batch: 1}
exploration: {p_init: 0.9, p_end: 0.0, annealing_steps: 1000000, hold_steps: 5000, p_train: 0.5}
algo: {gamma: 0.99, batch_size: 64, target_update_interval: 9000, init_random_frames: 5000, double_dqn: false,
       terminal_on_loop_closure: true}
buffer: {size: 10000}
optim: {lr: 1.0e-5, grad_clip_value: 0.5, max_grad_norm: 1.0e9}
checkpoint: {interval: 50000}
