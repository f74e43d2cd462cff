# The default scenario: the case study's pick and place (01) while a white mug falls from the
# cupboard onto the far end of the counter at a random time and place. The listener hears it
# (TA), the head turns to the sound and searches; the mug is not the task's object, so nothing
# is found (T3), the search widens once and the primary task resumes.
name: default
description: the kitchen case study with a randomised fall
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
  head_left: {width_px: 320, height_px: 240, rate_hz: 10}
  head_right: {width_px: 320, height_px: 240, rate_hz: 10}
  palm: {rate_hz: 15}
