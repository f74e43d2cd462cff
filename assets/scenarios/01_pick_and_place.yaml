# 01: the plain pick and place of the case study (sec. 5.2). The robot localises the green can
# on the counter with its head stereo camera, approaches it choosing between the head stereo
# camera and the palm camera every tick by E*a, grasps it with the tactile pads, carries it to B
# and puts it down until the wrist force-torque sensor feels the counter take its weight.
name: 01_pick_and_place
description: plain pick and place from A to B
scene: ../scenes/kitchen.yaml
seed: 1
duration_s: 30
task:
  file: ../tasks/case_study.yaml
  object: green_can
  start: {xyz: [0.72, 0.08, 0.961]}
  place: [0.72, -0.22]
# the case study's camera settings: quarter-VGA stereo at 10 Hz and the palm camera at 15 Hz
# keep a 15 s episode near real time on one core; stereo depth at 0.75 m stays within 1 cm
cameras:
  head_left: {width_px: 320, height_px: 240, rate_hz: 10}
  head_right: {width_px: 320, height_px: 240, rate_hz: 10}
  palm: {rate_hz: 15}
