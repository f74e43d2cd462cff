#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/random.h"
#include "sim/disturbances/disturbance_schedule.h"
#include "sim/physics/physics_world.h"
#include "sim/render/camera_sensor.h"
#include "sim/render/renderer.h"
#include "sim/robot/robot_articulation.h"
#include "sim/sensors/tactile_array_spec.h"

namespace kitchensim::sim {

/// Which sensors an episode samples, by the scenario's sensor names (the names faults use).
struct SensorSuiteSpec {
  std::vector<CameraSpec> cameras;          ///< each renders at its own rate
  std::string force_torque;                 ///< the wrist force-torque sensor; empty: none
  double force_noise_N = 0.2;               ///< its 1-sigma noise per axis [N]
  std::string microphones;                  ///< the microphone array; empty: none
  std::optional<TactileArraySpec> tactile;  ///< the pads' taxel arrays; none: force and slip only
};

/// What the sensors delivered at one control tick: raw data, the sense stage's output.
struct SensorSample {
  double time_s = 0.0;
  struct Camera {
    bool slot = false;     ///< a frame slot passed this tick (delivered, dropped or lost)
    bool link_up = false;  ///< the camera's link is up now
    std::vector<CameraFrame> delivered;  ///< frames that arrived this tick, oldest first
  };
  std::vector<Camera> cameras;  ///< in SensorSuiteSpec::cameras order
  Eigen::VectorXd q;            ///< joint positions in the articulation's order [rad or m]
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  ///< the robot base
  double gripper_width_m = 0.0;
  double pad_force_N = 0.0;  ///< the smaller of the pads' normal forces [N]
  double pad_touch_N = 0.0;  ///< the larger of the pads' normal forces: a pad touching anything [N]
  double slip_mps = 0.0;     ///< the larger of the pads' slip speeds [m/s]
  /// Where the object between the pads sits: the midpoint of the two pads' centres of pressure
  /// (their taxel arrays), world frame, through the robot's kinematics; none unless both pads'
  /// arrays report a centre. Its 1-sigma error per axis: `pressure_accuracy_m` (the arrays'
  /// accuracy_m).
  std::optional<Eigen::Vector3d> p_W_pressure;
  double pressure_accuracy_m = 0.0;
  /// The centre of pressure of the pad pressed hardest, world frame (a finger that lands on
  /// something tells where); none without arrays or when no pad reports a centre.
  std::optional<Eigen::Vector3d> p_W_touch;
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();  ///< wrist force on the tool, world frame, with
                                                  ///< the sensor's noise [N]
  bool force_torque_up = true;
  bool microphones_up = true;
};

/// The sense stage (DESIGN.md "One control tick"): the cameras that are due render and deliver
/// through their timing and fault models (frame slots, drops, latency, link down), the joints,
/// the gripper, the pads and the noisy force-torque sensor are read. Per-episode state; the world
/// and the robot must outlive it.
class SensorSuite {
 public:
  /// @param seed the episode seed: camera noise derives from it by camera name and frame, the
  ///        force-torque noise from the stream "force_torque", the taxels' from "tactile".
  SensorSuite(SensorSuiteSpec spec, const PhysicsWorld& world, const RobotArticulation& robot,
              std::uint64_t seed);
  ~SensorSuite();

  SensorSample Sample(double t_s, const DisturbanceSchedule& disturbances);

  const SensorSuiteSpec& spec() const { return spec_; }
  /// The world pose of camera `index`'s mount now.
  Eigen::Isometry3d CameraPose(int index) const;
  /// Primary rays of every frame rendered so far (one per pixel rendered; a window casts the
  /// 4x4 packets that cover it, a skipped frame none).
  long rays_cast() const;
  /// Shadow rays of those frames, every camera's.
  long shadow_rays() const;

  /// What camera `index` renders of the frames it takes at the next Sample() (a window, or
  /// nothing: FrameRequest::Skip); afterwards it takes full frames again unless asked anew.
  /// Frame slots, drops, latency and link faults advance exactly as for full frames. Without a
  /// request every frame is full.
  void RequestFrame(int index, const FrameRequest& request) { requests_.at(index) = request; }

  /// Renders `window` of `frame` again (a window's fallback to the full frame) or for the first
  /// time (a deferred frame), through the camera's own path with the frame's pose, light and
  /// noise: the pixels equal those a full frame would have had. Only a frame that camera `index`
  /// took at the latest Sample() can be rendered, and only before the world steps again (the
  /// renderer still holds the poses of its time).
  /// @return false, leaving the frame as it is, for any other frame.
  bool RenderAgain(int index, CameraFrame* frame, const cv::Rect& window);
  /// Frames rendered by RenderAgain so far, over all cameras.
  std::uint64_t frames_rendered_again() const;

 private:
  // the pads' taxel arrays: p_W_pressure, p_W_touch and their accuracy
  void ReadTaxels(const std::vector<PadReading>& pads, SensorSample& s);

  SensorSuiteSpec spec_;
  const PhysicsWorld& world_;
  const RobotArticulation& robot_;
  std::shared_ptr<const RenderGeometry> geometry_;
  Renderer renderer_;
  std::vector<CameraSensor> cameras_;
  std::vector<int> mounts_;
  std::vector<FrameRequest> requests_;  // per camera, for the next Sample()
  // per camera: the index of the newest frame taken at the latest Sample(), -1 for none
  std::vector<long long> taken_now_;
  RandomStream force_noise_;
  RandomStream tactile_noise_;
};

}  // namespace kitchensim::sim
