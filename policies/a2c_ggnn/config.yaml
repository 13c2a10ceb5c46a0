seed: 0
run_dir: runs/a2c_ggnn_fc_enc
env:
  explorer:
    world:
      map_size: 40
    reward:
      mode: predict
  max_nodes: 1024
  max_edges: 4096
model:
  backbone: ggnn
  hidden: 64
  layers: 3
  edge_weight: inverse
  normalise_features: true
  aggr: add
  encode_inputs: true
  value_hidden: 64
algo:
  name: a2c
  gamma: 0.7
  double_dqn: true
  target_update: hard
  target_update_interval: 2000
  tau: 0.005
  terminal_on_loop_closure: true
  batch_size: 64
  updates_per_batch: 1
  init_random_frames: 500
  value_estimator: gae
  gae_lambda: 0.95
  entropy_coeff: 0.01
  entropy_coeff_end: null
  entropy_anneal_frames: 20000
  critic_coeff: 0.5
  normalise_advantage: false
  critic: frontier
  critic_bootstrap: expected
  update_epochs: 4
  minibatch_size: 50
  clip_epsilon: 0.2
  label_planner: em
  epochs: 20
exploration:
  kind: mc_dropout
  p_init: 0.0
  p_end: 0.0
  annealing_steps: 20000
  hold_steps: 500
  p_train: 0.0
collector:
  frames_per_batch: 100
  total_frames: 30000
  workers: 1
buffer:
  size: 10000
  save_with_checkpoint: false
optim:
  lr: 0.0003
  grad_clip_value: 0.5
  max_grad_norm: 10.0
logger:
  log_interval: 100
  avg_window: 1000
  progress: false
checkpoint:
  interval: 2000
  resume: false
eval:
  interval: 5000
  seeds:
  - 1000
  - 1001
  - 1002
