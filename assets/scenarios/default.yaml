# The default scenario. Until the robot and the case study land this is the kitchen world on
# its own: a mug dropped from a random height next to the counter, the occluder board sliding
# in, the light dimming. (The case study will replace it: see issue 7.)
name: default
description: the default kitchen with a randomised fall
scene: ../scenes/kitchen.yaml
seed: 1
duration_s: 6
disturbances:
  - drop:
      node: white_mug
      time: {uniform: [1.0, 2.0]}
      pose: {xyz: [{uniform: [0.3, 0.5]}, {uniform: [-0.6, -0.3]}, {uniform: [1.1, 1.4]}], rpy_deg: [0, {uniform: [0, 90]}, 0]}
  - move:
      node: occluder_board
      waypoints:
        - {time: 2.0, pose: {xyz: [0.3, -1.6, 1.2]}}
        - {time: 4.0, pose: {xyz: [0.3, -0.2, 1.2]}}
  - light:
      keyframes:
        - {time: 0.0, level: 1.0}
        - {time: 5.0, level: 0.3}
