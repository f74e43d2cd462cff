#include "cli/task_episode.h"

#include <algorithm>

#include "common/input_error.h"
#include "control/task/start_posture.h"

namespace kitchensim::cli {
namespace {

// The sensor name of the first resource of a kind ("" when the task has none).
std::string SensorOf(const control::TaskModel& model, control::ResourceKind kind) {
  for (const control::TaskResource& r : model.resources().all()) {
    if (r.kind == kind && !r.sensors.empty()) return r.sensors.front();
  }
  return "";
}

const control::TaskPolicy& PolicyOf(const control::TaskModel& model, const std::string& name) {
  const control::TaskPolicy* policy = model.definition().FindPolicy(name);
  if (!policy) {
    std::string known;
    for (const std::string& n : model.definition().policy_names()) {
      known += (known.empty() ? "" : ", ") + n;
    }
    throw InputError("<command line>", 0, "--policy",
                     "the task has no policy '" + name + "' (its policies: " + known + ")");
  }
  return *policy;
}

}  // namespace

sim::SensorSuiteSpec TaskEpisode::SensorsFor(const Scenario& scenario) {
  const control::TaskModel& model = *scenario.task->model;
  sim::SensorSuiteSpec spec;
  std::vector<std::string> wanted;
  for (const control::TaskResource& r : model.resources().all()) {
    if (!control::IsCamera(r.kind)) continue;
    for (const std::string& name : r.sensors) {
      const bool known = std::any_of(scenario.cameras.begin(), scenario.cameras.end(),
                                     [&](const sim::CameraSpec& c) { return c.name == name; });
      if (!known) {
        throw InputError(r.file, r.line, "resources." + r.id + ".sensors",
                         "the scenario " + scenario.file.string() + " has no camera '" + name +
                             "' (its scene has no node of that name, and its cameras: do not "
                             "mount one)");
      }
      wanted.push_back(name);
    }
  }
  for (const sim::CameraSpec& c : scenario.cameras) {
    if (std::find(wanted.begin(), wanted.end(), c.name) != wanted.end()) spec.cameras.push_back(c);
  }
  // the other sensors are the robot's, as its sensors file names them
  const std::vector<std::string> known = SensorNames(*scenario.scene, scenario.cameras);
  for (const control::TaskResource& r : model.resources().all()) {
    if (control::IsCamera(r.kind)) continue;
    for (const std::string& name : r.sensors) {
      if (std::find(known.begin(), known.end(), name) != known.end()) continue;
      std::string names;
      for (const std::string& k : known) names += (names.empty() ? "" : ", ") + k;
      throw InputError(r.file, r.line, "resources." + r.id + ".sensors",
                       "the scenario " + scenario.file.string() + " has no sensor '" + name +
                           "' (its sensors: " + (names.empty() ? "none" : names) + ")");
    }
    if (r.kind == control::ResourceKind::kForceTorque) spec.force_noise_N = r.noise_N;
  }
  spec.force_torque = SensorOf(model, control::ResourceKind::kForceTorque);
  spec.microphones = SensorOf(model, control::ResourceKind::kMicrophoneArray);
  if (!scenario.scene->robots().empty()) {
    spec.tactile = scenario.scene->robots().front().sensors.tactile_array;
  }
  return spec;
}

TaskEpisode::TaskEpisode(const Scenario& scenario, sim::PhysicsWorld& world,
                         sim::RobotArticulation& robot, std::uint64_t seed,
                         const std::string& policy, const std::vector<double>& memory)
    : scenario_(scenario),
      model_(*scenario.task->model),
      world_(world),
      seed_(seed),
      object_node_(*world.scene().Find(scenario.task->object_node)),
      sensors_(SensorsFor(scenario), world, robot, seed),
      drive_(robot, model_.kinematics().position_names(), model_.robot_names().gripper_open_width_m,
             SensorOf(model_, control::ResourceKind::kGripper)),
      perception_(model_, sensors_, scenario.task->catalogue->Find(model_.spec().object), drive_),
      executive_(model_, PolicyOf(model_, policy), DeriveSeed(seed, "task"), memory),
      recorder_(model_, object_node_) {}

void TaskEpisode::Begin() {
  const Eigen::Isometry3d& X_WB = world_.scene().robots().front().X_WB;
  drive_.Begin(control::StartPosture(model_, X_WB, scenario_.task->p_WE_start, seed_), 40.0);
  if (scenario_.task->X_WO_start) {
    world_.SetBodyState(object_node_, *scenario_.task->X_WO_start, Eigen::Vector3d::Zero(),
                        Eigen::Vector3d::Zero());
  }
}

void TaskEpisode::RequestFrames(bool windows) {
  const std::vector<char> read = executive_.ReadResources();
  std::vector<char> wanted(sensors_.spec().cameras.size(), 0);
  for (int r = 0; r < model_.resources().size(); ++r) {
    if (!read[r]) continue;
    for (const int c : perception_.CamerasOf(r)) wanted[c] = 1;
  }
  for (std::size_t c = 0; c < wanted.size(); ++c) {
    if (!wanted[c]) sensors_.RequestFrame(static_cast<int>(c), sim::FrameRequest::Skip());
  }
  if (windows) perception_.RequestWindows(read, executive_.expected_object());
}

sim::DriveCommand TaskEpisode::DriveCommandOf(const control::TaskCommand& command) const {
  return {command.q,
          command.v,
          model_.kinematics().effort_limits(),
          command.gripper_width_m,
          command.gripper_force_N,
          command.gripper_speed_mps};
}

}  // namespace kitchensim::cli
