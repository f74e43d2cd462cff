// The detector's two reports of an event: the early one a fixed window after the onset, the final
// one when the event has ended, one id; on synthetic struck-bar sounds in white noise.
#include "perception/audio/sound_event_detector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace kitchensim::perception {
namespace {

constexpr double kRate = 16000.0;
constexpr int kBlock = 160;  // the episode's 10 ms blocks
constexpr double kWindow_s = 0.064;
constexpr double kHop_s = 0.008;  // the detector's frame hop

MicrophoneArray Array() {
  return LoadMicrophoneArray(std::string(KITCHENSIM_SOURCE_DIR) + "/assets/robots/head_mics.yaml");
}

// `duration_s` of white noise (rms 1 mPa) on every microphone with struck bars at `onsets_s`: two
// modes decaying with a 40 ms time constant, 40 dB over the noise at their start
MultichannelAudio StruckBars(const std::vector<double>& onsets_s, double duration_s) {
  const int channels = static_cast<int>(Array().p_MMic.size());
  MultichannelAudio audio(channels, static_cast<std::int64_t>(duration_s * kRate), kRate);
  std::mt19937 engine(7);
  std::normal_distribution<float> noise(0.0f, 1e-3f);
  for (int c = 0; c < channels; ++c) {
    float* x = audio.Channel(c);
    for (std::int64_t n = 0; n < audio.frames; ++n) {
      const double t = n / kRate;
      x[n] = noise(engine);
      for (double onset : onsets_s) {
        if (t < onset) continue;
        const double age = t - onset;
        x[n] += static_cast<float>(
            0.1 * std::exp(-age / 0.04) *
            (std::sin(2 * M_PI * 1200 * age) + 0.5 * std::sin(2 * M_PI * 3100 * age)));
      }
    }
  }
  return audio;
}

struct Delivered {
  SoundEvent report;
  int block = 0;  // the Push() that returned it; -1 for Flush()
};

// pushes `blocks` 10 ms blocks (all: -1), then flushes
std::vector<Delivered> Listen(const MultichannelAudio& audio, int blocks = -1) {
  SoundEventDetector detector(Array(), kRate, UninformativeSoundClassifier(kWindow_s));
  std::vector<Delivered> out;
  const int total = static_cast<int>(audio.frames / kBlock);
  for (int b = 0; b < (blocks < 0 ? total : blocks); ++b) {
    MultichannelAudio block(audio.channels, kBlock, kRate);
    for (int c = 0; c < audio.channels; ++c) {
      std::copy(audio.Channel(c) + b * kBlock, audio.Channel(c) + (b + 1) * kBlock,
                block.Channel(c));
    }
    for (SoundEvent& e : detector.Push(block)) out.push_back({std::move(e), b});
  }
  for (SoundEvent& e : detector.Flush()) out.push_back({std::move(e), -1});
  return out;
}

TEST(SoundEventDetectorTest, EventIsReportedEarlyAfterItsWindowThenFinalWithOneId) {
  const double onset_s = 0.5031;
  const std::vector<Delivered> reports = Listen(StruckBars({onset_s}, 1.5));
  ASSERT_EQ(reports.size(), 2u);
  const SoundEvent& early = reports[0].report;
  const SoundEvent& final = reports[1].report;
  EXPECT_EQ(early.stage, SoundEventStage::kEarly);
  EXPECT_EQ(final.stage, SoundEventStage::kFinal);
  EXPECT_EQ(early.id, 1);
  EXPECT_EQ(final.id, 1);
  // the onset is found within a 2 ms refinement step of the truth
  EXPECT_NEAR(early.time_s, onset_s, 0.002);
  // the early report comes with the block that completes the frames ending within the window
  // (16 ms frames every 8 ms: the last one ends at most a hop before the window's end), at most
  // one block after it
  EXPECT_GE(early.reported_s, early.time_s + kWindow_s - kHop_s);
  EXPECT_LE(early.reported_s, early.time_s + kWindow_s + 0.010 + 1e-9);
  EXPECT_DOUBLE_EQ(early.reported_s, (reports[0].block + 1) * 0.01);
  EXPECT_EQ(early.duration_s, kWindow_s);
  EXPECT_EQ(early.early_features.window_s, kWindow_s);
  // the bar decays within the window: its loudest frame is the first full one, then it falls
  // by 10 log10(e^2) = 8.7 dB per 40 ms, 217 dB/s
  EXPECT_LE(early.early_features.attack_s, 0.016 + 1e-9);
  EXPECT_NEAR(early.early_features.decay_rate_db_per_s, -217.0, 30.0);
  // the final report: the same onset, direction and quality, after the event has ended (its
  // level back in the noise, then the 0.3 s hangover)
  EXPECT_EQ(final.time_s, early.time_s);
  EXPECT_TRUE(final.direction.u_M.isApprox(early.direction.u_M));
  EXPECT_EQ(final.snr_db, early.snr_db);
  EXPECT_EQ(final.peak_sharpness, early.peak_sharpness);
  EXPECT_EQ(final.early_features.decay_rate_db_per_s, early.early_features.decay_rate_db_per_s);
  EXPECT_GT(final.reported_s, early.time_s + final.duration_s + 0.3 - 0.01);
  EXPECT_GT(final.duration_s, kWindow_s);
  EXPECT_GT(reports[1].block, reports[0].block);
}

TEST(SoundEventDetectorTest, NextEventHasTheNextId) {
  const std::vector<Delivered> reports = Listen(StruckBars({0.4, 1.6}, 2.8));
  ASSERT_EQ(reports.size(), 4u);
  const std::vector<std::pair<std::int64_t, SoundEventStage>> expected = {
      {1, SoundEventStage::kEarly},
      {1, SoundEventStage::kFinal},
      {2, SoundEventStage::kEarly},
      {2, SoundEventStage::kFinal}};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(reports[i].report.id, expected[i].first) << i;
    EXPECT_EQ(reports[i].report.stage, expected[i].second) << i;
  }
  EXPECT_NEAR(reports[2].report.time_s, 1.6, 0.002);
}

// a stream that ends 40 ms after the onset, inside the early window: both reports at once, from
// Flush(), the early one first
TEST(SoundEventDetectorTest, EventEndingInsideItsWindowGivesBothReportsAtOnce) {
  const std::vector<Delivered> reports = Listen(StruckBars({0.5}, 1.0), 54);
  ASSERT_EQ(reports.size(), 2u);
  EXPECT_EQ(reports[0].block, -1);
  EXPECT_EQ(reports[1].block, -1);
  EXPECT_EQ(reports[0].report.stage, SoundEventStage::kEarly);
  EXPECT_EQ(reports[1].report.stage, SoundEventStage::kFinal);
  EXPECT_EQ(reports[0].report.id, reports[1].report.id);
  EXPECT_DOUBLE_EQ(reports[0].report.reported_s, 0.54);
}

TEST(SoundEventDetectorTest, DetectSoundEventsGivesFinalReportsUnlessAskedForBoth) {
  const MultichannelAudio audio = StruckBars({0.4, 1.6}, 2.8);
  const SoundClassifier classifier = UninformativeSoundClassifier(kWindow_s);
  const auto finals = DetectSoundEvents(audio, Array(), classifier);
  const auto both =
      DetectSoundEvents(audio, Array(), classifier, {}, SoundEventReports::kEarlyAndFinal);
  ASSERT_EQ(finals.size(), 2u);
  ASSERT_EQ(both.size(), 4u);
  EXPECT_EQ(finals[0].stage, SoundEventStage::kFinal);
  EXPECT_EQ(both[0].stage, SoundEventStage::kEarly);
  EXPECT_EQ(both[1].time_s, finals[0].time_s);
  EXPECT_EQ(both[3].duration_s, finals[1].duration_s);
}

TEST(SoundEventDetectorTest, ClassifierWithoutEarlyStageIsRejected) {
  SoundClassifier classifier = UninformativeSoundClassifier(kWindow_s);
  classifier.early.components.clear();
  EXPECT_THROW(SoundEventDetector(Array(), kRate, classifier), std::invalid_argument);
  classifier = UninformativeSoundClassifier(0.0);
  EXPECT_THROW(SoundEventDetector(Array(), kRate, classifier), std::invalid_argument);
}

}  // namespace
}  // namespace kitchensim::perception
