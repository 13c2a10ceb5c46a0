defaults:
  - model_schema
  - _self_
backbone: ggnn
hidden: 64
layers: 3
