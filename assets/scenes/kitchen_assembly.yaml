# The default kitchen (kitchen.yaml) with an assembly cell on the counter, for the second task
# (assets/tasks/assembly.yaml, the paper's sec. 2 and Figs. 2 and 4): a wooden fixture block the
# can is put onto, and two fixed cameras on the front wall that watch the counter between A
# (0.72, 0.08) and the fixture, as a workcell's calibrated cameras would.
name: kitchen_assembly
gravity: [0, 0, -9.81]
nodes:
  - include: kitchen_room.yaml
  - include: kitchen_props.yaml
  # a 12 x 12 x 6 cm beech block on the counter top (z = 0.90 m): its top at 0.96 m. The can
  # (6.6 cm) stands on it with 2.7 cm to spare on each side.
  - name: fixture
    pose: {xyz: [0.72, -0.25, 0.93]}
    shape: {box: [0.12, 0.12, 0.06]}
    body: {type: static, friction: 0.7}
    look: {rgb: [0.78, 0.6, 0.42]}
    acoustic: wood
    tags: [furniture, surface, fixture]
  # the cell's cameras: on brackets 2 cm in front of the front wall, 0.2 m above the counter top
  # and 0.67 m apart, each in OpenCV's optical convention aimed at (0.72, -0.085, 0.99), the
  # middle of A and the fixture, 0.66 m away, looking 9.6 deg down (rpy from a look-at: z_C
  # towards the target, x_C = z_C x z_W, horizontal). So low a view sees the can's side below a
  # hand that holds it from above.
  - name: cell_camera_left
    pose: {xyz: [1.28, 0.25, 1.10], rpy_deg: [-99.57, 0, 120.89]}
  - name: cell_camera_right
    pose: {xyz: [1.28, -0.42, 1.10], rpy_deg: [-99.57, 0, 59.11]}

robots:
  - name: robot
    urdf: ../robots/kitchen_robot.urdf
    sensors: ../robots/kitchen_robot_sensors.yaml
    pose: {xyz: [0, 0, 0]}
