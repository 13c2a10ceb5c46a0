defaults:
  - env_schema
  - _self_
explorer:
  world: {map_size: 40}
  reward: {mode: predict}
max_nodes: 1024
max_edges: 4096
