#include "cli/commands/render_command.h"

#include <cmath>
#include <memory>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <sstream>

#include "cli/option_checks.h"
#include "cli/physics_fault_record.h"
#include "cli/scenario.h"
#include "common/atomic_file.h"
#include "common/input_error.h"
#include "common/message_text.h"
#include "common/random.h"
#include "perception/vision/calibration_file.h"
#include "sim/physics/physics_world.h"
#include "sim/render/camera_config.h"
#include "sim/render/camera_sensor.h"
#include "sim/render/renderer.h"
#include "sim/scene/pose_yaml.h"
#include "sim/scene/scene_loader.h"

namespace kitchensim::cli {
namespace {

constexpr const char* kCommandLine = "<command line>";

struct RenderOptions {
  std::string file;
  std::string camera;
  double time_s = 0.0;
  std::string out, depth, ids, calib, stereo_calib, pose;
};

void WritePng(const std::filesystem::path& path, const cv::Mat& image) {
  std::vector<unsigned char> bytes;
  if (!cv::imencode(".png", image, bytes)) {
    throw std::runtime_error("cannot encode " + path.string() + " as PNG");
  }
  WriteFileAtomically(path, std::string(bytes.begin(), bytes.end()));
}

void CheckPngPath(const std::string& path, const std::string& option) {
  if (std::filesystem::path(path).extension() != ".png") {
    throw InputError(kCommandLine, 0, option, "expected a .png file name, found '" + path + "'");
  }
}

// --pose x,y,z,roll,pitch,yaw: a camera body frame (x forward, y left, z up) in the world, angles
// in degrees (R = Rz(yaw) Ry(pitch) Rx(roll)); returns the optical frame C of that camera.
Eigen::Isometry3d ParsePose(const std::string& text) {
  std::vector<double> v;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      std::size_t used = 0;
      v.push_back(std::stod(item, &used));
      if (used != item.size() || !std::isfinite(v.back())) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw InputError(kCommandLine, 0, "--pose", "expected a number, found " + QuoteInput(item));
    }
  }
  if (v.size() != 6) {
    throw InputError(
        kCommandLine, 0, "--pose",
        "expected x,y,z,roll,pitch,yaw (6 numbers), found " + std::to_string(v.size()));
  }
  for (std::size_t k = 0; k < v.size(); ++k) {
    const double limit = k < 3 ? sim::kMaxPositionM : 1e5;  // m, deg
    if (std::abs(v[k]) > limit) {
      throw InputError(kCommandLine, 0, "--pose",
                       std::string(k < 3 ? "expected x, y, z within +-10000 m"
                                         : "expected roll, pitch, yaw within +-100000 deg") +
                           ", found " + FormatNumber(v[k]));
    }
  }
  const double deg = std::numbers::pi / 180.0;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  X_WB.linear() = sim::RotationFromRpy(Eigen::Vector3d(v[3], v[4], v[5]) * deg);
  // optical axes in the body frame: z_C = x_B, x_C = -y_B, y_C = -z_B
  Eigen::Matrix3d R_BC;
  R_BC << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d X_BC = Eigen::Isometry3d::Identity();
  X_BC.linear() = R_BC;
  return X_WB * X_BC;
}

cv::Mat DepthMillimetres(const cv::Mat& depth_C) {
  cv::Mat out(depth_C.size(), CV_16U);
  for (int v = 0; v < depth_C.rows; ++v) {
    for (int u = 0; u < depth_C.cols; ++u) {
      const double mm = std::round(1000.0 * depth_C.at<float>(v, u));
      out.at<std::uint16_t>(v, u) = static_cast<std::uint16_t>(std::clamp(mm, 0.0, 65535.0));
    }
  }
  return out;
}

cv::Mat IdsPlusOne(const cv::Mat& ids) {
  cv::Mat out(ids.size(), CV_16U);
  for (int v = 0; v < ids.rows; ++v) {
    for (int u = 0; u < ids.cols; ++u) {
      out.at<std::uint16_t>(v, u) =
          static_cast<std::uint16_t>(std::clamp(ids.at<int>(v, u) + 1, 0, 65535));
    }
  }
  return out;
}

void Run(const RenderOptions& o, CommandContext& context) {
  CheckPngPath(o.out, "--out");
  if (!o.depth.empty()) CheckPngPath(o.depth, "--depth");
  if (!o.ids.empty()) CheckPngPath(o.ids, "--ids");
  sim::MeshCache meshes;
  // a scenario names its scene; a bare scene file renders too (with --pose)
  const YamlNode root = YamlNode::LoadFile(o.file);
  std::optional<Scenario> scenario;
  std::shared_ptr<const sim::Scene> scene;
  if (root.IsMap() && root.Has("scene")) {
    scenario = LoadScenario(o.file, meshes);
    scene = scenario->scene;
  } else {
    scene = std::make_shared<const sim::Scene>(sim::LoadScene(o.file, meshes));
  }
  const std::vector<sim::CameraSpec> cameras =
      scenario ? scenario->cameras : sim::ReadCameraSpecs(nullptr, *scene);
  auto find_camera = [&](const std::string& name) -> std::optional<sim::CameraSpec> {
    for (const sim::CameraSpec& c : cameras) {
      if (c.name == name) return c;
    }
    return std::nullopt;
  };
  std::optional<sim::CameraSpec> spec = find_camera(o.camera);
  if (!spec && o.pose.empty()) {
    std::string names;
    for (const sim::CameraSpec& c : cameras) names += (names.empty() ? "" : ", ") + c.name;
    throw InputError(kCommandLine, 0, "--camera",
                     "no camera '" + o.camera + "' in " + o.file +
                         " (cameras: " + (names.empty() ? "none" : names) +
                         "); give --pose x,y,z,roll,pitch,yaw to render from anywhere");
  }
  if (!spec) spec = sim::DefaultCameraSpec(o.camera);

  // simulate to the requested time
  const std::uint64_t seed = scenario ? scenario->seed : 1;
  sim::PhysicsWorld world(*scene, scenario ? scenario->physics : sim::PhysicsConfig{});
  std::optional<sim::DisturbanceSchedule> disturbances;
  if (scenario) {
    disturbances.emplace(scenario->disturbances, RandomStream(seed).Derive("disturbances"));
    disturbances->Begin(world);
  }
  sim::PhysicsMonitor monitor(world);
  while (world.time() < o.time_s - 1e-9) {
    if (disturbances) disturbances->BeforeStep(world, world.time() + world.dt());
    world.Step();
    StopOnPhysicsFault(monitor, o.file);
  }
  if (disturbances && disturbances->faults().IsDown(spec->name, o.time_s)) {
    context.err << "camera " << spec->name << " is switched off at t = " << o.time_s
                << " s: no frame\n";
    context.exit_code = 1;
    return;
  }

  // render
  auto geometry = std::make_shared<const sim::RenderGeometry>(*scene);
  sim::Renderer renderer(geometry);
  for (int i = 0; i < static_cast<int>(scene->nodes().size()); ++i) {
    const int owner = scene->BodyOwner(i);
    if (owner >= 0 && scene->node(owner).body->type != sim::BodySpec::Type::kStatic) {
      renderer.SetVisible(i, world.IsBodyEnabled(owner));
    }
  }
  renderer.SetPoses(world.world_poses());
  auto mount_pose = [&](const sim::CameraSpec& c) {
    return world.world_pose(*scene->Find(c.mount));
  };
  const bool posed = !o.pose.empty();
  const Eigen::Isometry3d X_WC = posed ? ParsePose(o.pose) : mount_pose(*spec);
  const double light = disturbances ? disturbances->LightLevel(o.time_s) : 1.0;
  const sim::CameraRays rays(spec->model);
  sim::RenderedView view;
  renderer.Render(rays, X_WC, light, &view);
  const auto index = static_cast<std::uint64_t>(std::llround(o.time_s * spec->rate_hz));
  const cv::Mat bgr =
      sim::ExposeImage(view.radiance_rgb, *spec, sim::CameraFrameSeed(seed, spec->name, index));

  // outputs, each written atomically
  WritePng(o.out, bgr);
  if (!o.depth.empty()) WritePng(o.depth, DepthMillimetres(view.depth_C));
  if (!o.ids.empty()) WritePng(o.ids, IdsPlusOne(view.ids));
  const std::filesystem::path calib = o.calib.empty()
                                          ? std::filesystem::path(o.out).replace_extension(".yml")
                                          : std::filesystem::path(o.calib);
  perception::SaveCameraModel(calib, spec->model);
  context.out << "wrote " << o.out << " (" << spec->name << ", " << spec->model.width_px << "x"
              << spec->model.height_px << ", t = " << world.time() << " s, light " << light
              << ") and " << calib.string() << "\n";
  // a camera of a stereo pair also gets the pair's calibration, R and T from the mounts' poses
  const std::vector<sim::StereoPair> pairs =
      scenario ? scenario->stereo_pairs : sim::ReadStereoPairs(nullptr, *scene, cameras);
  if (const auto pair = sim::StereoPartner(pairs, spec->name); pair && !posed) {
    if (const auto partner = find_camera(pair->partner)) {
      const bool left = pair->left;
      const sim::CameraSpec& l = left ? *spec : *partner;
      const sim::CameraSpec& r = left ? *partner : *spec;
      const std::filesystem::path stereo =
          o.stereo_calib.empty()
              ? std::filesystem::path(o.out).replace_extension("").concat("_stereo.yml")
              : std::filesystem::path(o.stereo_calib);
      perception::SaveStereoCameraModel(
          stereo, sim::MakeStereoModel(l.model, r.model, mount_pose(l), mount_pose(r)));
      context.out << "wrote " << stereo.string() << " (stereo pair " << l.name << ", " << r.name
                  << ")\n";
    }
  }
}

}  // namespace

void AddRenderCommand(CLI::App& app, CommandContext& context) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Simulate a scenario to time T and render one camera: RGB PNG, optional depth (16-bit, mm) "
      "and instance ids (16-bit, node index + 1, 0 = nothing), calibration YAML beside the image");
  cmd->add_option("scenario", o->file, "Scenario file (YAML), or a scene file with --pose")
      ->required();
  cmd->add_option("--camera", o->camera,
                  "Camera name: head_left, head_right, palm (where the scene has that mount) or "
                  "one from the scenario's cameras: map")
      ->required();
  cmd->add_option("--time", o->time_s, "Simulate this many seconds first [s]")
      ->check(NumberIn("--time", 0, kMaxDurationS, "s"));
  cmd->add_option("--out", o->out, "Colour image (.png, 8-bit)")->required();
  cmd->add_option("--depth", o->depth,
                  "Depth image (.png, 16-bit, millimetres along the optical "
                  "axis, 0 = nothing hit)");
  cmd->add_option("--ids", o->ids, "Instance-id image (.png, 16-bit, scene node index + 1)");
  cmd->add_option("--calib", o->calib,
                  "Calibration file (OpenCV FileStorage YAML); default: --out with .yml");
  cmd->add_option("--stereo-calib", o->stereo_calib,
                  "Stereo calibration of head_left/head_right (R, T from the mounts); default: "
                  "--out stem + _stereo.yml");
  cmd->add_option("--pose", o->pose,
                  "x,y,z,roll,pitch,yaw: render from this pose instead of the camera's mount, for "
                  "scenes without one. A camera body frame (x forward, y left, z up) in the "
                  "world [m, deg]; an unknown camera name gets the default 640x480, 60 deg "
                  "intrinsics");
  cmd->callback([o, &context] { Run(*o, context); });
}

}  // namespace kitchensim::cli
