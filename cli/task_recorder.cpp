#include "cli/task_recorder.h"

#include <cmath>
#include <set>

namespace kitchensim::cli {
namespace {

bool HasQualityColumns(control::ResourceKind kind) {
  return kind != control::ResourceKind::kArm && kind != control::ResourceKind::kGripper;
}

}  // namespace

TaskRecorder::TaskRecorder(const control::TaskModel& model, int object_node)
    : model_(model), object_node_(object_node) {
  for (int r = 0; r < model.resources().size(); ++r) {
    if (HasQualityColumns(model.resources()[r].kind)) recorded_resources_.push_back(r);
    if (control::IsCamera(model.resources()[r].kind)) camera_resources_.push_back(r);
  }
}

void TaskRecorder::DeclareColumns(TraceRecorder& trace) {
  const auto& processes = model_.net().processes();
  c_first_process_ = trace.column_count();
  for (std::size_t p = 0; p < processes.size(); ++p) {
    trace.AddColumn(p == 0 ? std::string("active_skill") : processes[p].name + "_skill");
  }
  c_first_skill_ = trace.column_count();
  for (const control::Skill& s : model_.library().skills()) {
    trace.AddColumn(s.name + "_E");
    trace.AddColumn(s.name + "_a");
    trace.AddColumn(s.name + "_Ea");
    trace.AddColumn(s.name + "_memory");  // m of eq. (6); "_m" is metres
  }
  c_first_resource_ = trace.column_count();
  for (const int r : recorded_resources_) {
    for (const char* suffix : {"_av", "_q", "_E", "_illumination", "_noise", "_range"}) {
      trace.AddColumn(model_.resources()[r].id + suffix);
    }
  }
  c_occluded_ = trace.column_count();
  for (const int r : camera_resources_) trace.AddColumn(model_.resources()[r].id + "_occluded");
  c_estimates_ = trace.column_count();
  for (const int r : camera_resources_) {
    for (const char* suffix : {"_est_x_m", "_est_y_m", "_est_z_m"}) {
      trace.AddColumn(model_.resources()[r].id + suffix);
    }
  }
  // the task's fused estimate of its target (control::TargetEstimate) and its 1-sigma per axis
  c_target_ = trace.AddColumn("target_x_m");
  trace.AddColumn("target_y_m");
  trace.AddColumn("target_z_m");
  trace.AddColumn("target_sigma_m");
  c_truth_ = trace.AddColumn("target_true_x_m");
  trace.AddColumn("target_true_y_m");
  trace.AddColumn("target_true_z_m");
  c_gripper_state_ = trace.AddColumn("gripper_state");
  c_force_ = trace.AddColumn("wrist_force_z_N");
  // where the held object sits in the hand, tcp frame E (control::HeldObjectEstimate)
  c_held_ = trace.AddColumn("held_E_x_m");
  trace.AddColumn("held_E_y_m");
}

void TaskRecorder::RecordEvents(double t_s, const control::TaskExecutive& executive,
                                const sim::PhysicsWorld& world, EventLog& events) {
  const control::petri::PetriNet& net = model_.net();
  const std::vector<int>& skill_of = model_.definition().skill_of_place();
  for (const auto& f : executive.fired()) {
    events.Add({t_s, "transition", f.name, f.from, f.to, kNoValue, kNoPoint, ""});
    ++counts_.transitions;
    const control::petri::Transition& tr = net.transitions()[f.transition];
    if (tr.optional_switch) ++counts_.switches;
    for (const control::petri::Arc& a : tr.outputs) {
      if (skill_of[a.place] >= 0 && model_.skill(skill_of[a.place]).controller->corrective()) {
        ++counts_.corrections;
      }
    }
  }
  std::set<std::string> waiting;
  for (const auto& d : executive.decisions()) {
    // a wait is logged once, as it begins, with the numbers that made it
    if (d.waiting) {
      waiting.insert(d.place);
      if (!waiting_.count(d.place)) {
        events.Add({t_s, "decision", "wait", d.place, "", kNoValue, kNoPoint,
                    control::decision::DescribeDecision(d)});
      }
    }
    if (!d.fires()) continue;
    const auto& c = d.candidates[d.chosen];
    events.Add({t_s, "decision", c.transition, d.place, c.target, c.utility, kNoPoint,
                control::decision::DescribeDecision(d)});
  }
  waiting_ = std::move(waiting);
  for (const std::string& note : executive.notes()) {
    events.Add({t_s, "note", "report", world.scene().node(object_node_).name, "", kNoValue,
                world.world_pose(object_node_).translation(), note});
  }
}

void TaskRecorder::RecordResources(const control::TaskExecutive& executive,
                                   const control::TaskObservation& observation,
                                   TraceRecorder& trace) const {
  const auto& utilities = executive.utilities();
  for (std::size_t k = 0; k < recorded_resources_.size(); ++k) {
    const int r = recorded_resources_[k];
    const std::string& id = model_.resources()[r].id;
    // a camera that is not rendering measured nothing: its columns stay empty, not stale
    if (control::IsCamera(model_.resources()[r].kind) && !observation.sightings[r].rendering) {
      continue;
    }
    const int col = c_first_resource_ + 6 * static_cast<int>(k);
    // the resource's eq. (5) as the first skill that uses it evaluated it
    bool found = false;
    for (const auto& u : utilities) {
      for (const auto& e : u.resources) {
        if (e.id != id) continue;
        trace.Set(col, e.available ? 1.0 : 0.0);
        if (std::isfinite(e.quality)) trace.Set(col + 1, e.quality);
        trace.Set(col + 2, e.efficiency);
        found = true;
        break;
      }
      if (found) break;
    }
    const auto it = executive.readings().find(id);
    if (it == executive.readings().end()) continue;
    int f = 3;
    for (const char* feature : {"illumination", "noise", "range"}) {
      const auto v = it->second.features.find(feature);
      if (v != it->second.features.end() && std::isfinite(v->second)) trace.Set(col + f, v->second);
      ++f;
    }
  }
}

void TaskRecorder::Record(double t_s, const control::TaskExecutive& executive,
                          const control::TaskObservation& observation,
                          const sim::PhysicsWorld& world, TraceRecorder& trace, EventLog& events) {
  RecordEvents(t_s, executive, world, events);
  for (std::size_t p = 0; p < model_.net().processes().size(); ++p) {
    trace.Set(c_first_process_ + static_cast<int>(p), executive.process_skill(static_cast<int>(p)));
  }
  const auto& utilities = executive.utilities();
  for (std::size_t s = 0; s < utilities.size(); ++s) {
    const int col = c_first_skill_ + 4 * static_cast<int>(s);
    trace.Set(col, utilities[s].efficiency);
    trace.Set(col + 1, utilities[s].affinity);
    trace.Set(col + 2, utilities[s].utility);
    trace.Set(col + 3, utilities[s].memory_factor);
  }
  RecordResources(executive, observation, trace);
  for (std::size_t k = 0; k < camera_resources_.size(); ++k) {
    const control::ObjectSighting& s = observation.sightings[camera_resources_[k]];
    if (!s.rendering) continue;
    trace.Set(c_occluded_ + static_cast<int>(k), s.occluded ? 1.0 : 0.0);
    for (int i = 0; i < 3; ++i) {
      if (std::isfinite(s.p_WO[i]))
        trace.Set(c_estimates_ + 3 * static_cast<int>(k) + i, s.p_WO[i]);
    }
  }
  const control::TargetEstimate& target = executive.belief().target;
  if (target.p_W().allFinite()) {
    for (int i = 0; i < 3; ++i) trace.Set(c_target_ + i, target.p_W()[i]);
    if (std::isfinite(target.variance_m2()))
      trace.Set(c_target_ + 3, std::sqrt(target.variance_m2()));
  }
  for (int i = 0; i < 3; ++i) {
    trace.Set(c_truth_ + i, world.world_pose(object_node_).translation()[i]);
  }
  trace.Set(c_gripper_state_, control::GripperStateName(executive.gripper().state()));
  trace.Set(c_force_, observation.f_W.z());
  if (executive.belief().held.holding()) {
    const Eigen::Vector3d p_E = executive.belief().held.p_E();
    trace.Set(c_held_, p_E.x());
    trace.Set(c_held_ + 1, p_E.y());
  }
  counts_.objects_placed = executive.objects_placed();
  counts_.placed_error_m = PlaceError(executive, world);
}

double TaskRecorder::PlaceError(const control::TaskExecutive& executive,
                                const sim::PhysicsWorld& world) const {
  // the task's object at B; each further object (T2) at its place: the nearest body that looks
  // like the task's object, as a judge who cannot tell two cans apart would take it
  const std::vector<Eigen::Vector3d>& places = executive.places();
  const sim::Scene& scene = world.scene();
  const Eigen::Vector3d& rgb = scene.node(object_node_).look.rgb;
  double worst = (world.world_pose(object_node_).translation() - places.front()).head<2>().norm();
  for (std::size_t k = 1; k < places.size(); ++k) {
    double nearest = 1e300;
    for (int n = 0; n < static_cast<int>(scene.nodes().size()); ++n) {
      const sim::SceneNode& node = scene.node(n);
      if (n == object_node_ || !node.body || node.look.rgb != rgb) continue;
      nearest = std::min(nearest, (world.world_pose(n).translation() - places[k]).head<2>().norm());
    }
    worst = std::max(worst, nearest);
  }
  return worst;
}

}  // namespace kitchensim::cli
