# The assembly task (assets/tasks/assembly.yaml) under random cell-camera faults
# (assets/scenarios/assembly_cell_faults.yaml): the global decision against the local one on
# the same draws (paired). Run: kitchensim sweep assets/sweeps/assembly.yaml --jobs 2 --out out/assembly
name: assembly
scenario: ../scenarios/assembly_cell_faults.yaml
episodes: 40
seed: 5
policies: [global, local]
