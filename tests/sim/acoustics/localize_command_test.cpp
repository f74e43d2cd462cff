// `kitchensim localize` on a recording written by the simulator reproduces the events that the
// detector finds in-process, and bad inputs are input errors with exit code 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/app.h"
#include "common/atomic_file.h"
#include "common/csv.h"
#include "perception/audio/microphone_array.h"
#include "perception/audio/sound_event_detector.h"
#include "perception/audio/wav_file.h"
#include "sim/acoustics/acoustic_scene.h"

namespace kitchensim::sim {
namespace {

const std::string kSource = KITCHENSIM_SOURCE_DIR;
const std::string kArray = kSource + "/assets/robots/head_mics.yaml";

int RunCli(std::vector<std::string> args, std::string* out = nullptr, std::string* err = nullptr) {
  args.insert(args.begin(), "kitchensim");
  std::ostringstream o, e;
  const int code = cli::RunCommandLine(args, o, e);
  if (out) *out = o.str();
  if (err) *err = e.str();
  return code;
}

std::filesystem::path Temp(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("kitchensim_localize_" + name);
}

// an impact on the counter, then an alarm, heard by the head array in the standard kitchen
perception::MultichannelAudio Recording() {
  const auto array = perception::LoadMicrophoneArray(kArray);
  AcousticScene scene(AcousticSceneConfig{}, 42);
  ImpactEvent impact;
  impact.time_s = 0.3;
  impact.p_W = Eigen::Vector3d(3.4, 2.8, 0.9);
  impact.impulse_Ns = 0.4;
  impact.normal_speed_mps = 1.5;
  impact.material_a = AcousticMaterial::kCeramic;
  impact.mass_a_kg = 0.3;
  impact.material_b = AcousticMaterial::kStone;
  scene.AddImpact(impact);
  AlarmSource alarm;
  alarm.p_W = Eigen::Vector3d(1.0, 3.5, 1.2);
  alarm.start_time_s = 1.5;
  scene.AddAlarm(alarm);
  std::vector<Eigen::Vector3d> p_WMic;
  for (const auto& p : array.p_MMic) p_WMic.push_back(Eigen::Vector3d(2.0, 2.0, 1.35) + p);
  const int blocks = 330;
  perception::MultichannelAudio all(8, 160 * blocks, 16000.0);
  for (int b = 0; b < blocks; ++b) {
    const auto part = scene.Render(b * 0.01, 160, p_WMic);
    for (int c = 0; c < 8; ++c) {
      // full scale: 20 Pa (a MEMS microphone's 120 dB SPL acoustic overload point)
      for (int n = 0; n < 160; ++n) all.Channel(c)[b * 160 + n] = part.Channel(c)[n] / 20.0f;
    }
  }
  return all;
}

TEST(LocalizeCommandTest, ReproducesTheInProcessEventsOfAWrittenRecording) {
  const auto recording = Recording();
  const auto wav = Temp("rec.wav");
  perception::WriteWav(wav, recording);
  const auto array = perception::LoadMicrophoneArray(kArray);
  const auto classifier =
      perception::LoadSoundClassifier(kSource + "/assets/audio/sound_classifier.yaml");
  const auto events = perception::DetectSoundEvents(recording, array, classifier);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].classification.sound_class, perception::SoundClass::kImpact);
  EXPECT_EQ(events[1].classification.sound_class, perception::SoundClass::kAlarm);

  const auto csv = Temp("events.csv");
  ASSERT_EQ(RunCli({"localize", wav.string(), "--array", kArray, "--out", csv.string()}), 0);
  std::istringstream lines(ReadFile(csv));
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line,
            "time_s,azimuth_deg,elevation_deg,class,confidence,snr_db,peak_sharpness,"
            "direction_confidence,duration_s,stage,event_id,reported_s");
  for (const auto& e : events) {
    ASSERT_TRUE(std::getline(lines, line));
    const auto fields = SplitCsvRow(line);
    ASSERT_EQ(fields.size(), 12u);
    EXPECT_EQ(fields[9], "final");
    // the float WAV holds the samples exactly, so the numbers are the same to the last digit
    EXPECT_EQ(fields[0], FormatDouble(e.time_s));
    EXPECT_EQ(fields[1], FormatDouble(e.direction.azimuth_rad * (180.0 / M_PI)));
    EXPECT_EQ(fields[2], FormatDouble(e.direction.elevation_rad * (180.0 / M_PI)));
    EXPECT_EQ(fields[3], perception::SoundClassName(e.classification.sound_class));
    EXPECT_EQ(fields[4], FormatDouble(e.classification.confidence));
  }
  EXPECT_FALSE(std::getline(lines, line));
}

// --early adds each event's early report, before its final one, with the same event_id
TEST(LocalizeCommandTest, EarlyFlagAddsTheEarlyReports) {
  const auto recording = Recording();
  const auto wav = Temp("early.wav");
  perception::WriteWav(wav, recording);
  std::string out;
  ASSERT_EQ(RunCli({"localize", wav.string(), "--array", kArray, "--early"}, &out), 0);
  std::istringstream lines(out);
  std::string line;
  std::getline(lines, line);  // header
  std::vector<std::vector<std::string>> rows;
  while (std::getline(lines, line)) rows.push_back(SplitCsvRow(line));
  ASSERT_EQ(rows.size(), 4u) << out;
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"early", "1"}, {"final", "1"}, {"early", "2"}, {"final", "2"}};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i][9], expected[i].first) << out;
    EXPECT_EQ(rows[i][10], expected[i].second) << out;
  }
  // the impact and the alarm are told apart early too
  EXPECT_EQ(rows[0][3], "impact") << out;
  EXPECT_EQ(rows[2][3], "alarm") << out;
  // the early report 64 ms after the onset (frames every 8 ms, blocks of 10 ms)
  const double delay_s = std::stod(rows[0][11]) - std::stod(rows[0][0]);
  EXPECT_GE(delay_s, 0.064 - 0.008);
  EXPECT_LE(delay_s, 0.064 + 0.010);
}

TEST(LocalizeCommandTest, BadRecordingsAndArrayFilesExitWithCode2) {
  const auto recording = Recording();
  const auto wav = Temp("good.wav");
  perception::WriteWav(wav, recording);
  std::string err;

  const auto empty = Temp("empty.wav");
  std::ofstream(empty).close();
  EXPECT_EQ(RunCli({"localize", empty.string(), "--array", kArray}, nullptr, &err), 2);
  EXPECT_NE(err.find(empty.string()), std::string::npos) << err;

  const auto truncated = Temp("truncated.wav");
  std::filesystem::copy_file(wav, truncated, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::resize_file(truncated, std::filesystem::file_size(wav) / 3);
  EXPECT_EQ(RunCli({"localize", truncated.string(), "--array", kArray}, nullptr, &err), 2);
  EXPECT_NE(err.find("truncated"), std::string::npos) << err;

  // four channels for an eight-microphone array
  perception::MultichannelAudio four(4, 16000, 16000.0);
  std::copy(recording.samples.begin(), recording.samples.begin() + 4 * 16000, four.samples.begin());
  const auto mismatched = Temp("four.wav");
  perception::WriteWav(mismatched, four);
  EXPECT_EQ(RunCli({"localize", mismatched.string(), "--array", kArray}, nullptr, &err), 2);
  EXPECT_NE(err.find("expected 8 channels"), std::string::npos) << err;

  const auto empty_array = Temp("empty_array.yaml");
  std::ofstream(empty_array).close();
  EXPECT_EQ(RunCli({"localize", wav.string(), "--array", empty_array.string()}, nullptr, &err), 2);
  const auto cut_array = Temp("cut_array.yaml");
  std::ofstream(cut_array) << "microphones:\n  - [0.08, 0.0, -0.035]\n  - [0.0, 0.08";
  EXPECT_EQ(RunCli({"localize", wav.string(), "--array", cut_array.string()}, nullptr, &err), 2);
  EXPECT_EQ(
      RunCli({"localize", wav.string(), "--array", Temp("missing.yaml").string()}, nullptr, &err),
      2);
}

}  // namespace
}  // namespace kitchensim::sim
