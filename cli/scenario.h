#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cli/scenario_audio.h"
#include "cli/task_config.h"
#include "common/yaml_node.h"
#include "sim/disturbances/disturbance_schedule.h"
#include "sim/physics/physics_config.h"
#include "sim/render/camera_config.h"
#include "sim/scene/mesh_loader.h"
#include "sim/scene/scene.h"

namespace kitchensim::cli {

/// The sensors a scenario's faults may name: its cameras, and the microphone arrays,
/// force-torque frames, grippers and pads of the scene's robots' sensors files.
std::vector<std::string> SensorNames(const sim::Scene& scene,
                                     const std::vector<sim::CameraSpec>& cameras);

/// An experiment as the user wrote it (model, immutable after loading). Format (YAML):
///   name: text                         optional
///   description: text                  optional
///   scene: ../scenes/kitchen.yaml      required, relative to this file
///   seed: 1                            default 1
///   duration_s: 10                     default 10
///   physics: {rate_hz: 240, solver_iterations: 20, impact_threshold_Ns: 0.01}
///   control: {rate_hz: 100}            the episode loop's tick (trace rows are written per tick)
///   disturbances: [ ... ]              see sim::DisturbanceSpecs
///   cameras: {head_left: {...}, ...}   see sim::ReadCameraSpecs: over the cameras of the scene's
///                                      robots' sensors files
///   stereo_pairs: [[left, right]]      pairs of those cameras beyond the robots' (a camera rig)
///   audio: {...}                       the microphone array and scheduled sounds; see
///                                      ScenarioAudio (cli/scenario_audio.h)
struct Scenario {
  std::filesystem::path file;
  std::string name;
  std::string description;
  std::filesystem::path scene_file;
  std::uint64_t seed = 1;
  double duration_s = 10.0;
  sim::PhysicsConfig physics;
  double control_rate_hz = 100.0;
  sim::DisturbanceSpecs disturbances;
  std::vector<sim::CameraSpec> cameras;       ///< in name order
  std::vector<sim::StereoPair> stereo_pairs;  ///< the robots' and the scenario's own
  ScenarioAudio audio;                        ///< the microphone array and scheduled sounds
  std::optional<TaskConfig> task;             ///< the case study's task (`task:`), if any
  std::shared_ptr<const sim::Scene> scene;    ///< loaded with the scenario, shared read-only
};

/// Loads a scenario and its scene. @throws InputError with file, line and key.
Scenario LoadScenario(const std::filesystem::path& path, sim::MeshCache& meshes);
/// Loads a scenario from a parsed, possibly edited YAML tree (a sweep sets sampled values in it);
/// `root.file()` names the file for messages and relative paths. When `base` is given and names
/// the same scene file, its loaded scene is shared instead of loading the scene again.
/// @throws InputError with file, line and key.
Scenario LoadScenario(const YamlNode& root, sim::MeshCache& meshes, const Scenario* base = nullptr);

/// The default scenario shipped in assets (assets/scenarios/default.yaml).
std::filesystem::path DefaultScenarioPath();
/// The assets folder: $KITCHENSIM_ASSETS if set; else, for an installed binary
/// (PREFIX/bin/kitchensim), PREFIX/share/kitchensim/assets; else the source tree's assets/
/// that the build came from.
std::filesystem::path AssetsDirectory();

}  // namespace kitchensim::cli
