# The default kitchen with a second soda can like the task's green can, standing on the shelf
# behind the table until a scenario drops or spawns it (scenarios 05 and 07: another similar
# object falls, within reach and out of it).
name: kitchen_two_cans
gravity: [0, 0, -9.81]
nodes:
  - include: kitchen_room.yaml
  - include: kitchen_props.yaml
  # the same 330 ml can as green_can (6.6 cm x 12.2 cm, 0.35 kg)
  - name: spare_green_can
    pose: {xyz: [-0.9, 1.62, 0.971]}
    shape: {cylinder: {radius: 0.033, length: 0.122}}
    body: {type: dynamic, mass: 0.35, friction: 0.6, restitution: 0.2, rolling_friction: 0.001}
    look: {rgb: [0.1, 0.6, 0.2]}
    acoustic: metal
    tags: [graspable, can]

robots:
  - name: robot
    urdf: ../robots/kitchen_robot.urdf
    sensors: ../robots/kitchen_robot_sensors.yaml
    pose: {xyz: [0, 0, 0]}
