#include "cli/commands/render_command.h"

#include <cmath>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>

#include "cli/asset_argument.h"
#include "cli/episode_view.h"
#include "cli/image_files.h"
#include "cli/load_warnings.h"
#include "cli/option_checks.h"
#include "cli/output_format.h"
#include "common/csv.h"
#include "common/input_error.h"
#include "common/message_text.h"
#include "perception/vision/calibration_file.h"
#include "sim/render/camera_config.h"
#include "sim/render/camera_sensor.h"
#include "sim/render/renderer.h"
#include "sim/scene/pose_yaml.h"

namespace kitchensim::cli {
namespace {

constexpr const char* kCommandLine = "<command line>";

struct RenderOptions {
  std::string file;
  std::string camera;
  double time_s = 0.0;
  std::optional<std::uint64_t> seed;
  std::string out, depth, ids, calib, stereo_calib, pose;
};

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

void CheckOutputExtensions(const RenderOptions& o) {
  CheckOutputExtension(o.out, "--out", {".png"}, "PNG");
  if (!o.depth.empty()) CheckOutputExtension(o.depth, "--depth", {".png"}, "16-bit PNG");
  if (!o.ids.empty()) CheckOutputExtension(o.ids, "--ids", {".png"}, "16-bit PNG");
  const std::vector<std::string> yaml = {".yml", ".yaml"};
  if (!o.calib.empty()) CheckOutputExtension(o.calib, "--calib", yaml, "OpenCV FileStorage YAML");
  if (!o.stereo_calib.empty()) {
    CheckOutputExtension(o.stereo_calib, "--stereo-calib", yaml, "OpenCV FileStorage YAML");
  }
}

std::optional<sim::CameraSpec> FindCamera(const std::vector<sim::CameraSpec>& cameras,
                                          const std::string& name) {
  for (const sim::CameraSpec& c : cameras) {
    if (c.name == name) return c;
  }
  return std::nullopt;
}

// --camera's spec; a camera the file does not have is an error unless --pose places one
sim::CameraSpec ChooseCamera(const RenderOptions& o, const std::vector<sim::CameraSpec>& cameras) {
  if (std::optional<sim::CameraSpec> spec = FindCamera(cameras, o.camera)) return *spec;
  if (o.pose.empty()) {
    std::string names;
    for (const sim::CameraSpec& c : cameras) names += (names.empty() ? "" : ", ") + c.name;
    throw InputError(kCommandLine, 0, "--camera",
                     "no camera '" + o.camera + "' in " + o.file +
                         " (cameras: " + (names.empty() ? "none" : names) +
                         "); give --pose x,y,z,roll,pitch,yaw to render from anywhere");
  }
  return sim::DefaultCameraSpec(o.camera);
}

// A camera of a stereo pair also gets the pair's calibration, R and T from the mounts' poses.
void WriteStereoCalibration(const RenderOptions& o, const EpisodeView& view,
                            const std::vector<sim::CameraSpec>& cameras,
                            const sim::CameraSpec& spec, const WorldState& state,
                            CommandContext& context) {
  const sim::Scene& scene = view.scene();
  const std::vector<sim::StereoPair> pairs = view.scenario()
                                                 ? view.scenario()->stereo_pairs
                                                 : sim::ReadStereoPairs(nullptr, scene, cameras);
  const auto pair = sim::StereoPartner(pairs, spec.name);
  if (!pair) return;
  const std::optional<sim::CameraSpec> partner = FindCamera(cameras, pair->partner);
  if (!partner) return;
  auto mount_pose = [&](const sim::CameraSpec& c) {
    return state.X_WN[static_cast<std::size_t>(*scene.Find(c.mount))];
  };
  const sim::CameraSpec& l = pair->left ? spec : *partner;
  const sim::CameraSpec& r = pair->left ? *partner : spec;
  const std::filesystem::path stereo =
      o.stereo_calib.empty()
          ? std::filesystem::path(o.out).replace_extension("").concat("_stereo.yml")
          : std::filesystem::path(o.stereo_calib);
  perception::SaveStereoCameraModel(
      stereo, sim::MakeStereoModel(l.model, r.model, mount_pose(l), mount_pose(r)));
  context.out << "wrote " << stereo.string() << " (stereo pair " << l.name << ", " << r.name
              << ")\n";
}

void Run(const RenderOptions& o, CommandContext& context) {
  CheckOutputExtensions(o);
  sim::MeshCache meshes;
  const std::unique_ptr<EpisodeView> view = EpisodeView::Open(o.file, o.time_s, o.seed, meshes);
  PrintUrdfWarnings(view->scene(), context.err);
  const sim::Scene& scene = view->scene();
  const std::vector<sim::CameraSpec> cameras =
      view->scenario() ? view->scenario()->cameras : sim::ReadCameraSpecs(nullptr, scene);
  const sim::CameraSpec spec = ChooseCamera(o, cameras);

  // the episode's state at the time asked for
  const WorldState state = view->At(o.time_s);
  if (view->states() && view->states()->faults().IsDown(spec.name, state.time_s)) {
    std::ostringstream m;
    m << "camera " << spec.name << " is switched off at t = " << state.time_s
      << " s in this episode (a sensor_off disturbance): it took no frame";
    throw InputError(kCommandLine, 0, "--time", m.str());
  }

  // render
  auto geometry = std::make_shared<const sim::RenderGeometry>(scene);
  sim::Renderer renderer(geometry);
  for (int i = 0; i < static_cast<int>(scene.nodes().size()); ++i) {
    renderer.SetVisible(i, state.visible[static_cast<std::size_t>(i)]);
  }
  renderer.SetPoses(state.X_WN);
  const bool posed = !o.pose.empty();
  const Eigen::Isometry3d X_WC =
      posed ? ParsePose(o.pose) : state.X_WN[static_cast<std::size_t>(*scene.Find(spec.mount))];
  const sim::CameraRays rays(spec.model);
  sim::RenderedView rendered;
  renderer.Render(rays, X_WC, state.light_level, &rendered);
  // the noise of the camera's frame at that time, as the episode's camera drew it
  const auto index = static_cast<std::uint64_t>(std::llround(state.time_s * spec.rate_hz));
  const cv::Mat bgr = sim::ExposeImage(rendered.radiance_rgb, spec,
                                       sim::CameraFrameSeed(view->seed(), spec.name, index));

  // outputs, each written atomically
  WritePng(o.out, bgr);
  if (!o.depth.empty()) WritePng(o.depth, DepthMillimetres(rendered.depth_C));
  if (!o.ids.empty()) WritePng(o.ids, IdsPlusOne(rendered.ids));
  // the calibration beside the image, unless the image goes to a device or a FIFO (there is
  // no "beside" /dev/null)
  std::error_code ec;
  const std::filesystem::file_status out_status = std::filesystem::status(o.out, ec);
  const bool beside =
      !std::filesystem::exists(out_status) || std::filesystem::is_regular_file(out_status);
  const std::filesystem::path calib = !o.calib.empty() ? std::filesystem::path(o.calib)
                                      : beside
                                          ? std::filesystem::path(o.out).replace_extension(".yml")
                                          : std::filesystem::path();
  if (!calib.empty()) perception::SaveCameraModel(calib, spec.model);
  context.out << "wrote " << o.out << " (" << spec.name << ", " << spec.model.width_px << "x"
              << spec.model.height_px << ", t = " << FormatDouble(state.time_s) << " s of the "
              << view->description() << ", light " << FormatDouble(state.light_level) << ")"
              << (calib.empty() ? "" : " and " + calib.string()) << "\n";
  if (!posed && (beside || !o.stereo_calib.empty())) {
    WriteStereoCalibration(o, *view, cameras, spec, state, context);
  }
}

}  // namespace

void AddRenderCommand(CLI::App& app, CommandContext& context) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Render one camera at time T of an episode: RGB PNG, optional depth (16-bit, mm) and\n"
      "instance ids (16-bit, node index + 1, 0 = nothing), calibration YAML beside the image.\n"
      "The episode's state at T (robot joints and head, objects, light): from a run folder's\n"
      "trace.csv (as `run` wrote it), or by simulating the scenario with its task to T; a bare\n"
      "scene is its bodies under gravity with the robots at zero joints.\n"
      "Exit codes: 0 written (whatever the task's outcome), 2 invalid input or an unwritable\n"
      "output, 1 internal error.");
  cmd->add_option("file", o->file,
                  "A run folder (trace.csv, run.json), a scenario file (YAML), or a scene file "
                  "with --pose")
      ->required()
      ->transform(AssetArgument());
  cmd->add_option("--camera", o->camera,
                  "Camera name: head_left, head_right, palm (where the scene has that mount) or "
                  "one from the scenario's cameras: map")
      ->required();
  cmd->add_option("--time", o->time_s,
                  "The episode's time to show [s]: the last control tick at or before it")
      ->check(NumberIn("--time", 0, kMaxDurationS, "s"));
  cmd->add_option("--seed", o->seed, "Episode seed (overrides the scenario's or run.json's)")
      ->check(SeedValue("--seed"));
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
