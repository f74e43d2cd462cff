# The listening process beside the main task (sec. 5.2): the microphone array waits for a
# foreign sound. It moves nothing; its affinity is configured (no alternative to compare with).
skill: listen
description: wait for impact sounds with the microphone array
goals: [sound_heard]
affinity: 1.0
resources:
  - column: hearing
    cooperative:
      - {resource: microphone_array, rule_base: ../fuzzy/microphone_array_quality.fll}
hybrid_motion:
  controller: hold
  control_frame: B
leave_condition: {condition: sound_heard}
commands:
  - {command: activate, resource: microphone_array}
# memory factor m of eq. (6): the defaults MemoryFactor documents, stated here
memory: {initial: 1.0, minimum: 0.5, maximum: 1.0, abort_step: 0.1, success_step: 0.05}
