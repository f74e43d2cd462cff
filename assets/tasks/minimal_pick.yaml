# The smallest useful task: pick the object up with the head's stereo camera alone and put it
# down at the place, no listener, no second camera. README "Writing a task" walks through it;
# copy it, run it (assets/scenarios/minimal_pick.yaml), change it. Every skill, condition and
# effect is bound from the vocabulary (`kitchensim vocabulary`).
net: minimal_pick
description: localise, approach, grasp, carry and put down, by the stereo camera
# the skills this net binds, each a file (a folder lists all of its files)
skills: [../skills/localise_stereo.yaml, ../skills/approach_head_stereo.yaml,
         ../skills/grasp_tactile.yaml, ../skills/transport.yaml, ../skills/place_blind.yaml,
         ../skills/retreat.yaml]
resources:
  head_stereo_camera: {kind: stereo_camera, sensors: [head_left, head_right], fresh_frames: 2,
                       occlusion_frames: 2}
  wrist_force_torque: {kind: force_torque, sensors: [wrist_ft], noise_n: 0.2, range_n: 200}
  gripper: {kind: gripper, sensors: [gripper]}
  arm: {kind: arm}
robot: {tcp: tcp, head_camera: head_left, posture_link: arm_link4, reach_m: 0.95,
        max_tcp_speed_mps: 0.3, gripper_open_width_m: 0.08, start_ik_seeds: 40}
processes:
  - {name: main, goal: placed}
places:
  - {name: localise, skill: localise_stereo, tokens: 1}
  - {name: approach, skill: approach_head_stereo}
  - {name: grasp, skill: grasp_tactile}
  - {name: carry, skill: transport}
  - {name: put_down, skill: place_blind}
  - {name: back_off, skill: retreat}
  - placed
# `guard: leave`: the transition fires when the skill of its input place meets its leave
# condition (its file's leave_condition); `completes: true` counts that as the skill's success
# for its memory factor
transitions:
  - {name: located, from: [localise], to: [approach], guard: leave, completes: true}
  - {name: reached, from: [approach], to: [grasp], guard: leave, completes: true}
  - {name: grasped, from: [grasp], to: [carry], guard: leave, completes: true,
     effects: [{effect: carrying, value: true}]}
  - {name: arrived, from: [carry], to: [put_down], guard: leave, completes: true}
  - {name: put_down_done, from: [put_down], to: [back_off], guard: leave, completes: true,
     effects: [{effect: carrying, value: false}]}
  - {name: done, from: [back_off], to: [placed], guard: leave, completes: true,
     effects: [count_placed]}
