# A sweep that runs in seconds: 12 short episodes on a grid of two durations.
# Run: kitchensim sweep assets/sweeps/tiny.yaml --jobs 2 --out out/tiny
name: tiny
scenario: ../scenarios/default.yaml
episodes: 12
seed: 7
policies: [none]
parameters:
  duration_s: {grid: [0.5, 1.0]}
  disturbances[0].drop.pose.xyz[2]: {uniform: [1.1, 1.4]}
  disturbances[0].drop.time: {uniform: [0.1, 0.5]}
