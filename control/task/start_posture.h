#pragma once

#include <Eigen/Geometry>
#include <cstdint>

#include "control/task/task_model.h"

namespace kitchensim::control {

/// The robot's configuration as a task starts: the tcp at p_WE pointing down (the top-down grasp
/// orientation), found by inverse kinematics from the mid-range posture and from
/// robot.start_ik_seeds - 1 random seeds; of the solutions that keep every arm joint 0.5 rad
/// from its limits (room for the approach to move), the one with the task's posture link lowest
/// (a raised elbow stands in the head cameras' view of the counter). The mid-range posture when
/// none converges. Random seeds come from the stream "start_posture" of `seed`.
/// @param X_WB the robot's base in the world.
Eigen::VectorXd StartPosture(const TaskModel& model, const Eigen::Isometry3d& X_WB,
                             const Eigen::Vector3d& p_WE, std::uint64_t seed);

}  // namespace kitchensim::control
