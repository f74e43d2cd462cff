# tests/control/arm: kinematics, inverse kinematics and controllers of control/arm.
kitchensim_add_test(control_arm_test
  SOURCES
    kinematic_model_test.cpp
    inverse_kinematics_test.cpp
    resolved_rate_controller_test.cpp
    joint_trajectory_test.cpp
    gripper_logic_test.cpp
    look_at_controller_test.cpp
  LIBS kitchensim_control)

# `kitchensim robot`, run in-process: its own binary because it links the whole experiment layer.
kitchensim_add_test(control_arm_cli_test
  SOURCES robot_command_test.cpp
  LIBS kitchensim_experiment)
