#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "common/yaml_node.h"
#include "control/arm/kinematic_model.h"
#include "control/petri/net.h"
#include "control/skills/skill_library.h"
#include "control/task/task_executive.h"
#include "perception/vision/object_appearance.h"
#include "sim/scene/scene.h"

namespace kitchensim::cli {

/// The case study's task as a scenario configures it (model, loaded once, shared read-only).
/// Format (YAML, the scenario's `task:` key; paths relative to the scenario, defaults in the
/// assets folder):
///   net: tasks/case_study.yaml         the task net (default)
///   skills: skills                     a folder of skill files (default)
///   objects: perception/objects.yaml   the catalogue of looks (default)
///   object: green_can                  the scene node to pick (ground truth only)
///   look: green_can                    its catalogue entry (what perception looks for)
///   start: {xyz: [x, y, z]}            optional: the object's pose at t = 0 (a sweep varies it)
///   search: [x, y, z]                  where the robot expects the object (default: start)
///   place: [x, y]                      B on the support surface [m]
///   place_step: [dx, dy]               each further object (T2) goes this far from the last [m]
///   carry_height_m: 0.2                tcp above the surface while carrying (0.1 to 0.5)
///   surface_z_m: 0.9                   the support's height at A and B
///   policy: global                     default decision policy (--policy overrides it)
///   robot_start: {xyz: [x, y, z]}      the tcp's start position, pointing down (IK)
///   switch_hysteresis: 0.0             margin in E*a an approach camera switch must beat
///   collision_force_n: 20              a robot contact this hard, not the hand handling an
///                                      object, is a collision and fails the episode [N]
struct TaskConfig {
  std::shared_ptr<const control::petri::PetriNet> net;
  std::shared_ptr<const control::SkillLibrary> skills;
  std::shared_ptr<const control::KinematicModel> model;
  std::shared_ptr<const perception::ObjectCatalogue> catalogue;
  control::TaskSpec spec;
  std::string object_node;
  std::optional<Eigen::Isometry3d> X_WO_start;
  Eigen::Vector3d p_WE_start{0.3, -0.5, 1.05};
  std::string policy = "global";
  double collision_force_N = 20.0;
};

/// @throws InputError with file, line and key.
TaskConfig ReadTaskConfig(const YamlNode& node, const sim::Scene& scene);

}  // namespace kitchensim::cli
