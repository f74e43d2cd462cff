# The corrective vertical move of Fig. 13a: the palm camera has lost the object (something is
# between the hand and the object, or the hand is too close), so the hand rises 8 cm until the
# palm camera sees the object again. Affinity 0.5: it competes with the head stereo camera's
# approach (E*a up to 0.8), which the decision unit takes instead when the stereo view is good.
skill: move_vertical
description: raise the hand until the palm camera sees the object again
goals: [palm_view_restored]
affinity: 0.5
resources:
  - column: manipulator
    cooperative:
      - {resource: arm, quality: 1.0}
hybrid_motion:
  controller: vertical_correction
  control_frame: W
  set_points: {distance_m: 0.08}
# ends when the palm camera sees the object again, or at the goal point (1 cm), or after 3 s
leave_condition: {condition: occlusion_cleared,
                  parameters: {min_held_s: 0.3, tolerance_m: 0.01, timeout_s: 3.0}}
commands:
  - {command: activate, resource: palm_camera}
# memory factor m of eq. (6): the defaults MemoryFactor documents, stated here
memory: {initial: 1.0, minimum: 0.5, maximum: 1.0, abort_step: 0.1, success_step: 0.05}
