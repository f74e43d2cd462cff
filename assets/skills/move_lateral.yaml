# The corrective lateral move of Fig. 13b: the head's view of the object is blocked (by the arm
# or an obstacle), so the hand moves 8 cm sideways, across the head's line of sight. Its affinity
# of 0.5 makes it compete with the palm camera: when the palm camera's E*a beats 0.5 the
# approach switches to the palm camera instead of correcting (the decision unit's choice).
skill: move_lateral
description: move the hand sideways until the head stereo camera sees the object again
goals: [stereo_view_restored]
affinity: 0.5
resources:
  - column: manipulator
    cooperative:
      - {resource: arm, quality: 1.0}
hybrid_motion:
  controller: lateral_correction
  control_frame: W
  # 8 cm beside the object, at least 10 cm above the grasp height; below 6 cm above it the hand
  # first rises straight up, clear of the object
  set_points: {distance_m: 0.08, clearance_m: 0.1, fingers_clear_m: 0.06}
# ends when the stereo camera sees the object again, or at the goal point (1 cm), or after 3 s
leave_condition: {condition: occlusion_cleared,
                  parameters: {min_held_s: 0.3, tolerance_m: 0.01, timeout_s: 3.0}}
commands:
  - {command: activate, resource: head_stereo_camera}
# memory factor m of eq. (6): the defaults MemoryFactor documents, stated here
memory: {initial: 1.0, minimum: 0.5, maximum: 1.0, abort_step: 0.1, success_step: 0.05}
