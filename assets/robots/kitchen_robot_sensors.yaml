# The kitchen robot's sensors (sim/scene/robot_sensors.h): where each sits on
# kitchen_robot.urdf and its model. A scene's robot placement names this file; a scenario's
# `cameras:` overrides any field per camera.
#
# Head stereo pair: two 640x480 cameras, 60 deg horizontal field of view (f = 554 px), 15 Hz, on
# the pan-tilt head with the URDF's 0.1 m baseline. Their good range is 0.4 to 1.5 m: the depth
# error per pixel of disparity is z^2 / (f b), 2.9 mm at 0.4 m and 41 mm at 1.5 m before the
# sub-pixel refinement, and nearer than 0.4 m the object leaves one camera's view.
# Palm camera: 320x240, 90 deg (f = 160 px) at 30 Hz with a wide-angle lens's mild barrel
# distortion that perception must undo; good range 0.1 to 0.4 m, the last part of an approach.
cameras:
  head_left: {mount: head_left, width_px: 640, height_px: 480, fov_deg: 60, rate_hz: 15,
              good_range_m: [0.4, 1.5]}
  head_right: {mount: head_right, width_px: 640, height_px: 480, fov_deg: 60, rate_hz: 15,
               good_range_m: [0.4, 1.5]}
  palm: {mount: palm, width_px: 320, height_px: 240, fov_deg: 90, rate_hz: 30,
         distortion: [-0.08, 0.012, 0.0, 0.0, 0.0], good_range_m: [0.1, 0.4]}
stereo_pairs: [[head_left, head_right]]
# the array's geometry (microphone positions in the frame of head_mics) is its own file
microphone_array: {link: head_mics, geometry: head_mics.yaml}
# the fixed joint between the flange and the hand measures the wrench, expressed at wrist_ft
force_torque: {link: hand, frame: wrist_ft}
tactile_pads: [left_pad, right_pad]
# each 18 x 30 mm pad carries a taxel array (sim/sensors/tactile_array_spec.h): 5 x 8 cells of
# 3.4 mm (DSA 9205-like) under a skin that spreads a load by 1 mm, 0.01 N of noise per cell; the
# centre of pressure of a grasp's contact line is good to 0.3 mm (0.13 mm from the taxels,
# TactileArrayTest; up to 0.32 mm on a held cup, GraspTest)
tactile_array: {taxels: [5, 8], pitch_m: 0.0034, spread_m: 0.001, noise_N: 0.01, min_force_N: 0.5,
                accuracy_m: 0.0003}
gripper: {name: gripper, finger_joints: [left_finger_joint, right_finger_joint]}
