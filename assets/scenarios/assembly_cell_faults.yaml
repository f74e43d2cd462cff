# The assembly (assets/tasks/assembly.yaml) under random faults of the cell's cameras: the base
# scenario of the assembly sweep (assets/sweeps/assembly.yaml). Each cell camera's link goes down
# for good at a random time in [0, 16] s; the grasp decision comes near 4.8 s, so each is down
# then with probability ~0.3 and both with ~0.09, and both go dark before the insert ends (near
# 8.3 s) in about a quarter of the episodes. Every policy of a sweep meets the same draws.
name: assembly_cell_faults
description: the assembly with the cell's cameras failing at random times
scene: ../scenes/kitchen_assembly.yaml
seed: 1
duration_s: 20
task:
  file: ../tasks/assembly.yaml
  object: green_can
  start: {xyz: [0.72, 0.08, 0.961]}
  # the fixture's top, 6 cm above the counter
  place: [0.72, -0.25, 0.96]
# the case study's quarter-VGA head stereo at 10 Hz and palm camera at 15 Hz; the cell's cameras
# are quarter-VGA at 10 Hz with a 60 deg field of view (f = 277 px): the can, 6.6 cm wide at
# 0.6 to 0.75 m, is 24 to 30 px wide, and their good range spans the counter below them
cameras:
  head_left: {width_px: 320, height_px: 240, rate_hz: 10}
  head_right: {width_px: 320, height_px: 240, rate_hz: 10}
  palm: {rate_hz: 15}
  cell_left: {mount: cell_camera_left, width_px: 320, height_px: 240, fov_deg: 60, rate_hz: 10,
              good_range_m: [0.3, 1.2]}
  cell_right: {mount: cell_camera_right, width_px: 320, height_px: 240, fov_deg: 60,
               rate_hz: 10, good_range_m: [0.3, 1.2]}
disturbances:
  - sensor_off: {sensor: cell_left, from: {uniform: [0.0, 16.0]}, to: 30.0}
  - sensor_off: {sensor: cell_right, from: {uniform: [0.0, 16.0]}, to: 30.0}
  - sensor_drop: {sensor: cell_left, probability: {uniform: [0.0, 0.2]}}
  - sensor_drop: {sensor: cell_right, probability: {uniform: [0.0, 0.2]}}
