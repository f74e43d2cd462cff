# The other way to bring the can to the fixture: carry it at half of transport's speed, so that
# it does not swing in the pads and lands where the arm puts it when it is placed by feel
# (place_blind) without a camera. Eq. (4) against transport (the a-priori optimal carry, a = 1):
# twice its time with k = 0.5 gives a = 1 - 0.5 * (2t - t) / 2t = 0.75.
skill: transport_steady
description: carry the held object to above the place point at half speed
goals: [object_at_place]
affinity: 0.75
resources:
  - column: manipulator
    cooperative:
      - {resource: arm, quality: 1.0}
hybrid_motion:
  controller: transport
  control_frame: W
  set_points: {lift_tolerance_m: 0.03, place_radius_m: 0.05}
  gains: {speed_fraction: 0.3}
leave_condition: {condition: at_place, parameters: {tolerance_m: 0.015}}
memory: {initial: 1.0, minimum: 0.5, maximum: 1.0, abort_step: 0.1, success_step: 0.05}
