# Training: python -m explore_rl.train experiment=dqn_gcn   (CPU defaults; *_paper = reference values)
# Groups mirror the dataclass schemas of explore_rl/algos/config.py (unknown keys / wrong types fail).
defaults:
  - train_schema
  - env: default
  - model: gcn
  - algo: dqn
  - exploration: mc_dropout
  - collector: default
  - buffer: default
  - optim: default
  - logger: default
  - checkpoint: default
  - eval: default
  - _self_
  - optional experiment: null

seed: 0
run_dir: runs/${algo.name}_${model.backbone}_seed${seed}

hydra:
  run:
    dir: ${run_dir}
  sweep:
    dir: runs/multirun
    subdir: ${algo.name}_${model.backbone}_seed${seed}
  job:
    chdir: false
