# Issue 8's 200-episode sweep: the default case study (the random fall of the mug) under the
# paper's global decision and the two fixed-sensor baselines, every policy on the same draws.
# Its global rows 0-99 are the episodes of default_acceptance.yaml (same seed, same draws).
# Run: kitchensim sweep assets/sweeps/default_policies.yaml --jobs 2 --out out/policies
name: default_policies
scenario: ../scenarios/default.yaml
episodes: 200
seed: 7
policies: [global, head-only, hand-only]
