# 06: T3 of the case study (Fig. 8): nothing found. While the robot reaches for the green can, a
# white mug falls from the cupboard onto the far end of the counter. The listener hears the
# impact (TA), the head turns to the sound and the stereo camera searches for the task's object;
# the mug is not it, so nothing is found (T3_nothing_found), the search widens once
# (widen_search), finds nothing again (T3_search_exhausted) and the primary task resumes and
# completes.
name: 06_nothing_found
description: TA then T3 (nothing found, widen the search) during the pick and place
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
      time: 1.5
      pose: {xyz: [1.0, 0.55, 1.3], rpy_deg: [0, 30, 0]}
cameras:
  head_left: {width_px: 320, height_px: 240, rate_hz: 10}
  head_right: {width_px: 320, height_px: 240, rate_hz: 10}
  palm: {rate_hz: 15}
