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
  # lift straight up to within 3 cm of the carrying height (unless already within 5 cm above
  # the place), then across, at 0.6 of the tcp speed limit
  set_points: {lift_tolerance_m: 0.03, place_radius_m: 0.05}
  gains: {speed_fraction: 0.6}
leave_condition: {condition: at_place, parameters: {tolerance_m: 0.015}}
# memory factor m of eq. (6): the defaults MemoryFactor documents, stated here
memory: {initial: 1.0, minimum: 0.5, maximum: 1.0, abort_step: 0.1, success_step: 0.05}
