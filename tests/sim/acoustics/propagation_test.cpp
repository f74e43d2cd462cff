#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "perception/audio/gcc_phat.h"
#include "perception/audio/microphone_array.h"
#include "perception/audio/srp_phat.h"
#include "sim/acoustics/acoustic_scene.h"

namespace kitchensim::sim {
namespace {

perception::MicrophoneArray HeadArray() {
  return perception::LoadMicrophoneArray(std::string(KITCHENSIM_SOURCE_DIR) +
                                         "/assets/robots/head_mics.yaml");
}

// Renders one impact in free field without noise and returns [mics x samples] from t = 0.
perception::MultichannelAudio RenderFreeField(const Eigen::Vector3d& p_WS,
                                              const std::vector<Eigen::Vector3d>& p_WMic,
                                              double time_s, int blocks) {
  AcousticSceneConfig config;
  config.reflection_order = 0;
  config.background_level_db_spl = -200;
  config.self_noise_db_spl = -200;
  AcousticScene scene(config, 7);
  ImpactEvent impact;
  impact.time_s = time_s;
  impact.p_W = p_WS;
  impact.impulse_Ns = 0.5;
  impact.normal_speed_mps = 2.0;
  impact.material_a = AcousticMaterial::kCeramic;
  impact.mass_a_kg = 0.3;
  impact.material_b = AcousticMaterial::kWood;
  scene.AddImpact(impact);
  perception::MultichannelAudio all(static_cast<int>(p_WMic.size()), 160 * blocks, 16000.0);
  for (int b = 0; b < blocks; ++b) {
    const auto part = scene.Render(b * 0.01, 160, p_WMic);
    for (int c = 0; c < part.channels; ++c) {
      std::copy(part.Channel(c), part.Channel(c) + 160, all.Channel(c) + b * 160);
    }
  }
  return all;
}

TEST(PropagationTest, GccPhatTdoaOfEveryPairMatchesGeometryWithinAQuarterSample) {
  const perception::MicrophoneArray array = HeadArray();
  const Eigen::Vector3d p_WM(2.0, 2.0, 1.3);
  std::vector<Eigen::Vector3d> p_WMic;
  for (const auto& p : array.p_MMic) p_WMic.push_back(p_WM + p);
  const double rate = 16000.0, c = 343.0;
  for (const Eigen::Vector3d& p_WS :
       {Eigen::Vector3d(3.5, 2.4, 0.9), Eigen::Vector3d(1.2, 3.1, 0.0),
        Eigen::Vector3d(2.3, 0.4, 0.75)}) {
    const auto audio = RenderFreeField(p_WS, p_WMic, 0.1031, 20);
    const int length = 512;
    const auto from = static_cast<std::int64_t>((0.1031 + (p_WS - p_WM).norm() / c) * rate) - 64;
    std::vector<const float*> channels;
    for (int m = 0; m < audio.channels; ++m) channels.push_back(audio.Channel(m) + from);
    perception::GccPhat gcc(length, rate);
    gcc.Compute(channels);
    for (int p = 0; p < gcc.pair_count(); ++p) {
      const auto [i, j] = gcc.Pair(p);
      const double expected = ((p_WS - p_WMic[i]).norm() - (p_WS - p_WMic[j]).norm()) / c * rate;
      const double estimated = gcc.EstimateTdoaSamples(p, 10.0);
      EXPECT_NEAR(estimated, expected, 0.25) << "pair " << i << "," << j;
    }
    perception::SrpPhatLocalizer srp(array, length, rate);
    const auto estimate = srp.Localize(channels);
    const Eigen::Vector3d u = (p_WS - p_WM).normalized();
    std::printf("angle error %.3f deg, range %.2f sharp %.2f\n",
                perception::AngleBetween(u, estimate.u_M) * 180 / M_PI, estimate.focus_range_m,
                estimate.peak_sharpness);
  }
}

}  // namespace
}  // namespace kitchensim::sim
