#include "sim/acoustics/acoustic_scene.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/acoustics/audio_clock.h"
#include "sim/acoustics/room.h"

namespace kitchensim::sim {
namespace {

AcousticSceneConfig Quiet(int order) {
  AcousticSceneConfig config;
  config.reflection_order = order;
  config.background_level_db_spl = -200.0;
  config.self_noise_db_spl = -200.0;
  return config;
}

ImpactEvent Impact(double time_s, const Eigen::Vector3d& p_W) {
  ImpactEvent impact;
  impact.time_s = time_s;
  impact.p_W = p_W;
  impact.impulse_Ns = 0.5;
  impact.normal_speed_mps = 2.0;
  impact.material_a = AcousticMaterial::kMetal;
  impact.mass_a_kg = 0.5;
  return impact;
}

perception::MultichannelAudio RenderAll(AcousticScene& scene, const std::vector<Eigen::Vector3d>& p,
                                        int block, int blocks, int first_block = 0) {
  perception::MultichannelAudio all(static_cast<int>(p.size()), block * blocks, 16000.0);
  for (int b = 0; b < blocks; ++b) {
    const auto part = scene.Render((first_block + b) * block / 16000.0, block, p);
    for (int c = 0; c < part.channels; ++c) {
      std::copy(part.Channel(c), part.Channel(c) + block, all.Channel(c) + b * block);
    }
  }
  return all;
}

TEST(RoomTest, ImageSourcesOfOrderTwoInABox) {
  const Room room = StandardKitchenRoom();
  const auto images = ImageSources(room, Eigen::Vector3d(1.0, 1.5, 0.9), 2);
  // 1 direct + 6 first-order + 18 second-order (3 x 2 x 2 = 12 across two axes, 6 along one)
  EXPECT_EQ(images.size(), 25u);
  // the floor image is mirrored at z = 0 and carries the floor's reflection factor
  bool found = false;
  for (const auto& image : images) {
    if (image.order == 1 && std::abs(image.p_W.z() + 0.9) < 1e-12) {
      EXPECT_NEAR(image.gain, std::sqrt(1.0 - room.absorption[Room::kFloor]), 1e-12);
      found = true;
    }
  }
  EXPECT_TRUE(found);
  // a source outside the room is heard over its direct path only
  EXPECT_EQ(ImageSources(room, Eigen::Vector3d(7.0, 1.0, 1.0), 2).size(), 1u);
}

TEST(AcousticSceneTest, DelayAndSpreadingFollowDistance) {
  AcousticScene scene(Quiet(0), 1);
  const Eigen::Vector3d source(1.0, 2.0, 1.0);
  scene.AddImpact(Impact(0.05, source));
  // two microphones 1 m and 2 m away on a line
  const std::vector<Eigen::Vector3d> mics = {source + Eigen::Vector3d(1, 0, 0),
                                             source + Eigen::Vector3d(2, 0, 0)};
  const auto audio = RenderAll(scene, mics, 160, 30);
  const auto first_loud = [&](int c) {
    const float* x = audio.Channel(c);
    float peak = 0;
    for (std::int64_t n = 0; n < audio.frames; ++n) peak = std::max(peak, std::abs(x[n]));
    for (std::int64_t n = 0; n < audio.frames; ++n) {
      if (std::abs(x[n]) > 0.05f * peak) return std::make_pair(n, peak);
    }
    return std::make_pair(std::int64_t{-1}, peak);
  };
  const auto [n1, peak1] = first_loud(0);
  const auto [n2, peak2] = first_loud(1);
  // 1 m more path: 1 / 343 s = 46.6 samples later, within the filter's spread of a sample or two
  EXPECT_NEAR(static_cast<double>(n2 - n1), 16000.0 / 343.0, 2.0);
  EXPECT_NEAR(n1, (0.05 + 1.0 / 343.0) * 16000.0, 3.0);
  // 1/r: half the pressure at twice the distance
  EXPECT_NEAR(peak2 / peak1, 0.5, 0.02);
}

TEST(AcousticSceneTest, SoundsStraddleBlocksWhateverTheBlockLength) {
  const std::vector<Eigen::Vector3d> mics = {{2.0, 2.0, 1.3}, {2.1, 2.0, 1.3}};
  AcousticScene a(Quiet(2), 3), b(Quiet(2), 3);
  a.AddImpact(Impact(0.0137, {3.0, 2.5, 0.9}));
  b.AddImpact(Impact(0.0137, {3.0, 2.5, 0.9}));
  const auto ten_ms = RenderAll(a, mics, 160, 30);
  const auto odd = RenderAll(b, mics, 96, 50);  // 6 ms blocks
  for (std::int64_t n = 0; n < ten_ms.frames; ++n) {
    ASSERT_NEAR(ten_ms.Channel(1)[n], odd.Channel(1)[n], 1e-6) << n;
  }
}

TEST(AcousticSceneTest, DecayedSoundsAreDroppedAndNoiseHasItsLevel) {
  AcousticSceneConfig config;  // 35 dB SPL background, 30 dB self-noise
  AcousticScene scene(config, 9);
  ImpactEvent impact = Impact(0.0, {3.0, 2.0, 0.9});
  impact.material_a = AcousticMaterial::kCardboard;  // heavily damped: gone within 0.2 s
  scene.AddImpact(impact);
  const std::vector<Eigen::Vector3d> mics = {{2.0, 2.0, 1.3}};
  EXPECT_EQ(scene.active_voice_count(), 1);
  RenderAll(scene, mics, 160, 50);
  EXPECT_EQ(scene.active_voice_count(), 0);
  const auto noise = RenderAll(scene, mics, 160, 100, 50);
  double power = 0.0;
  for (float v : noise.samples) power += double(v) * v;
  const double rms = std::sqrt(power / noise.samples.size());
  // 1 s of noise: the rms is within a few per cent of the configured level
  EXPECT_NEAR(rms / scene.NoiseRms(), 1.0, 0.1);
}

TEST(AcousticSceneTest, SameSeedSameSound) {
  const std::vector<Eigen::Vector3d> mics = {{2.0, 2.0, 1.3}, {2.1, 2.0, 1.3}};
  AcousticScene a(AcousticSceneConfig{}, 11), b(AcousticSceneConfig{}, 11),
      c(AcousticSceneConfig{}, 12);
  for (AcousticScene* s : {&a, &b, &c}) s->AddImpact(Impact(0.01, {3.0, 2.5, 0.9}));
  const auto x = RenderAll(a, mics, 160, 10);
  EXPECT_EQ(x.samples, RenderAll(b, mics, 160, 10).samples);
  EXPECT_NE(x.samples, RenderAll(c, mics, 160, 10).samples);
  EXPECT_THROW(a.Render(0.0, 160, mics), std::logic_error);  // going back in time
}

TEST(AudioClockTest, RendersWholeBlocksOnTheAudioClockWhateverTheControlRate) {
  const perception::MicrophoneArray array = perception::LoadMicrophoneArray(
      std::string(KITCHENSIM_SOURCE_DIR) + "/assets/robots/head_mics.yaml");
  AcousticScene scene(Quiet(2), 5);
  scene.AddImpact(Impact(0.02, {3.0, 2.5, 0.9}));
  AudioClock clock(array);
  AudioRecorder recorder;
  const Eigen::Isometry3d X_WM(Eigen::Translation3d(2.0, 2.0, 1.35));
  // a 30 Hz control loop: ticks do not line up with the 10 ms blocks
  int blocks = 0;
  for (int tick = 1; tick <= 30; ++tick) {
    for (const auto& block : clock.AdvanceTo(scene, tick / 30.0, X_WM)) {
      EXPECT_EQ(block.frames, 160);
      recorder.Append(block);
      ++blocks;
    }
  }
  EXPECT_EQ(blocks, 100);  // one second
  EXPECT_EQ(recorder.Recording().frames, 16000);
  EXPECT_EQ(recorder.Recording().channels, 8);
  EXPECT_NEAR(clock.next_block_time_s(scene), 1.0, 1e-12);
}

}  // namespace
}  // namespace kitchensim::sim
