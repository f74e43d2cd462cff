# PS4 of sec. 2 ("motion to the assembling point and establishment of the contact"): the
# target is seen by either camera (cooperative: one column, the better one counts) and the
# contact is supervised by the wrist force-torque sensor (complementary: its own column), so
# E = m * max(E_head, E_palm) * E_ft (sec. 3.2).
skill: place_with_contact
description: move the carried object to the place point and put it down until contact
goals: [object_placed]
comparison: {parameter: time, value: 3.0}
resources:
  - column: place_point
    cooperative:
      - {resource: head_stereo_camera, rule_base: ../fuzzy/camera_quality.fll}
      - {resource: palm_camera, rule_base: ../fuzzy/camera_quality.fll}
  - column: contact
    cooperative:
      - {resource: wrist_force_torque, rule_base: ../fuzzy/force_torque_quality.fll}
hybrid_motion:
  controller: guarded_move
  control_frame: W
  # lower at 3 cm/s (the set-point leads the tcp by 0.25 s, at most 2 cm below the grasp height)
  # until the support takes 3 N of the object's weight off the wrist
  set_points: {contact_force_n: 3.0, approach_speed_mps: 0.03, lead_s: 0.25, undershoot_m: 0.02}
leave_condition: {condition: released}
commands:
  - {command: activate, resource: wrist_force_torque}
# memory factor m of eq. (6): the defaults MemoryFactor documents, stated here
memory: {initial: 1.0, minimum: 0.5, maximum: 1.0, abort_step: 0.1, success_step: 0.05}
