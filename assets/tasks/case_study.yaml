# The case study of sec. 5.2 (Fig. 8) as a Petri net: a pick-and-place task from A to B, and a
# listening process that preempts it when a foreign sound is heard. Every skill, condition and
# effect named here is bound from the vocabulary (`kitchensim vocabulary`); the skills' files
# are listed under `skills:`.
net: case_study
description: pick and place with a listening process (Fig. 8)
skills: [../skills]
# what the skills' resources are on the kitchen robot (assets/robots/kitchen_robot.urdf) and in
# the scenarios' sensors
resources:
  head_stereo_camera: {kind: stereo_camera, sensors: [head_left, head_right], fresh_frames: 2,
                       occlusion_frames: 2}
  palm_camera: {kind: camera, sensors: [palm], fresh_frames: 2, occlusion_frames: 2}
  microphone_array: {kind: microphone_array, sensors: [head_mics]}
  wrist_force_torque: {kind: force_torque, sensors: [wrist_ft], noise_n: 0.2, range_n: 200}
  gripper: {kind: gripper, sensors: [gripper]}
  arm: {kind: arm}
robot: {tcp: tcp, head_camera: head_left, posture_link: arm_link4, reach_m: 0.95,
        max_tcp_speed_mps: 0.3, gripper_open_width_m: 0.08, start_ik_seeds: 40}
# the robot's own contacts are not events (an efference copy); a sound is acted on for 2 s
hearing: {match_deg: 20, sharp_peak: 0.5, blunt_sharpness: 0.2, contact_before_s: 0.3,
          contact_after_s: 0.5, memory_s: 2.0, hand_history_s: 3.0}
association: {target_radius_m: 0.15, hand_radius_m: 0.15, search_radius_m: 0.3}
# the fixed-sensor baselines of the policy ranking: they decide as if the other camera
# delivered nothing
policies:
  head-only: {decision: local, ignore: [palm_camera]}
  hand-only: {decision: local, ignore: [head_stereo_camera]}
# guard conditions used by several transitions
conditions:
  carried_object_fell: {condition: fallen_object, which: carried}
processes:
  - {name: main, goal: placed, preemptible: true}
  - {name: listener, goal: listening, priority: 1}
places:
  # main task: localise, approach (head stereo or palm camera), grasp, transport, place
  - {name: localise_object, skill: localise_stereo, tokens: 1}
  - {name: localise_touch, skill: localise_touch}  # the head cannot see the object
  - {name: approach_head, skill: approach_head_stereo}
  - {name: approach_hand, skill: approach_palm_camera}
  - {name: move_lateral, skill: move_lateral}     # the stereo camera is occluded (Fig. 13b)
  - {name: move_vertical, skill: move_vertical}   # the palm camera is occluded (Fig. 13a)
  - {name: grasp, skill: grasp_tactile}
  - {name: transport, skill: transport}
  - {name: place_seen, skill: place_with_contact}
  - {name: place_felt, skill: place_blind}
  - {name: retreat, skill: retreat}
  - placed
  # listening process: TA / TB / TC after a sound, T1 to T4 after the search
  - {name: listening, skill: listen, tokens: 1, process: listener}
  - {name: classify_sound, skill: classify_sound, process: listener}
  - {name: search, skill: search_fallen_object, process: listener}
  - {name: widen_search, skill: search_wide, process: listener}
  - {name: alarm, skill: report_alarm, process: listener}
  - {name: unreachable, skill: report_unreachable, process: listener}
  - {name: recover_head, skill: approach_head_stereo, process: listener}
  - {name: recover_hand, skill: approach_palm_camera, process: listener}
  - {name: recover_grasp, skill: grasp_tactile, process: listener}
transitions:
  - {name: located_head, from: [localise_object], to: [approach_head], guard: leave}
  - {name: located_hand, from: [localise_object], to: [approach_hand], guard: leave}
  # touch may localise the task's own object instead of the stereo camera, by E*a (0.58 against
  # the camera's E): each gets 0.5 s for its first measurements before the other may take over
  - {name: stereo_to_touch, from: [localise_object], to: [localise_touch], switch: true,
     min_dwell_s: 0.5, guard: {condition: own_object}}
  - {name: touch_to_stereo, from: [localise_touch], to: [localise_object], switch: true,
     min_dwell_s: 0.5}
  # the object is between the pads: the hand is already where the grasp is
  - {name: located_touch, from: [localise_touch], to: [grasp], guard: leave,
     effects: [target_touched_object]}
  # a goal reached comes first in a tie with a switch (net order breaks ties)
  - {name: reached_head, from: [approach_head], to: [grasp], guard: leave}
  - {name: reached_hand, from: [approach_hand], to: [grasp], guard: leave}
  - {name: head_to_hand, from: [approach_head], to: [approach_hand], switch: true}
  - {name: hand_to_head, from: [approach_hand], to: [approach_head], switch: true}
  - {name: stereo_occluded, from: [approach_head], to: [move_lateral],
     guard: {condition: camera_occluded, resource: head_stereo_camera}}
  - {name: stereo_free, from: [move_lateral], to: [approach_head], guard: leave}
  - {name: palm_occluded, from: [approach_hand], to: [move_vertical],
     guard: {condition: camera_occluded, resource: palm_camera}}
  - {name: palm_free, from: [move_vertical], to: [approach_hand], guard: leave}
  - {name: grasped, from: [grasp], to: [transport], guard: leave,
     effects: [{effect: carrying, value: true}]}
  # the object slipped out of the hand and the listener did not take it up (a sound it did not
  # hear, or heard as another class): localise it again where it fell
  - {name: dropped, from: [transport], to: [localise_object],
     guard: {condition: hand_empty, min_held_s: 1.0},
     effects: [{effect: carrying, value: false}, target_dropped_object,
               {effect: note, text: "the object slipped out of the hand; localising it again"}]}
  - {name: at_place_seen, from: [transport], to: [place_seen], guard: leave}
  - {name: at_place_felt, from: [transport], to: [place_felt], guard: leave}
  - {name: put_down_seen, from: [place_seen], to: [retreat], guard: leave,
     effects: [{effect: carrying, value: false}]}
  - {name: put_down_felt, from: [place_felt], to: [retreat], guard: leave,
     effects: [{effect: carrying, value: false}]}
  - {name: retreated, from: [retreat], to: [placed], guard: leave, effects: [count_placed]}
  # after T2 the fallen object is picked too: the primary task starts again from the goal
  - {name: next_object, from: [placed], to: [localise_object],
     guard: {condition: objects_pending}, effects: [next_queued_object]}
  - {name: object_missing, from: [localise_object], to: [placed],
     guard: {condition: queued_object_not_found, resource: head_stereo_camera, after_s: 5.0},
     effects: [give_up_queued_object,
               {effect: note, text: "T2: the fallen object is not where it fell; given up"}]}
  - {name: sound_heard, completes: true, from: [listening], to: [classify_sound], guard: {event: sound},
     preempts: main, effects: [reset_search]}
  - {name: TA_object_fell, completes: true, from: [classify_sound], to: [search], guard: {condition: sound_class, class: impact}}
  - {name: TB_unknown_sound, completes: true, from: [classify_sound], to: [listening],
     guard: {condition: sound_class, class: unknown}, resumes: main}
  - {name: TC_alarm, completes: true, from: [classify_sound], to: [alarm],
     guard: {condition: sound_class, class: alarm}, effects: [{effect: note, text: "TC: alarm noted"}]}
  - {name: alarm_reported, from: [alarm], to: [listening], guard: leave, resumes: main}
  - {name: T1_carried_fell_head, completes: true, from: [search], to: [recover_head],
     guard: {condition: carried_object_fell}, effects: [target_fallen_object]}
  - {name: T1_carried_fell_hand, completes: true, from: [search], to: [recover_hand],
     guard: {condition: carried_object_fell}, effects: [target_fallen_object]}
  - {name: recovered_head, from: [recover_head], to: [recover_grasp], guard: leave}
  - {name: recovered_hand, from: [recover_hand], to: [recover_grasp], guard: leave}
  - {name: recover_head_to_hand, from: [recover_head], to: [recover_hand], switch: true}
  - {name: recover_hand_to_head, from: [recover_hand], to: [recover_head], switch: true}
  - {name: regrasped, from: [recover_grasp], to: [listening], guard: leave, resumes: main,
     effects: [{effect: carrying, value: true}]}
  - {name: T2_other_object_fell, completes: true, from: [search], to: [listening],
     guard: {condition: fallen_object, which: other}, resumes: main,
     effects: [queue_fallen_object,
               {effect: note, text: "T2: another object fell within reach; it is picked next"}]}
  - {name: T3_nothing_found, from: [search], to: [widen_search],
     guard: {condition: nothing_found, after_s: 2.5, after_widening: false},
     effects: [count_widened_search]}
  - {name: widened, from: [widen_search], to: [search], guard: leave}
  - {name: T3_search_exhausted, from: [search], to: [listening],
     guard: {condition: nothing_found, after_s: 2.5, after_widening: true}, resumes: main,
     effects: [{effect: note, text: "T3: nothing found near the sound"}]}
  - {name: T4_unreachable, completes: true, from: [search], to: [unreachable],
     guard: {condition: fallen_object, which: unreachable},
     effects: [{effect: note, text: "T4: the fallen object is out of reach"}]}
  - {name: unreachable_reported, from: [unreachable], to: [listening], guard: leave,
     resumes: main}
