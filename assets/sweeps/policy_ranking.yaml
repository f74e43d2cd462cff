# Issue 7's policy ranking: 100 seeds of the case study under random occlusions, camera faults
# and frame drops (assets/scenarios/occlusions_and_faults.yaml), the paper's decision (global,
# local) against the fixed-sensor baselines, every policy on the same draws (paired).
# Run: kitchensim sweep assets/sweeps/policy_ranking.yaml --jobs 2 --out out/ranking
name: policy_ranking
scenario: ../scenarios/occlusions_and_faults.yaml
episodes: 100
seed: 11
policies: [global, local, head-only, hand-only]
