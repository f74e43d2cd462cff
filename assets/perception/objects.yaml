# Target props of the default kitchen as the cameras see them (read by perception's
# ObjectCatalogue). rgb: the colour under white light, 0-255; size_m: the characteristic
# diameter (the diameter of a circle with the silhouette's area as the palm camera sees the
# prop from above). hsv_range: [h_lo_deg, h_hi_deg, s_min, s_max, v_min, v_max] overrides the
# range derived from rgb.
objects:
  - name: red_cup
    description: red mug, seen from above its rim
    rgb: [200, 30, 30]
    size_m: 0.08
  - name: blue_bowl
    description: blue cereal bowl
    rgb: [30, 60, 200]
    size_m: 0.15
  - name: green_can
    description: green soda can
    rgb: [30, 170, 50]
    size_m: 0.066
  - name: yellow_box
    description: yellow food box, top face
    rgb: [230, 200, 30]
    size_m: 0.10
  - name: white_plate
    description: white dinner plate (achromatic, found as the brightest low-saturation blob)
    rgb: [240, 240, 235]
    size_m: 0.26
