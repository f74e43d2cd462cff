# The robot head's microphone array, mounted at the URDF frame `head_mics`.
# Array frame M: x forward, y left, z up (origin at the centre of the head); positions in metres.
# Two rings that are rotated 45 degrees against each other: four microphones around the lower head
# (radius 8 cm, 3.5 cm below the centre) and four on the crown (radius 5.7 cm, 4.5 cm above).
# The 8 cm height difference makes elevation observable; the aperture is 16 cm, like the head.
name: head_mics
sample_rate_hz: 16000
microphones:
  - [0.080, 0.000, -0.035]
  - [0.000, 0.080, -0.035]
  - [-0.080, 0.000, -0.035]
  - [0.000, -0.080, -0.035]
  - [0.040, 0.040, 0.045]
  - [-0.040, 0.040, 0.045]
  - [-0.040, -0.040, 0.045]
  - [0.040, -0.040, 0.045]
