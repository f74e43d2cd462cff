# The case study of sec. 5.2 (Fig. 8) as a Petri net: a pick-and-place task from A to B, and a
# listening process that preempts it when a foreign sound is heard. The skill set of the whole
# case study is defined with the scenarios; assets/skills holds the approach and place skills.
net: case_study
description: pick and place with a listening process (Fig. 8)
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
  # the stereo camera has not found the object for a while: touch may take over, by E*a
  - {name: stereo_to_touch, from: [localise_object], to: [localise_touch], switch: true,
     guard: {condition: localisation_stalled}}
  - {name: touch_to_stereo, from: [localise_touch], to: [localise_object], switch: true}
  # the object is between the pads: the hand is already where the grasp is
  - {name: located_touch, from: [localise_touch], to: [grasp], guard: leave}
  - {name: head_to_hand, from: [approach_head], to: [approach_hand], switch: true}
  - {name: hand_to_head, from: [approach_hand], to: [approach_head], switch: true}
  - {name: stereo_occluded, from: [approach_head], to: [move_lateral],
     guard: {condition: stereo_camera_occluded}}
  - {name: stereo_free, from: [move_lateral], to: [approach_head], guard: leave}
  - {name: palm_occluded, from: [approach_hand], to: [move_vertical],
     guard: {condition: palm_camera_occluded}}
  - {name: palm_free, from: [move_vertical], to: [approach_hand], guard: leave}
  - {name: reached_head, from: [approach_head], to: [grasp], guard: leave}
  - {name: reached_hand, from: [approach_hand], to: [grasp], guard: leave}
  - {name: grasped, from: [grasp], to: [transport], guard: leave}
  - {name: at_place_seen, from: [transport], to: [place_seen], guard: leave}
  - {name: at_place_felt, from: [transport], to: [place_felt], guard: leave}
  - {name: put_down_seen, from: [place_seen], to: [retreat], guard: leave}
  - {name: put_down_felt, from: [place_felt], to: [retreat], guard: leave}
  - {name: retreated, from: [retreat], to: [placed], guard: leave}
  # after T2 the fallen object is picked too: the primary task starts again from the goal
  - {name: next_object, from: [placed], to: [localise_object],
     guard: {condition: object_pending}}
  - {name: object_missing, from: [localise_object], to: [placed],
     guard: {condition: object_not_found}}
  - {name: sound_heard, from: [listening], to: [classify_sound], guard: {event: sound},
     preempts: main}
  - {name: TA_object_fell, from: [classify_sound], to: [search], guard: {condition: object_fell}}
  - {name: TB_unknown_sound, from: [classify_sound], to: [listening],
     guard: {condition: unknown_sound}, resumes: main}
  - {name: TC_alarm, from: [classify_sound], to: [alarm], guard: {condition: alarm_ringing}}
  - {name: alarm_reported, from: [alarm], to: [listening], guard: leave, resumes: main}
  - {name: T1_carried_fell_head, from: [search], to: [recover_head],
     guard: {condition: carried_object_fell}}
  - {name: T1_carried_fell_hand, from: [search], to: [recover_hand],
     guard: {condition: carried_object_fell}}
  - {name: recover_head_to_hand, from: [recover_head], to: [recover_hand], switch: true}
  - {name: recover_hand_to_head, from: [recover_hand], to: [recover_head], switch: true}
  - {name: recovered_head, from: [recover_head], to: [recover_grasp], guard: leave}
  - {name: recovered_hand, from: [recover_hand], to: [recover_grasp], guard: leave}
  - {name: regrasped, from: [recover_grasp], to: [listening], guard: leave, resumes: main}
  - {name: T2_other_object_fell, from: [search], to: [listening],
     guard: {condition: other_object_fell}, resumes: main}
  - {name: T3_nothing_found, from: [search], to: [widen_search],
     guard: {condition: nothing_found}}
  - {name: widened, from: [widen_search], to: [search], guard: leave}
  - {name: T3_search_exhausted, from: [search], to: [listening],
     guard: {condition: search_exhausted}, resumes: main}
  - {name: T4_unreachable, from: [search], to: [unreachable],
     guard: {condition: object_unreachable}}
  - {name: unreachable_reported, from: [unreachable], to: [listening], guard: leave,
     resumes: main}
