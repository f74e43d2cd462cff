# Robustness of the default case study to when and where the mug falls, comparing the paper's
# decision (global, local) with the fixed-sensor baselines on the same draws (paired).
# Run: kitchensim sweep assets/sweeps/default_robustness.yaml --jobs 2 --out out/sweep
name: default_robustness
scenario: ../scenarios/default.yaml
episodes: 100
seed: 1
policies: [global, local, head-only, hand-only]
parameters:
  disturbances[0].drop.time: {uniform: [0.5, 8.0]}
  disturbances[0].drop.pose.xyz[0]: {uniform: [0.9, 1.15]}
  disturbances[0].drop.pose.xyz[1]: {uniform: [0.3, 0.8]}
  disturbances[0].drop.pose.xyz[2]: {normal: {mean: 1.3, stddev: 0.1, min: 1.1, max: 1.6}}
