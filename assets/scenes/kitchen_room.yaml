# The default kitchen's room, fixtures and furniture (without the props of kitchen_props.yaml),
# for the scenes that furnish it: kitchen.yaml and kitchen_two_cans.yaml.
nodes:
  # the room: floor, ceiling and walls are static boxes tagged for the acoustics (image sources)
  - name: floor
    pose: {xyz: [-1.2, 0, -0.05]}
    shape: {box: [5.0, 4.0, 0.1]}
    body: {type: static, friction: 0.7, restitution: 0.3}
    look: {rgb: [0.55, 0.52, 0.48]}
    acoustic: stone
    tags: [floor, surface, room]
  - name: ceiling
    pose: {xyz: [-1.2, 0, 2.65]}
    shape: {box: [5.0, 4.0, 0.1]}
    body: {type: static}
    look: {rgb: [0.92, 0.92, 0.9]}
    acoustic: stone
    tags: [ceiling, room]
  - name: wall_front
    pose: {xyz: [1.35, 0, 1.3]}
    shape: {box: [0.1, 4.0, 2.6]}
    body: {type: static}
    look: {rgb: [0.85, 0.83, 0.78]}
    acoustic: stone
    tags: [wall, room]
  - name: wall_back
    pose: {xyz: [-3.75, 0, 1.3]}
    shape: {box: [0.1, 4.0, 2.6]}
    body: {type: static}
    look: {rgb: [0.85, 0.83, 0.78]}
    acoustic: stone
    tags: [wall, room]
  - name: wall_left
    pose: {xyz: [-1.2, 2.05, 1.3]}
    shape: {box: [5.0, 0.1, 2.6]}
    body: {type: static}
    look: {rgb: [0.8, 0.84, 0.86]}
    acoustic: stone
    tags: [wall, room]
  - name: wall_right
    pose: {xyz: [-1.2, -2.05, 1.3]}
    shape: {box: [5.0, 0.1, 2.6]}
    body: {type: static}
    look: {rgb: [0.8, 0.84, 0.86]}
    acoustic: stone
    tags: [wall, room]
  - name: ceiling_light
    pose: {xyz: [0.0, 0.0, 2.45]}
    light: {type: point, intensity: 1.0, rgb: [1.0, 0.97, 0.92]}
  - name: window_light
    pose: {xyz: [-1.0, 1.5, 2.0], rpy_deg: [40, 0, 0]}
    light: {type: directional, intensity: 0.35, rgb: [0.9, 0.95, 1.0]}

  # the counter along the front wall: carcass plus a stone top
  - name: counter
    pose: {xyz: [0.95, 0, 0.43]}
    shape: {box: [0.6, 2.4, 0.86]}
    body: {type: static, friction: 0.7}
    look: {rgb: [0.93, 0.93, 0.9]}
    acoustic: wood
    tags: [furniture]
    children:
      - name: counter_top
        pose: {xyz: [0, 0, 0.45]}
        shape: {box: [0.62, 2.42, 0.04]}
        look: {rgb: [0.32, 0.3, 0.3]}
        acoustic: stone
        tags: [surface]
  # the stove on the counter's right end, with a pan on it
  - name: stove
    pose: {xyz: [0.95, -0.75, 0.915]}
    shape: {box: [0.55, 0.55, 0.03]}
    body: {type: static, friction: 0.6}
    look: {rgb: [0.1, 0.1, 0.11]}
    acoustic: glass
    tags: [furniture, surface]
  - name: pan
    pose: {xyz: [0.95, -0.75, 0.932]}
    shape: {mesh: {file: ../meshes/pan_body.obj}}
    body: {type: dynamic, mass: 1.1, friction: 0.5, restitution: 0.2}
    look: {rgb: [0.2, 0.2, 0.22]}
    acoustic: metal
    tags: [cookware]
    children:
      - name: pan_handle
        pose: {xyz: [-0.2, 0, 0.035], rpy_deg: [0, 80, 0]}
        shape: {cylinder: {radius: 0.012, length: 0.18}}
        look: {rgb: [0.05, 0.05, 0.05]}
  # the microwave on the counter's left end: the alarm of the case study rings here
  - name: microwave
    pose: {xyz: [1.05, 0.9, 1.05]}
    shape: {box: [0.4, 0.5, 0.3]}
    body: {type: static}
    look: {rgb: [0.75, 0.75, 0.77]}
    acoustic: metal
    tags: [appliance, sound_source]
  # a sink cut into the counter between stove and middle (a basin below the top level)
  - name: sink
    pose: {xyz: [1.0, -0.2, 0.93]}
    shape: {box: [0.4, 0.3, 0.02]}
    body: {type: static}
    look: {rgb: [0.7, 0.72, 0.74]}
    acoustic: metal
    tags: [furniture]
  # the wall cupboard above the counter
  - name: cupboard
    pose: {xyz: [1.12, 0, 1.85]}
    shape: {box: [0.35, 2.0, 0.7]}
    body: {type: static}
    look: {rgb: [0.6, 0.45, 0.3]}
    acoustic: wood
    tags: [furniture]

  # the table on the robot's left
  - name: table
    pose: {xyz: [0.1, 0.95, 0.0]}
    children:
      - name: table_top
        pose: {xyz: [0, 0, 0.73]}
        shape: {box: [0.8, 0.8, 0.04]}
        look: {rgb: [0.55, 0.38, 0.22]}
        acoustic: wood
        tags: [surface, furniture]
      - name: table_leg_1
        pose: {xyz: [0.35, 0.35, 0.355]}
        shape: {box: [0.05, 0.05, 0.71]}
        look: {rgb: [0.45, 0.3, 0.18]}
        acoustic: wood
      - name: table_leg_2
        pose: {xyz: [-0.35, 0.35, 0.355]}
        shape: {box: [0.05, 0.05, 0.71]}
        look: {rgb: [0.45, 0.3, 0.18]}
        acoustic: wood
      - name: table_leg_3
        pose: {xyz: [0.35, -0.35, 0.355]}
        shape: {box: [0.05, 0.05, 0.71]}
        look: {rgb: [0.45, 0.3, 0.18]}
        acoustic: wood
      - name: table_leg_4
        pose: {xyz: [-0.35, -0.35, 0.355]}
        shape: {box: [0.05, 0.05, 0.71]}
        look: {rgb: [0.45, 0.3, 0.18]}
        acoustic: wood

  # the shelf against the left wall
  - name: shelf
    pose: {xyz: [-0.9, 1.82, 0.0]}
    children:
      - name: shelf_side_a
        pose: {xyz: [0.4, 0, 0.8]}
        shape: {box: [0.02, 0.3, 1.6]}
        look: {rgb: [0.7, 0.6, 0.45]}
        acoustic: wood
      - name: shelf_side_b
        pose: {xyz: [-0.4, 0, 0.8]}
        shape: {box: [0.02, 0.3, 1.6]}
        look: {rgb: [0.7, 0.6, 0.45]}
        acoustic: wood
      - name: shelf_board_1
        pose: {xyz: [0, 0, 0.4]}
        shape: {box: [0.78, 0.3, 0.02]}
        look: {rgb: [0.7, 0.6, 0.45]}
        acoustic: wood
        tags: [surface]
      - name: shelf_board_2
        pose: {xyz: [0, 0, 0.9]}
        shape: {box: [0.78, 0.3, 0.02]}
        look: {rgb: [0.7, 0.6, 0.45]}
        acoustic: wood
        tags: [surface]
      - name: shelf_board_3
        pose: {xyz: [0, 0, 1.4]}
        shape: {box: [0.78, 0.3, 0.02]}
        look: {rgb: [0.7, 0.6, 0.45]}
        acoustic: wood
        tags: [surface]

  # a cutting board that scenarios slide between a camera and the target (kinematic occluder)
  - name: occluder_board
    pose: {xyz: [0.3, -1.6, 1.2]}
    shape: {box: [0.02, 0.3, 0.4]}
    body: {type: kinematic}
    look: {rgb: [0.5, 0.5, 0.5]}
    acoustic: wood
    tags: [occluder]
