# The listener's decision point after a sound (Fig. 8): the sound's class decides between TA
# (impact: an object fell), TB (unknown: ignore and resume) and TC (an alarm).
skill: classify_sound
description: hold still while the sound's class decides TA, TB or TC
goals: [sound_classified]
affinity: 1.0
resources:
  - column: hearing
    cooperative:
      - {resource: microphone_array, rule_base: ../fuzzy/microphone_array_quality.fll}
hybrid_motion:
  controller: hold
  control_frame: B
leave_condition: {condition: sound_classified}
# memory factor m of eq. (6): the defaults MemoryFactor documents, stated here
memory: {initial: 1.0, minimum: 0.5, maximum: 1.0, abort_step: 0.1, success_step: 0.05}
