defaults:
  - algo_schema
  - _self_
name: dqn
