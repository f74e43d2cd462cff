# A sweep that runs in seconds, for machinery rather than results: 12 episodes of 0.5 s and 1 s,
# too short for the task to succeed. scripts/slurm/test-local-cluster shards it across a Slurm
# job array and checks the merge against a local run.
# Run: kitchensim sweep assets/sweeps/smoke.yaml --jobs 2 --out out/smoke
name: smoke
scenario: ../scenarios/default.yaml
episodes: 12
seed: 7
policies: [none]
parameters:
  duration_s: {grid: [0.5, 1.0]}
  disturbances[0].drop.pose.xyz[2]: {uniform: [1.1, 1.4]}
  disturbances[0].drop.time: {uniform: [0.1, 0.5]}
