# 07: T4 of the case study (Fig. 8): the fallen object is out of reach. During the approach a
# second can like the task's falls onto the far corner of the counter, beyond the arm's reach.
# The listener hears it (TA), the head turns to the sound and the stereo camera finds a can
# where the sound came from, farther from the shoulder than the arm reaches (0.95 m): T4, the
# robot reports it (report_unreachable) and the primary task resumes and completes.
name: 07_out_of_reach
description: TA then T4 (the fallen object is out of reach), report and resume
scene: ../scenes/kitchen_two_cans.yaml
seed: 1
duration_s: 40
task:
  file: ../tasks/case_study.yaml
  object: green_can
  start: {xyz: [0.72, 0.08, 0.961]}
  place: [0.72, -0.22]
disturbances:
  - spawn:
      node: spare_green_can
      time: 1.5
      pose: {xyz: [1.15, 0.22, 1.0]}
cameras:
  head_left: {width_px: 320, height_px: 240, rate_hz: 10}
  head_right: {width_px: 320, height_px: 240, rate_hz: 10}
  palm: {rate_hz: 15}
