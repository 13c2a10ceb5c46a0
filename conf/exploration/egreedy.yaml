defaults:
  - exploration_schema
  - _self_
kind: egreedy
p_init: 1.0
p_end: 0.05
