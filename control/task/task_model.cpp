#include "control/task/task_model.h"

#include "common/input_error.h"

namespace kitchensim::control {
namespace {

int RequireLink(const KinematicModel& model, const TaskDefinition& task, const std::string& key,
                const std::string& name) {
  const std::optional<int> link = model.FindLink(name);
  if (!link) {
    std::string known;
    for (const auto& l : model.links()) known += (known.empty() ? "" : ", ") + l.name;
    throw InputError(task.file(), task.robot().line, "robot." + key,
                     "the robot has no link '" + name + "' (its links are: " + known + ")");
  }
  return *link;
}

}  // namespace

Eigen::Matrix3d TopDownGraspRotation() {
  Eigen::Matrix3d R;
  R << -1, 0, 0, 0, 1, 0, 0, 0, -1;
  return R;
}

TaskModel::TaskModel(std::shared_ptr<const TaskDefinition> definition,
                     std::shared_ptr<const KinematicModel> kinematics, TaskSpec spec)
    : definition_(std::move(definition)),
      kinematics_(std::move(kinematics)),
      spec_(std::move(spec)) {
  const KinematicModel& model = *kinematics_;
  const TaskRobotNames& names = definition_->robot();
  robot_.base_link = model.LinkIndex(model.links().front().name);
  robot_.tcp_link = RequireLink(model, *definition_, "tcp", names.tcp);
  robot_.head_camera_link = RequireLink(model, *definition_, "head_camera", names.head_camera);
  robot_.posture_link = RequireLink(model, *definition_, "posture_link", names.posture_link);
  const KinematicChain arm = model.Chain(robot_.base_link, robot_.tcp_link);
  if (arm.position_indices.empty()) {
    throw InputError(definition_->file(), names.line, "robot.tcp",
                     "no moving joint between the robot's base and '" + names.tcp + "'");
  }
  robot_.shoulder_link =
      model.joints()[model.PositionJoint(arm.position_indices.front())].child_link;
}

Eigen::Isometry3d TaskModel::GraspPose(const Eigen::Vector3d& p_WO) const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = TopDownGraspRotation();
  X.translation() = Eigen::Vector3d(p_WO.x(), p_WO.y(), spec_.surface_z_m + spec_.grasp_height_m);
  return X;
}

}  // namespace kitchensim::control
