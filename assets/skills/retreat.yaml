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
leave_condition: {condition: retreated}
