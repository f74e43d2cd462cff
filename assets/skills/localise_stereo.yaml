# Localise the object with the head stereo camera (sec. 5.2): the head turns to where the object
# is expected and the skill ends once the stereo pair has a fresh estimate of it.
skill: localise_stereo
description: look at the expected region and localise the object with the head stereo camera
goals: [object_localised]
comparison: {parameter: time, value: 1.0, gain: 1.0}
resources:
  - column: localisation
    cooperative:
      - {resource: head_stereo_camera, rule_base: ../fuzzy/camera_quality.fll}
hybrid_motion:
  controller: look_for_object
  control_frame: H
  gains: {head_gain: 5.0, target_drift_mps: 0.0005, target_gate_sigma: 4.0}
# the camera's first frames take 0.2 s
leave_condition: {condition: object_localised, parameters: {min_held_s: 0.2}}
# waiting here for an approach with E*a above 0 (or for touch) ends the task after 10 s
timeout_s: 10
commands:
  - {command: activate, resource: head_stereo_camera}
# memory factor m of eq. (6): the defaults MemoryFactor documents, stated here
memory: {initial: 1.0, minimum: 0.5, maximum: 1.0, abort_step: 0.1, success_step: 0.05}
