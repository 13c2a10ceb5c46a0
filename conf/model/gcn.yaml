defaults:
  - model_schema
  - _self_
backbone: gcn
hidden: 64
layers: 2
