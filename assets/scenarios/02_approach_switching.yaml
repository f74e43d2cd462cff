# 02: the approach of Fig. 12. The robot localises the can by stereo and starts the approach on
# the head camera (a = 0.8, its quality 1 at this range). As the hand comes over the can the palm
# camera gets it in its good range and its E*a = 1 beats 0.8: the approach switches to the palm
# camera. Nearer still the can is too close for the palm camera, its quality sinks below the
# head's and the approach switches back to stereo just before the grasp. The switches follow the
# utilities alone, as in the paper, so they may chatter while the two cross (task key
# switch_hysteresis adds a margin). Seed 1: head_to_hand at 3.20 s, hand_to_head at 3.60 s,
# reached_head at 4.20 s (docs/images/fig12_utilities.png is this run's plot).
name: 02_approach_switching
description: stereo -> palm camera -> stereo during the approach (Fig. 12)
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
