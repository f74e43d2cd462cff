#include "sim/render/camera_sensor.h"

#include <algorithm>
#include <cmath>

#include "common/input_error.h"
#include "common/random.h"

namespace kitchensim::sim {

cv::Mat ExposeImage(const cv::Mat& radiance_rgb, const CameraSpec& spec, std::uint64_t seed) {
  RandomStream random(seed);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  const float gain = static_cast<float>(255.0 * spec.exposure);
  const float shot = static_cast<float>(spec.shot_noise);
  const float read2 = static_cast<float>(spec.read_noise * spec.read_noise);
  cv::Mat bgr(radiance_rgb.rows, radiance_rgb.cols, CV_8UC3);
  for (int v = 0; v < radiance_rgb.rows; ++v) {
    const auto* in = radiance_rgb.ptr<cv::Vec3f>(v);
    auto* px = bgr.ptr<cv::Vec3b>(v);
    for (int u = 0; u < radiance_rgb.cols; ++u) {
      for (int c = 0; c < 3; ++c) {
        const float signal = gain * in[u][c];
        const float sigma = std::sqrt(shot * std::max(signal, 0.0f) + read2);
        const float dn = signal + sigma * normal(random.engine());
        // RGB in, BGR out
        px[u][2 - c] = static_cast<unsigned char>(std::clamp(std::lround(dn), 0L, 255L));
      }
    }
  }
  return bgr;
}

std::uint64_t CameraFrameSeed(std::uint64_t episode_seed, const std::string& camera,
                              std::uint64_t index) {
  return DeriveSeed(DeriveSeed(episode_seed, "camera/" + camera), index);
}

namespace {

perception::CameraModel CheckedModel(const CameraSpec& spec) {
  const std::string source = "<camera " + spec.name + ">";
  if (!(spec.rate_hz > 0.0)) throw InputError(source, 0, "rate_hz", "expected a rate > 0");
  if (spec.latency_s < 0.0) throw InputError(source, 0, "latency_s", "expected a latency >= 0");
  return spec.model;
}

}  // namespace

CameraSensor::CameraSensor(CameraSpec spec, std::uint64_t episode_seed)
    : spec_(std::move(spec)), rays_(CheckedModel(spec_)), episode_seed_(episode_seed) {}

double CameraSensor::next_time_s() const {
  return static_cast<double>(next_index_) / spec_.rate_hz;
}

bool CameraSensor::Capture(const Renderer& renderer, const Eigen::Isometry3d& X_WC,
                           double light_level, const SensorFaults& faults) {
  const std::uint64_t k = next_index_++;
  const double t = static_cast<double>(k) / spec_.rate_hz;
  if (faults.IsDown(spec_.name, t)) {
    ++lost_link_;
    return false;
  }
  if (faults.DropsSample(spec_.name, t, k)) {
    ++dropped_;
    return false;
  }
  renderer.Render(rays_, X_WC, light_level, &view_);
  CameraFrame frame;
  frame.camera = spec_.name;
  frame.index = k;
  frame.time_s = t;
  frame.delivery_time_s = t + spec_.latency_s;
  frame.X_WC = X_WC;
  frame.bgr = ExposeImage(view_.radiance_rgb, spec_, CameraFrameSeed(episode_seed_, spec_.name, k));
  frame.depth_C = view_.depth_C.clone();
  frame.ids = view_.ids.clone();
  in_flight_.push_back(std::move(frame));
  return true;
}

std::vector<CameraFrame> CameraSensor::Deliver(double t_s, const SensorFaults& faults) {
  std::vector<CameraFrame> out;
  while (!in_flight_.empty() && in_flight_.front().delivery_time_s <= t_s + 1e-9) {
    CameraFrame frame = std::move(in_flight_.front());
    in_flight_.pop_front();
    if (faults.IsDown(spec_.name, frame.delivery_time_s)) {
      ++lost_link_;
      continue;
    }
    out.push_back(std::move(frame));
  }
  return out;
}

}  // namespace kitchensim::sim
