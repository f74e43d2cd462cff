#include "sim/sensors/sensor_suite.h"

#include <algorithm>

#include "common/input_error.h"
#include "sim/sensors/camera_calibration_error.h"
#include "sim/sensors/tactile_array.h"

namespace kitchensim::sim {

SensorSuite::SensorSuite(SensorSuiteSpec spec, const PhysicsWorld& world,
                         const RobotArticulation& robot, std::uint64_t seed)
    : spec_(std::move(spec)),
      world_(world),
      robot_(robot),
      geometry_(std::make_shared<const RenderGeometry>(world.scene())),
      renderer_(geometry_),
      force_noise_(DeriveSeed(seed, "force_torque")),
      tactile_noise_(DeriveSeed(seed, "tactile")) {
  for (const CameraSpec& c : spec_.cameras) {
    const auto mount = world.scene().Find(c.mount);
    if (!mount) {
      throw InputError("<cameras>", 0, c.name, "no scene node '" + c.mount + "' to mount on");
    }
    cameras_.emplace_back(c, seed,
                          DrawCalibrationError(world.scene(), *mount, c.calibration, seed));
    mounts_.push_back(*mount);
  }
  requests_.assign(cameras_.size(), FrameRequest::Full());
  taken_now_.assign(cameras_.size(), -1);
}

SensorSuite::~SensorSuite() = default;

Eigen::Isometry3d SensorSuite::CameraPose(int index) const {
  return world_.world_pose(mounts_.at(index));
}

SensorSample SensorSuite::Sample(double t_s, const DisturbanceSchedule& disturbances) {
  const SensorFaults& faults = disturbances.faults();
  SensorSample s;
  s.time_s = t_s;
  // cameras: every frame due renders with the world as it is now
  bool posed = false;
  for (std::size_t i = 0; i < cameras_.size(); ++i) {
    CameraSensor& camera = cameras_[i];
    SensorSample::Camera out;
    const std::uint64_t attempted_before = camera.frames_attempted();
    taken_now_[i] = -1;
    while (camera.IsDue(t_s)) {
      if (!posed) {
        renderer_.SetPoses(world_.world_poses());
        posed = true;
      }
      taken_now_[i] = static_cast<long long>(camera.frames_attempted());
      camera.Capture(renderer_, world_.world_pose(mounts_[i]), disturbances.LightLevel(t_s), faults,
                     requests_[i]);
    }
    requests_[i] = FrameRequest::Full();
    out.delivered = camera.Deliver(t_s, faults);
    out.slot = camera.frames_attempted() > attempted_before;
    out.link_up = !faults.IsDown(camera.spec().name, t_s);
    s.cameras.push_back(std::move(out));
  }
  // proprioception, touch and the wrist
  s.q = robot_.positions();
  s.X_WB = world_.scene().robots().front().X_WB;
  s.gripper_width_m = robot_.gripper_width();
  const std::vector<PadReading> pads = robot_.Pads();
  s.pad_force_N = pads.empty() ? 0.0 : 1e300;
  for (const PadReading& p : pads) {
    s.pad_force_N = std::min(s.pad_force_N, p.normal_force_N);
    s.pad_touch_N = std::max(s.pad_touch_N, p.normal_force_N);
    s.slip_mps = std::max(s.slip_mps, p.slip_mps);
  }
  if (spec_.tactile && pads.size() == 2) {
    ReadTaxels(pads, s);
  }
  const Wrench wrench = robot_.ForceTorque();
  const std::optional<Eigen::Isometry3d> X_WS = robot_.ForceTorqueFramePose();
  const Eigen::Matrix3d R_WS = X_WS ? Eigen::Matrix3d(X_WS->linear()) : Eigen::Matrix3d::Identity();
  const double sigma = spec_.force_noise_N;
  const Eigen::Vector3d noise(force_noise_.Normal(0, sigma), force_noise_.Normal(0, sigma),
                              force_noise_.Normal(0, sigma));
  s.force_torque_up = spec_.force_torque.empty() || !faults.IsDown(spec_.force_torque, t_s);
  s.f_W = R_WS * (wrench.force_S + noise);
  s.microphones_up = spec_.microphones.empty() || !faults.IsDown(spec_.microphones, t_s);
  return s;
}

void SensorSuite::ReadTaxels(const std::vector<PadReading>& pads, SensorSample& s) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  bool both = true;
  double hardest_N = 0.0;
  for (const PadReading& pad : pads) {
    const TactileReading r = ReadTactileArray(*spec_.tactile, pad.contacts, tactile_noise_);
    if (!r.centre_P) {
      both = false;
      continue;
    }
    // the centre lies on the pad's surface: the contacts' mean height over the pad frame
    double z = 0.0, f = 0.0;
    for (const PadContact& c : pad.contacts) {
      z += c.normal_force_N * c.p_P.z();
      f += c.normal_force_N;
    }
    const Eigen::Vector3d p_W =
        pad.X_WP * Eigen::Vector3d(r.centre_P->x(), r.centre_P->y(), f > 0 ? z / f : 0.0);
    sum += p_W;
    if (r.total_N > hardest_N) {
      hardest_N = r.total_N;
      s.p_W_touch = p_W;
    }
  }
  if (both) s.p_W_pressure = 0.5 * sum;
  // the two pads' errors are not independent (one object, one contact geometry)
  s.pressure_accuracy_m = spec_.tactile->accuracy_m;
}

long SensorSuite::rays_cast() const {
  long rays = 0;
  for (const CameraSensor& camera : cameras_) rays += camera.rays_cast();
  return rays;
}

long SensorSuite::shadow_rays() const {
  long rays = 0;
  for (const CameraSensor& camera : cameras_) rays += camera.shadow_rays();
  return rays;
}

bool SensorSuite::RenderAgain(int index, CameraFrame* frame, const cv::Rect& window) {
  CameraSensor& camera = cameras_.at(index);
  if (taken_now_[index] < 0 || frame->index != static_cast<std::uint64_t>(taken_now_[index]) ||
      frame->camera != camera.spec().name) {
    return false;
  }
  camera.RenderAgain(renderer_, frame, window);
  return true;
}

std::uint64_t SensorSuite::frames_rendered_again() const {
  std::uint64_t n = 0;
  for (const CameraSensor& c : cameras_) n += c.frames_rendered_again();
  return n;
}

}  // namespace kitchensim::sim
