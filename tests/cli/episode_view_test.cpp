#include "cli/episode_view.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <assimp/Importer.hpp>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>

#include "common/atomic_file.h"
#include "tests/cli/cli_runner.h"

namespace kitchensim::cli {
namespace {

namespace fs = std::filesystem;

// One run of the default case study's first second with its head and palm frames, shared by
// the tests of this file.
class EpisodeViewTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // per process: ctest runs each test of this file in a process of its own, in parallel
    dir_ = fs::temp_directory_path() / ("kitchensim_episode_view_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    ASSERT_EQ(RunCli({"run", "--duration", "1", "--out", (dir_ / "run").string(), "--frames",
                      "head_left,palm"}),
              3);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static fs::path dir_;

  // The share of pixels that differ between two images of one size.
  static double DifferentPixels(const cv::Mat& a, const cv::Mat& b) {
    EXPECT_EQ(a.size(), b.size());
    cv::Mat diff;
    cv::absdiff(a, b, diff);
    cv::Mat gray;
    cv::cvtColor(diff, gray, cv::COLOR_BGR2GRAY);
    return static_cast<double>(cv::countNonZero(gray)) / static_cast<double>(gray.total());
  }
  static std::string Run(const std::string& command) {
    std::string out;
    FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
    if (!pipe) return out;
    char buffer[4096];
    while (std::fgets(buffer, sizeof(buffer), pipe)) out += buffer;
    ::pclose(pipe);
    return out;
  }
};
fs::path EpisodeViewTest::dir_;

TEST_F(EpisodeViewTest, ARunFoldersStateIsTheEpisodesNotTheScenes) {
  sim::MeshCache meshes;
  const auto view = EpisodeView::Open(dir_ / "run", std::nullopt, std::nullopt, meshes);
  ASSERT_NE(view->states(), nullptr);
  EXPECT_EQ(view->states()->rows(), 100u);
  const WorldState s = view->At(1.0);
  EXPECT_DOUBLE_EQ(s.time_s, 1.0);
  const sim::Scene& scene = view->scene();
  // the can stands where the task put it (0.72, 0.08), not at the scene's pose
  const Eigen::Vector3d p_can =
      s.X_WN[static_cast<std::size_t>(*scene.Find("green_can"))].translation();
  EXPECT_NEAR(p_can.x(), 0.72, 1e-3);
  EXPECT_NEAR(p_can.y(), 0.08, 1e-3);
  const Eigen::Vector3d p_scene =
      scene.initial_world_poses()[static_cast<std::size_t>(*scene.Find("green_can"))].translation();
  EXPECT_GT((p_can - p_scene).norm(), 0.05);
  // the arm where the task moved it, not at zero joints (where the scene has it)
  const auto palm = static_cast<std::size_t>(*scene.Find("palm"));
  EXPECT_GT((s.X_WN[palm].translation() - scene.initial_world_poses()[palm].translation()).norm(),
            0.1);
  // and the head has tilted towards the counter: its cameras turned from the scene's pose
  const auto head = static_cast<std::size_t>(*scene.Find("head_left"));
  const Eigen::AngleAxisd turn(scene.initial_world_poses()[head].linear().transpose() *
                               s.X_WN[head].linear());
  EXPECT_GT(turn.angle(), 0.1);
}

TEST_F(EpisodeViewTest, RenderAtTShowsWhatTheCameraDeliveredThen) {
  // frame 10 of the 10 Hz head camera was taken at t = 1 s: rendering the run folder at 1 s
  // sees the same world (the same poses through trace.csv's round-trip decimals) with the same
  // noise
  for (const auto& [camera, frame] :
       {std::pair{"head_left", "000010"}, std::pair{"palm", "000015"}}) {
    const fs::path image = dir_ / (std::string(camera) + "_run.png");
    std::string out, err;
    ASSERT_EQ(RunCli({"render", (dir_ / "run").string(), "--camera", camera, "--time", "1", "--out",
                      image.string()},
                     &out, &err),
              0)
        << err;
    EXPECT_NE(out.find("run folder"), std::string::npos) << out;
    const cv::Mat rendered = cv::imread(image.string());
    const cv::Mat delivered =
        cv::imread((dir_ / "run" / "frames" / camera / (std::string(frame) + ".png")).string());
    EXPECT_LT(DifferentPixels(rendered, delivered), 0.001) << camera;
  }
  // the palm camera has turned with the arm: at 1 s it no longer stares into the ceiling light
  // as at zero joints (the scene alone); most of the picture differs by far more than noise
  const cv::Mat palm = cv::imread((dir_ / "palm_run.png").string(), cv::IMREAD_GRAYSCALE);
  const fs::path zero = dir_ / "palm_zero.png";
  ASSERT_EQ(
      RunCli({"render", (fs::path(KITCHENSIM_SOURCE_DIR) / "assets/scenes/kitchen.yaml").string(),
              "--camera", "palm", "--out", zero.string()}),
      0);
  cv::Mat diff;
  cv::absdiff(palm, cv::imread(zero.string(), cv::IMREAD_GRAYSCALE), diff);
  const double changed =
      static_cast<double>(cv::countNonZero(diff > 40)) / static_cast<double>(diff.total());
  EXPECT_GT(changed, 0.3);
}

TEST_F(EpisodeViewTest, RenderOfAScenarioSimulatesItsTask) {
  // the scenario simulated with its task to 1 s is the run's episode: the same image
  const fs::path image = dir_ / "scenario.png";
  std::string out;
  ASSERT_EQ(RunCli({"render", DefaultScenarioPath().string(), "--camera", "head_left", "--time",
                    "1", "--out", image.string()},
                   &out),
            0);
  EXPECT_NE(out.find("with its task"), std::string::npos) << out;
  const fs::path from_run = dir_ / "scenario_vs_run.png";
  ASSERT_EQ(RunCli({"render", (dir_ / "run").string(), "--camera", "head_left", "--time", "1",
                    "--out", from_run.string()}),
            0);
  EXPECT_EQ(ReadFile(image), ReadFile(from_run));
}

TEST_F(EpisodeViewTest, ExportIsAnAnimationWithCamerasThatAssimpLoads) {
  const fs::path glb = dir_ / "episode.glb";
  std::string out;
  ASSERT_EQ(RunCli({"export", (dir_ / "run").string(), "--out", glb.string()}, &out), 0);
  EXPECT_NE(out.find("100 keys"), std::string::npos) << out;
  // assimp's own command-line tool (assimp-utils), as a viewer would load the file
  const std::string info = Run("assimp info " + glb.string());
  EXPECT_NE(info.find("Animations:         1"), std::string::npos) << info;
  EXPECT_NE(info.find("Cameras:            3"), std::string::npos) << info;

  Assimp::Importer importer;
  const aiScene* in = importer.ReadFile(glb.string(), 0);
  ASSERT_NE(in, nullptr) << importer.GetErrorString();
  ASSERT_EQ(in->mNumAnimations, 1u);
  const aiAnimation& animation = *in->mAnimations[0];
  // every moving node has a track keyed at the 100 control ticks: the arm's links among them
  bool arm = false;
  for (unsigned c = 0; c < animation.mNumChannels; ++c) {
    const aiNodeAnim& channel = *animation.mChannels[c];
    if (std::string(channel.mNodeName.C_Str()) != "arm_link4/visual0") continue;
    arm = true;
    EXPECT_EQ(channel.mNumPositionKeys, 100u);
    EXPECT_EQ(channel.mNumRotationKeys, 100u);
  }
  EXPECT_TRUE(arm) << "no track for arm_link4's visual";
  // and the cameras are glTF cameras on the head and the palm
  std::set<std::string> cameras;
  for (unsigned k = 0; k < in->mNumCameras; ++k) cameras.insert(in->mCameras[k]->mName.C_Str());
  EXPECT_EQ(cameras, (std::set<std::string>{"head_left", "head_right", "palm"}));

  // text glTF: one file, no extension declared that nothing uses
  const fs::path gltf = dir_ / "episode.gltf";
  ASSERT_EQ(RunCli({"export", (dir_ / "run").string(), "--out", gltf.string(), "--time", "0.5"}),
            0);
  const std::string text = ReadFile(gltf);
  EXPECT_EQ(text.find("extensionsUsed"), std::string::npos);
  EXPECT_EQ(text.find("\"animations\""), std::string::npos) << "a still at 0.5 s";
  EXPECT_NE(Run("assimp info " + gltf.string()).find("Cameras:            3"), std::string::npos);
}

}  // namespace
}  // namespace kitchensim::cli
