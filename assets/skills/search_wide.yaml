# T3 (sec. 5.2): the first search found nothing near the sound's direction, so the head sweeps
# a wider sector around it before the audio-visual check is made again.
skill: search_wide
description: sweep the head +-25 degrees about the sound direction
goals: [fallen_object_found]
comparison: {parameter: time, value: 4.0, gain: 1.0}
resources:
  - column: vision
    cooperative:
      - {resource: head_stereo_camera, rule_base: ../fuzzy/camera_quality.fll}
hybrid_motion:
  controller: head_scan
  control_frame: H
  set_points: {scan_amplitude_deg: 25.0, scan_period_s: 2.0}
  gains: {head_gain: 5.0}
leave_condition: {condition: elapsed, parameters: {duration_s: 4.0}}
# memory factor m of eq. (6): the defaults MemoryFactor documents, stated here
memory: {initial: 1.0, minimum: 0.5, maximum: 1.0, abort_step: 0.1, success_step: 0.05}
