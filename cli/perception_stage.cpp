#include "cli/perception_stage.h"

#include <limits>

#include "common/input_error.h"
#include "sim/render/camera_config.h"

namespace kitchensim::cli {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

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
// about whether the object is in view and so is no miss.
void Update(control::ObjectSighting& s, perception::VisualEstimate e,
            perception::VisualQualityMonitor& monitor, bool link_up, const Eigen::Isometry3d& X_WC,
            const perception::CameraModel* model, const control::ExpectedObject& expected) {
  // a detection far from where the object should be is another object alike: not a sighting
  if (e.detected && (X_WC * e.p_CO - expected.p_W).norm() > expected.radius_m) e.detected = false;
  monitor.Update(e, link_up, X_WC);
  s.link_up = link_up;
  s.estimate = e;
  if (e.detected) {
    s.p_WO = X_WC * e.p_CO;
    s.p_WO_last = s.p_WO;
    s.last_detection_s = e.time_s;
    s.last_range_normalized = e.features.range_normalized;
    s.missed_frames = 0;
    s.seen = true;
    s.expected_in_view = true;
    return;
  }
  s.p_WO = Eigen::Vector3d::Constant(kNaN);
  if (link_up && model) ++s.missed_frames;
  if (model && s.seen) {
    const Eigen::Vector3d p_CO = X_WC.inverse() * s.p_WO_last;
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
};

PerceptionStage::PerceptionStage(const control::TaskModel& model, const sim::SensorSuite& sensors,
                                 const perception::ObjectAppearance& object,
                                 const sim::RobotDrive& drive)
    : model_(model), object_(object), drive_(drive), sightings_(model.resources().size()) {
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
      c->stereo = std::make_unique<perception::StereoLocalizer>(
          sim::MakeStereoModel(first.model, second.model, sensors.CameraPose(c->cameras.front()),
                               sensors.CameraPose(c->cameras.back())),
          options);
    } else {
      perception::PalmCameraLocalizerOptions options;
      options.good_range = {first.good_range_near_m, first.good_range_far_m};
      options.silhouette = static_cast<perception::SilhouetteModel>(resource.silhouette);
      c->mono = std::make_unique<perception::PalmCameraLocalizer>(first.model, options);
    }
    perception::QualityMonitorOptions quality;
    quality.fresh_frames = resource.fresh_frames;
    c->quality = perception::VisualQualityMonitor(quality);
    c->occlusion_frames = resource.occlusion_frames;
    cameras_.push_back(std::move(c));
  }
  latest_.resize(specs.size());
}

PerceptionStage::~PerceptionStage() = default;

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
  if (pair_ready) {
    const Eigen::Vector3d p_C_expected = first->X_WC.inverse() * expected.p_W;
    perception::VisualEstimate e =
        r.stereo
            ? r.stereo->Locate(first->bgr, second->bgr, object_.colour, first->time_s, p_C_expected)
            : r.mono->Locate(first->bgr, object_.colour, object_.size_m, first->time_s,
                             p_C_expected);
    e.camera = id;
    const perception::CameraModel& model = r.stereo ? r.stereo->model().left : r.mono->model();
    Update(s, e, r.quality, link_up, first->X_WC, &model, expected);
    first.reset();
    second.reset();
  } else if (slot) {
    perception::VisualEstimate e;
    e.time_s = sample.time_s;
    e.camera = id;
    Update(s, e, r.quality, link_up, Eigen::Isometry3d::Identity(), nullptr, expected);
  }
  // occlusion evidence: the camera works and has seen the object, but not in its last frames;
  // an object lost below the near end of the working range is too close to see
  s.occluded = control::OcclusionEvidence(s, r.occlusion_frames);
}

control::TaskObservation PerceptionStage::Perceive(const sim::SensorSample& sample,
                                                   std::vector<control::HeardSound> sounds,
                                                   const control::ExpectedObject& expected) {
  for (std::size_t c = 0; c < sample.cameras.size(); ++c) {
    for (const sim::CameraFrame& f : sample.cameras[c].delivered) latest_[c] = f;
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
  o.slip_mps = sample.slip_mps;
  o.f_W = sample.f_W;
  o.force_torque_up = sample.force_torque_up;
  return o;
}

}  // namespace kitchensim::cli
