#include "cli/frame_export.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>

#include "cli/episode.h"
#include "cli/image_files.h"
#include "common/atomic_file.h"
#include "common/csv.h"
#include "common/input_error.h"
#include "tests/cli/cli_runner.h"

namespace kitchensim::cli {
namespace {

namespace fs = std::filesystem;

TEST(FrameRequestTest, CamerasAndAnOptionalRate) {
  const FrameRequest a = ParseFrameRequest("head_left,palm@5Hz");
  EXPECT_EQ(a.cameras, (std::vector<std::string>{"head_left", "palm"}));
  ASSERT_TRUE(a.rate_hz);
  EXPECT_EQ(*a.rate_hz, 5.0);
  const FrameRequest b = ParseFrameRequest("palm");
  EXPECT_EQ(b.cameras, std::vector<std::string>{"palm"});
  EXPECT_FALSE(b.rate_hz);
  EXPECT_EQ(*ParseFrameRequest("head_right@2.5").rate_hz, 2.5);
  for (const char* bad : {"", "head_left,,palm", "palm@", "palm@fast", "palm@-1Hz", "palm@0"}) {
    EXPECT_THROW(ParseFrameRequest(bad), InputError) << bad;
  }
}

// Keeps every frame an episode delivers, as perception gets it.
class RecordingSink : public FrameSink {
 public:
  void Deliver(const sim::CameraFrame& frame) override {
    frames[frame.camera].push_back(
        {frame.index, frame.bgr.clone(), frame.depth_C.clone(), frame.ids.clone()});
  }
  struct Frame {
    std::uint64_t index;
    cv::Mat bgr, depth_C, ids;
  };
  std::map<std::string, std::vector<Frame>> frames;
};

class FrameExportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / "kitchensim_frame_export" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // one second of the default case study: too short for its task (exit code 3)
  int Run(const std::string& name, std::vector<std::string> extra, std::string* err = nullptr) {
    std::vector<std::string> args = {"run", "--duration", "1", "--out", (dir_ / name).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    std::string out;
    return RunCli(args, &out, err);
  }
  static std::vector<std::string> Files(const fs::path& folder) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(folder)) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }
  fs::path dir_;
};

TEST_F(FrameExportTest, TheFramesAreWhatPerceptionGotAndChangeNothingElse) {
  ASSERT_EQ(Run("plain", {}), 3);
  ASSERT_EQ(Run("frames", {"--frames", "head_left,palm", "--frames-depth", "--frames-ids"}), 3);
  // exporting measures nothing differently: every other output is byte for byte the same
  for (const char* f : {"trace.csv", "events.csv", "run.json", "summary.csv"}) {
    EXPECT_EQ(ReadFile(dir_ / "plain" / f), ReadFile(dir_ / "frames" / f)) << f;
  }

  // the same episode in process, its delivered frames recorded as perception gets them
  sim::MeshCache meshes;
  const Scenario scenario = LoadScenario(DefaultScenarioPath(), meshes);
  RecordingSink sink;
  EpisodeOutputs outputs;
  outputs.frames = &sink;
  EpisodeOverrides overrides;
  overrides.duration_s = 1.0;
  RunEpisode(scenario, overrides, outputs);
  // one second of the head camera at 10 Hz and the palm camera at 15 Hz: frames 0 to 10 and 0
  // to 15, every one delivered (the scenario has no camera fault)
  for (const auto& [camera, count] : {std::pair{"head_left", 11u}, std::pair{"palm", 16u}}) {
    const fs::path folder = dir_ / "frames" / "frames" / camera;
    const auto& delivered = sink.frames.at(camera);
    ASSERT_EQ(delivered.size(), count) << camera;
    const CsvTable index = ParseCsvTable(ReadFile(folder / "frames.csv"), "frames.csv");
    ASSERT_EQ(index.rows.size(), delivered.size());
    for (std::size_t k = 0; k < delivered.size(); ++k) {
      const auto& f = delivered[k];
      EXPECT_EQ(index.rows[k][*index.Column("frame")], std::to_string(f.index));
      const std::string stem = folder / index.rows[k][*index.Column("file")];
      const cv::Mat png = cv::imread(stem, cv::IMREAD_UNCHANGED);
      ASSERT_EQ(png.type(), CV_8UC3);
      EXPECT_EQ(cv::norm(png, f.bgr, cv::NORM_INF), 0.0) << stem << ": not the delivered frame";
      const cv::Mat depth =
          cv::imread(folder / index.rows[k][*index.Column("depth_file")], cv::IMREAD_UNCHANGED);
      EXPECT_EQ(cv::norm(depth, DepthMillimetres(f.depth_C), cv::NORM_INF), 0.0);
      const cv::Mat ids =
          cv::imread(folder / index.rows[k][*index.Column("ids_file")], cv::IMREAD_UNCHANGED);
      EXPECT_EQ(cv::norm(ids, IdsPlusOne(f.ids), cv::NORM_INF), 0.0);
    }
  }
  // the legend names every node by its id (node index + 1)
  const CsvTable legend = ParseCsvTable(ReadFile(dir_ / "frames" / "frames" / "ids.csv"), "ids");
  ASSERT_EQ(legend.rows.size(), scenario.scene->nodes().size());
  EXPECT_EQ(legend.header, (std::vector<std::string>{"id", "node"}));
  const int can = *scenario.scene->Find("green_can");
  EXPECT_EQ(legend.rows[static_cast<std::size_t>(can)][1], "green_can");
  EXPECT_EQ(legend.rows[static_cast<std::size_t>(can)][0], std::to_string(can + 1));
}

TEST_F(FrameExportTest, ARateSubsamplesAndAReplayWritesTheSameBytes) {
  for (const char* run : {"first", "second"}) {
    ASSERT_EQ(Run(run, {"--frames", "head_left@5Hz"}), 3);
  }
  // the first frame at or after every 0.2 s slot of a 10 Hz camera: frames 0, 2, 4, ... 10
  const fs::path first = dir_ / "first" / "frames" / "head_left";
  EXPECT_EQ(Files(first),
            (std::vector<std::string>{"000000.png", "000002.png", "000004.png", "000006.png",
                                      "000008.png", "000010.png", "frames.csv"}));
  for (const std::string& f : Files(first)) {
    EXPECT_EQ(ReadFile(first / f), ReadFile(dir_ / "second" / "frames" / "head_left" / f)) << f;
  }
}

TEST_F(FrameExportTest, AVideoWithFfmpegAndANoteOnceWithout) {
  std::string err;
  ASSERT_EQ(Run("video", {"--frames", "head_left,palm", "--video"}, &err), 3) << err;
  for (const auto& [camera, count] : {std::pair{"head_left", 11}, std::pair{"palm", 16}}) {
    const fs::path video = dir_ / "video" / "frames" / (std::string(camera) + ".mp4");
    ASSERT_TRUE(fs::is_regular_file(video)) << err;
    // ffprobe (ffmpeg's) counts the frames: one per PNG
    const std::string probe =
        "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
        "stream=nb_read_frames -of csv=p=0 " +
        video.string();
    FILE* pipe = ::popen(probe.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    char line[64] = {};
    ASSERT_NE(std::fgets(line, sizeof(line), pipe), nullptr);
    ::pclose(pipe);
    EXPECT_EQ(std::stoi(line), count) << camera;
  }
  // no scratch files are left: the concat list and the temporary video
  for (const auto& e : fs::directory_iterator(dir_ / "video" / "frames")) {
    EXPECT_EQ(e.path().filename().string().find("kitchensim-tmp"), std::string::npos) << e.path();
  }

  // without ffmpeg on PATH: the PNGs, and one note for the two cameras
  const fs::path empty = dir_ / "no_tools";
  fs::create_directories(empty);
  const std::string path = std::getenv("PATH");
  ::setenv("PATH", empty.c_str(), 1);
  err.clear();
  const int code = Run("no_video", {"--frames", "head_left,palm", "--video"}, &err);
  ::setenv("PATH", path.c_str(), 1);
  EXPECT_EQ(code, 3);
  const std::string note = "ffmpeg is not on PATH: PNG frames only";
  ASSERT_NE(err.find(note), std::string::npos) << err;
  EXPECT_EQ(err.find(note, err.find(note) + 1), std::string::npos) << "said once: " << err;
  EXPECT_FALSE(fs::exists(dir_ / "no_video" / "frames" / "head_left.mp4"));
  EXPECT_TRUE(fs::exists(dir_ / "no_video" / "frames" / "head_left" / "000010.png"));
}

TEST_F(FrameExportTest, BadRequestsAreExitCode2) {
  std::string err;
  EXPECT_EQ(Run("a", {"--frames", "nose_camera"}, &err), 2);
  EXPECT_NE(err.find("no camera 'nose_camera'"), std::string::npos) << err;
  EXPECT_EQ(Run("b", {"--frames", "palm@100Hz"}, &err), 2);
  EXPECT_NE(err.find("at most palm's own rate"), std::string::npos) << err;
  EXPECT_EQ(Run("c", {"--frames-depth"}, &err), 2);
  EXPECT_NE(err.find("needs --frames"), std::string::npos) << err;
  // a scenario without a task renders no camera
  const fs::path world = dir_ / "world.yaml";
  std::ofstream(world) << "scene: " << KITCHENSIM_SOURCE_DIR << "/assets/scenes/kitchen.yaml\n";
  EXPECT_EQ(RunCli({"run", world.string(), "--duration", "0.1", "--out", (dir_ / "w").string(),
                    "--frames", "palm"},
                   nullptr, &err),
            2);
  EXPECT_NE(err.find("has no task"), std::string::npos) << err;
}

}  // namespace
}  // namespace kitchensim::cli
