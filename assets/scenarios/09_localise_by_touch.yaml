# 09: localisation by touch. The head's left camera is down from the start, so the stereo pair
# never sees the green can. After 1.5 s without a sighting the decision unit may hand the
# localisation to touch (localise_touch, a = 0.583 against the stereo camera's E = 0 now): the
# open hand goes down over where the can is expected and closes; the fingers stop at the can's
# width, so the can is between the pads. The grasp follows at once, then transport and place as
# in 01 (the palm camera still works).
name: 09_localise_by_touch
description: the stereo camera is down, the object is found by touch
scene: ../scenes/kitchen.yaml
seed: 1
duration_s: 30
task:
  file: ../tasks/case_study.yaml
  object: green_can
  start: {xyz: [0.72, 0.08, 0.961]}
  place: [0.72, -0.22]
cameras:
  head_left: {width_px: 320, height_px: 240, rate_hz: 10}
  head_right: {width_px: 320, height_px: 240, rate_hz: 10}
  palm: {rate_hz: 15}
disturbances:
  - sensor_off: {sensor: head_left, from: 0.0, to: 30.0}
