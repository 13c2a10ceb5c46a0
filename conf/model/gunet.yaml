defaults:
  - model_schema
  - _self_
backbone: gunet
hidden: 64
layers: 3
