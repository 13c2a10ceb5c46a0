# One seeded exploration episode with the nearest-frontier rule (the main job until policies ship).
# Any simulator field can be overridden, e.g. `explorer.world.map_size=60 seed=3`.
seed: 0
max_decisions: 1000
plot: true
explorer:
  world:
    map_size: 40
  reward:
    mode: none        # predict | simulate | none; with a mode, the chosen candidate's reward is printed
  track_step_metrics: true
hydra:
  run:
    dir: outputs/episode/${now:%Y-%m-%d_%H-%M-%S}
  job:
    chdir: false
