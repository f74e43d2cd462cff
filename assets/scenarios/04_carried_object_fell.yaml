# 04: T1 of the case study (Fig. 8): the carried object fell. Just after the grasp, as the hand
# lifts the can, the gripper's drive faults and springs open for 0.3 s: the can drops 2 cm back
# onto the counter and stays upright. The fingers feel it go (gripper state lost) and the
# transport waits. The listener hears the can land (TA; the sound rings into the grasp's own, but
# the hand has lost what it carried, so it is not taken for the robot's own contact), the head
# turns to the sound and the stereo camera finds the can there while the gripper holds nothing:
# the carried object fell (T1). The robot approaches it again (head stereo or palm camera, by
# utility), grasps it (regrasped) and the primary task resumes the transport to B.
# Seed 1: the fault at 5.0 s, TA 5.17 s, T1 6.30 s, regrasped 8.81 s, retreated 13.59 s.
name: 04_carried_object_fell
description: TA then T1 (the carried object fell, grasp it again) during the transport
scene: ../scenes/kitchen.yaml
seed: 1
duration_s: 40
task:
  file: ../tasks/case_study.yaml
  object: green_can
  start: {xyz: [0.72, 0.08, 0.961]}
  place: [0.72, -0.22]
disturbances:
  - sensor_off: {sensor: gripper, from: 5.0, to: 5.3}
cameras:
  head_left: {width_px: 320, height_px: 240, rate_hz: 10}
  head_right: {width_px: 320, height_px: 240, rate_hz: 10}
  palm: {rate_hz: 15}
