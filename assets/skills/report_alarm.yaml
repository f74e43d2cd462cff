# TC (sec. 5.2): an alarm rang; the head looks at its source for a second, the runner notes it
# in events.csv, and the primary task resumes.
skill: report_alarm
description: look at the alarm's source and note it
goals: [alarm_noted]
affinity: 1.0
resources:
  - column: hearing
    cooperative:
      - {resource: microphone_array, rule_base: ../fuzzy/microphone_array_quality.fll}
hybrid_motion:
  controller: report
  control_frame: H
  gains: {head_gain: 5.0}
leave_condition: {condition: elapsed, parameters: {duration_s: 1.0}}
# memory factor m of eq. (6): the defaults MemoryFactor documents, stated here
memory: {initial: 1.0, minimum: 0.5, maximum: 1.0, abort_step: 0.1, success_step: 0.05}
