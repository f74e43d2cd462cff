#include "sim/render/camera_sensor.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "common/input_error.h"
#include "common/random.h"

namespace kitchensim::sim {

cv::Mat ExposeImage(const cv::Mat& radiance_rgb, const CameraSpec& spec, std::uint64_t seed) {
  CV_Assert(radiance_rgb.type() == CV_32FC3);
  // whole-image array operations (OpenCV vectorises them) and OpenCV's ziggurat normal
  // sampler: drawing each pixel's noise through std::normal_distribution took as long as
  // rendering the frame
  // one channel of rows x 3 cols: OpenCV's scalar expressions act on the first channel only
  const cv::Mat signal = radiance_rgb.reshape(1) * (255.0 * spec.exposure);
  cv::Mat sigma = cv::max(signal, 0.0) * spec.shot_noise + spec.read_noise * spec.read_noise;
  cv::sqrt(sigma, sigma);
  cv::Mat noise(signal.size(), CV_32F);
  cv::RNG random(seed);
  random.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
  cv::Mat rgb;
  // clipped and rounded to 8 bits by the conversion
  cv::Mat(signal + sigma.mul(noise)).convertTo(rgb, CV_8U);
  cv::Mat bgr;
  cv::cvtColor(rgb.reshape(3), bgr, cv::COLOR_RGB2BGR);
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
  // the frame takes the rendered buffers; the next Render allocates new ones
  frame.depth_C = std::move(view_.depth_C);
  frame.ids = std::move(view_.ids);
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
