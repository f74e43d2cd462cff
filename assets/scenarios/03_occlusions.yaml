# 03: the occlusions of Figs. 14 and 15 (sec. 5.2), during the approach to the green can at A.
# The kinematic occluder_board, turned horizontal (0.4 m along x, 0.3 m along y, 2 cm thick), works
# between the hand and the can, in three poses:
#   park  (0.45, 0.50, 1.10): beside the can, hides nothing;
#   S     (0.45, 0.10, 1.10): in the head's line of sight to the can, short of the palm camera's
#                             view: the stereo camera loses the can, the palm camera keeps it;
#   B     (0.62, 0.10, 1.05): right under the hand, 2 cm over the can's top and at least 3 cm
#                             under the fingertips: both cameras lose the can. (At 1.10 m the
#                             board hit the descending fingers, which the collision check found.)
# The board holds S through the whole palm phase and dips into B for each palm occlusion, so the
# approach stays on the palm camera while it corrects (with the head's view free as well, the
# decision unit could equally hand the approach to the head, which the paper's figure does not
# show here).
# Seed 1, times measured from events.csv:
#   0.50 located_head: the approach waits until the stereo camera's E*a is above 0.
#   3.47 head_to_hand: the hand comes over the can and the palm camera takes the approach.
#   3.46 the board blocks the head's view (S) and stays there through the palm phase.
#   four passes S -> B -> S: palm_occluded at 3.60, 4.27, 4.94, 5.60, each a vertical
#        correction that ends when the palm camera sees the can again (palm_free at 3.91, 4.58,
#        5.25, 5.91).
#   6.17 the palm camera is switched off; 6.27 the board leaves S and the head sees again:
#   6.30 hand_to_head, with the palm camera down.
#   three passes park -> S -> park: stereo_occluded at 7.10, 8.10, 9.10, each a lateral
#        correction (sideways, clear above the can; with the palm camera down its E*a is 0, so
#        the correction's 0.5 wins), stereo_free at 7.41, 8.40, 9.40.
#   10.99 reached_head, 11.39 grasped, 12.96 at_place_felt, 15.73 put_down_felt,
#   16.19 retreated: the can 2 mm from B.
# The board's times are fixed, the robot's are not: the schedule fits seed 1.
name: 03_occlusions
description: four palm camera occlusions with vertical corrections, the palm camera off and the stereo camera taking over, three stereo occlusions with lateral corrections (Figs. 14, 15)
scene: ../scenes/kitchen.yaml
seed: 1
duration_s: 17.5
task:
  file: ../tasks/case_study.yaml
  object: green_can
  start: {xyz: [0.72, 0.08, 0.961]}
  place: [0.72, -0.22]
cameras:
  head_left: {width_px: 320, height_px: 240, rate_hz: 10}
  head_right: {width_px: 320, height_px: 240, rate_hz: 10}
  palm: {rate_hz: 15}
disturbances:
  - move:
      node: occluder_board
      waypoints:
        # park beside the can from the start
        - {time: 0.00, pose: {xyz: [0.45, 0.50, 1.10], rpy_deg: [0, 90, 0]}}
        - {time: 3.38, pose: {xyz: [0.45, 0.50, 1.10], rpy_deg: [0, 90, 0]}}
        # S: the head loses the can
        - {time: 3.46, pose: {xyz: [0.45, 0.10, 1.10], rpy_deg: [0, 90, 0]}}
        # palm occlusion 1: B and back to S
        - {time: 3.54, pose: {xyz: [0.62, 0.10, 1.05], rpy_deg: [0, 90, 0]}}
        - {time: 3.64, pose: {xyz: [0.62, 0.10, 1.05], rpy_deg: [0, 90, 0]}}
        - {time: 3.72, pose: {xyz: [0.45, 0.10, 1.10], rpy_deg: [0, 90, 0]}}
        # palm occlusion 2
        - {time: 4.13, pose: {xyz: [0.45, 0.10, 1.10], rpy_deg: [0, 90, 0]}}
        - {time: 4.21, pose: {xyz: [0.62, 0.10, 1.05], rpy_deg: [0, 90, 0]}}
        - {time: 4.31, pose: {xyz: [0.62, 0.10, 1.05], rpy_deg: [0, 90, 0]}}
        - {time: 4.39, pose: {xyz: [0.45, 0.10, 1.10], rpy_deg: [0, 90, 0]}}
        # palm occlusion 3
        - {time: 4.80, pose: {xyz: [0.45, 0.10, 1.10], rpy_deg: [0, 90, 0]}}
        - {time: 4.88, pose: {xyz: [0.62, 0.10, 1.05], rpy_deg: [0, 90, 0]}}
        - {time: 4.98, pose: {xyz: [0.62, 0.10, 1.05], rpy_deg: [0, 90, 0]}}
        - {time: 5.06, pose: {xyz: [0.45, 0.10, 1.10], rpy_deg: [0, 90, 0]}}
        # palm occlusion 4
        - {time: 5.47, pose: {xyz: [0.45, 0.10, 1.10], rpy_deg: [0, 90, 0]}}
        - {time: 5.55, pose: {xyz: [0.62, 0.10, 1.05], rpy_deg: [0, 90, 0]}}
        - {time: 5.65, pose: {xyz: [0.62, 0.10, 1.05], rpy_deg: [0, 90, 0]}}
        - {time: 5.73, pose: {xyz: [0.45, 0.10, 1.10], rpy_deg: [0, 90, 0]}}
        # the palm camera is off (below): free the head's view, the stereo camera takes over
        - {time: 6.27, pose: {xyz: [0.45, 0.10, 1.10], rpy_deg: [0, 90, 0]}}
        - {time: 6.35, pose: {xyz: [0.45, 0.50, 1.10], rpy_deg: [0, 90, 0]}}
        # stereo occlusion 1: park -> S -> park
        - {time: 6.87, pose: {xyz: [0.45, 0.50, 1.10], rpy_deg: [0, 90, 0]}}
        - {time: 6.95, pose: {xyz: [0.45, 0.10, 1.10], rpy_deg: [0, 90, 0]}}
        - {time: 7.27, pose: {xyz: [0.45, 0.10, 1.10], rpy_deg: [0, 90, 0]}}
        - {time: 7.35, pose: {xyz: [0.45, 0.50, 1.10], rpy_deg: [0, 90, 0]}}
        # stereo occlusion 2
        - {time: 7.87, pose: {xyz: [0.45, 0.50, 1.10], rpy_deg: [0, 90, 0]}}
        - {time: 7.95, pose: {xyz: [0.45, 0.10, 1.10], rpy_deg: [0, 90, 0]}}
        - {time: 8.27, pose: {xyz: [0.45, 0.10, 1.10], rpy_deg: [0, 90, 0]}}
        - {time: 8.35, pose: {xyz: [0.45, 0.50, 1.10], rpy_deg: [0, 90, 0]}}
        # stereo occlusion 3
        - {time: 8.87, pose: {xyz: [0.45, 0.50, 1.10], rpy_deg: [0, 90, 0]}}
        - {time: 8.95, pose: {xyz: [0.45, 0.10, 1.10], rpy_deg: [0, 90, 0]}}
        - {time: 9.27, pose: {xyz: [0.45, 0.10, 1.10], rpy_deg: [0, 90, 0]}}
        - {time: 9.35, pose: {xyz: [0.45, 0.50, 1.10], rpy_deg: [0, 90, 0]}}
  # the palm camera's fault: down from 6.17 s to the end
  - sensor_off: {sensor: palm, from: 6.17, to: 17.5}
