# 05: T2 of the case study (Fig. 8): another similar object fell. While the robot carries the
# green can to B, a second can like it drops onto the counter beside A. The listener hears it
# (TA), the head turns to the sound and the stereo camera finds a can there while the hand still
# holds the first: another object fell, within reach (T2). The robot finishes placing the first
# can at B, then takes on the fallen one (next_object): localise, approach, grasp, transport, and
# put it down 10 cm beside the first (place_step).
name: 05_other_object_fell
description: TA then T2 (another object fell), finish placing, then pick and place it too
scene: ../scenes/kitchen_two_cans.yaml
seed: 1
duration_s: 40
task:
  file: ../tasks/case_study.yaml
  object: green_can
  start: {xyz: [0.72, 0.08, 0.961]}
  place: [0.72, -0.22]
  place_step: [0.0, -0.15]
  carry_height_m: 0.26   # the second can is carried over the first
disturbances:
  - spawn:
      node: spare_green_can
      time: 6.4
      pose: {xyz: [0.86, 0.02, 0.98]}
cameras:
  head_left: {width_px: 320, height_px: 240, rate_hz: 10}
  head_right: {width_px: 320, height_px: 240, rate_hz: 10}
  palm: {rate_hz: 15}
