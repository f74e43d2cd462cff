# Close the gripper on the object; contact is detected by the pads' force or by the fingers
# stalling short of closed (tactile sensing), the skill ends when the object is held.
skill: grasp_tactile
description: close the gripper until the tactile pads hold the object
goals: [object_grasped]
affinity: 1.0
resources:
  - column: touch
    cooperative:
      - {resource: gripper, quality: 1.0}
hybrid_motion:
  controller: grasp
  control_frame: E
  gains: {grip_force_n: 40.0}
# the pads hold it (by stall or force) and 0.4 s have passed
leave_condition: {condition: holding, parameters: {min_held_s: 0.4}}
commands:
  - {command: close, resource: gripper}
# memory factor m of eq. (6): the defaults MemoryFactor documents, stated here
memory: {initial: 1.0, minimum: 0.5, maximum: 1.0, abort_step: 0.1, success_step: 0.05}
