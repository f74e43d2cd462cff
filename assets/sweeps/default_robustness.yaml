# Robustness of the default scenario to when, where and how the mug falls and to how far
# the light dims. Run: kitchensim sweep assets/sweeps/default_robustness.yaml --jobs 2 --out out/sweep
# (Until the case study lands the only policy is `none`; it will compare global, local,
# head-only and hand-only here.)
name: default_robustness
scenario: ../scenarios/default.yaml
episodes: 200
seed: 1
policies: [none]
parameters:
  disturbances[0].drop.time: {uniform: [0.5, 3.0]}
  disturbances[0].drop.pose.xyz[2]: {normal: {mean: 1.25, stddev: 0.1, min: 1.0, max: 1.5}}
  disturbances[0].drop.pose.xyz[0]: {uniform: [0.25, 0.55]}
  disturbances[0].drop.pose.rpy_deg[1]: {choice: [0, 45, 90]}
  disturbances[2].light.keyframes[1].level: {log_uniform: [0.05, 1.0]}
