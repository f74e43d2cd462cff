# The graspable props of the default kitchen, with real-world sizes and masses.
# Counter top at z = 0.9 m, table top at z = 0.75 m. Cylinders are centred on their origin, the
# revolved meshes (scripts/make-kitchen-meshes) stand on theirs.
nodes:
  # the case study's object: a red ceramic mug (8 cm x 9.5 cm, 0.30 kg)
  - name: red_mug
    pose: {xyz: [0.75, 0.25, 0.9]}
    shape: {mesh: {file: ../meshes/mug_body.obj}}
    body: {type: dynamic, mass: 0.30, friction: 0.8, restitution: 0.15, rolling_friction: 0.001}
    look: {rgb: [0.8, 0.1, 0.08]}
    acoustic: ceramic
    tags: [graspable, mug, target]
    children:
      - name: red_mug_handle
        pose: {xyz: [0.048, 0, 0.05]}
        shape: {box: [0.016, 0.012, 0.06]}
        look: {rgb: [0.8, 0.1, 0.08]}
  - name: white_mug
    pose: {xyz: [0.98, 0.08, 0.9]}
    shape: {mesh: {file: ../meshes/mug_body.obj}}
    body: {type: dynamic, mass: 0.30, friction: 0.8, restitution: 0.15, rolling_friction: 0.001}
    look: {rgb: [0.92, 0.92, 0.9]}
    acoustic: ceramic
    tags: [graspable, mug]
    children:
      - name: white_mug_handle
        pose: {xyz: [0.048, 0, 0.05]}
        shape: {box: [0.016, 0.012, 0.06]}
        look: {rgb: [0.92, 0.92, 0.9]}
  # a 330 ml soda can (6.6 cm x 12.2 cm, 0.35 kg full)
  - name: green_can
    pose: {xyz: [0.9, 0.42, 0.961]}
    shape: {cylinder: {radius: 0.033, length: 0.122}}
    body: {type: dynamic, mass: 0.35, friction: 0.6, restitution: 0.2, rolling_friction: 0.001}
    look: {rgb: [0.1, 0.6, 0.2]}
    acoustic: metal
    tags: [graspable, can]
  # a 400 g tin of tomatoes (7.4 cm x 11 cm)
  - name: tomato_can
    pose: {xyz: [0.25, 0.8, 0.805]}
    shape: {cylinder: {radius: 0.037, length: 0.11}}
    body: {type: dynamic, mass: 0.45, friction: 0.6, restitution: 0.2, rolling_friction: 0.001}
    look: {rgb: [0.85, 0.45, 0.1]}
    acoustic: metal
    tags: [graspable, can]
  # a glass wine bottle (7 cm x 28 cm, 0.75 kg full)
  - name: glass_bottle
    pose: {xyz: [1.05, 0.35, 0.9]}
    shape: {mesh: {file: ../meshes/bottle.obj}}
    body: {type: dynamic, mass: 0.75, friction: 0.5, restitution: 0.1, rolling_friction: 0.001}
    look: {rgb: [0.15, 0.35, 0.2]}
    acoustic: glass
    tags: [graspable, bottle]
  # a 0.5 l plastic water bottle (6.5 cm x 21 cm, 0.52 kg full)
  - name: plastic_bottle
    pose: {xyz: [-0.05, 1.1, 0.855]}
    shape: {cylinder: {radius: 0.0325, length: 0.21}}
    body: {type: dynamic, mass: 0.52, friction: 0.5, restitution: 0.3, rolling_friction: 0.001}
    look: {rgb: [0.55, 0.75, 0.95]}
    acoustic: plastic
    tags: [graspable, bottle]
  # a dinner plate (24 cm, 0.5 kg)
  - name: white_plate
    pose: {xyz: [0.1, 0.65, 0.75]}
    shape: {mesh: {file: ../meshes/plate.obj}}
    body: {type: dynamic, mass: 0.5, friction: 0.6, restitution: 0.1}
    look: {rgb: [0.95, 0.95, 0.93]}
    acoustic: ceramic
    tags: [graspable, plate]
  # a cereal bowl (15 cm x 6 cm, 0.35 kg)
  - name: blue_bowl
    pose: {xyz: [-0.15, 0.75, 0.75]}
    shape: {mesh: {file: ../meshes/bowl.obj}}
    body: {type: dynamic, mass: 0.35, friction: 0.6, restitution: 0.1}
    look: {rgb: [0.15, 0.3, 0.8]}
    acoustic: ceramic
    tags: [graspable, bowl]
  # a cracker box (16 x 6 x 21 cm, 0.41 kg)
  - name: yellow_box
    pose: {xyz: [0.8, 0.58, 1.005]}
    shape: {box: [0.16, 0.06, 0.21]}
    body: {type: dynamic, mass: 0.41, friction: 0.6, restitution: 0.1}
    look: {rgb: [0.95, 0.8, 0.1]}
    acoustic: cardboard
    tags: [graspable, box]
  # a wooden cutting board on the table (30 x 20 x 2 cm, 0.6 kg)
  - name: cutting_board
    pose: {xyz: [0.3, 1.15, 0.76]}
    shape: {box: [0.3, 0.2, 0.02]}
    body: {type: dynamic, mass: 0.6, friction: 0.7, restitution: 0.2}
    look: {rgb: [0.75, 0.58, 0.38]}
    acoustic: wood
    tags: [graspable, board]
  # a glass on the shelf
  - name: drinking_glass
    pose: {xyz: [-0.9, 1.82, 0.965]}
    shape: {cylinder: {radius: 0.035, length: 0.11}}
    body: {type: dynamic, mass: 0.25, friction: 0.5, restitution: 0.1, rolling_friction: 0.001}
    look: {rgb: [0.8, 0.9, 0.95]}
    acoustic: glass
    tags: [graspable, glass]
