defaults:
  - exploration_schema
  - _self_
kind: mc_dropout
p_init: 0.9
p_end: 0.0
