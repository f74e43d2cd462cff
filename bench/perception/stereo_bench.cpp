// Stereo localisation of one 640x480 pair (rectify both, detect, match, triangulate) against a
// floor measured in the same run: rectifying the two images alone (cv::remap with the cached
// maps), the least any rectified-stereo pipeline pays. Reported: medians over repetitions and
// the ratio of the localisation to the floor. The lead relates the localisation time to the
// rendering time of the same pair once the renderer exists.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "bench/common/ratio_reporter.h"
#include "common/random.h"
#include "perception/vision/object_appearance.h"
#include "perception/vision/stereo_localizer.h"
#include "tests/perception/vision/synthetic_images.h"

namespace kitchensim::perception {
namespace {

struct Frames {
  StereoCameraModel model = testing::HeadStereoModel();
  cv::Mat left, right;

  Frames() {
    RandomStream rng(7);
    testing::SyntheticImage l(model.left, rng), r(model.right, rng);
    testing::SyntheticProp prop;
    const cv::Vec3d p_LO(0.05, 0.03, 0.9);
    prop.p_CO = p_LO;
    l.DrawProp(prop);
    prop.p_CO = model.R * p_LO + model.T;
    r.DrawProp(prop);
    left = l.Capture(1.0, 2.0, rng);
    right = r.Capture(1.0, 2.0, rng);
  }
};

const Frames& SharedFrames() {
  static const Frames frames;
  return frames;
}

void BM_StereoLocate(benchmark::State& state) {
  const Frames& frames = SharedFrames();
  const StereoLocalizer localizer(frames.model);
  const ColourRange red = ColourRangeFromRgb({200, 30, 30});
  for (auto _ : state) {
    VisualEstimate e = localizer.Locate(frames.left, frames.right, red);
    benchmark::DoNotOptimize(e);
    if (!e.detected) state.SkipWithError("the ball was not found");
  }
}
BENCHMARK(BM_StereoLocate)->Unit(benchmark::kMillisecond);

void BM_FloorRectifyPair(benchmark::State& state) {
  const Frames& frames = SharedFrames();
  const StereoLocalizer localizer(frames.model);
  for (auto _ : state) {
    cv::Mat l = localizer.Rectify(frames.left, 0);
    cv::Mat r = localizer.Rectify(frames.right, 1);
    benchmark::DoNotOptimize(l.data);
    benchmark::DoNotOptimize(r.data);
  }
}
BENCHMARK(BM_FloorRectifyPair)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace kitchensim::perception

int main(int argc, char** argv) {
  return kitchensim::bench::RunAndReport(
      argc, argv,
      [](const kitchensim::bench::MedianReporter& reporter) {
        const double locate = reporter.RealMedian("BM_StereoLocate");
        const double floor = reporter.RealMedian("BM_FloorRectifyPair");
        if (locate > 0 && floor > 0) {
          std::printf(
              "stereo localisation of a 640x480 pair: median %.3f ms = %.2fx the rectify floor "
              "(%.3f "
              "ms)\n",
              locate, locate / floor, floor);
        }
      },
      9);
}
