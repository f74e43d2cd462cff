# The default case study (the pick and place while a white mug falls at a random time and
# place) with every camera at 160 x 120: a quarter of the default's rays, about twice as fast,
# for the first sweep a user runs (assets/sweeps/tiny.yaml).
name: quick_case_study
description: the kitchen case study with a randomised fall, cameras at 160 x 120
scene: ../scenes/kitchen.yaml
seed: 1
duration_s: 40
task:
  file: ../tasks/case_study.yaml
  object: green_can
  start: {xyz: [0.72, 0.08, 0.961]}
  place: [0.72, -0.22]
disturbances:
  - drop:
      node: white_mug
      time: {uniform: [1.0, 3.0]}
      pose: {xyz: [{uniform: [0.9, 1.1]}, {uniform: [0.4, 0.7]}, {uniform: [1.2, 1.4]}], rpy_deg: [0, {uniform: [0, 90]}, 0]}
cameras:
  head_left: {width_px: 160, height_px: 120, rate_hz: 10}
  head_right: {width_px: 160, height_px: 120, rate_hz: 10}
  palm: {width_px: 160, height_px: 120, rate_hz: 15}
