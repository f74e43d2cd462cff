#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "common/yaml_node.h"
#include "control/task/task_model.h"
#include "perception/vision/object_appearance.h"
#include "sim/scene/scene.h"

namespace kitchensim::cli {

/// A scenario's task (model, loaded once, shared read-only): the task file (net, skills, rule
/// bases, resources, vocabulary bindings; see control::TaskDefinition) bound to the scene's first
/// robot, and this scenario's a-priori knowledge. Format (YAML, the scenario's `task:` key; paths
/// relative to the scenario):
///   file: ../tasks/case_study.yaml     the task file (required)
///   objects: perception/objects.yaml   the catalogue of looks (default: in the assets folder)
///   object: green_can                  the scene node to pick (ground truth only)
///   look: green_can                    its catalogue entry (what perception looks for)
///   start: {xyz: [x, y, z]}            optional: the object's pose at t = 0 (a sweep varies it)
///   search: [x, y, z]                  where the robot expects the object (default: start)
///   place: [x, y] or [x, y, z]         B on the support surface, or on a support whose top is
///                                      at z (a fixture) [m]
///   place_step: [dx, dy]               each further object (T2) goes this far from the last [m]
///   carry_height_m: 0.2                tcp above the surface while carrying (0.1 to 0.5)
///   surface_z_m: 0.9                   the support's height at A (and at B unless place has z)
///   policy: global                     default decision policy (--policy overrides it): global,
///                                      local, random or one of the task file's policies
///   robot_start: {xyz: [x, y, z]}      the tcp's start position, pointing down (IK)
///   switch_hysteresis: 0.0             margin in E*a an optional switch must beat
///   collision_force_n: 20              a robot contact this hard, not the hand handling an
///                                      object, is a collision and fails the episode [N]
struct TaskConfig {
  std::filesystem::path file;  ///< the task file, resolved
  std::shared_ptr<const control::TaskModel> model;
  std::shared_ptr<const RobotDescription> robot;  ///< the scene's robot the model is bound to
  std::shared_ptr<const perception::ObjectCatalogue> catalogue;
  std::filesystem::path catalogue_file;
  std::string object_node;
  std::optional<Eigen::Isometry3d> X_WO_start;
  Eigen::Vector3d p_WE_start{0.3, -0.5, 1.05};
  std::string policy = "global";
  double collision_force_N = 20.0;
};

/// @param base a task read before for the same scene (a sweep's base scenario): its definition,
///        kinematics and catalogue are shared when the files are the same.
/// @throws InputError with file, line and key.
TaskConfig ReadTaskConfig(const YamlNode& node, const sim::Scene& scene,
                          const TaskConfig* base = nullptr);

}  // namespace kitchensim::cli
