// Acoustics benchmark: the cost of synthesis per 10 ms block of a typical scene and of SRP-PHAT
// per event, each against a floor measured in the same run.
//
// - BM_SceneBlock: AcousticScene::Render of one 10 ms block for the 8-microphone head array in
//   the standard kitchen: two sounding impacts (order-2 image sources: 25 paths each), the
//   diffuse background (12 plane waves) and self-noise. Floor BM_BareFir: the same number of
//   16-tap FIR outputs (paths x microphones x samples) in a plain loop, no geometry, no noise.
// - BM_SrpPhat: SrpPhatLocalizer::Localize on one event's 10 ms window (28 pairs, 2 degree grid
//   plus refinement). Floor BM_BareDft: cv::dft of the eight channels' zero-padded windows.
// - BM_DetectorBlock: SoundEventDetector::Push of a 10 ms block of background noise.
//
//   build-*/bench/acoustics/acoustics_bench [--benchmark_repetitions=N]

#include <benchmark/benchmark.h>

#include <cstdio>
#include <opencv2/core.hpp>

#include "bench/common/ratio_reporter.h"
#include "perception/audio/microphone_array.h"
#include "perception/audio/sound_event_detector.h"
#include "perception/audio/srp_phat.h"
#include "sim/acoustics/acoustic_scene.h"

namespace kitchensim::bench {
namespace {

constexpr int kBlock = 160;  // 10 ms at 16 kHz
constexpr int kImpacts = 2;
constexpr int kPathsPerImpact = 25;
constexpr int kBackgroundWaves = 12;
constexpr int kTaps = 16;

const perception::MicrophoneArray& Array() {
  static const perception::MicrophoneArray array = perception::LoadMicrophoneArray(
      std::string(KITCHENSIM_SOURCE_DIR) + "/assets/robots/head_mics.yaml");
  return array;
}

std::vector<Eigen::Vector3d> Mics() {
  std::vector<Eigen::Vector3d> p;
  for (const auto& m : Array().p_MMic) p.push_back(Eigen::Vector3d(2.0, 2.0, 1.35) + m);
  return p;
}

sim::ImpactEvent Impact(double time_s, const Eigen::Vector3d& p_W) {
  sim::ImpactEvent impact;
  impact.time_s = time_s;
  impact.p_W = p_W;
  impact.impulse_Ns = 0.5;
  impact.normal_speed_mps = 2.0;
  impact.material_a = sim::AcousticMaterial::kMetal;  // rings for seconds: stays active
  impact.mass_a_kg = 0.5;
  impact.material_b = sim::AcousticMaterial::kStone;
  return impact;
}

void BM_SceneBlock(benchmark::State& state) {
  const auto mics = Mics();
  sim::AcousticScene scene(sim::AcousticSceneConfig{}, 1);
  scene.AddImpact(Impact(0.0, {3.2, 2.6, 0.9}));
  scene.AddImpact(Impact(0.0, {2.5, 3.1, 0.0}));
  std::int64_t block = 0;
  for (auto _ : state) {
    // keep two impacts sounding: a new one whenever one has decayed and been dropped
    if (scene.active_voice_count() < kImpacts)
      scene.AddImpact(Impact(block * 0.01, {3.2, 2.6, 0.9}));
    auto audio = scene.Render(block++ * 0.01, kBlock, mics);
    benchmark::DoNotOptimize(audio.samples.data());
  }
  state.counters["voices"] = scene.active_voice_count();
}

void BM_BareFir(benchmark::State& state) {
  const int paths = kImpacts * kPathsPerImpact + kBackgroundWaves;
  const int mics = static_cast<int>(Array().p_MMic.size());
  std::vector<float> signal(kBlock + 4096, 0.25f), out(mics * kBlock);
  std::vector<double> h(kTaps, 0.01);
  for (auto _ : state) {
    for (int p = 0; p < paths; ++p) {
      for (int m = 0; m < mics; ++m) {
        const float* s = signal.data() + 64 + p * 7 + m * 3;
        for (int n = 0; n < kBlock; ++n) {
          double acc = 0.0;
          for (int k = 0; k < kTaps; ++k) acc += h[k] * s[n + kTaps - k];
          out[m * kBlock + n] += static_cast<float>(acc);
        }
      }
    }
    benchmark::DoNotOptimize(out.data());
  }
}

perception::MultichannelAudio EventWindow() {
  sim::AcousticScene scene(sim::AcousticSceneConfig{}, 2);
  scene.AddImpact(Impact(0.001, {3.2, 2.6, 0.9}));
  scene.Render(0.0, kBlock, Mics());
  return scene.Render(0.01, kBlock, Mics());
}

void BM_SrpPhat(benchmark::State& state) {
  const auto window = EventWindow();
  perception::SrpPhatLocalizer localizer(Array(), kBlock, 16000.0);
  std::vector<const float*> channels;
  for (int c = 0; c < window.channels; ++c) channels.push_back(window.Channel(c));
  for (auto _ : state) benchmark::DoNotOptimize(localizer.Localize(channels));
}

void BM_BareDft(benchmark::State& state) {
  const auto window = EventWindow();
  const int n = cv::getOptimalDFTSize(2 * kBlock);
  cv::Mat padded(1, n, CV_32F, cv::Scalar(0)), spectrum;
  for (auto _ : state) {
    for (int c = 0; c < window.channels; ++c) {
      std::copy(window.Channel(c), window.Channel(c) + kBlock, padded.ptr<float>(0));
      cv::dft(padded, spectrum, cv::DFT_COMPLEX_OUTPUT);
      benchmark::DoNotOptimize(spectrum.data);
    }
  }
}

void BM_DetectorBlock(benchmark::State& state) {
  const auto mics = Mics();
  sim::AcousticScene scene(sim::AcousticSceneConfig{}, 3);
  std::vector<perception::MultichannelAudio> blocks;
  for (int b = 0; b < 100; ++b) blocks.push_back(scene.Render(b * 0.01, kBlock, mics));
  perception::SoundEventDetector detector(Array(), 16000.0,
                                          perception::UninformativeSoundClassifier(0.064));
  std::size_t b = 0;
  for (auto _ : state) benchmark::DoNotOptimize(detector.Push(blocks[b++ % blocks.size()]));
}

BENCHMARK(BM_SceneBlock)->Unit(benchmark::kMicrosecond)->Repetitions(9)->ReportAggregatesOnly();
BENCHMARK(BM_BareFir)->Unit(benchmark::kMicrosecond)->Repetitions(9)->ReportAggregatesOnly();
BENCHMARK(BM_SrpPhat)->Unit(benchmark::kMicrosecond)->Repetitions(9)->ReportAggregatesOnly();
BENCHMARK(BM_BareDft)->Unit(benchmark::kMicrosecond)->Repetitions(9)->ReportAggregatesOnly();
BENCHMARK(BM_DetectorBlock)->Unit(benchmark::kMicrosecond)->Repetitions(9)->ReportAggregatesOnly();

}  // namespace
}  // namespace kitchensim::bench

int main(int argc, char** argv) {
  return kitchensim::bench::RunAndReport(
      argc, argv, [](const kitchensim::bench::MedianReporter& reporter) {
        const double scene = reporter.Median("BM_SceneBlock");
        const double fir = reporter.Median("BM_BareFir");
        const double srp = reporter.Median("BM_SrpPhat");
        const double dft = reporter.Median("BM_BareDft");
        const double detector = reporter.Median("BM_DetectorBlock");
        if (scene > 0 && fir > 0 && srp > 0 && dft > 0) {
          std::printf("\nacoustics, 8 microphones, 16 kHz (medians of 9, CPU time):\n");
          std::printf("  synthesis per 10 ms block  %8.1f us  (2 impacts x 25 paths + 12 waves)\n",
                      scene);
          std::printf("  bare FIR floor             %8.1f us  ratio %.2f\n", fir, scene / fir);
          std::printf("  synthesis real-time factor %8.1fx  (10 ms of sound per block)\n",
                      10000.0 / scene);
          std::printf("  SRP-PHAT per event         %8.1f us\n", srp);
          std::printf("  bare DFT floor             %8.1f us  ratio %.1f\n", dft, srp / dft);
          std::printf("  detector per 10 ms block   %8.1f us  real-time factor %.0fx\n", detector,
                      10000.0 / detector);
        }
      });
}
