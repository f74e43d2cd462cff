#include "cli/scenario.h"

#include <cstdlib>

#include "common/input_error.h"
#include "sim/render/camera_config.h"
#include "sim/scene/scene_loader.h"

namespace kitchensim::cli {

std::vector<std::string> SensorNames(const sim::Scene& scene,
                                     const std::vector<sim::CameraSpec>& cameras) {
  std::vector<std::string> names;
  for (const sim::CameraSpec& c : cameras) names.push_back(c.name);
  for (const sim::RobotPlacement& robot : scene.robots()) {
    const sim::RobotSensors& s = robot.sensors;
    for (const std::string* name : {&s.microphone_array, &s.force_torque_frame, &s.gripper}) {
      if (!name->empty()) names.push_back(robot.prefix + *name);
    }
    for (const std::string& pad : s.tactile_pads) names.push_back(robot.prefix + pad);
  }
  return names;
}

std::filesystem::path AssetsDirectory() {
  if (const char* env = std::getenv("KITCHENSIM_ASSETS"); env && *env) return env;
  // installed: PREFIX/bin/kitchensim next to PREFIX/share/kitchensim/assets (relocatable: the
  // prefix is wherever the binary is now)
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path installed =
        exe.parent_path().parent_path() / "share" / "kitchensim" / "assets";
    if (std::filesystem::is_directory(installed, ec)) return installed;
  }
  // a build tree: the sources it was built from
  return std::filesystem::path(KITCHENSIM_ASSETS_DIR);
}

std::filesystem::path DefaultScenarioPath() {
  return AssetsDirectory() / "scenarios" / "default.yaml";
}

Scenario LoadScenario(const std::filesystem::path& path, sim::MeshCache& meshes) {
  return LoadScenario(YamlNode::LoadFile(path), meshes);
}

Scenario LoadScenario(const YamlNode& root, sim::MeshCache& meshes, const Scenario* base) {
  const std::filesystem::path path = root.file();
  if (!root.IsMap()) root.Fail("expected a scenario map with at least 'scene'");
  root.ExpectKeys({"name", "description", "scene", "seed", "duration_s", "physics", "control",
                   "disturbances", "cameras", "stereo_pairs", "audio", "task"});
  Scenario s;
  s.file = path;
  s.name = root.GetString("name", path.stem().string());
  s.description = root.GetString("description", "");
  const YamlNode scene = root.Get("scene");
  s.scene_file = scene.ResolvePath(scene.AsString());
  std::error_code ec;
  if (!std::filesystem::is_regular_file(s.scene_file, ec)) {
    scene.Fail("scene file '" + s.scene_file.string() + "' not found");
  }
  if (auto seed = root.Find("seed")) s.seed = seed->AsUint64();
  if (auto d = root.Find("duration_s")) s.duration_s = d->AsDoubleIn(1e-3, 1e6);
  if (auto p = root.Find("physics")) {
    p->ExpectKeys({"rate_hz", "solver_iterations", "impact_threshold_Ns", "impact_rise_factor",
                   "impact_refractory_s", "impact_min_speed_mps", "collision_margin_m"});
    if (auto r = p->Find("rate_hz")) s.physics.rate_hz = r->AsDoubleIn(30, 10000);
    if (auto it = p->Find("solver_iterations")) {
      const auto n = it->AsInt();
      if (n < 1 || n > 1000) it->Fail("expected 1 to 1000 solver iterations");
      s.physics.solver_iterations = static_cast<int>(n);
    }
    if (auto t = p->Find("impact_threshold_Ns"))
      s.physics.impact_threshold_Ns = t->AsDoubleIn(0, 1e3);
    if (auto f = p->Find("impact_rise_factor"))
      s.physics.impact_rise_factor = f->AsDoubleIn(1, 1e3);
    if (auto r = p->Find("impact_refractory_s"))
      s.physics.impact_refractory_s = r->AsDoubleIn(0, 10);
    if (auto v = p->Find("impact_min_speed_mps"))
      s.physics.impact_min_speed_mps = v->AsDoubleIn(0, 100);
    if (auto m = p->Find("collision_margin_m"))
      s.physics.collision_margin_m = m->AsDoubleIn(1e-5, 0.1);
  }
  if (auto c = root.Find("control")) {
    c->ExpectKeys({"rate_hz"});
    if (auto r = c->Find("rate_hz")) s.control_rate_hz = r->AsDoubleIn(1, 10000);
  }
  if (base && base->scene && base->scene_file == s.scene_file) {
    s.scene = base->scene;
  } else {
    s.scene = std::make_shared<const sim::Scene>(sim::LoadScene(s.scene_file, meshes));
  }
  const std::optional<YamlNode> cameras = root.Find("cameras");
  s.cameras = sim::ReadCameraSpecs(cameras ? &*cameras : nullptr, *s.scene);
  const std::optional<YamlNode> pairs = root.Find("stereo_pairs");
  s.stereo_pairs = sim::ReadStereoPairs(pairs ? &*pairs : nullptr, *s.scene, s.cameras);
  if (auto d = root.Find("disturbances")) {
    s.disturbances = sim::ReadDisturbances(*d, *s.scene, SensorNames(*s.scene, s.cameras));
  }
  if (const auto task = root.Find("task")) {
    s.task = ReadTaskConfig(*task, *s.scene, base && base->task ? &*base->task : nullptr);
  }
  const std::optional<YamlNode> audio = root.Find("audio");
  s.audio = ReadScenarioAudio(audio ? &*audio : nullptr, *s.scene, base ? &base->audio : nullptr);
  return s;
}

}  // namespace kitchensim::cli
