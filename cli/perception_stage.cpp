#include "cli/perception_stage.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "cli/episode_profile.h"
#include "common/input_error.h"
#include "perception/vision/colour_blob_detector.h"
#include "sim/render/camera_config.h"

namespace kitchensim::cli {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// after a region crossed the epipolar band's top or bottom edge: the frames whose right image
// starts from the band grown past that edge
constexpr int kWidenedBandFrames = 10;

int SuiteCamera(const sim::SensorSuite& sensors, const control::TaskResource& resource,
                const std::string& name) {
  const auto& cameras = sensors.spec().cameras;
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    if (cameras[i].name == name) return static_cast<int>(i);
  }
  throw InputError(resource.file, resource.line, "resources." + resource.id + ".sensors",
                   "the scenario has no camera '" + name + "'");
}

// One frame slot of a camera resource: the estimate (a detection or not) through the quality
// monitor. `model` is null when the slot brought no frame (dropped or late), which says nothing
// about whether the object is in view and so is no miss. `calibration_sigma_m`: the error the
// camera's calibration leaves in this estimate (CalibrationSigma). `p_PO_W`: from the point the
// localiser finds to the object's centre, the point every sighting is of (world frame) [m].
void Update(control::ObjectSighting& s, perception::VisualEstimate e,
            perception::VisualQualityMonitor& monitor, bool link_up, const Eigen::Isometry3d& X_WC,
            const perception::CameraModel* model, const control::ExpectedObject& expected,
            double calibration_sigma_m, const Eigen::Vector3d& p_PO_W) {
  // a detection far from where the object should be is another object alike: not a sighting
  const Eigen::Vector3d p_WO = X_WC * e.p_CO + p_PO_W;
  if (e.detected && (p_WO - expected.p_W).norm() > expected.radius_m) e.detected = false;
  monitor.Update(e, link_up, X_WC);
  s.link_up = link_up;
  s.estimate = e;
  if (e.detected) {
    s.p_WO = p_WO;
    s.calibration_sigma_m = calibration_sigma_m;
    s.p_WO_last = s.p_WO;
    s.last_detection_s = e.time_s;
    s.last_range_normalized = e.features.range_normalized;
    s.missed_frames = 0;
    s.seen = true;
    s.expected_in_view = true;
    return;
  }
  s.p_WO = Eigen::Vector3d::Constant(kNaN);
  s.calibration_sigma_m = kNaN;
  if (link_up && model) ++s.missed_frames;
  if (model && s.seen) {
    const Eigen::Vector3d p_CO = X_WC.inverse() * (s.p_WO_last - p_PO_W);
    const cv::Point2d px = model->Project(cv::Vec3d(p_CO.x(), p_CO.y(), p_CO.z()));
    s.expected_in_view = p_CO.z() > 0.05 && px.x >= 0 && px.y >= 0 && px.x < model->width_px &&
                         px.y < model->height_px;
  }
}

}  // namespace

struct PerceptionStage::CameraResource {
  int resource = -1;
  std::vector<int> cameras;  // suite indices: one, or left and right
  std::unique_ptr<perception::StereoLocalizer> stereo;
  std::unique_ptr<perception::PalmCameraLocalizer> mono;
  perception::VisualQualityMonitor quality;
  int occlusion_frames = 2;
  // from the point the localiser finds to the object's centre: a disc silhouette (a camera
  // looking down) is the upright object's top face, half its height above the centre that the
  // belief, the stereo pair and an upright cylinder's silhouette refer to
  Eigen::Vector3d p_PO_W = Eigen::Vector3d::Zero();
  sim::CalibrationAccuracy calibration;  // the first camera's
  double baseline_m = 0.0;               // a stereo pair's

  // The error the cameras' calibration leaves in an estimate at p_CO, 1 sigma per axis [m]:
  // the rotation of the rig and the camera turns it about the camera by r sigma; a pair's
  // relative error, sqrt(2) sigma_camera between the two, shifts the disparity by f dtheta and
  // the depth by r^2 dtheta / baseline.
  double CalibrationSigma(const Eigen::Vector3d& p_CO) const {
    constexpr double kRadPerDeg = std::numbers::pi / 180.0;
    const double r = p_CO.norm();
    const double turn = r * kRadPerDeg * std::hypot(calibration.rig_deg, calibration.camera_deg);
    if (baseline_m <= 0.0) return turn;
    return std::hypot(turn,
                      r * r * std::sqrt(2.0) * calibration.camera_deg * kRadPerDeg / baseline_m);
  }
  // a stereo pair's requested window: rectified left pixels, and the raw left window it reads
  cv::Rect rectified_window;
  cv::Rect raw_window;
  // frames to come whose right image starts from the band grown past the edges in
  // widened_band_cut (a region crossed them lately)
  int widened_band_frames = 0;
  perception::CutEdges widened_band_cut;
  double object_size_m = 0.0;  // the object's characteristic diameter [m]
};

PerceptionStage::PerceptionStage(const control::TaskModel& model, sim::SensorSuite& sensors,
                                 const perception::ObjectAppearance& object,
                                 const sim::RobotDrive& drive)
    : model_(model),
      sensors_(sensors),
      object_(object),
      drive_(drive),
      sightings_(model.resources().size()) {
  const auto& specs = sensors.spec().cameras;
  for (int r = 0; r < model.resources().size(); ++r) {
    const control::TaskResource& resource = model.resources()[r];
    if (!control::IsCamera(resource.kind)) continue;
    auto c = std::make_unique<CameraResource>();
    c->resource = r;
    for (const std::string& name : resource.sensors) {
      c->cameras.push_back(SuiteCamera(sensors, resource, name));
    }
    const sim::CameraSpec& first = specs[c->cameras.front()];
    if (resource.kind == control::ResourceKind::kStereoCamera) {
      // the pair's calibration from its mounts (on one link: the relative pose does not change
      // as the link moves)
      const sim::CameraSpec& second = specs[c->cameras.back()];
      perception::StereoLocalizerOptions options;
      options.good_range = {first.good_range_near_m, first.good_range_far_m};
      // half the near end of the working range: nearer, the pair cannot hold the object anyway
      options.min_range_m = 0.5 * first.good_range_near_m;
      c->stereo = std::make_unique<perception::StereoLocalizer>(
          sim::MakeStereoModel(first.model, second.model, sensors.CameraPose(c->cameras.front()),
                               sensors.CameraPose(c->cameras.back())),
          options);
    } else {
      perception::PalmCameraLocalizerOptions options;
      options.good_range = {first.good_range_near_m, first.good_range_far_m};
      options.silhouette = static_cast<perception::SilhouetteModel>(resource.silhouette);
      c->mono = std::make_unique<perception::PalmCameraLocalizer>(first.model, options);
      if (options.silhouette == perception::SilhouetteModel::kDisc) {
        c->p_PO_W = Eigen::Vector3d(0.0, 0.0, -0.5 * model.spec().object_height_m);
      }
    }
    perception::QualityMonitorOptions quality;
    quality.fresh_frames = resource.fresh_frames;
    c->quality = perception::VisualQualityMonitor(quality);
    c->occlusion_frames = resource.occlusion_frames;
    c->calibration = first.calibration;
    if (c->stereo) c->baseline_m = cv::norm(c->stereo->model().T);
    c->object_size_m = object.size_m;
    cameras_.push_back(std::move(c));
  }
  latest_.resize(specs.size());
  skipped_.assign(specs.size(), false);
}

PerceptionStage::~PerceptionStage() = default;

std::vector<int> PerceptionStage::CamerasOf(int resource) const {
  for (const auto& c : cameras_) {
    if (c->resource == resource) return c->cameras;
  }
  return {};
}

void PerceptionStage::Localise(CameraResource& r, const sim::SensorSample& sample,
                               const control::ExpectedObject& expected) {
  control::ObjectSighting& s = sightings_[r.resource];
  const std::string& id = model_.resources()[r.resource].id;
  bool link_up = true;
  for (const int c : r.cameras) link_up = link_up && sample.cameras[c].link_up;
  const bool slot = sample.cameras[r.cameras.front()].slot;
  std::optional<sim::CameraFrame>& first = latest_[r.cameras.front()];
  std::optional<sim::CameraFrame>& second = latest_[r.cameras.back()];
  const bool pair_ready = first && second && first->index == second->index;
  // a skipped slot (no skill could read it) goes through the monitor as a dark slot: freshness
  // ages per slot as through a dropout, so a camera resumes warm (see sightings())
  if (skipped_[r.cameras.front()] || skipped_[r.cameras.back()]) s.rendering = false;
  if (pair_ready) {
    s.rendering = true;
    const Eigen::Vector3d p_C_expected = first->X_WC.inverse() * (expected.p_W - r.p_PO_W);
    const int left = r.cameras.front(), right = r.cameras.back();
    const bool whole_left =
        first->rendered &&
        first->window == cv::Rect({0, 0}, sensors_.spec().cameras[left].model.size());
    // a whole left image and a right one deferred: the right renders only the bands where
    // partners of the left's detections can lie (RequestWindows)
    const bool right_on_demand = r.stereo && right != left && whole_left && second->deferred;
    const bool parts = !right_on_demand && (!whole_left || first->deferred || second->deferred);
    std::optional<perception::VisualEstimate> windowed;
    if (parts) {
      const std::optional<perception::ColourRange> colour =
          first->rendered ? FrameColour(r, *first) : std::nullopt;
      if (colour) windowed = LocateInWindows(r, *first, *second, p_C_expected, *colour);
      if (windowed) {
        ++window_frames_;
      } else {
        // the fallback: the rest of the frame, through the same path, perceived whole
        ++window_fallbacks_;
        RenderWhole(left, *first);
        if (right != left) RenderWhole(right, *second);
      }
    }
    // a whole frame always knows its colour range (a reference region clipped to the image)
    const perception::ColourRange colour =
        windowed ? perception::ColourRange{} : FrameColour(r, *first).value();
    // the right image's parts that pairing reads, rendered in this tick
    const cv::Size size = sensors_.spec().cameras[right].model.size();
    const auto right_raw = [&](const cv::Rect& raw) {
      if (!RenderAgain(right, &*second, raw)) {
        throw std::logic_error("PerceptionStage: the deferred frame of " + second->camera +
                               " is not of the latest sample");
      }
      return perception::ImagePart{second->bgr, second->window.tl(), size};
    };
    perception::VisualEstimate e =
        windowed ? *windowed
        : right_on_demand
            ? r.stereo->LocateInBands(first->bgr, right_raw, colour, first->time_s, p_C_expected)
        : r.stereo
            ? r.stereo->Locate(first->bgr, second->bgr, colour, first->time_s, p_C_expected)
            : r.mono->Locate(first->bgr, colour, object_.size_m, first->time_s, p_C_expected);
    if (right_on_demand && (!second->rendered || second->window.size() != size)) {
      ++partial_rights_;
    }
    e.camera = id;
    const perception::CameraModel& model = r.stereo ? r.stereo->model().left : r.mono->model();
    Update(s, e, r.quality, link_up, first->X_WC, &model, expected, r.CalibrationSigma(e.p_CO),
           r.p_PO_W);
    first.reset();
    second.reset();
  } else if (slot) {
    perception::VisualEstimate e;
    e.time_s = sample.time_s;
    e.camera = id;
    Update(s, e, r.quality, link_up, Eigen::Isometry3d::Identity(), nullptr, expected, kNaN,
           r.p_PO_W);
  }
  // occlusion evidence: the camera works and has seen the object, but not in its last frames;
  // an object lost below the near end of the working range is too close to see
  s.occluded = control::OcclusionEvidence(s, r.occlusion_frames);
}

bool PerceptionStage::RenderAgain(int camera, sim::CameraFrame* frame, const cv::Rect& rect) {
  const StageTimer timer(&render_s_);
  return sensors_.RenderAgain(camera, frame, rect);
}

void PerceptionStage::RenderWhole(int camera, sim::CameraFrame& frame) {
  const cv::Rect image({0, 0}, sensors_.spec().cameras[camera].model.size());
  if (frame.rendered && frame.window == image) return;
  // a window is only requested of cameras without latency, so its frame is this tick's
  if (!RenderAgain(camera, &frame, image)) {
    throw std::logic_error("PerceptionStage: the frame of " + frame.camera +
                           " to render whole is not of the latest sample");
  }
}

std::optional<perception::ColourRange> PerceptionStage::FrameColour(
    const CameraResource& r, const sim::CameraFrame& first) const {
  if (!object_.colour.value_relative) return object_.colour;
  const control::ObjectSighting& s = sightings_[r.resource];
  const cv::Rect& box = s.estimate.box_px;
  const Eigen::Vector3d p_CO = first.X_WC.inverse() * (s.p_WO - r.p_PO_W);
  // nothing known of where the object is: the whole image's reference, as the detector takes it
  if (!s.estimate.detected || !p_CO.allFinite() || !(p_CO.z() > 0.05) || box.empty()) {
    return object_.colour;
  }
  // tracking: the object's surroundings where it was last seen, its box and as much again
  // around it (the illumination window), in this frame's raw image of the (left) camera
  const perception::CameraModel& model = sensors_.spec().cameras[r.cameras.front()].model;
  const cv::Point2d px = model.Project(cv::Vec3d(p_CO.x(), p_CO.y(), p_CO.z()));
  if (!std::isfinite(px.x) || !std::isfinite(px.y)) return object_.colour;
  const cv::Point tl(static_cast<int>(std::floor(std::clamp(px.x - box.width, -1e5, 1e5))),
                     static_cast<int>(std::floor(std::clamp(px.y - box.height, -1e5, 1e5))));
  const cv::Rect region(tl, cv::Size(2 * box.width + 1, 2 * box.height + 1));
  if ((region & cv::Rect({0, 0}, model.size())).empty()) return object_.colour;
  const std::optional<double> reference =
      perception::BrightReference({first.bgr, first.window.tl(), model.size()}, region);
  if (!reference) return std::nullopt;
  return perception::WithValueReference(object_.colour, *reference);
}

std::optional<perception::VisualEstimate> PerceptionStage::LocateInWindows(
    CameraResource& r, sim::CameraFrame& first, sim::CameraFrame& second,
    const Eigen::Vector3d& p_C_expected, const perception::ColourRange& colour) {
  const int left = r.cameras.front();
  const cv::Size size = sensors_.spec().cameras[left].model.size();
  if (!first.rendered) return std::nullopt;
  const perception::ImagePart left_raw{first.bgr, first.window.tl(), size};
  if (r.mono) {
    return r.mono->LocateInPart(left_raw, colour, object_.size_m, first.time_s, p_C_expected);
  }
  // the window the left camera was asked for; another (a clipped one) is perceived whole
  if (r.rectified_window.empty() || first.window != r.raw_window) return std::nullopt;
  const perception::ImagePart left_rect = r.stereo->RectifyPart(left_raw, r.rectified_window, 0);
  const auto sighting = r.stereo->LocateLeftInPart(left_rect, colour, p_C_expected);
  if (!sighting) return std::nullopt;
  // the epipolar band, grown at once past the edges that a region crossed lately, and widened
  // while a region crosses its edges (Widened); the whole frame when that cannot tell
  std::optional<cv::Rect> band = sighting->right_band;
  if (r.widened_band_frames > 0) {
    --r.widened_band_frames;
    if (auto grown = perception::StereoLocalizer::Widened(*band, r.widened_band_cut, size)) {
      band = grown;
    }
  } else {
    r.widened_band_cut = perception::CutEdges{};
  }
  while (band) {
    const cv::Rect raw = r.stereo->RawWindowFor(*band, 1);
    if (raw.empty() || !RenderAgain(r.cameras.back(), &second, raw)) return std::nullopt;
    const perception::ImagePart right_raw{second.bgr, second.window.tl(), size};
    const perception::ImagePart right_rect = r.stereo->RectifyPart(right_raw, *band, 1);
    perception::CutEdges cut;
    if (auto e = r.stereo->LocateRightInPart(*sighting, right_rect, colour, first.time_s, &cut)) {
      return e;
    }
    if (cut.top || cut.bottom) {
      r.widened_band_cut.top |= cut.top;
      r.widened_band_cut.bottom |= cut.bottom;
      r.widened_band_frames = kWidenedBandFrames;
    }
    band = perception::StereoLocalizer::Widened(*band, cut, size);
  }
  return std::nullopt;
}

namespace {

// the camera's motion over a tick and the detector's edge band [px]
constexpr double kMarginPx = 8.0;
// points on each circle of the cone, and circles along its axis, that bound its image
constexpr int kConePoints = 16;
constexpr int kConeCircles = 6;

// The integer rectangle of [lo, hi] (pixel centres) with a pixel to spare, clipped to `image`.
cv::Rect PixelRect(cv::Point2d lo, cv::Point2d hi, const cv::Rect& image) {
  const auto at = [](double v) { return static_cast<int>(std::floor(std::clamp(v, -1e5, 1e5))); };
  return cv::Rect(cv::Point(at(lo.x), at(lo.y)), cv::Point(at(hi.x) + 2, at(hi.y) + 2)) & image;
}

}  // namespace

std::optional<cv::Rect> PerceptionStage::TrackingWindow(const CameraResource& c,
                                                        const control::ExpectedObject& expected,
                                                        const PixelOf& pixel) const {
  const control::ObjectSighting& s = sightings_[c.resource];
  if (!s.rendering || !s.estimate.detected || !std::isfinite(s.p_WO.x())) return std::nullopt;
  const sim::CameraSpec& spec = sensors_.spec().cameras[c.cameras.front()];
  const Eigen::Isometry3d X_CW = sensors_.CameraPose(c.cameras.front()).inverse();
  const Eigen::Vector3d p_C_object = X_CW * (s.p_WO - c.p_PO_W);
  const Eigen::Vector3d p_C_expected = X_CW * (expected.p_W - c.p_PO_W);
  if (!(p_C_object.z() > 0.05) || !(p_C_expected.z() > 0.05)) return std::nullopt;
  const std::optional<cv::Point2d> object_px = pixel(p_C_object);
  const std::optional<cv::Point2d> expected_px = pixel(p_C_expected);
  if (!object_px || !expected_px) return std::nullopt;
  // centred on the expected pixel (the detection must be nearer it than any inner edge), out
  // to the last detection's box with its illumination window (twice the box), 3 sigma of its
  // noise, the camera's motion over a tick and the detector's edge band
  const cv::Rect& box = s.estimate.box_px;
  const double noise_m =
      std::isfinite(s.estimate.features.noise_m) ? s.estimate.features.noise_m : 0.0;
  const double margin = 3.0 * spec.model.fx() * noise_m / p_C_object.z() + kMarginPx;
  const double offset = cv::norm(*object_px - *expected_px);
  const double half_x = offset + box.width + margin;
  const double half_y = offset + box.height + margin;
  if (!std::isfinite(half_x) || !std::isfinite(half_y) || box.empty()) return std::nullopt;
  return PixelRect(*expected_px - cv::Point2d(half_x, half_y),
                   *expected_px + cv::Point2d(half_x, half_y), cv::Rect({0, 0}, spec.model.size()));
}

std::optional<cv::Rect> PerceptionStage::ConeWindow(const CameraResource& c,
                                                    const control::ExpectedObject& expected,
                                                    const PixelOf& pixel) const {
  if (!expected.cone) return std::nullopt;
  const control::ExpectedObject::Cone& cone = *expected.cone;
  const double tan_half = std::tan(cone.half_angle_rad);
  if (!(cone.half_angle_rad > 0.0) || !(tan_half < 10.0)) return std::nullopt;
  const sim::CameraSpec& spec = sensors_.spec().cameras[c.cameras.front()];
  const Eigen::Isometry3d X_CW = sensors_.CameraPose(c.cameras.front()).inverse();
  const Eigen::Vector3d p_C_expected = X_CW * expected.p_W;
  if (!(p_C_expected.z() > 0.05) || !pixel(p_C_expected)) return std::nullopt;
  // the cone's circles from half the near end of the working range (where the stereo pair stops
  // measuring) to its far end; farther, the circles' images shrink towards the axis' vanishing
  // point, which the far circle's image holds
  const Eigen::Vector3d u = cone.u_W.normalized();
  const Eigen::Vector3d e1 = u.unitOrthogonal();
  const Eigen::Vector3d e2 = u.cross(e1);
  const double near_m = 0.5 * spec.good_range_near_m;
  const double far_m = std::max(spec.good_range_far_m, near_m);
  cv::Point2d lo(1e300, 1e300), hi(-1e300, -1e300);
  for (int k = 0; k < kConeCircles; ++k) {
    const double d = near_m * std::pow(far_m / near_m, k / (kConeCircles - 1.0));
    for (int j = 0; j < kConePoints; ++j) {
      const double phi = 2.0 * M_PI * j / kConePoints;
      const Eigen::Vector3d p_W =
          cone.p_W_apex + d * (u + tan_half * (std::cos(phi) * e1 + std::sin(phi) * e2));
      const Eigen::Vector3d p_C = X_CW * p_W;
      // a part of the cone beside or behind the camera: its image is unbounded
      if (!(p_C.z() > 0.05)) return std::nullopt;
      const std::optional<cv::Point2d> px = pixel(p_C);
      if (!px) return std::nullopt;
      // an object centred there reaches its apparent size farther, and the camera moves
      const double reach = spec.model.fx() * c.object_size_m / p_C.z() + kMarginPx;
      lo = {std::min(lo.x, px->x - reach), std::min(lo.y, px->y - reach)};
      hi = {std::max(hi.x, px->x + reach), std::max(hi.y, px->y + reach)};
    }
  }
  return PixelRect(lo, hi, cv::Rect({0, 0}, spec.model.size()));
}

void PerceptionStage::RequestWindows(const std::vector<char>& read,
                                     const control::ExpectedObject& expected) {
  const auto& specs = sensors_.spec().cameras;
  // a camera that two read resources share renders in full (each would want its own window)
  std::vector<int> readers(specs.size(), 0);
  for (const auto& c : cameras_) {
    if (!read[c->resource]) continue;
    for (const int k : c->cameras) ++readers[k];
    if (c->cameras.size() == 2 && c->cameras.front() == c->cameras.back()) --readers[c->cameras[0]];
  }
  for (auto& c : cameras_) {
    c->rectified_window = c->raw_window = cv::Rect();
    if (!read[c->resource]) continue;
    bool alone = true;
    for (const int k : c->cameras) alone = alone && readers[k] == 1;
    if (!alone) continue;
    bool timely = true;
    for (const int k : c->cameras) timely = timely && specs[k].latency_s == 0.0;
    if (!timely) continue;
    const int left = c->cameras.front();
    const sim::CameraSpec& spec = specs[left];
    const cv::Rect image({0, 0}, spec.model.size());
    // pixels of the stereo pair's rectified left image, or the raw image of one camera
    const PixelOf pixel = [&](const Eigen::Vector3d& p_C) -> std::optional<cv::Point2d> {
      if (c->stereo) return c->stereo->RectifiedPixel(p_C);
      return spec.model.Project(cv::Vec3d(p_C.x(), p_C.y(), p_C.z()));
    };
    // tracking: around the expected object out to the last detection; searching after a sound:
    // the cone of sightings that would explain it
    std::optional<cv::Rect> window = TrackingWindow(*c, expected, pixel);
    if (!window && !sightings_[c->resource].estimate.detected) {
      window = ConeWindow(*c, expected, pixel);
      if (window) ++cone_windows_;
    }
    // a whole frame: a pair's right image only if the left one has a detection to pair
    const auto whole = [&] {
      c->rectified_window = cv::Rect();
      if (c->cameras.back() != left) {
        sensors_.RequestFrame(c->cameras.back(), sim::FrameRequest::Deferred());
      }
    };
    if (!window || window->empty()) {
      whole();
      continue;
    }
    cv::Rect raw = *window;
    if (c->stereo) {
      c->rectified_window = *window;
      raw = c->stereo->RawWindowFor(*window, 0);
    }
    // a window the size of the image is a full frame; an empty one finds nothing
    if (raw.empty() || raw == image) {
      whole();
      continue;
    }
    c->raw_window = raw;
    sensors_.RequestFrame(left, sim::FrameRequest::Window(raw));
    if (c->cameras.back() != left) {
      sensors_.RequestFrame(c->cameras.back(), sim::FrameRequest::Deferred());
    }
  }
}

control::TaskObservation PerceptionStage::Perceive(const sim::SensorSample& sample,
                                                   std::vector<control::HeardSound> sounds,
                                                   const control::ExpectedObject& expected) {
  for (std::size_t c = 0; c < sample.cameras.size(); ++c) {
    skipped_[c] = false;
    for (const sim::CameraFrame& f : sample.cameras[c].delivered) {
      if (f.rendered || f.deferred) {
        latest_[c] = f;
      } else {
        latest_[c].reset();
        skipped_[c] = true;
      }
    }
  }
  for (auto& r : cameras_) Localise(*r, sample, expected);
  control::TaskObservation o;
  o.time_s = sample.time_s;
  o.X_WB = sample.X_WB;
  o.q = drive_.ToController(sample.q);
  o.sightings = sightings_;
  o.sounds = std::move(sounds);
  o.microphones_up = sample.microphones_up;
  o.gripper_width_m = sample.gripper_width_m;
  o.pad_force_N = sample.pad_force_N;
  o.pad_touch_N = sample.pad_touch_N;
  o.slip_mps = sample.slip_mps;
  o.p_W_pressure = sample.p_W_pressure;
  o.pressure_accuracy_m = sample.pressure_accuracy_m;
  o.p_W_touch = sample.p_W_touch;
  o.f_W = sample.f_W;
  o.force_torque_up = sample.force_torque_up;
  return o;
}

}  // namespace kitchensim::cli
