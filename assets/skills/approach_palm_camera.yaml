# THand of the case study (sec. 5.2): approach the object closing the loop with the camera in the
# palm, the most accurate localisation at close range: the a-priori optimal skill for the goal,
# a = 1 by eq. (4).
skill: approach_palm_camera
description: approach the object using the palm camera's estimate
goals: [object_approached]
comparison: {parameter: accuracy, value: 0.004, gain: 1.0}
resources:
  - column: localisation
    cooperative:
      - {resource: palm_camera, rule_base: ../fuzzy/camera_quality.fll}
  - column: manipulator
    cooperative:
      - {resource: arm, quality: 1.0}
hybrid_motion:
  controller: cartesian_servo
  control_frame: W
  target: object_estimate
  set_points: {standoff_m: 0.02, approach_direction: [0.0, 0.0, -1.0]}
  gains: {position_gain: 1.5, max_speed_mps: 0.2}
leave_condition: {condition: target_reached, parameters: {tolerance_m: 0.01}}
commands:
  - {command: activate, resource: palm_camera}
  - {command: open, resource: gripper}
