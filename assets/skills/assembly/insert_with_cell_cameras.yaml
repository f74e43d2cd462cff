# PS4 of the paper's assembly example (sec. 2, Fig. 2): "motion to the assembling point and
# establishment of the contact", supervised by the cell's two fixed cameras and the wrist
# force-torque sensor. The cameras see the same thing (cooperative: one column, the better one
# counts) and the force-torque sensor something else (complementary: its own column), so by
# eq. (6) with two columns E = m * max(E_cell_left, E_cell_right) * E_ft.
skill: insert_with_cell_cameras
description: lower the carried object onto the fixture under the cell cameras until contact
goals: [object_placed]
# the same 3 s as place_with_contact: a = 1 for both, E decides between them
comparison: {parameter: time, value: 3.0}
resources:
  - column: assembling_point
    cooperative:
      - {resource: cell_camera_left, rule_base: ../../fuzzy/camera_quality.fll}
      - {resource: cell_camera_right, rule_base: ../../fuzzy/camera_quality.fll}
  - column: contact
    cooperative:
      - {resource: wrist_force_torque, rule_base: ../../fuzzy/force_torque_quality.fll}
hybrid_motion:
  controller: guarded_move
  control_frame: W
  # lower at 3 cm/s (the set-point leads the tcp by 0.25 s, at most 2 cm below the grasp height)
  # until the fixture takes 3 N of the can's 3.4 N weight off the wrist
  set_points: {contact_force_n: 3.0, approach_speed_mps: 0.03, lead_s: 0.25, undershoot_m: 0.02}
leave_condition: {condition: released}
commands:
  - {command: activate, resource: wrist_force_torque}
# an insert that has not ended 8 s after it started (the cell lost sight of the can, the
# fixture is not where it should be) fails the task rather than pressing on
timeout_s: 8
memory: {initial: 1.0, minimum: 0.5, maximum: 1.0, abort_step: 0.1, success_step: 0.05}
