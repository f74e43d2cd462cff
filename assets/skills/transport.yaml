# Carry the held object to above B: lift to the carrying height first, then move across.
skill: transport
description: lift the object and carry it to above the place point B
goals: [object_at_place]
affinity: 1.0
resources:
  - column: manipulator
    cooperative:
      - {resource: arm, quality: 1.0}
hybrid_motion:
  controller: transport
  control_frame: W
  target: place_point
leave_condition: {condition: at_place, parameters: {tolerance_m: 0.015}}
