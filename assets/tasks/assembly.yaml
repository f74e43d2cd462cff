# The paper's assembly example (sec. 2, Figs. 2 and 4) in the kitchen: pick the can up at A and
# put it onto the fixture block of the assembly cell (assets/scenes/kitchen_assembly.yaml). The
# final Primitive Skill, "motion to the assembling point and establishment of the contact", is
# supervised by the cell's two fixed cameras and the wrist force-torque sensor:
# E = m * max(E_cell_left, E_cell_right) * E_ft (eq. 6 with two columns).
#
# After the grasp the net branches (Fig. 4):
#   a) carry: transport (a = 1, the arm alone, E = 1), then insert under the cell cameras;
#   b) carry_steady: transport_steady (a = 0.75, half speed so the can does not swing), then
#      place_blind, by the force-torque sensor alone (a = 0.8).
# Branch a's first step always has the higher E*a, so a local decision always takes it. When the
# cell's cameras are dark, the insert that follows has E = 0 and is never started: the local
# decision waits above the fixture, and the task fails at the episode's time limit. The global decision weighs
# each arc into a skill k with 1 - E_k*a_k along the whole path to the goal, sees the dark cell,
# and takes branch b.
net: assembly
description: put the can onto the fixture of the assembly cell (Figs. 2 and 4)
skills: [../skills/localise_stereo.yaml, ../skills/approach_head_stereo.yaml,
         ../skills/approach_palm_camera.yaml, ../skills/grasp_tactile.yaml,
         ../skills/transport.yaml, ../skills/assembly/transport_steady.yaml,
         ../skills/assembly/insert_with_cell_cameras.yaml, ../skills/place_blind.yaml,
         ../skills/retreat.yaml]
resources:
  head_stereo_camera: {kind: stereo_camera, sensors: [head_left, head_right], fresh_frames: 2,
                       occlusion_frames: 2}
  palm_camera: {kind: camera, sensors: [palm], fresh_frames: 2, occlusion_frames: 2}
  # the cell's cameras (mounted in the scene, configured in the scenario's `cameras:`) see the
  # upright can from above and aside: its range from its width
  cell_camera_left: {kind: camera, sensors: [cell_left], fresh_frames: 2, occlusion_frames: 2,
                     silhouette: upright_cylinder}
  cell_camera_right: {kind: camera, sensors: [cell_right], fresh_frames: 2, occlusion_frames: 2,
                      silhouette: upright_cylinder}
  wrist_force_torque: {kind: force_torque, sensors: [wrist_ft], noise_n: 0.2, range_n: 200}
  gripper: {kind: gripper, sensors: [gripper]}
  arm: {kind: arm}
robot: {tcp: tcp, head_camera: head_left, posture_link: arm_link4, reach_m: 0.95,
        max_tcp_speed_mps: 0.3, gripper_open_width_m: 0.08, start_ik_seeds: 40}
association: {target_radius_m: 0.15, hand_radius_m: 0.15, search_radius_m: 0.3}
processes:
  - {name: main, goal: assembled}
places:
  - {name: localise, skill: localise_stereo, tokens: 1}
  - {name: approach_head, skill: approach_head_stereo}
  - {name: approach_hand, skill: approach_palm_camera}
  - {name: grasp, skill: grasp_tactile}
  - {name: carry, skill: transport}                  # branch a
  - {name: insert, skill: insert_with_cell_cameras}
  - {name: carry_steady, skill: transport_steady}    # branch b
  - {name: place_felt, skill: place_blind}
  - {name: back_off, skill: retreat}
  - assembled
transitions:
  - {name: located_head, from: [localise], to: [approach_head], guard: leave}
  - {name: located_hand, from: [localise], to: [approach_hand], guard: leave}
  - {name: reached_head, from: [approach_head], to: [grasp], guard: leave}
  - {name: reached_hand, from: [approach_hand], to: [grasp], guard: leave}
  - {name: head_to_hand, from: [approach_head], to: [approach_hand], switch: true}
  - {name: hand_to_head, from: [approach_hand], to: [approach_head], switch: true}
  # the branch of Fig. 4: two ways from the grasp to the goal
  - {name: grasped_carry, from: [grasp], to: [carry], guard: leave,
     effects: [{effect: carrying, value: true}]}
  - {name: grasped_steady, from: [grasp], to: [carry_steady], guard: leave,
     effects: [{effect: carrying, value: true}]}
  # the insert cannot work unseen: with the cell dark (E*a = 0) the robot waits above the fixture
  - {name: at_fixture, from: [carry], to: [insert], guard: leave, needs_utility: true}
  - {name: at_fixture_steady, from: [carry_steady], to: [place_felt], guard: leave}
  - {name: inserted, from: [insert], to: [back_off], guard: leave,
     effects: [{effect: carrying, value: false}]}
  - {name: put_down_felt, from: [place_felt], to: [back_off], guard: leave,
     effects: [{effect: carrying, value: false}]}
  - {name: retreated, from: [back_off], to: [assembled], guard: leave, effects: [count_placed]}
