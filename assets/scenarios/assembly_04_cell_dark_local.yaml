# Assembly 04: assembly_03 (the cell dark) decided locally (eq. 8 at each conflict alone). The
# first step of branch a, transport (E*a = 1), beats transport_steady (E*a = 0.75), so the robot
# carries the can to the fixture and waits above it: the insert has E = 0 and is never started,
# and the task fails at the time limit. This is the paper's Fig. 4 point: the local decision
# walks into the dead end that the global one (assembly_03) avoids.
name: assembly_04_cell_dark_local
description: the assembly with the cell's cameras dark, decided locally (it fails)
scene: ../scenes/kitchen_assembly.yaml
seed: 1
duration_s: 20
task:
  file: ../tasks/assembly.yaml
  object: green_can
  start: {xyz: [0.72, 0.08, 0.961]}
  # the fixture's top, 6 cm above the counter
  place: [0.72, -0.25, 0.96]
  policy: local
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
  - sensor_off: {sensor: cell_right, from: 0.0, to: 30.0}
