defaults:
  - algo_schema
  - _self_
name: supervised
label_planner: em
epochs: 20
batch_size: 64
