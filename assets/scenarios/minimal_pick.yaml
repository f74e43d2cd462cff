# The minimal task (assets/tasks/minimal_pick.yaml) on scenario 01's pick and place: the green
# can from A on the counter to B, 30 cm to the right, with the head's stereo camera alone.
name: minimal_pick
scene: ../scenes/kitchen.yaml
seed: 1
duration_s: 20
task:
  file: ../tasks/minimal_pick.yaml
  object: green_can
  start: {xyz: [0.72, 0.08, 0.961]}
  place: [0.72, -0.22]
cameras:
  head_left: {width_px: 320, height_px: 240, rate_hz: 10}
  head_right: {width_px: 320, height_px: 240, rate_hz: 10}
