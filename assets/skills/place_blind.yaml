# A slower alternative to place_with_contact that needs no camera: move to the stored place
# point and lower until the force-torque sensor feels contact. Eq. (4) with k = 0.5 against the
# 3 s of place_with_contact: a = 1 - 0.5 * (5 - 3) / 5 = 0.8.
skill: place_blind
description: place at the remembered point, guided by force only
goals: [object_placed]
comparison: {parameter: time, value: 5.0, gain: 0.5}
resources:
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
