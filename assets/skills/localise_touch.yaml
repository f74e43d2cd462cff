# Localise the object by touch, the alternative to localise_stereo when the head cannot see it
# (its camera down, the view blocked, the light too poor): the open hand goes down over the
# expected point and closes; fingers that stop at the object's width have it between the pads,
# and then the object is where the hand is. Fingers that close on nothing, or land on something
# on the way down, send the hand to the next point of a small grid around the expectation.
# Slower than a look: eq. (4) with k = 0.5, 6 s against the 1 s of localise_stereo:
# a = 1 - 0.5 * (6 - 1) / 6 = 0.583, so the decision unit takes it only when the stereo camera's
# E falls below that.
skill: localise_touch
description: find the object by closing the open hand over where it is expected
goals: [object_localised]
comparison: {parameter: time, value: 6.0, gain: 0.5}
resources:
  - column: touch
    cooperative:
      - {resource: gripper, quality: 1.0}
  - column: manipulator
    cooperative:
      - {resource: arm, quality: 1.0}
hybrid_motion:
  controller: touch_probe
  control_frame: W
  # the grid: `grid_step_m` apart along the closing axis (the fingers clear a can by 7 mm a
  # side), twice that across it, `grid_size` points a side; the last 10 cm down are guarded;
  # fingers stopped within `width_tolerance_m` of the object's width hold it; its axis is then
  # within the pads' half width (1.8 cm pads) of the tcp across the fingers
  set_points: {grid_step_m: 0.012, grid_size: 5, descent_m: 0.1, approach_speed_mps: 0.05,
               contact_force_n: 3.0, width_tolerance_m: 0.003, pad_half_width_m: 0.009}
  gains: {speed_fraction: 0.6}
leave_condition: {condition: object_touched}
commands:
  - {command: open, resource: gripper}
# memory factor m of eq. (6): the defaults MemoryFactor documents, stated here
memory: {initial: 1.0, minimum: 0.5, maximum: 1.0, abort_step: 0.1, success_step: 0.05}
