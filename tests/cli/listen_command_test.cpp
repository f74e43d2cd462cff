// `kitchensim listen`: the WAV file holds what the array heard in the episode, `localize` finds
// the episode's events in it, and bad input is exit code 2 without a file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/atomic_file.h"
#include "common/csv.h"
#include "perception/audio/wav_file.h"
#include "tests/cli/cli_runner.h"

namespace kitchensim::cli {
namespace {

namespace fs = std::filesystem;

const std::string kSource = KITCHENSIM_SOURCE_DIR;

class ListenCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / "kitchensim_listen_command" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  fs::path Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  // the white mug dropped onto the counter, and the microwave's alarm later
  fs::path Scenario() {
    return Write("mug.yaml", "scene: " + kSource + "/assets/scenes/kitchen.yaml\nseed: 4\n" + R"(
disturbances:
  - drop: {node: white_mug, time: 0.3, pose: {xyz: [0.9, -0.3, 1.2]}}
audio:
  sounds:
    - alarm: {time: 2.8, node: microwave, beep_count: 3}
)");
  }
  fs::path dir_;
};

// rows of a CSV without its header
std::vector<std::vector<std::string>> Rows(const std::string& csv) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) rows.push_back(SplitCsvRow(line));
  return rows;
}

TEST_F(ListenCommandTest, RecordingHasTheArraysChannelsAndTheEpisodesLength) {
  const fs::path wav = dir_ / "mic.wav";
  std::string out;
  ASSERT_EQ(
      RunCli({"listen", Scenario().string(), "--out", wav.string(), "--duration", "2.5"}, &out), 0)
      << out;
  const perception::MultichannelAudio audio = perception::ReadWav(wav);
  EXPECT_EQ(audio.channels, 8);  // assets/robots/head_mics.yaml
  EXPECT_EQ(audio.sample_rate_hz, 16000.0);
  EXPECT_EQ(audio.frames, 40000);  // 2.5 s at 16 kHz: 250 blocks of 10 ms
  // the noise floor is there from the first sample: 35 dB SPL background and 30 dB SPL
  // self-noise make 36.2 dB SPL, 1.29 mPa. Measured in the first 10 ms, before the glass that
  // settles on the shelf at 12 ms is heard; 8 x 160 samples of noise low-passed at 1 kHz hold
  // some 150 independent values: +-15 % (two standard errors of an rms)
  double power = 0.0;
  for (int c = 0; c < audio.channels; ++c) {
    for (int n = 0; n < 160; ++n) power += audio.Channel(c)[n] * audio.Channel(c)[n];
  }
  EXPECT_NEAR(std::sqrt(power / (160.0 * audio.channels)) * 20.0, 1.29e-3, 0.2e-3);
}

TEST_F(ListenCommandTest, LocalizeOnTheRecordingFindsTheEpisodesEvents) {
  const fs::path scenario = Scenario();
  ASSERT_EQ(
      RunCli({"run", scenario.string(), "--duration", "4.2", "--out", (dir_ / "run").string()}), 0);
  const fs::path wav = dir_ / "mic.wav";
  ASSERT_EQ(RunCli({"listen", scenario.string(), "--out", wav.string(), "--duration", "4.2"}), 0);
  std::string csv;
  ASSERT_EQ(RunCli({"localize", wav.string(), "--array", kSource + "/assets/robots/head_mics.yaml"},
                   &csv),
            0);
  std::vector<std::vector<std::string>> in_episode;
  // the episode writes each sound's early report too; `localize` gives the final ones
  const CsvTable events = ParseCsvTable(ReadFile(dir_ / "run" / "events.csv"), "events.csv");
  const std::size_t array_azimuth = *events.Column("array_azimuth_deg");
  const std::size_t stage = *events.Column("stage");
  for (auto& row : events.rows) {
    if (row[1] == "sound" && row[stage] == "final") in_episode.push_back(row);
  }
  const auto offline = Rows(csv);
  ASSERT_GE(offline.size(), 2u) << csv;  // at least the mug and the alarm
  ASSERT_EQ(offline.size(), in_episode.size()) << csv;
  for (std::size_t k = 0; k < offline.size(); ++k) {
    // the same samples through the same detector: same onset, class and direction (the WAV's
    // float32 full-scale units change nothing but rounding)
    EXPECT_NEAR(std::stod(offline[k][0]), std::stod(in_episode[k][0]), 1e-9);
    EXPECT_EQ(offline[k][3], in_episode[k][2]);
    EXPECT_NEAR(std::stod(offline[k][1]), std::stod(in_episode[k][array_azimuth]), 0.01);
  }
  bool impact = false, alarm = false;
  for (const auto& row : offline) {
    impact |= row[3] == "impact";
    alarm |= row[3] == "alarm";
  }
  EXPECT_TRUE(impact) << csv;
  EXPECT_TRUE(alarm) << csv;
}

TEST_F(ListenCommandTest, TheRecordingIsTheJobWhateverTheTasksOutcome) {
  // the default case study's first second: its task fails (run says 3), listen did its job (0)
  const fs::path wav = dir_ / "short.wav";
  std::string out;
  EXPECT_EQ(RunCli({"listen", "--out", wav.string(), "--duration", "1"}, &out), 0) << out;
  EXPECT_NE(out.find("task: failed"), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(wav));
  // and the name says WAV: nothing is written under another format's name
  EXPECT_EQ(RunCli({"listen", "--out", (dir_ / "short.mp3").string(), "--duration", "1"}), 2);
  EXPECT_FALSE(fs::exists(dir_ / "short.mp3"));
}

TEST_F(ListenCommandTest, BadInputIsExitCodeTwoAndNoFile) {
  const fs::path wav = dir_ / "mic.wav";
  std::string out, err;
  // a scenario file that does not exist
  EXPECT_EQ(RunCli({"listen", (dir_ / "none.yaml").string(), "--out", wav.string()}, &out, &err),
            2);
  // a scene without a microphone array
  Write("bare.yaml", "nodes:\n  - name: floor\n    shape: {box: [4, 4, 0.1]}\n");
  const fs::path bare = Write("bare_scenario.yaml", "scene: bare.yaml\nduration_s: 0.5\n");
  EXPECT_EQ(RunCli({"listen", bare.string(), "--out", wav.string()}, &out, &err), 2);
  EXPECT_NE(err.find("bare_scenario.yaml: audio: expected a scenario with a microphone array"),
            std::string::npos)
      << err;
  // an unknown sample format
  EXPECT_EQ(
      RunCli({"listen", Scenario().string(), "--out", wav.string(), "--format", "mp3"}, &out, &err),
      2)
      << err;
  EXPECT_FALSE(fs::exists(wav));
  // no temporary files left behind either
  for (const auto& entry : fs::directory_iterator(dir_)) {
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
  }
}

TEST_F(ListenCommandTest, ARecordingAtAnotherRateThanTheArraysIsRefused) {
  // eight channels as the array has, but at 44.1 kHz where the array says 16 kHz
  perception::MultichannelAudio audio(8, 4410, 44100.0);
  const fs::path wav = dir_ / "cd_rate.wav";
  perception::WriteWav(wav, audio);
  std::string err;
  EXPECT_EQ(RunCli({"localize", wav.string(), "--array", kSource + "/assets/robots/head_mics.yaml"},
                   nullptr, &err),
            2);
  EXPECT_NE(err.find(wav.string() + ": sample_rate: expected 16000 Hz, the rate of"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("found 44100 Hz"), std::string::npos) << err;
}

TEST_F(ListenCommandTest, Pcm16RecordingLocalisesTheSameImpact) {
  const fs::path wav = dir_ / "mic16.wav";
  ASSERT_EQ(RunCli({"listen", Scenario().string(), "--out", wav.string(), "--duration", "1",
                    "--format", "pcm16"}),
            0);
  std::string csv;
  ASSERT_EQ(RunCli({"localize", wav.string(), "--array", kSource + "/assets/robots/head_mics.yaml"},
                   &csv),
            0);
  bool impact = false;
  for (const auto& row : Rows(csv)) impact |= row[3] == "impact" && std::stod(row[0]) > 0.3;
  EXPECT_TRUE(impact) << csv;
}

}  // namespace
}  // namespace kitchensim::cli
