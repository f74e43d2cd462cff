%YAML:1.0
---
image_width: 320
image_height: 240
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1e300, 0., 159.5, 0., 170., 119.5, 0., 0., 1. ]
distortion_coefficients: !!openct-matrix
   rows: 1
   cols: T:5
   dt: d
   data: [ -0.28, 0.09, 0., 0., -0.012 ]
