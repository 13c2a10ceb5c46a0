defaults:
  - buffer_schema
  - _self_
