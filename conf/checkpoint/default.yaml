defaults:
  - checkpoint_schema
  - _self_
