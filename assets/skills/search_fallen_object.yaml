# After an impact sound: turn the head towards the sound's direction and search for the fallen
# object with the stereo camera (sec. 5.2). It needs the sound direction and the camera, two
# complementary resources. The only skill reaching its goal: a = 1.
skill: search_fallen_object
description: align the stereo camera with the sound direction and look for the object
goals: [fallen_object_found]
comparison: {parameter: time, value: 2.0}
resources:
  - column: sound_direction
    cooperative:
      - {resource: microphone_array, rule_base: ../fuzzy/microphone_array_quality.fll}
  - column: vision
    cooperative:
      - {resource: head_stereo_camera, rule_base: ../fuzzy/camera_quality.fll}
hybrid_motion:
  controller: head_look_at
  control_frame: H
  # where the sound's ray meets the counter (a direction more than 0.05 down; 0.2 to 3 m away),
  # else 1.5 m along it; audio-visual consistency: sightings count after 1 s, a fallen object is
  # found after 3 frames in one place (within 2 cm); sightings within 6 cm of a known object or
  # 10 cm of the holding hand are that object; a widened search accepts twice the angle
  set_points: {down_threshold: 0.05, default_range_m: 1.5, min_range_m: 0.2, max_range_m: 3.0,
               settle_s: 1.0, consistent_frames: 3, consistent_spread_m: 0.02,
               known_object_radius_m: 0.06, hand_radius_m: 0.1, widened_factor: 2.0}
  gains: {head_gain: 5.0}
leave_condition: {condition: elapsed, parameters: {duration_s: 4.0}}
commands:
  - {command: activate, resource: head_stereo_camera}
  - {command: activate, resource: microphone_array}
# memory factor m of eq. (6): the defaults MemoryFactor documents, stated here
memory: {initial: 1.0, minimum: 0.5, maximum: 1.0, abort_step: 0.1, success_step: 0.05}
