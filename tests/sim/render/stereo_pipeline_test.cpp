// End to end: the renderer's images of the red mug, localised by perception's StereoLocalizer,
// and `kitchensim locate` on the PNGs and calibration that `kitchensim render` writes.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "cli/app.h"
#include "cli/scenario.h"
#include "perception/vision/object_appearance.h"
#include "perception/vision/stereo_localizer.h"
#include "sim/render/camera_config.h"
#include "sim/render/camera_sensor.h"
#include "sim/render/renderer.h"

namespace kitchensim::sim {
namespace {

const std::filesystem::path kSource = KITCHENSIM_SOURCE_DIR;

// Optical frame of a camera at p_W looking along +x, pitched down by `pitch` [rad].
Eigen::Isometry3d PitchedCamera(const Eigen::Vector3d& p_W, double pitch) {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation() = p_W;
  X_WB.linear() = Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()).matrix();
  Eigen::Isometry3d X_BC = Eigen::Isometry3d::Identity();
  X_BC.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  return X_WB * X_BC;
}

std::string PoseYaml(const Eigen::Isometry3d& X) {
  // RotationFromRpy is R = Rz(yaw) Ry(pitch) Rx(roll): Eigen's (2, 1, 0) Euler angles
  const Eigen::Vector3d ypr = X.linear().eulerAngles(2, 1, 0);
  std::ostringstream s;
  s.precision(17);
  s << "{xyz: [" << X.translation().x() << ", " << X.translation().y() << ", "
    << X.translation().z() << "], rpy: [" << ypr[2] << ", " << ypr[1] << ", " << ypr[0] << "]}";
  return s.str();
}

// The red mug of the default kitchen on a counter, under a lamp, and a stereo pair of scene
// nodes 0.1 m apart, 0.8 m from the mug, looking down at it.
struct StereoRig {
  Eigen::Isometry3d X_WL = PitchedCamera({0.1, 0.30, 1.35}, 0.55);
  Eigen::Isometry3d X_WR = PitchedCamera({0.1, 0.20, 1.35}, 0.55);
  // the mug's axis, halfway up its 9.5 cm body (the mesh stands on its origin at z = 0.9)
  Eigen::Vector3d p_WO{0.75, 0.25, 0.9 + 0.0475};

  std::filesystem::path Write(const std::filesystem::path& dir) const {
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "scene.yaml")
        << "name: stereo_rig\nnodes:\n"
        << "  - name: counter_top\n"
        << "    pose: {xyz: [0.95, 0, 0.88]}\n"
        << "    shape: {box: [0.62, 2.42, 0.04]}\n"
        << "    look: {rgb: [0.32, 0.3, 0.3]}\n"
        << "  - name: lamp\n"
        << "    pose: {xyz: [0.3, 0.2, 2.0]}\n"
        << "    light: {type: point, intensity: 1.5}\n"
        << "  - name: head_left\n"
        << "    pose: " << PoseYaml(X_WL) << "\n"
        << "  - name: head_right\n"
        << "    pose: " << PoseYaml(X_WR) << "\n"
        << "  - name: red_mug\n"
        << "    pose: {xyz: [0.75, 0.25, 0.9]}\n"
        << "    shape: {mesh: {file: " << (kSource / "assets/meshes/mug_body.obj").string()
        << "}}\n"
        << "    look: {rgb: [0.8, 0.1, 0.08]}\n";
    // a stereo rig without a robot: the scenario mounts the cameras and pairs them
    std::ofstream(dir / "scenario.yaml")
        << "scene: scene.yaml\nseed: 3\nduration_s: 1\n"
        << "cameras: {head_left: {}, head_right: {}}\nstereo_pairs: [[head_left, head_right]]\n";
    return dir / "scenario.yaml";
  }
};

struct InProcess {
  cv::Mat left, right;
  perception::StereoCameraModel model;
};

InProcess RenderInProcess(const cli::Scenario& scenario) {
  const Scene& scene = *scenario.scene;
  Renderer renderer(std::make_shared<const RenderGeometry>(scene));
  renderer.SetPoses(scene.initial_world_poses());
  InProcess out;
  const CameraSpec* specs[2] = {nullptr, nullptr};
  for (const CameraSpec& c : scenario.cameras) {
    if (c.name == "head_left") specs[0] = &c;
    if (c.name == "head_right") specs[1] = &c;
  }
  EXPECT_TRUE(specs[0] && specs[1]);
  Eigen::Isometry3d X_WC[2];
  for (int i = 0; i < 2; ++i) {
    X_WC[i] = scene.initial_world_poses()[*scene.Find(specs[i]->mount)];
    RenderedView view;
    renderer.Render(CameraRays(specs[i]->model), X_WC[i], 1.0, &view);
    (i == 0 ? out.left : out.right) = ExposeImage(
        view.radiance_rgb, *specs[i], CameraFrameSeed(scenario.seed, specs[i]->name, 0));
  }
  out.model = MakeStereoModel(specs[0]->model, specs[1]->model, X_WC[0], X_WC[1]);
  return out;
}

TEST(StereoPipelineTest, RenderedRedMugIsLocalisedWithinAFewCentimetres) {
  const StereoRig rig;
  const auto file = rig.Write(std::filesystem::temp_directory_path() / "ks_render_stereo_a");
  MeshCache meshes;
  const cli::Scenario scenario = cli::LoadScenario(file, meshes);
  const InProcess images = RenderInProcess(scenario);
  const auto catalogue =
      perception::ObjectCatalogue::Load(kSource / "assets/perception/objects.yaml");
  const perception::StereoLocalizer localizer(images.model);
  const perception::VisualEstimate e =
      localizer.Locate(images.left, images.right, catalogue.Find("red_cup").colour);
  ASSERT_TRUE(e.detected);
  const Eigen::Vector3d p_LO = rig.X_WL.inverse() * rig.p_WO;
  // the silhouette centre of a mug with its handle is not its axis: 3 cm at 0.8 m
  EXPECT_LT((e.p_CO - p_LO).norm(), 0.03) << e.p_CO.transpose() << " vs " << p_LO.transpose();
}

TEST(StereoPipelineTest, LocateOnRenderedPngsMatchesInProcessPipeline) {
  const StereoRig rig;
  const auto dir = std::filesystem::temp_directory_path() / "ks_render_stereo_b";
  const auto file = rig.Write(dir);
  std::ostringstream out, err;
  for (const char* camera : {"head_left", "head_right"}) {
    const std::string png = (dir / (std::string(camera) + ".png")).string();
    ASSERT_EQ(
        cli::RunCommandLine({"kitchensim", "render", file.string(), "--camera", camera, "--time",
                             "0", "--out", png, "--stereo-calib", (dir / "stereo.yml").string()},
                            out, err),
        0)
        << err.str();
  }
  std::ostringstream csv;
  ASSERT_EQ(cli::RunCommandLine({"kitchensim", "locate", "--left", (dir / "head_left.png").string(),
                                 "--right", (dir / "head_right.png").string(), "--calib",
                                 (dir / "stereo.yml").string(), "--object", "red_cup", "--objects",
                                 (kSource / "assets/perception/objects.yaml").string()},
                                csv, err),
            0)
      << err.str();

  MeshCache meshes;
  const InProcess images = RenderInProcess(cli::LoadScenario(file, meshes));
  // the PNGs are lossless: the files hold the in-process images exactly
  EXPECT_EQ(cv::norm(cv::imread((dir / "head_left.png").string()), images.left, cv::NORM_INF), 0);
  const auto catalogue =
      perception::ObjectCatalogue::Load(kSource / "assets/perception/objects.yaml");
  const perception::VisualEstimate e =
      perception::StereoLocalizer(images.model)
          .Locate(images.left, images.right, catalogue.Find("red_cup").colour);
  ASSERT_TRUE(e.detected);
  // the CSV's x_m, y_m, z_m (columns 5 to 7 after time_s, camera, object, detected)
  std::istringstream lines(csv.str());
  std::string header, row;
  std::getline(lines, header);
  std::getline(lines, row);
  std::vector<std::string> fields;
  std::stringstream cells(row);
  for (std::string cell; std::getline(cells, cell, ',');) fields.push_back(cell);
  ASSERT_GE(fields.size(), 7u) << csv.str();
  // the calibration file's round trip and the CSV's printed digits: 1e-6 m
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(std::stod(fields[4 + k]), e.p_CO[k], 1e-6) << csv.str();
}

TEST(RenderCommandTest, WritesDepthAndIdsAndRejectsBadInputWithExitCode2) {
  const StereoRig rig;
  const auto dir = std::filesystem::temp_directory_path() / "ks_render_stereo_c";
  const auto file = rig.Write(dir);
  std::ostringstream out, err;
  const std::string png = (dir / "f.png").string();
  ASSERT_EQ(cli::RunCommandLine(
                {"kitchensim", "render", file.string(), "--camera", "head_left", "--out", png,
                 "--depth", (dir / "d.png").string(), "--ids", (dir / "i.png").string()},
                out, err),
            0)
      << err.str();
  EXPECT_TRUE(std::filesystem::exists(dir / "f.yml"));
  EXPECT_TRUE(std::filesystem::exists(dir / "f_stereo.yml"));
  const cv::Mat depth = cv::imread((dir / "d.png").string(), cv::IMREAD_UNCHANGED);
  const cv::Mat ids = cv::imread((dir / "i.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(depth.type(), CV_16U);
  ASSERT_EQ(ids.type(), CV_16U);
  // the pixel of the mug's axis point sees the body's outer wall (radius 4 cm) in front of the
  // axis: along a ray through the vertical axis the wall is r / h nearer, h the ray direction's
  // horizontal part, so the depth is z_C less (r / h) d_C.z. Tolerance 3 mm: the 1 mm
  // quantisation, the pixel's rounding (under 1 mm across the wall) and the mesh's facets.
  const Eigen::Vector3d p_LO = rig.X_WL.inverse() * rig.p_WO;
  const perception::CameraModel model = DefaultCameraSpec("head_left").model;
  const cv::Point2d px = model.Project({p_LO.x(), p_LO.y(), p_LO.z()});
  const int u = int(std::lround(px.x)), v = int(std::lround(px.y));
  const Eigen::Vector3d d_C = p_LO.normalized();
  const Eigen::Vector3d d_W = rig.X_WL.linear() * d_C;
  const double kMugRadius = 0.040;
  const double expected_depth = p_LO.z() - kMugRadius / d_W.head<2>().norm() * d_C.z();
  EXPECT_NEAR(depth.at<std::uint16_t>(v, u) / 1000.0, expected_depth, 0.003);
  MeshCache meshes;
  const cli::Scenario scenario = cli::LoadScenario(file, meshes);
  EXPECT_EQ(ids.at<std::uint16_t>(v, u), *scenario.scene->Find("red_mug") + 1);

  for (const std::vector<std::string>& bad :
       {std::vector<std::string>{"--camera", "nope", "--out", png},
        {"--camera", "x", "--pose", "1,2,3", "--out", png},
        {"--camera", "x", "--pose", "0,0,1,0,0,zero", "--out", png},
        {"--camera", "head_left", "--out", (dir / "f.jpg").string()}}) {
    std::vector<std::string> args{"kitchensim", "render", file.string()};
    args.insert(args.end(), bad.begin(), bad.end());
    std::ostringstream o, e;
    EXPECT_EQ(cli::RunCommandLine(args, o, e), 2) << bad[1];
  }
}

}  // namespace
}  // namespace kitchensim::sim
