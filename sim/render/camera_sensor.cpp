#include "sim/render/camera_sensor.h"

#include <stdexcept>

#include "common/input_error.h"
#include "common/random.h"

namespace kitchensim::sim {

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

CameraSensor::CameraSensor(CameraSpec spec, std::uint64_t episode_seed,
                           const Eigen::Isometry3d& X_CA)
    : spec_(std::move(spec)),
      rays_(CheckedModel(spec_)),
      episode_seed_(episode_seed),
      X_CA_(X_CA) {}

double CameraSensor::next_time_s() const {
  return static_cast<double>(next_index_) / spec_.rate_hz;
}

bool CameraSensor::Capture(const Renderer& renderer, const Eigen::Isometry3d& X_WC,
                           double light_level, const SensorFaults& faults,
                           const FrameRequest& request) {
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
  CameraFrame frame;
  frame.camera = spec_.name;
  frame.index = k;
  frame.time_s = t;
  frame.delivery_time_s = t + spec_.latency_s;
  frame.X_WC = X_WC;
  frame.X_WA = X_WC * X_CA_;
  frame.light_level = light_level;
  if (request.kind == FrameRequest::Kind::kSkip || request.kind == FrameRequest::Kind::kDeferred) {
    frame.rendered = false;
    frame.deferred = request.kind == FrameRequest::Kind::kDeferred;
    if (!frame.deferred) ++skipped_;
    in_flight_.push_back(std::move(frame));
    return true;
  }
  const cv::Rect image(0, 0, rays_.width_px(), rays_.height_px());
  RenderInto(renderer, &frame,
             request.kind == FrameRequest::Kind::kWindow ? request.window & image : image);
  in_flight_.push_back(std::move(frame));
  return true;
}

void CameraSensor::RenderAgain(const Renderer& renderer, CameraFrame* frame,
                               const cv::Rect& window) {
  ++rendered_again_;
  const cv::Rect wanted = window & cv::Rect(0, 0, rays_.width_px(), rays_.height_px());
  const cv::Rect have = frame->rendered ? frame->window : cv::Rect();
  if (have.empty() || (have & wanted) != have || have == wanted || frame->bgr.empty() ||
      frame->depth_C.empty() || frame->ids.empty()) {
    RenderInto(renderer, frame, wanted);
    return;
  }
  // a window's pixels are bit for bit the full frame's: only the rest of `wanted` is rendered,
  // in up to four rectangles (the rows above and below the window, its rows left and right)
  const cv::Rect pieces[] = {{wanted.x, wanted.y, wanted.width, have.y - wanted.y},
                             {wanted.x, have.br().y, wanted.width, wanted.br().y - have.br().y},
                             {wanted.x, have.y, have.x - wanted.x, have.height},
                             {have.br().x, have.y, wanted.br().x - have.br().x, have.height}};
  cv::Mat bgr(wanted.size(), frame->bgr.type());
  cv::Mat depth_C(wanted.size(), frame->depth_C.type());
  cv::Mat ids(wanted.size(), frame->ids.type());
  const auto place = [&](const CameraFrame& part) {
    const cv::Rect at = part.window - wanted.tl();
    part.bgr.copyTo(bgr(at));
    part.depth_C.copyTo(depth_C(at));
    part.ids.copyTo(ids(at));
  };
  place(*frame);
  for (const cv::Rect& piece : pieces) {
    if (piece.width <= 0 || piece.height <= 0) continue;
    CameraFrame part = *frame;
    RenderInto(renderer, &part, piece);
    place(part);
  }
  frame->window = wanted;
  frame->bgr = bgr;
  frame->depth_C = depth_C;
  frame->ids = ids;
}

void CameraSensor::RenderInto(const Renderer& renderer, CameraFrame* frame,
                              const cv::Rect& window) {
  if (window.empty()) {
    throw std::invalid_argument("CameraSensor: window outside the image of " + spec_.name);
  }
  frame->window = window;
  frame->rendered = true;
  frame->deferred = false;
  rays_cast_ += renderer.Render(rays_, frame->X_WA, frame->light_level, &view_, window);
  shadow_rays_ += view_.shadow_rays;
  frame->bgr = ExposeWindow(view_.radiance_rgb, spec_,
                            CameraFrameSeed(episode_seed_, spec_.name, frame->index), window.tl(),
                            rays_.width_px());
  // the frame takes the rendered buffers; the next Render allocates new ones
  frame->depth_C = std::move(view_.depth_C);
  frame->ids = std::move(view_.ids);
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
