#include "cli/episode.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "cli/collision_monitor.h"
#include "cli/episode_audio.h"
#include "cli/event_log.h"
#include "cli/physics_fault_record.h"
#include "cli/resolved_configuration.h"
#include "cli/run_manifest.h"
#include "cli/task_episode.h"
#include "cli/trace_columns.h"
#include "cli/trace_recorder.h"
#include "common/atomic_file.h"
#include "common/input_error.h"
#include "common/random.h"
#include "sim/physics/physics_world.h"
#include "sim/robot/robot_articulation.h"

namespace kitchensim::cli {
namespace {

// Trace columns for the pose of every dynamic or kinematic node: position and quaternion.
struct PoseColumns {
  int node;
  int first_column;
};

std::vector<PoseColumns> DeclarePoseColumns(const sim::Scene& scene, TraceRecorder& trace) {
  std::vector<PoseColumns> out;
  for (int i = 0; i < static_cast<int>(scene.nodes().size()); ++i) {
    const sim::SceneNode& n = scene.node(i);
    if (!n.body || n.body->type == sim::BodySpec::Type::kStatic) continue;
    const auto names = PoseColumnNames(n.name);
    const int first = trace.AddColumn(names[0]);
    for (std::size_t k = 1; k < names.size(); ++k) trace.AddColumn(names[k]);
    out.push_back({i, first});
  }
  return out;
}

std::string MaterialPair(const sim::ImpactEvent& e) {
  return std::string(sim::AcousticMaterialName(e.material_a)) + "/" +
         std::string(sim::AcousticMaterialName(e.material_b));
}

bool Finite(const Eigen::Isometry3d& X) { return X.matrix().allFinite(); }

// Trace columns of one robot: joint positions, the tcp pose, the gripper opening and the pads'
// normal forces.
struct RobotColumns {
  int first_joint = -1;
  int tcp_node = -1;
  int first_tcp = -1;
  int gripper = -1;
  int first_pad = -1;
};

RobotColumns DeclareRobotColumns(const sim::Scene& scene, int robot_index,
                                 const sim::RobotArticulation& robot, TraceRecorder& trace,
                                 const std::string& tcp_link) {
  const sim::RobotPlacement& placement = scene.robots()[robot_index];
  const std::string p = placement.name + "_";
  RobotColumns c;
  for (const std::string& joint : robot.joint_names()) {
    const int col = trace.AddColumn(JointPositionColumn(placement, joint));
    if (c.first_joint < 0) c.first_joint = col;
  }
  if (auto tcp = tcp_link.empty() ? std::nullopt : scene.Find(placement.prefix + tcp_link)) {
    c.tcp_node = *tcp;
    c.first_tcp = trace.AddColumn(p + "tcp_x_m");
    for (const char* suffix : {"tcp_y_m", "tcp_z_m", "tcp_qw", "tcp_qx", "tcp_qy", "tcp_qz"}) {
      trace.AddColumn(p + suffix);
    }
  }
  c.gripper = trace.AddColumn(p + "gripper_width_m");
  for (const std::string& pad : placement.sensors.tactile_pads) {
    const int col = trace.AddColumn(p + pad + "_force_N");
    if (c.first_pad < 0) c.first_pad = col;
  }
  return c;
}

void RecordPose(const Eigen::Isometry3d& X, int first_column, TraceRecorder& trace) {
  const Eigen::Quaterniond q(X.linear());
  const double values[7] = {
      X.translation().x(), X.translation().y(), X.translation().z(), q.w(), q.x(), q.y(), q.z()};
  for (int k = 0; k < 7; ++k) trace.Set(first_column + k, values[k]);
}

std::vector<control::HeardSound> Heard(const std::vector<SoundEventRecord>& sound_events) {
  std::vector<control::HeardSound> heard;
  for (const SoundEventRecord& e : sound_events) {
    control::HeardSound h;
    h.id = static_cast<int>(e.event.id);
    h.final = e.event.stage == perception::SoundEventStage::kFinal;
    h.time_s = e.event.time_s;
    h.sound_class = std::string(perception::SoundClassName(e.event.classification.sound_class));
    h.confidence = e.event.classification.confidence;
    h.u_W = e.world.u_W;
    h.p_WM = e.X_WM.translation();
    h.snr_db = e.event.snr_db;
    h.peak_sharpness = e.event.peak_sharpness;
    heard.push_back(h);
  }
  return heard;
}

// One episode's state: the world, its disturbances, robots, sensors and the task's stages, the
// recorders. The stages of a control tick are its methods; RunEpisode calls them in order.
class Episode {
 public:
  Episode(const Scenario& scenario, const EpisodeOverrides& overrides,
          const EpisodeOutputs& outputs)
      : scenario_(scenario),
        overrides_(overrides),
        profile_(overrides.profile),
        frames_(outputs.frames),
        random_(overrides.seed.value_or(scenario.seed)),
        world_(*scenario.scene, scenario.physics),
        monitor_(world_),
        disturbances_(scenario.disturbances, random_.Derive("disturbances")) {
    summary_.seed = overrides.seed.value_or(scenario.seed);
    summary_.sampled = disturbances_.sampled();
    summary_.policy = ResolvedPolicy(scenario, overrides.policy);
    summary_.configuration_hash = ConfigurationHash(
        scenario, IdentityOf(summary_, overrides.duration_s.value_or(scenario.duration_s)));
    disturbances_.Begin(world_);
    // every robot of the scene stands in its zero configuration, held by its joint motors, until
    // a controller drives it
    robots_ = sim::PlaceSceneRobots(world_);
    SetUpTask();
    DeclareColumns();
    // the listener reacts at a sound's onset: every event is reported early, then when it ended
    audio_ = EpisodeAudio::Create(scenario, summary_.seed, !outputs.wav.empty(),
                                  perception::SoundEventReports::kEarlyAndFinal);
    if (!outputs.wav.empty() && !audio_) {
      throw InputError(scenario.file.string(), 0, "audio", "no microphone array to record");
    }
  }

  EpisodeSummary& summary() { return summary_; }

  /// The cooperative limits: a wall-time deadline or a cancellation ends the episode.
  bool Interrupted() {
    const char* reason = nullptr;
    if (overrides_.deadline && std::chrono::steady_clock::now() > *overrides_.deadline) {
      reason = "wall-time limit";
    } else if (overrides_.cancel && overrides_.cancel->load(std::memory_order_relaxed)) {
      reason = "cancelled";
    }
    if (!reason) return false;
    summary_.outcome = "failed";
    summary_.failure_reason = reason;
    return true;
  }

  /// Starts this tick's trace row.
  void BeginRow(double t_s) {
    trace_.BeginRow();
    trace_.Set(time_column_, t_s);
  }
  long rays_cast() const { return task_ ? task_->sensors().rays_cast() : 0; }
  long shadow_rays() const { return task_ ? task_->sensors().shadow_rays() : 0; }
  long window_frames() const { return task_ ? task_->perception().window_frames() : 0; }
  long window_fallbacks() const { return task_ ? task_->perception().window_fallbacks() : 0; }
  long cone_windows() const { return task_ ? task_->perception().cone_windows() : 0; }
  long partial_rights() const { return task_ ? task_->perception().partial_rights() : 0; }
  double render_on_demand_s() const { return task_ ? task_->perception().render_s() : 0.0; }

  /// Physics substeps up to t: disturbances fire, contacts become impacts (and sounds), the
  /// robot's collisions are watched. False when the physics monitor found a fault (the episode
  /// has failed, with the fault recorded): nothing after it is meaningful.
  bool StepPhysics(double t_s);
  /// The microphones hear up to t; the sound events they detected.
  std::vector<SoundEventRecord> Listen(double t_s);
  /// The task's four stages at t (DESIGN.md "One control tick").
  void TickTask(double t_s, double dt, const std::vector<SoundEventRecord>& sounds);
  /// This tick's trace row: time, light, every moving node's pose, the robots. False when a
  /// pose stopped being finite (the episode has failed).
  bool RecordRow(double t_s);
  /// The task's goal was reached half a second ago (the object settled), or a skill's timeout
  /// ended it.
  bool TaskFinished(double t_s) const {
    return (task_done_s_ && t_s >= *task_done_s_ + 0.5) ||
           (task_ && !task_->executive().failure().empty());
  }
  /// The outcome, the counts, the last sound events, the outputs.
  void Finish(double duration_s, const EpisodeOutputs& outputs);

 private:
  void SetUpTask();
  void DeclareColumns();
  void JudgeTask();

  const Scenario& scenario_;
  const EpisodeOverrides& overrides_;
  EpisodeProfile* profile_;
  FrameSink* frames_;  // the frames perception gets, as it gets them (null: none)
  EpisodeSummary summary_;
  RandomStream random_;
  sim::PhysicsWorld world_;
  sim::PhysicsMonitor monitor_;  // physics faults end the episode (issue 18)
  sim::DisturbanceSchedule disturbances_;
  std::vector<std::unique_ptr<sim::RobotArticulation>> robots_;
  std::unique_ptr<TaskEpisode> task_;
  std::unique_ptr<EpisodeAudio> audio_;
  std::optional<CollisionMonitor> collisions_;
  std::string first_collision_;
  std::optional<double> task_done_s_;
  TraceRecorder trace_;
  EventLog events_;
  int time_column_ = -1, light_column_ = -1;
  std::vector<PoseColumns> pose_columns_;
  std::vector<RobotColumns> robot_columns_;
};

void Episode::SetUpTask() {
  if (!scenario_.task || robots_.empty()) return;
  task_ = std::make_unique<TaskEpisode>(scenario_, world_, *robots_.front(), summary_.seed,
                                        summary_.policy, overrides_.memory);
  task_->Begin();
  if (profile_) task_->executive().ProfileMotion(&ProcessCpuSeconds, &profile_->motion_s);
  // collisions of the task's robot with props, furniture and walls
  collisions_.emplace(scenario_.task->collision_force_N, scenario_.task->object_node);
}

void Episode::DeclareColumns() {
  const sim::Scene& scene = *scenario_.scene;
  time_column_ = trace_.AddColumn("time_s");
  light_column_ = trace_.AddColumn("light_level");
  pose_columns_ = DeclarePoseColumns(scene, trace_);
  const std::string tcp = task_ ? task_->model().robot_names().tcp : std::string();
  for (std::size_t r = 0; r < robots_.size(); ++r) {
    robot_columns_.push_back(
        DeclareRobotColumns(scene, static_cast<int>(r), *robots_[r], trace_, r == 0 ? tcp : ""));
  }
  if (task_) task_->recorder().DeclareColumns(trace_);
}

bool Episode::StepPhysics(double t_s) {
  while (world_.time() < t_s - 1e-9) {
    std::vector<sim::ImpactEvent> impacts;
    {
      const StageTimer physics_timer(profile_ ? &profile_->physics_s : nullptr);
      const double t_next = world_.time() + world_.dt();
      for (const auto& d : disturbances_.BeforeStep(world_, t_next)) {
        events_.Add({d.time_s, "disturbance", d.kind, d.subject, "", d.value, d.p_W, ""});
        ++summary_.disturbances;
      }
      world_.Step();
      if (const auto fault = monitor_.Check()) {
        RecordPhysicsFault(*fault, events_, summary_.outcome, summary_.failure_reason);
        return false;
      }
      if (profile_) ++profile_->physics_steps;
      impacts = world_.TakeImpacts();
      if (collisions_) {
        for (const Collision& c : collisions_->Update(world_.time(), robots_.front()->Contacts(),
                                                      robots_.front()->Pads())) {
          events_.Add({c.time_s, "collision", c.link, c.node, "", c.force_N, kNoPoint, ""});
          if (first_collision_.empty()) first_collision_ = c.link + " with " + c.node;
        }
      }
    }
    const StageTimer acoustics_timer(profile_ ? &profile_->acoustics_s : nullptr);
    for (const auto& impact : impacts) {
      std::ostringstream detail;
      detail << "speed_mps=" << impact.normal_speed_mps << ";materials=" << MaterialPair(impact);
      events_.Add({impact.time_s, "impact", "contact", impact.node_a, impact.node_b,
                   impact.impulse_Ns, impact.p_W, detail.str()});
      ++summary_.impacts;
      if (audio_) audio_->AddImpact(impact);
    }
  }
  return true;
}

std::vector<SoundEventRecord> Episode::Listen(double t_s) {
  std::vector<SoundEventRecord> sound_events;
  if (audio_) {
    const StageTimer acoustics_timer(profile_ ? &profile_->acoustics_s : nullptr);
    // a microphone array whose link is down (sensor_off) delivers silence
    const sim::SensorFaults& faults = disturbances_.faults();
    sound_events = audio_->Advance(t_s, world_.world_pose(audio_->array_node()), [&](double t) {
      return faults.IsDown(audio_->array_node_name(), t);
    });
  }
  for (const auto& e : sound_events) events_.Add(SoundEventRow(e, audio_->array_node_name()));
  return sound_events;
}

void Episode::TickTask(double t_s, double dt, const std::vector<SoundEventRecord>& sounds) {
  if (!task_) return;
  TaskEpisode& task = *task_;
  // the rays of a search's frames (the head looking along a sound: the object may be anywhere),
  // asked for under the expectation of the last tick
  const bool searching = profile_ && std::isinf(task.executive().expected_object().radius_m);
  const long rays_before = searching ? task.sensors().rays_cast() : 0;
  // 1. sense: the sensors sample
  sim::SensorSample sample;
  {
    const StageTimer timer(profile_ ? &profile_->render_s : nullptr);
    sample = task.sensors().Sample(t_s, disturbances_);
  }
  if (frames_) {
    for (const sim::SensorSample::Camera& camera : sample.cameras) {
      for (const sim::CameraFrame& frame : camera.delivered) frames_->Deliver(frame);
    }
  }
  // 2. perceive: frames and sounds to measurements, for the object the executive is after
  control::TaskObservation observation;
  {
    const StageTimer timer(profile_ ? &profile_->perception_s : nullptr);
    observation =
        task.perception().Perceive(sample, Heard(sounds), task.executive().expected_object());
  }
  if (searching) profile_->search_rays += task.sensors().rays_cast() - rays_before;
  // 3. decide: the executive and the decision unit
  control::TaskCommand command;
  {
    // the executive's tick but its arm and head controllers, which it times as motion_s
    const double motion_before_s = profile_ ? profile_->motion_s : 0.0;
    {
      const StageTimer timer(profile_ ? &profile_->decision_s : nullptr);
      command = task.executive().Tick(observation, dt);
    }
    if (profile_) profile_->decision_s -= profile_->motion_s - motion_before_s;
  }
  // the next tick's frames: only what a skill may read is rendered
  if (!overrides_.render_every_frame) {
    task.RequestFrames(!overrides_.full_frames && frames_ == nullptr);
  }
  // 4. act: the commands to the joint motors and the gripper's drive
  task.drive().Apply(task.DriveCommandOf(command), disturbances_.faults(), t_s, dt);
  task.recorder().Record(t_s, task.executive(), observation, world_, trace_, events_);
  // the episode ends half a second after the task's goal (the object settles)
  if (task.executive().done() && !task_done_s_) task_done_s_ = t_s;
}

bool Episode::RecordRow(double t_s) {
  trace_.Set(light_column_, disturbances_.LightLevel(t_s));
  for (const PoseColumns& pc : pose_columns_) {
    const Eigen::Isometry3d& X_WN = world_.world_pose(pc.node);
    if (!Finite(X_WN)) {
      summary_.outcome = "failed";
      summary_.failure_reason =
          "physics diverged: non-finite pose of " + scenario_.scene->node(pc.node).name;
      return false;
    }
    RecordPose(X_WN, pc.first_column, trace_);
  }
  for (std::size_t r = 0; r < robots_.size(); ++r) {
    const RobotColumns& c = robot_columns_[r];
    const Eigen::VectorXd q = robots_[r]->positions();
    for (int j = 0; j < q.size(); ++j) trace_.Set(c.first_joint + j, q[j]);
    if (c.tcp_node >= 0) RecordPose(world_.world_pose(c.tcp_node), c.first_tcp, trace_);
    trace_.Set(c.gripper, robots_[r]->gripper_width());
    const auto pads = robots_[r]->Pads();
    for (std::size_t k = 0; k < pads.size() && c.first_pad >= 0; ++k) {
      trace_.Set(c.first_pad + static_cast<int>(k), pads[k].normal_force_N);
    }
  }
  return true;
}

void Episode::JudgeTask() {
  summary_.has_task = true;
  const TaskCounts& c = task_->recorder().counts();
  summary_.switches = c.switches;
  summary_.corrections = c.corrections;
  summary_.transitions = c.transitions;
  summary_.place_error_m = c.placed_error_m;
  summary_.task_time_s = task_done_s_.value_or(std::nan(""));
  summary_.collisions = collisions_->count();
  const control::TaskExecutive& executive = task_->executive();
  const auto memory = executive.memory_factors();
  for (std::size_t s = 0; s < memory.size(); ++s) {
    summary_.memory.emplace_back(task_->model().library().skills()[s].name, memory[s]);
  }
  // success: the goal reached without a collision, the object standing within 3 cm of B
  if (summary_.outcome != "completed") return;
  // (a collision first: it is often why the task ran out of time)
  if (!first_collision_.empty()) {
    summary_.outcome = "failed";
    summary_.failure_reason = "collision: " + first_collision_;
  } else if (!executive.failure().empty()) {
    summary_.outcome = "failed";
    summary_.failure_reason = executive.failure();
  } else if (!task_done_s_) {
    summary_.outcome = "failed";
    summary_.failure_reason = "time limit in " + executive.process_skill(0);
  } else if (c.placed_error_m > 0.03) {
    summary_.outcome = "failed";
    summary_.failure_reason = "object not at B";
  }
}

void Episode::Finish(double duration_s, const EpisodeOutputs& outputs) {
  if (task_) JudgeTask();
  if (audio_) {
    for (const auto& e : audio_->Finish()) events_.Add(SoundEventRow(e, audio_->array_node_name()));
    if (!outputs.wav.empty()) {
      WriteRecordingWav(outputs.wav, audio_->Recording(), outputs.wav_format);
    }
  }
  summary_.sim_time_s = world_.time();
  summary_.physics_steps = world_.step_count();
  if (outputs.trace_text) *outputs.trace_text = trace_.ToCsv();
  if (outputs.dir.empty()) return;
  if (outputs.trace) WriteFileAtomically(outputs.dir / "trace.csv", trace_.ToCsv());
  if (outputs.events) WriteFileAtomically(outputs.dir / "events.csv", events_.ToCsv());
  if (outputs.run_json) {
    WriteFileAtomically(outputs.dir / "run.json", RunManifest(scenario_, summary_, duration_s));
  }
}

}  // namespace

std::vector<std::string> PolicyNames(const Scenario& scenario) {
  std::vector<std::string> names = {"none"};
  if (scenario.task) {
    for (const std::string& n : scenario.task->model->definition().policy_names()) {
      names.push_back(n);
    }
  }
  return names;
}

void CheckPolicy(const Scenario& scenario, const std::string& policy) {
  const std::vector<std::string> known = PolicyNames(scenario);
  if (std::find(known.begin(), known.end(), policy) != known.end()) return;
  std::string list;
  for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
  throw InputError("<command line>", 0, "--policy",
                   "unknown policy '" + policy + "' for " + scenario.file.string() +
                       " (expected one of " + list + ")");
}

EpisodeSummary RunEpisode(const Scenario& scenario, const EpisodeOverrides& overrides,
                          const EpisodeOutputs& outputs) {
  EpisodeProfile* const profile = overrides.profile;
  const StageTimer total_timer(profile ? &profile->total_s : nullptr);
  const double setup_start_s = profile ? ProcessCpuSeconds() : 0.0;
  Episode episode(scenario, overrides, outputs);
  if (profile) profile->setup_s += ProcessCpuSeconds() - setup_start_s;
  const double duration = overrides.duration_s.value_or(scenario.duration_s);
  const double control_dt = 1.0 / scenario.control_rate_hz;
  const long n_ticks = std::lround(duration * scenario.control_rate_hz);
  episode.summary().outcome = "completed";
  for (long tick = 1; tick <= n_ticks; ++tick) {
    // tick / rate is the double nearest the tick's time (tick * dt drifts: 0.35000000000000003)
    const double t = static_cast<double>(tick) / scenario.control_rate_hz;
    if (episode.Interrupted()) break;
    if (!episode.StepPhysics(t)) break;
    ++episode.summary().control_ticks;
    const std::vector<SoundEventRecord> sounds = episode.Listen(t);
    episode.BeginRow(t);
    episode.TickTask(t, control_dt, sounds);
    if (!episode.RecordRow(t)) break;
    if (episode.TaskFinished(t)) break;
  }
  episode.Finish(duration, outputs);
  if (profile) {
    profile->camera_rays += episode.rays_cast();
    profile->shadow_rays += episode.shadow_rays();
    profile->window_frames += episode.window_frames();
    profile->window_fallbacks += episode.window_fallbacks();
    profile->cone_windows += episode.cone_windows();
    profile->partial_rights += episode.partial_rights();
    // frames rendered on demand while perceiving count as rendering
    profile->render_s += episode.render_on_demand_s();
    profile->perception_s -= episode.render_on_demand_s();
  }
  return episode.summary();
}

}  // namespace kitchensim::cli
