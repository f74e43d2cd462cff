# T4 (sec. 5.2): the fallen object lies out of the arm's reach; the robot reports it (a note in
# events.csv) while looking at it, and the primary task resumes.
skill: report_unreachable
description: report that the fallen object is out of reach
goals: [unreachable_reported]
affinity: 1.0
resources:
  - column: vision
    cooperative:
      - {resource: head_stereo_camera, rule_base: ../fuzzy/camera_quality.fll}
hybrid_motion:
  controller: report
  control_frame: H
  gains: {head_gain: 5.0}
leave_condition: {condition: elapsed, parameters: {duration_s: 1.0}}
# memory factor m of eq. (6): the defaults MemoryFactor documents, stated here
memory: {initial: 1.0, minimum: 0.5, maximum: 1.0, abort_step: 0.1, success_step: 0.05}
