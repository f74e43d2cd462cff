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
  # a funnel over the object: the tcp descends from hover_m as it comes within
  # funnel_width_m + funnel_start_m of the object's axis; an open finger whose pad feels 8 N
  # (the gripper's contact force) has come down on the object's rim: the tcp rises 1 cm until
  # it is free and the target moves 3 mm toward that finger
  set_points: {hover_m: 0.25, funnel_start_m: 0.005, funnel_width_m: 0.03,
               finger_guard_n: 8.0, finger_step_m: 0.003, finger_lift_m: 0.01}
  # v = max(E, min_speed_fraction) * max_speed_mps: slower when the measurement is poor
  # the target is every fresh estimate fused by its spread (control/task/target_estimate.h):
  # the object may creep target_drift_mps; target_restart_count measurements in a row
  # target_gate_sigma off mean it moved
  gains: {max_speed_mps: 0.2, min_speed_fraction: 0.25, position_gain: 4.0, orientation_gain: 4.0,
          target_drift_mps: 0.0005, target_gate_sigma: 4.0,
          target_restart_count: 3}
leave_condition: {condition: target_reached, parameters: {tolerance_m: 0.01}}
commands:
  - {command: activate, resource: palm_camera}
  - {command: open, resource: gripper}
# memory factor m of eq. (6): the defaults MemoryFactor documents, stated here
memory: {initial: 1.0, minimum: 0.5, maximum: 1.0, abort_step: 0.1, success_step: 0.05}
