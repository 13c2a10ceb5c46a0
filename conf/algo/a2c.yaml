defaults:
  - algo_schema
  - _self_
name: a2c
value_estimator: nstep
entropy_coeff: 0.01
critic_coeff: 0.25
