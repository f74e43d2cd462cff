#include "cli/task_runner.h"

#include <cmath>

#include "control/arm/inverse_kinematics.h"
#include "sim/render/camera_config.h"

namespace kitchensim::cli {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The wrist force-torque sensor's noise, 1 sigma per axis [N] (a six-axis strain-gauge sensor
// of 200 N range resolves about 0.1 % of it).
constexpr double kForceNoiseN = 0.2;
// the default robot's gripper fully open (2 x 0.04 m)
constexpr double kGripperOpenWidth_m = 0.08;

Eigen::Matrix3d GraspRotation() {
  Eigen::Matrix3d R;
  R << -1, 0, 0, 0, 1, 0, 0, 0, -1;
  return R;
}

bool IsApproachSwitch(const std::string& transition) {
  return transition == "head_to_hand" || transition == "hand_to_head" ||
         transition == "recover_head_to_hand" || transition == "recover_hand_to_head";
}

}  // namespace

struct TaskRunner::Camera {
  sim::CameraSpec spec;
  sim::CameraSensor sensor;
  int mount = -1;
  std::optional<sim::CameraFrame> latest;  // the newest delivered frame not yet processed
  std::uint64_t attempted_before = 0;
};

TaskRunner::TaskRunner(const TaskConfig& config, const std::vector<sim::CameraSpec>& cameras,
                       sim::PhysicsWorld& world, sim::RobotArticulation& robot, std::uint64_t seed,
                       control::TaskPolicy policy)
    : config_(config),
      world_(world),
      robot_(robot),
      seed_(seed),
      executive_(*config.net, *config.skills, *config.model, config.spec, policy,
                 DeriveSeed(seed, "task")),
      geometry_(std::make_shared<const sim::RenderGeometry>(world.scene())),
      renderer_(geometry_),
      ft_noise_(DeriveSeed(seed, "force_torque")) {
  const sim::Scene& scene = world.scene();
  const std::string& prefix = scene.robots().front().prefix;
  for (const sim::CameraSpec& spec : cameras) {
    if (spec.name != "head_left" && spec.name != "head_right" && spec.name != "palm") continue;
    const auto mount = scene.Find(spec.mount);
    if (!mount) continue;
    cameras_.push_back(std::make_unique<Camera>(
        Camera{spec, sim::CameraSensor(spec, seed), *mount, std::nullopt, 0}));
  }
  auto camera = [&](const std::string& name) -> Camera* {
    for (auto& c : cameras_) {
      if (c->spec.name == name) return c.get();
    }
    return nullptr;
  };
  Camera* left = camera("head_left");
  Camera* right = camera("head_right");
  if (left && right) {
    // the pair's calibration from its mounts (both on the head link: the relative pose does not
    // change as the head turns)
    perception::StereoLocalizerOptions options;
    options.good_range = {left->spec.good_range_near_m, left->spec.good_range_far_m};
    stereo_ = std::make_unique<perception::StereoLocalizer>(
        sim::MakeStereoModel(left->spec.model, right->spec.model, world.world_pose(left->mount),
                             world.world_pose(right->mount)),
        options);
  }
  if (Camera* palm = camera("palm")) {
    perception::PalmCameraLocalizerOptions options;
    options.good_range = {palm->spec.good_range_near_m, palm->spec.good_range_far_m};
    palm_ = std::make_unique<perception::PalmCameraLocalizer>(palm->spec.model, options);
  }
  const control::KinematicModel& model = *config.model;
  for (const std::string& name : model.position_names()) {
    const auto j = robot.JointIndex(name);
    to_sim_.push_back(j ? *j : -1);
    is_finger_.push_back(name.find("finger") != std::string::npos);
  }
  object_node_ = *scene.Find(config.object_node);
  // a measurement stays fresh for two frame slots: one frame without a detection (noise at the
  // colour threshold, a finger's edge) does not take the camera away from the decision
  perception::QualityMonitorOptions quality;
  quality.fresh_frames = 2;
  stereo_quality_ = perception::VisualQualityMonitor(quality);
  palm_quality_ = perception::VisualQualityMonitor(quality);
  (void)prefix;
}

TaskRunner::~TaskRunner() = default;

void TaskRunner::Begin() {
  const control::KinematicModel& model = *config_.model;
  const Eigen::Isometry3d& X_WB = world_.scene().robots().front().X_WB;
  Eigen::Isometry3d X_WE = Eigen::Isometry3d::Identity();
  X_WE.linear() = GraspRotation();
  X_WE.translation() = config_.p_WE_start;
  control::IkOptions ik_options;
  ik_options.seed = seed_;
  const control::InverseKinematics ik(model, 0, model.LinkIndex("tcp"), ik_options);
  // of the solutions from a few seeds, the one with the elbow lowest: a raised elbow stands in
  // the head cameras' view of the counter
  const int elbow = model.FindLink("arm_link4").value_or(model.LinkIndex("tcp"));
  RandomStream seeds(DeriveSeed(seed_, "start_posture"));
  Eigen::VectorXd q_start = model.MidRangePositions();
  double best_elbow_z = 1e300;
  for (int attempt = 0; attempt < 40; ++attempt) {
    Eigen::VectorXd q_seed = model.MidRangePositions();
    if (attempt > 0) {
      for (int i = 0; i < q_seed.size(); ++i) {
        const double lo = model.lower_limits()[i], hi = model.upper_limits()[i];
        q_seed[i] = seeds.Uniform(0.75 * lo + 0.25 * hi, 0.25 * lo + 0.75 * hi);
      }
    }
    const control::IkResult r = ik.Solve(X_WB.inverse() * X_WE, q_seed);
    if (!r.converged) continue;
    // keep 0.5 rad from every limit, so the approach has room to move
    bool margin = true;
    for (int i : ik.chain().position_indices) {
      margin = margin && r.q[i] > model.lower_limits()[i] + 0.5 &&
               r.q[i] < model.upper_limits()[i] - 0.5;
    }
    if (!margin) continue;
    const double z = model.FramePose(r.q, elbow).translation().z();
    if (z < best_elbow_z) {
      best_elbow_z = z;
      q_start = r.q;
    }
  }
  Eigen::VectorXd q_sim = robot_.positions();
  for (int i = 0; i < model.num_positions(); ++i) {
    if (to_sim_[i] >= 0 && !is_finger_[i]) q_sim[to_sim_[i]] = q_start[i];
  }
  robot_.ResetPositions(q_sim);
  robot_.CommandGripper(kGripperOpenWidth_m, 40.0);
  gripper_width_cmd_ = kGripperOpenWidth_m;
  if (config_.X_WO_start) {
    world_.SetBodyState(object_node_, *config_.X_WO_start, Eigen::Vector3d::Zero(),
                        Eigen::Vector3d::Zero());
  }
}

void TaskRunner::DeclareColumns(TraceRecorder& trace) {
  c_active_ = trace.AddColumn("active_skill");
  c_listener_ = trace.AddColumn("listener_skill");
  c_first_skill_ = trace.column_count();
  for (const control::Skill& s : config_.skills->skills()) {
    trace.AddColumn(s.name + "_E");
    trace.AddColumn(s.name + "_a");
    trace.AddColumn(s.name + "_Ea");
  }
  resource_ids_ = {"head_stereo_camera", "palm_camera", "microphone_array", "wrist_force_torque"};
  c_first_resource_ = trace.column_count();
  for (const std::string& r : resource_ids_) {
    for (const char* suffix : {"_av", "_q", "_E", "_illumination", "_noise", "_range"}) {
      trace.AddColumn(r + suffix);
    }
  }
  c_occluded_ = trace.AddColumn("head_stereo_camera_occluded");
  trace.AddColumn("palm_camera_occluded");
  c_stereo_est_ = trace.AddColumn("head_stereo_camera_est_x_m");
  trace.AddColumn("head_stereo_camera_est_y_m");
  trace.AddColumn("head_stereo_camera_est_z_m");
  c_palm_est_ = trace.AddColumn("palm_camera_est_x_m");
  trace.AddColumn("palm_camera_est_y_m");
  trace.AddColumn("palm_camera_est_z_m");
  c_truth_ = trace.AddColumn("target_true_x_m");
  trace.AddColumn("target_true_y_m");
  trace.AddColumn("target_true_z_m");
  c_gripper_state_ = trace.AddColumn("gripper_state");
  c_force_ = trace.AddColumn("wrist_force_z_N");
}

void TaskRunner::Sense(double t_s, const sim::DisturbanceSchedule& disturbances) {
  const sim::SensorFaults& faults = disturbances.faults();
  bool posed = false;
  {
    const StageTimer render_timer(profile_ ? &profile_->render_s : nullptr);
    for (auto& c : cameras_) {
      c->attempted_before = c->sensor.frames_attempted();
      while (c->sensor.IsDue(t_s)) {
        if (!posed) {
          renderer_.SetPoses(world_.world_poses());
          posed = true;
        }
        c->sensor.Capture(renderer_, world_.world_pose(c->mount), disturbances.LightLevel(t_s),
                          faults);
        if (profile_) profile_->camera_rays += c->spec.model.width_px * c->spec.model.height_px;
      }
      for (sim::CameraFrame& f : c->sensor.Deliver(t_s, faults)) {
        if (frame_sink_) frame_sink_->Deliver(f);
        c->latest = std::move(f);
      }
    }
  }
  const StageTimer perception_timer(profile_ ? &profile_->perception_s : nullptr);
  const perception::ColourRange& colour = config_.catalogue->Find(config_.spec.object).colour;
  const double size_m = config_.catalogue->Find(config_.spec.object).size_m;
  // where the executive expects the object it is after (its last tick's view)
  const control::ExpectedObject expected = executive_.expected_object();
  const Eigen::Vector3d& p_W_expected = expected.p_W;

  // one frame slot of a camera: the estimate (a detection or not) through the quality monitor;
  // `model` is null when the slot brought no frame (dropped or late), which says nothing about
  // whether the object is in view and so is no miss
  auto update = [&](control::ObjectSighting& s, perception::VisualEstimate e,
                    perception::VisualQualityMonitor& monitor, bool link_up,
                    const Eigen::Isometry3d& X_WC, const perception::CameraModel* model) {
    // a detection far from where the object should be is another object alike: not a sighting
    if (e.detected && (X_WC * e.p_CO - expected.p_W).norm() > expected.radius_m) {
      e.detected = false;
    }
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
    } else {
      s.p_WO = Eigen::Vector3d::Constant(kNaN);
      if (link_up && model) ++s.missed_frames;
      if (model && s.seen) {
        const Eigen::Vector3d p_CO = X_WC.inverse() * s.p_WO_last;
        const cv::Point2d px = model->Project(cv::Vec3d(p_CO.x(), p_CO.y(), p_CO.z()));
        s.expected_in_view = p_CO.z() > 0.05 && px.x >= 0 && px.y >= 0 && px.x < model->width_px &&
                             px.y < model->height_px;
      }
    }
  };
  Camera* left = nullptr;
  Camera* right = nullptr;
  Camera* palm = nullptr;
  for (auto& c : cameras_) {
    if (c->spec.name == "head_left") left = c.get();
    if (c->spec.name == "head_right") right = c.get();
    if (c->spec.name == "palm") palm = c.get();
  }
  if (stereo_ && left && right) {
    const bool slot = left->sensor.frames_attempted() > left->attempted_before;
    const bool link_up = !faults.IsDown("head_left", t_s) && !faults.IsDown("head_right", t_s);
    if (left->latest && right->latest && left->latest->index == right->latest->index) {
      perception::VisualEstimate e =
          stereo_->Locate(left->latest->bgr, right->latest->bgr, colour, left->latest->time_s,
                          left->latest->X_WC.inverse() * p_W_expected);
      update(head_sighting_, e, stereo_quality_, link_up, left->latest->X_WC, &left->spec.model);
      left->latest.reset();
      right->latest.reset();
    } else if (slot) {
      perception::VisualEstimate e;
      e.time_s = t_s;
      e.camera = "head_stereo";
      update(head_sighting_, e, stereo_quality_, link_up, Eigen::Isometry3d::Identity(), nullptr);
    }
  }
  if (palm_ && palm) {
    const bool slot = palm->sensor.frames_attempted() > palm->attempted_before;
    const bool link_up = !faults.IsDown("palm", t_s);
    if (palm->latest) {
      perception::VisualEstimate e =
          palm_->Locate(palm->latest->bgr, colour, size_m, palm->latest->time_s,
                        palm->latest->X_WC.inverse() * p_W_expected);
      update(palm_sighting_, e, palm_quality_, link_up, palm->latest->X_WC, &palm->spec.model);
      palm->latest.reset();
    } else if (slot) {
      perception::VisualEstimate e;
      e.time_s = t_s;
      e.camera = "palm";
      update(palm_sighting_, e, palm_quality_, link_up, Eigen::Isometry3d::Identity(), nullptr);
    }
  }
}

void TaskRunner::Tick(double t_s, double dt, const sim::DisturbanceSchedule& disturbances,
                      const std::vector<control::HeardSound>& sounds, TraceRecorder& trace,
                      EventLog& events) {
  Sense(t_s, disturbances);
  const sim::SensorFaults& faults = disturbances.faults();
  const control::KinematicModel& model = *config_.model;

  // the observation: proprioception in the model's joint order, estimates, touch, force
  control::TaskObservation o;
  o.time_s = t_s;
  o.X_WB = world_.scene().robots().front().X_WB;
  const Eigen::VectorXd q_sim = robot_.positions();
  o.q = Eigen::VectorXd::Zero(model.num_positions());
  for (int i = 0; i < model.num_positions(); ++i) {
    if (to_sim_[i] >= 0) o.q[i] = q_sim[to_sim_[i]];
  }
  o.head_stereo = head_sighting_;
  o.palm = palm_sighting_;
  o.sounds = sounds;
  o.microphones_up = !faults.IsDown("head_mics", t_s);
  o.gripper_width_m = robot_.gripper_width();
  const auto pads = robot_.Pads();
  o.pad_force_N = pads.empty() ? 0.0 : 1e300;
  for (const sim::PadReading& p : pads) {
    o.pad_force_N = std::min(o.pad_force_N, p.normal_force_N);
    o.slip_mps = std::max(o.slip_mps, p.slip_mps);
  }
  const sim::Wrench wrench = robot_.ForceTorque();
  const std::string& prefix = world_.scene().robots().front().prefix;
  const auto ft_node = world_.scene().Find(prefix + "wrist_ft");
  const Eigen::Matrix3d R_WS =
      ft_node ? Eigen::Matrix3d(world_.world_pose(*ft_node).linear()) : Eigen::Matrix3d::Identity();
  Eigen::Vector3d noise(ft_noise_.Normal(0, kForceNoiseN), ft_noise_.Normal(0, kForceNoiseN),
                        ft_noise_.Normal(0, kForceNoiseN));
  o.force_torque_up = !faults.IsDown("wrist_ft", t_s);
  o.f_W = R_WS * (wrench.force_S + noise);

  // decide and move
  control::TaskCommand cmd;
  {
    const StageTimer decision_timer(profile_ ? &profile_->decision_s : nullptr);
    cmd = executive_.Tick(o, dt);
  }
  for (int i = 0; i < model.num_positions(); ++i) {
    if (to_sim_[i] < 0 || is_finger_[i]) continue;
    robot_.CommandJoint(to_sim_[i], cmd.q[i], cmd.v[i], model.effort_limits()[i]);
  }
  // the opening is ramped at the commanded speed: fingers driven at the motors' full speed hit
  // the object hard enough to ring it
  const double step = cmd.gripper_speed_mps * dt;
  // a reversal starts from where the fingers are, not from the last command (which a held
  // object kept them from reaching)
  const double width = robot_.gripper_width();
  if ((cmd.gripper_width_m > gripper_width_cmd_ && gripper_width_cmd_ < width) ||
      (cmd.gripper_width_m < gripper_width_cmd_ && gripper_width_cmd_ > width)) {
    gripper_width_cmd_ = width;
  }
  gripper_width_cmd_ += std::clamp(cmd.gripper_width_m - gripper_width_cmd_, -step, step);
  // a gripper whose drive faults (sensor_off: gripper) springs open, as a normally-open gripper
  // does without power, and drops what it holds; the command ramp starts again from where the
  // fingers are when the fault ends
  if (faults.IsDown("gripper", t_s)) {
    gripper_width_cmd_ = kGripperOpenWidth_m;
    robot_.CommandGripper(kGripperOpenWidth_m, cmd.gripper_force_N);
  } else {
    robot_.CommandGripper(gripper_width_cmd_, cmd.gripper_force_N);
  }

  // events: transitions fired, the decisions that fired them, notes
  for (const auto& f : executive_.fired()) {
    events.Add({t_s, "transition", f.transition, f.from, f.to, kNoValue, kNoPoint, ""});
    ++counts_.transitions;
    if (IsApproachSwitch(f.transition)) ++counts_.switches;
    if (f.to == "move_vertical" || f.to == "move_lateral") ++counts_.corrections;
  }
  for (const auto& d : executive_.decisions()) {
    if (!d.fires()) continue;
    const auto& c = d.candidates[d.chosen];
    events.Add({t_s, "decision", c.transition, d.place, c.target, c.utility, kNoPoint,
                control::decision::DescribeDecision(d)});
  }
  for (const std::string& note : executive_.notes()) {
    events.Add({t_s, "note", "report", config_.object_node, "", kNoValue,
                world_.world_pose(object_node_).translation(), note});
  }

  // trace: active skills, every skill's E, a, E*a, resources, estimates, truth
  trace.Set(c_active_, executive_.main_skill());
  trace.Set(c_listener_, executive_.listener_skill());
  const auto& utilities = executive_.utilities();
  for (std::size_t s = 0; s < utilities.size(); ++s) {
    const int col = c_first_skill_ + 3 * static_cast<int>(s);
    trace.Set(col, utilities[s].efficiency);
    trace.Set(col + 1, utilities[s].affinity);
    trace.Set(col + 2, utilities[s].utility);
  }
  for (std::size_t r = 0; r < resource_ids_.size(); ++r) {
    const int col = c_first_resource_ + 6 * static_cast<int>(r);
    for (const auto& u : utilities) {
      bool found = false;
      for (const auto& e : u.resources) {
        if (e.id != resource_ids_[r]) continue;
        trace.Set(col, e.available ? 1.0 : 0.0);
        if (std::isfinite(e.quality)) trace.Set(col + 1, e.quality);
        trace.Set(col + 2, e.efficiency);
        found = true;
        break;
      }
      if (found) break;
    }
    const auto it = executive_.readings().find(resource_ids_[r]);
    if (it != executive_.readings().end()) {
      int k = 3;
      for (const char* feature : {"illumination", "noise", "range"}) {
        const auto f = it->second.features.find(feature);
        if (f != it->second.features.end() && std::isfinite(f->second))
          trace.Set(col + k, f->second);
        ++k;
      }
    }
  }
  trace.Set(c_occluded_, executive_.camera_occluded("head_stereo_camera") ? 1.0 : 0.0);
  trace.Set(c_occluded_ + 1, executive_.camera_occluded("palm_camera") ? 1.0 : 0.0);
  for (int k = 0; k < 3; ++k) {
    if (std::isfinite(head_sighting_.p_WO[k])) trace.Set(c_stereo_est_ + k, head_sighting_.p_WO[k]);
    if (std::isfinite(palm_sighting_.p_WO[k])) trace.Set(c_palm_est_ + k, palm_sighting_.p_WO[k]);
    trace.Set(c_truth_ + k, world_.world_pose(object_node_).translation()[k]);
  }
  trace.Set(c_gripper_state_, control::GripperStateName(executive_.gripper().state()));
  trace.Set(c_force_, o.f_W.z());
  counts_.objects_placed = executive_.objects_placed();
  counts_.placed_error_m = PlaceError();
}

double TaskRunner::PlaceError() const {
  // the task's object at B; each further object (T2) at its place: the nearest body that looks
  // like the task's object, as a judge who cannot tell two cans apart would take it
  const std::vector<Eigen::Vector3d>& places = executive_.places();
  const sim::Scene& scene = world_.scene();
  const Eigen::Vector3d& rgb = scene.node(object_node_).look.rgb;
  double worst = (world_.world_pose(object_node_).translation() - places.front()).head<2>().norm();
  for (std::size_t k = 1; k < places.size(); ++k) {
    double nearest = 1e300;
    for (int n = 0; n < static_cast<int>(scene.nodes().size()); ++n) {
      const sim::SceneNode& node = scene.node(n);
      if (n == object_node_ || !node.body || node.look.rgb != rgb) continue;
      const Eigen::Vector3d p = world_.world_pose(n).translation();
      nearest = std::min(nearest, (p - places[k]).head<2>().norm());
    }
    worst = std::max(worst, nearest);
  }
  return worst;
}

}  // namespace kitchensim::cli
