# 08: TC and TB of the case study (Fig. 8). The microwave's alarm beeps during the approach: the
# listener classifies it as an alarm (TC_alarm), the head looks at the source and the robot notes
# it (report_alarm), then the primary task resumes. Later, cutlery clatters in the far corner of
# the kitchen: the listener classifies it as unknown (TB_unknown_sound) and the primary task goes
# on at once.
name: 08_alarm_and_unknown_sound
description: an alarm (TC) and an unknown sound (TB) during the pick and place
scene: ../scenes/kitchen.yaml
seed: 1
duration_s: 40
task:
  file: ../tasks/case_study.yaml
  object: green_can
  start: {xyz: [0.72, 0.08, 0.961]}
  place: [0.72, -0.22]
audio:
  sounds:
    - alarm: {time: 1.5, node: microwave, frequency_hz: 2500, beep_s: 0.2, gap_s: 0.2,
              beep_count: 4, amplitude_pa: 0.2}
    - unknown: {time: 4.2, position: [-3.0, 1.5, 1.2], kind: clatter, duration_s: 1.0,
                amplitude_pa: 0.2}
cameras:
  head_left: {width_px: 320, height_px: 240, rate_hz: 10}
  head_right: {width_px: 320, height_px: 240, rate_hz: 10}
  palm: {rate_hz: 15}
