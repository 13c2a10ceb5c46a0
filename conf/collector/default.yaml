defaults:
  - collector_schema
  - _self_
