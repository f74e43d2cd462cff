# THead of the case study (sec. 5.2): approach the object closing the loop with the stereo
# camera in the head. Less accurate than the palm camera (5 mm against 4 mm expected positional
# error), so eq. (4) with k = 1 gives a = 1 - (0.005 - 0.004) / 0.005 = 0.8, the paper's value.
skill: approach_head_stereo
description: approach the object using the head stereo camera's estimate
goals: [object_approached]
comparison: {parameter: accuracy, value: 0.005, gain: 1.0}
resources:
  - column: localisation
    cooperative:
      - {resource: head_stereo_camera, rule_base: ../fuzzy/camera_quality.fll}
  - column: manipulator
    cooperative:
      - {resource: arm, quality: 1.0}
hybrid_motion:
  controller: cartesian_servo
  control_frame: W
  target: object_estimate
  set_points: {standoff_m: 0.02, approach_direction: [0.0, 0.0, -1.0]}
  gains: {position_gain: 1.5, max_speed_mps: 0.25}
leave_condition: {condition: target_reached, parameters: {tolerance_m: 0.01}}
commands:
  - {command: activate, resource: head_stereo_camera}
  - {command: open, resource: gripper}
