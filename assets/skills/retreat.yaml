# After letting go, the hand rises clear of the placed object.
skill: retreat
description: raise the open hand clear of the placed object
goals: [retreated]
affinity: 1.0
resources:
  - column: manipulator
    cooperative:
      - {resource: arm, quality: 1.0}
hybrid_motion:
  controller: retreat
  control_frame: W
  gains: {speed_fraction: 1.0}
# back at the carrying height (within 1 cm), after at least 0.3 s
leave_condition: {condition: retreated, parameters: {min_held_s: 0.3, tolerance_m: 0.01}}
# memory factor m of eq. (6): the defaults MemoryFactor documents, stated here
memory: {initial: 1.0, minimum: 0.5, maximum: 1.0, abort_step: 0.1, success_step: 0.05}
