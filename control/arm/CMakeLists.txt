# control/arm: kinematics from the URDF description (common/robot_description.h), inverse kinematics, the Cartesian resolved-rate
# controller, joint trajectories, gripper logic and the head's look-at controller. urdfdom and
# Eigen only: the simulator drives Bullet's joint motors with what these compute.
target_sources(kitchensim_control PRIVATE
  kinematic_model.cpp
  inverse_kinematics.cpp
  resolved_rate_controller.cpp
  joint_trajectory.cpp
  gripper_logic.cpp
  look_at_controller.cpp
)
