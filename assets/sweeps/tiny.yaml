# The first sweep to run: 6 draws of the quick case study (cameras at 160 x 120) under the
# paper's global decision and the palm-camera-only baseline, on the same draws (12 episodes,
# under a minute at --jobs 2). The can's start varies across A and the mug falls at a random
# time: success per bin of each (success_*.png) and the task's times (time_distribution.png).
# Run: kitchensim sweep assets/sweeps/tiny.yaml --jobs 2 --out out/sweep
#      scripts/plot-sweep out/sweep
name: tiny
scenario: ../scenarios/quick_case_study.yaml
episodes: 6
seed: 7
policies: [global, hand-only]
parameters:
  task.start.xyz[1]: {uniform: [0.0, 0.16]}
  disturbances[0].drop.time: {uniform: [1.0, 3.0]}
