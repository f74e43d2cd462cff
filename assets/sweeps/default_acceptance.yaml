# Issue 7's acceptance run: the default case study (the random fall of the mug over its
# default ranges) on 100 seeds under the paper's global decision. Success: the can placed
# within 3 cm of B within the time limit.
# Run: kitchensim sweep assets/sweeps/default_acceptance.yaml --jobs 2 --out out/acceptance
name: default_acceptance
scenario: ../scenarios/default.yaml
episodes: 100
seed: 7
policies: [global]
