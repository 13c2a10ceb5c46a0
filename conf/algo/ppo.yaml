defaults:
  - algo_schema
  - _self_
name: ppo
value_estimator: gae
entropy_coeff: 0.01
critic_coeff: 0.5
normalise_advantage: true
update_epochs: 4
minibatch_size: 50
clip_epsilon: 0.2
