# The default case study (a randomised fall of the mug) under randomised occlusions and sensor
# faults: the base scenario of the policy ranking sweep (assets/sweeps/policy_ranking.yaml).
# Every draw comes from the episode's seed, so each policy of a sweep meets the same world.
#   - the kinematic occluder_board slides into the head's line of sight to A twice, at random
#     times around the approach (which starts once the search for the mug is over, near 11 s), to
#     a random sideways position: y = 0.10 m hides the can from the stereo pair completely (pose
#     S of scenario 03), y = 0.35 m hides nothing, values in between part of it;
#   - the palm camera is down for a random interval (empty when 'to' comes before 'from');
#   - the left head camera is down for a random interval (empty when 'to' comes before 'from');
#   - both cameras drop frames with a random probability;
#   - every camera's extrinsic calibration is off by a fresh error each episode, as a real
#     robot's is (sim/sensors/camera_calibration_error.h): the rig against the robot by 0.2 deg
#     per axis (1 sigma; hand-eye calibrations leave 0.1 to 0.5 deg), each camera against its
#     pair partner by 0.02 deg (a stereo calibration at 0.1 to 0.2 px of reprojection error with
#     f = 277 to 554 px). What that leaves in a measurement, 1 sigma: the head pair at 0.8 m,
#     2.8 mm across the line of sight and 3.2 mm in depth (z^2 sqrt(2) dtheta / b, b = 0.1 m);
#     the palm camera at 0.15 m, 0.5 mm.
name: occlusions_and_faults
description: the default case study with random stereo occlusions, camera faults and frame drops
scene: ../scenes/kitchen.yaml
seed: 1
duration_s: 30
task:
  file: ../tasks/case_study.yaml
  object: green_can
  start: {xyz: [0.72, 0.08, 0.961]}
  place: [0.72, -0.22]
cameras:
  head_left: {width_px: 320, height_px: 240, rate_hz: 10,
              calibration_error_deg: {rig: 0.2, camera: 0.02}}
  head_right: {width_px: 320, height_px: 240, rate_hz: 10,
               calibration_error_deg: {rig: 0.2, camera: 0.02}}
  palm: {rate_hz: 15, calibration_error_deg: {rig: 0.2, camera: 0.02}}
disturbances:
  - drop:
      node: white_mug
      time: {uniform: [1.0, 3.0]}
      pose: {xyz: [{uniform: [0.9, 1.1]}, {uniform: [0.4, 0.7]}, {uniform: [1.2, 1.4]}], rpy_deg: [0, {uniform: [0, 90]}, 0]}
  - move:
      node: occluder_board
      waypoints:
        - {time: 0.00, pose: {xyz: [0.45, 0.50, 1.10], rpy_deg: [0, 90, 0]}}
        # window 1: slides in from park to a random sideways position, holds, slides out
        - {time: {uniform: [9.5, 11.5]}, pose: {xyz: [0.45, 0.50, 1.10], rpy_deg: [0, 90, 0]}}
        - {time: {uniform: [11.5, 12.0]}, pose: {xyz: [0.45, {uniform: [0.10, 0.35]}, 1.10], rpy_deg: [0, 90, 0]}}
        - {time: {uniform: [12.5, 13.5]}, pose: {xyz: [0.45, {uniform: [0.10, 0.35]}, 1.10], rpy_deg: [0, 90, 0]}}
        - {time: {uniform: [13.5, 14.0]}, pose: {xyz: [0.45, 0.50, 1.10], rpy_deg: [0, 90, 0]}}
        # window 2
        - {time: {uniform: [14.5, 15.5]}, pose: {xyz: [0.45, 0.50, 1.10], rpy_deg: [0, 90, 0]}}
        - {time: {uniform: [15.5, 16.0]}, pose: {xyz: [0.45, {uniform: [0.10, 0.35]}, 1.10], rpy_deg: [0, 90, 0]}}
        - {time: {uniform: [16.5, 17.5]}, pose: {xyz: [0.45, {uniform: [0.10, 0.35]}, 1.10], rpy_deg: [0, 90, 0]}}
        - {time: {uniform: [17.5, 18.0]}, pose: {xyz: [0.45, 0.50, 1.10], rpy_deg: [0, 90, 0]}}
  - sensor_off: {sensor: palm, from: {uniform: [2.0, 20.0]}, to: {uniform: [2.0, 26.0]}}
  - sensor_off: {sensor: head_left, from: {uniform: [3.0, 12.0]}, to: {uniform: [3.0, 26.0]}}
  - sensor_drop: {sensor: palm, probability: {uniform: [0.0, 0.3]}}
  - sensor_drop: {sensor: head_left, probability: {uniform: [0.0, 0.3]}}
  - sensor_drop: {sensor: head_right, probability: {uniform: [0.0, 0.3]}}
