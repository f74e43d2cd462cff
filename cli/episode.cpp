#include "cli/episode.h"

#include <cmath>
#include <sstream>

#include "cli/collision_monitor.h"
#include "cli/episode_audio.h"
#include "cli/event_log.h"
#include "cli/physics_fault_record.h"
#include "cli/run_manifest.h"
#include "cli/task_runner.h"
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
    const int first = trace.AddColumn(n.name + "_x_m");
    for (const char* suffix : {"_y_m", "_z_m", "_qw", "_qx", "_qy", "_qz"}) {
      trace.AddColumn(n.name + suffix);
    }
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
                                 const sim::RobotArticulation& robot, TraceRecorder& trace) {
  const sim::RobotPlacement& placement = scene.robots()[robot_index];
  const std::string p = placement.name + "_";
  RobotColumns c;
  for (const std::string& joint : robot.joint_names()) {
    const int col = trace.AddColumn(p + joint + "_q");
    if (c.first_joint < 0) c.first_joint = col;
  }
  if (auto tcp = scene.Find(placement.prefix + "tcp")) {
    c.tcp_node = *tcp;
    c.first_tcp = trace.AddColumn(p + "tcp_x_m");
    for (const char* suffix : {"tcp_y_m", "tcp_z_m", "tcp_qw", "tcp_qx", "tcp_qy", "tcp_qz"}) {
      trace.AddColumn(p + suffix);
    }
  }
  c.gripper = trace.AddColumn(p + "gripper_width_m");
  c.first_pad = trace.AddColumn(p + "left_pad_force_N");
  trace.AddColumn(p + "right_pad_force_N");
  return c;
}

void RecordPose(const Eigen::Isometry3d& X, int first_column, TraceRecorder& trace) {
  const Eigen::Quaterniond q(X.linear());
  const double values[7] = {
      X.translation().x(), X.translation().y(), X.translation().z(), q.w(), q.x(), q.y(), q.z()};
  for (int k = 0; k < 7; ++k) trace.Set(first_column + k, values[k]);
}

}  // namespace

const std::vector<std::string>& KnownPolicies() {
  // none: the scenario's own policy (its task's, or no controller at all)
  static const std::vector<std::string> kPolicies = {"none",      "global",    "local",
                                                     "head-only", "hand-only", "random"};
  return kPolicies;
}

EpisodeSummary RunEpisode(const Scenario& scenario, const EpisodeOverrides& overrides,
                          const EpisodeOutputs& outputs) {
  EpisodeProfile* const profile = overrides.profile;
  const StageTimer total_timer(profile ? &profile->total_s : nullptr);
  const sim::Scene& scene = *scenario.scene;
  EpisodeSummary summary;
  summary.seed = overrides.seed.value_or(scenario.seed);
  const double duration = overrides.duration_s.value_or(scenario.duration_s);
  RandomStream random(summary.seed);

  // the world and this episode's draws of the disturbances
  sim::PhysicsWorld world(scene, scenario.physics);
  sim::PhysicsMonitor monitor(world);  // physics faults end the episode (issue 18)
  sim::DisturbanceSchedule disturbances(scenario.disturbances, random.Derive("disturbances"));
  summary.sampled = disturbances.sampled();
  disturbances.Begin(world);

  // every robot of the scene stands in its zero configuration, held by its joint motors, until
  // a controller drives it
  const std::vector<std::unique_ptr<sim::RobotArticulation>> robots = sim::PlaceSceneRobots(world);

  TraceRecorder trace;
  const int time_column = trace.AddColumn("time_s");
  const int light_column = trace.AddColumn("light_level");
  const auto pose_columns = DeclarePoseColumns(scene, trace);
  std::vector<RobotColumns> robot_columns;
  for (std::size_t r = 0; r < robots.size(); ++r) {
    robot_columns.push_back(DeclareRobotColumns(scene, static_cast<int>(r), *robots[r], trace));
  }
  EventLog events;
  // the case study's task on the first robot, when the scenario has one
  std::unique_ptr<TaskRunner> task;
  if (scenario.task && !robots.empty()) {
    const std::string policy = overrides.policy == "none" || overrides.policy.empty()
                                   ? scenario.task->policy
                                   : overrides.policy;
    task = std::make_unique<TaskRunner>(*scenario.task, scenario.cameras, world, *robots.front(),
                                        summary.seed, *control::TaskPolicyFromName(policy));
    task->set_profile(profile);
    task->Begin();
    task->DeclareColumns(trace);
  }
  // the microphone array's pipeline, when the scene has one
  const std::unique_ptr<EpisodeAudio> audio =
      EpisodeAudio::Create(scenario, summary.seed, !outputs.wav.empty());
  if (!outputs.wav.empty() && !audio) {
    throw InputError(scenario.file.string(), 0, "audio", "no microphone array to record");
  }

  // collisions of the task's robot with props, furniture and walls
  std::optional<CollisionMonitor> collisions;
  std::string first_collision;
  if (task) collisions.emplace(scenario.task->collision_force_N, scenario.task->object_node);

  std::optional<double> task_done_s;
  const double control_dt = 1.0 / scenario.control_rate_hz;
  const long n_ticks = std::lround(duration * scenario.control_rate_hz);
  summary.outcome = "completed";
  for (long tick = 1; tick <= n_ticks; ++tick) {
    const double t_tick = tick * control_dt;
    if (overrides.deadline && std::chrono::steady_clock::now() > *overrides.deadline) {
      summary.outcome = "failed";
      summary.failure_reason = "wall-time limit";
      break;
    }
    if (overrides.cancel && overrides.cancel->load(std::memory_order_relaxed)) {
      summary.outcome = "failed";
      summary.failure_reason = "cancelled";
      break;
    }
    // physics substeps up to this tick; contacts -> impacts; disturbances fire
    while (world.time() < t_tick - 1e-9) {
      std::vector<sim::ImpactEvent> impacts;
      {
        const StageTimer physics_timer(profile ? &profile->physics_s : nullptr);
        const double t_next = world.time() + world.dt();
        for (const auto& d : disturbances.BeforeStep(world, t_next)) {
          events.Add({d.time_s, "disturbance", d.kind, d.subject, "", d.value, d.p_W, ""});
          ++summary.disturbances;
        }
        world.Step();
        if (const auto fault = monitor.Check()) {
          RecordPhysicsFault(*fault, events, summary.outcome, summary.failure_reason);
          break;
        }
        if (profile) ++profile->physics_steps;
        impacts = world.TakeImpacts();
        if (collisions) {
          for (const Collision& c : collisions->Update(world.time(), robots.front()->Contacts(),
                                                       robots.front()->Pads())) {
            events.Add({c.time_s, "collision", c.link, c.node, "", c.force_N,
                        Eigen::Vector3d::Zero(), ""});
            if (first_collision.empty()) first_collision = c.link + " with " + c.node;
          }
        }
      }
      const StageTimer acoustics_timer(profile ? &profile->acoustics_s : nullptr);
      for (const auto& impact : impacts) {
        std::ostringstream detail;
        detail << "speed_mps=" << impact.normal_speed_mps << ";materials=" << MaterialPair(impact);
        events.Add({impact.time_s, "impact", "contact", impact.node_a, impact.node_b,
                    impact.impulse_Ns, impact.p_W, detail.str()});
        ++summary.impacts;
        if (audio) audio->AddImpact(impact);
      }
    }
    if (summary.outcome == "failed") break;  // a physics fault: nothing after it is meaningful
    ++summary.control_ticks;

    // the microphones hear up to this tick; the sound events that ended in it
    std::vector<SoundEventRecord> sound_events;
    if (audio) {
      const StageTimer acoustics_timer(profile ? &profile->acoustics_s : nullptr);
      sound_events = audio->Advance(t_tick, world.world_pose(audio->array_node()));
    }
    for (const auto& e : sound_events) events.Add(SoundEventRow(e, audio->array_node_name()));

    // one trace row per control tick
    trace.BeginRow();
    trace.Set(time_column, t_tick);
    if (task) {
      std::vector<control::HeardSound> heard;
      for (const SoundEventRecord& e : sound_events) {
        heard.push_back(
            {e.event.time_s,
             std::string(perception::SoundClassName(e.event.classification.sound_class)),
             e.event.classification.confidence, e.world.u_W, e.X_WM.translation(), e.event.snr_db,
             e.event.peak_sharpness});
      }
      task->Tick(t_tick, control_dt, disturbances, heard, trace, events);
      // the episode ends half a second after the task's goal (the object settles)
      if (task->done() && !task_done_s) task_done_s = t_tick;
    }
    trace.Set(light_column, disturbances.LightLevel(t_tick));
    for (const PoseColumns& pc : pose_columns) {
      const Eigen::Isometry3d& X_WN = world.world_pose(pc.node);
      if (!Finite(X_WN)) {
        summary.outcome = "failed";
        summary.failure_reason = "physics diverged: non-finite pose of " + scene.node(pc.node).name;
        break;
      }
      RecordPose(X_WN, pc.first_column, trace);
    }
    for (std::size_t r = 0; r < robots.size(); ++r) {
      const RobotColumns& c = robot_columns[r];
      const Eigen::VectorXd q = robots[r]->positions();
      for (int j = 0; j < q.size(); ++j) trace.Set(c.first_joint + j, q[j]);
      if (c.tcp_node >= 0) RecordPose(world.world_pose(c.tcp_node), c.first_tcp, trace);
      trace.Set(c.gripper, robots[r]->gripper_width());
      const auto pads = robots[r]->Pads();
      for (std::size_t k = 0; k < pads.size() && k < 2; ++k) {
        trace.Set(c.first_pad + static_cast<int>(k), pads[k].normal_force_N);
      }
    }
    if (summary.outcome == "failed") break;
    if (task_done_s && t_tick >= *task_done_s + 0.5) break;
  }
  if (task) {
    const TaskCounts& c = task->counts();
    summary.switches = c.switches;
    summary.corrections = c.corrections;
    summary.transitions = c.transitions;
    summary.place_error_m = c.placed_error_m;
    summary.task_time_s = task_done_s.value_or(std::nan(""));
    summary.collisions = collisions->count();
    // success: the goal reached without a collision, the object standing within 3 cm of B
    if (summary.outcome == "completed") {
      // (a collision first: it is often why the task ran out of time)
      if (!first_collision.empty()) {
        summary.outcome = "failed";
        summary.failure_reason = "collision: " + first_collision;
      } else if (!task_done_s) {
        summary.outcome = "failed";
        summary.failure_reason = "time limit in " + task->executive().main_skill();
      } else if (c.placed_error_m > 0.03) {
        summary.outcome = "failed";
        summary.failure_reason = "object not at B";
      }
    }
  }
  if (audio) {
    for (const auto& e : audio->Finish()) events.Add(SoundEventRow(e, audio->array_node_name()));
    if (!outputs.wav.empty())
      WriteRecordingWav(outputs.wav, audio->Recording(), outputs.wav_format);
  }
  summary.sim_time_s = world.time();
  summary.physics_steps = world.step_count();

  if (!outputs.dir.empty()) {
    if (outputs.trace) WriteFileAtomically(outputs.dir / "trace.csv", trace.ToCsv());
    if (outputs.events) WriteFileAtomically(outputs.dir / "events.csv", events.ToCsv());
    if (outputs.run_json) {
      WriteFileAtomically(outputs.dir / "run.json", RunManifest(scenario, summary, duration));
    }
  }
  return summary;
}

}  // namespace kitchensim::cli
