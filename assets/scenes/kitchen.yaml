# The default kitchen: a 5 m x 4 m x 2.6 m room. World frame: z up, floor at z = 0.
# The robot stands at the origin facing +x, in front of the counter (top at 0.9 m); the table
# (top at 0.75 m) is on its left, the shelf behind the table. Props live in kitchen_props.yaml.
name: kitchen
gravity: [0, 0, -9.81]
nodes:
  - include: kitchen_room.yaml
  - include: kitchen_props.yaml

# the robot stands at the origin facing +x: counter in front, table on its left
robots:
  - name: robot
    urdf: ../robots/kitchen_robot.urdf
    sensors: ../robots/kitchen_robot_sensors.yaml
    pose: {xyz: [0, 0, 0]}
