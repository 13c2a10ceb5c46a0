# The paper's evaluation protocol for one planner on one map size.
#   python -m explore_rl.evaluate planner=em env.map_size=60 trials=10
#   python -m explore_rl.evaluate -m planner=nearest_frontier,random,em,oracle_greedy env.map_size=40,60
#   python -m explore_rl.evaluate planner=policy checkpoint=policies/dqn_gcn/policy.pt name=dqn_gcn
# Results go to a stable folder per planner and size, so a rerun resumes (skips finished trials).
planner: nearest_frontier       # nearest_frontier | random | em | oracle_greedy | policy
planner_options: {}             # e.g. {mode: simulate} for oracle_greedy, {uncertainty_cells: all} for em,
                                #   {sample: true} for an actor-critic policy (draws from π instead of argmax)
checkpoint: null                # planner=policy: a policy.pt written by `python -m explore_rl.train`
name: ${planner}                # the method's name in tables and plots (set it for policies: name=dqn_gcn)
env:
  map_size: 40
  horizon: null                 # env steps; null = the paper's 400/1200/2400/4500 for 40/60/80/100 m
trials: 50                      # seeds first_seed .. first_seed + trials - 1, identical across methods
first_seed: 0
workers: null                   # worker processes; null = all cores
resume: true
progress: true
explorer: {}                    # any simulator override, e.g. {sensor: {max_range: 5.0}}
hydra:
  run:
    dir: outputs/evaluate/${name}_${env.map_size}m
  sweep:
    dir: outputs/evaluate
    subdir: ${name}_${env.map_size}m
  job:
    chdir: false
