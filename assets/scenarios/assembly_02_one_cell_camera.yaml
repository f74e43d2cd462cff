# Assembly 02: the left cell camera's link is down for the whole episode. The cameras are
# cooperative (one column of eq. 6), so the right one carries the column alone,
# E = m * E_cell_right * E_ft, and the insert goes ahead under it (branch a).
name: assembly_02_one_cell_camera
description: the assembly with one of the cell's two cameras down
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
  - sensor_off: {sensor: cell_left, from: 0.0, to: 30.0}
