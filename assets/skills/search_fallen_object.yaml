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
  target: sound_direction
  gains: {pan_gain: 3.0, tilt_gain: 3.0}
leave_condition: {condition: search_finished, parameters: {timeout_s: 4.0}}
commands:
  - {command: activate, resource: head_stereo_camera}
  - {command: activate, resource: microphone_array}
