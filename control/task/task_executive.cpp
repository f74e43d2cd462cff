#include "control/task/task_executive.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kitchensim::control {
namespace {

bool IsPermit(const petri::PetriNet& net, int place) {
  for (const petri::Process& p : net.processes()) {
    if (p.permit == place) return true;
  }
  return false;
}

decision::DecisionOptions DecisionOptionsFor(const TaskPolicy& policy, const TaskSpec& spec) {
  decision::DecisionOptions o;
  o.hysteresis = spec.switch_hysteresis;
  o.policy = policy.decision;
  return o;
}

ResolvedRateOptions ArmOptions(const TaskRobotNames& robot) {
  ResolvedRateOptions o;
  o.position_gain = 4.0;
  o.orientation_gain = 4.0;
  o.max_linear_speed = robot.max_tcp_speed_mps;
  return o;
}

GripperOptions GripperOptionsFor(const TaskRobotNames& robot) {
  GripperOptions o;
  o.open_width = robot.gripper_open_width_m;
  return o;
}

}  // namespace

TaskExecutive::TaskExecutive(const TaskModel& model, const TaskPolicy& policy, std::uint64_t seed,
                             const std::vector<double>& memory)
    : model_(model),
      policy_(policy),
      random_(seed),
      state_(model.library()),
      decision_(model.net(), DecisionOptionsFor(policy, model.spec())),
      marking_(model.net().InitialMarking()),
      runs_(model.net().places().size()),
      arm_(model.kinematics(), model.robot().base_link, model.robot().tcp_link,
           ArmOptions(model.robot_names())),
      head_(model.kinematics(), model.robot().head_camera_link),
      gripper_(GripperOptionsFor(model.robot_names())) {
  belief_.p_W_search = model.spec().p_W_search;
  belief_.p_W_place = model.spec().p_W_place;
  belief_.places.push_back(belief_.p_W_place);
  for (std::size_t s = 0; s < memory.size() && s < model.library().skills().size(); ++s) {
    state_.SetMemoryFactor(s, memory[s]);
  }
}

std::string TaskExecutive::process_skill(int process) const {
  const petri::PetriNet& net = model_.net();
  for (int p = 0; p < static_cast<int>(marking_.size()); ++p) {
    if (marking_[p] > 0 && net.places()[p].process == process && !net.places()[p].skill.empty()) {
      return net.places()[p].skill;
    }
  }
  return "";
}

std::vector<double> TaskExecutive::memory_factors() const {
  std::vector<double> out;
  for (std::size_t s = 0; s < model_.library().skills().size(); ++s) {
    out.push_back(state_.memory_factor(s));
  }
  return out;
}

ExpectedObject TaskExecutive::expected_object() const {
  const std::vector<int>& skill_of = model_.definition().skill_of_place();
  for (const int p : model_.net().ActiveSkillPlaces(marking_)) {
    if (skill_of[p] < 0) continue;
    if (const auto e = model_.skill(skill_of[p]).controller->Expectation(belief_, model_))
      return *e;
  }
  const AssociationOptions& a = model_.definition().association();
  // the object in the hand moves with it
  if (belief_.carrying && gripper_.holding() && !hand_history_.empty()) {
    return {hand_history_.back().p_WE, a.hand_radius_m, std::nullopt};
  }
  if (belief_.target.p_W().allFinite()) {
    return {belief_.target.p_W(), a.target_radius_m, std::nullopt};
  }
  return {belief_.p_W_search, a.search_radius_m, std::nullopt};
}

std::vector<char> TaskExecutive::ReadResources() const {
  const TaskResources& resources = model_.resources();
  std::vector<char> read(resources.size(), started_ ? 0 : 1);
  if (!started_) return read;
  const petri::PetriNet& net = model_.net();
  const std::vector<int>& skill_of = model_.definition().skill_of_place();
  std::vector<char> places = decision_.ReadPlaces(marking_);
  for (const int p : net.ActiveSkillPlaces(marking_)) places[p] = 1;
  for (int p = 0; p < static_cast<int>(marking_.size()); ++p) {
    if (marking_[p] > 0 && skill_of[p] >= 0 && model_.skill(skill_of[p]).controller->observes()) {
      places[p] = 1;
    }
  }
  for (int p = 0; p < static_cast<int>(places.size()); ++p) {
    if (!places[p] || skill_of[p] < 0) continue;
    for (const int r : model_.skill(skill_of[p]).reads) read[r] = 1;
  }
  for (int t = 0; t < static_cast<int>(net.transitions().size()); ++t) {
    const auto& condition = model_.definition().transition(t).condition;
    if (!condition || !net.IsTokenEnabled(marking_, t)) continue;
    for (const int r : condition->resources()) read[r] = 1;
  }
  return read;
}

TickContext TaskExecutive::Context(const TaskObservation& o, double dt) {
  TickContext tick{model_, o, belief_, gripper_, state_.utilities(), dt};
  tick.X_WE = o.X_WB * model_.kinematics().FramePose(o.q, model_.robot().tcp_link);
  tick.p_WH =
      (o.X_WB * model_.kinematics().FramePose(o.q, model_.robot().head_camera_link)).translation();
  return tick;
}

// --- readings: eq. (5)'s availability and the rule bases' features per resource -------------

void TaskExecutive::BuildReadings(const TaskObservation& o) {
  readings_.clear();
  const TaskResources& resources = model_.resources();
  const HearingOptions& hearing = model_.definition().hearing();
  for (int r = 0; r < resources.size(); ++r) {
    const TaskResource& resource = resources[r];
    ResourceReading reading;
    switch (resource.kind) {
      case ResourceKind::kCamera:
      case ResourceKind::kStereoCamera: {
        const ObjectSighting& s = o.sightings.at(r);
        reading.link_up = s.link_up;
        reading.fresh = s.estimate.features.fresh;
        reading.features["illumination"] = s.estimate.features.illumination;
        reading.features["noise"] = s.estimate.features.noise_m;
        reading.features["range"] = s.estimate.features.range_normalized;
        break;
      }
      case ResourceKind::kMicrophoneArray:
        // judged by the newest sound's SNR and peak sharpness; fresh while it is acted on
        reading.link_up = o.microphones_up;
        if (belief_.sound) {
          reading.fresh = o.time_s - belief_.sound->time_s < hearing.memory_s;
          reading.features["snr_db"] = belief_.sound->snr_db;
          reading.features["peak_sharpness"] = belief_.sound->peak_sharpness;
        }
        break;
      case ResourceKind::kForceTorque:
        // the reading against the sensor's noise and its range
        reading.link_up = o.force_torque_up;
        reading.fresh = o.force_torque_up;
        reading.features["snr"] =
            20.0 * std::log10(std::max(o.f_W.norm(), resource.noise_N) / resource.noise_N);
        reading.features["saturation"] =
            std::min(1.0, o.f_W.cwiseAbs().maxCoeff() / resource.range_N);
        break;
      case ResourceKind::kGripper:
      case ResourceKind::kArm:
        reading.link_up = true;
        reading.fresh = true;
        break;
    }
    readings_[resource.id] = reading;
  }
}

// where the held object sits in the hand: the target the grasp closed on, then the pads
void TaskExecutive::FeelHeldObject(const TaskObservation& o, const Eigen::Isometry3d& X_WE) {
  if (!gripper_.holding()) {
    belief_.held.Reset();
    return;
  }
  if (!belief_.held.holding()) {
    belief_.held.Begin(X_WE, belief_.target.p_W(), std::sqrt(belief_.target.variance_m2()));
  }
  if (o.p_W_pressure) belief_.held.AddPressure(X_WE, *o.p_W_pressure, o.pressure_accuracy_m);
}

// --- hearing: foreign sounds are events, the robot's own contacts are not --------------------

void TaskExecutive::RecordHand(const TaskObservation& o, const Eigen::Vector3d& p_WE) {
  const std::vector<int>& skill_of = model_.definition().skill_of_place();
  bool touching = false;
  for (int p = 0; p < static_cast<int>(marking_.size()); ++p) {
    if (marking_[p] > 0 && model_.net().places()[p].process == 0 && skill_of[p] >= 0) {
      touching = model_.skill(skill_of[p]).controller->hand_in_contact();
      break;
    }
  }
  // an open hand whose pad feels a contact touches something too (an approach landing a finger
  // on the object): what it hits there is the robot's own sound
  const GripperState gripper = gripper_.state();
  const bool open_hand = gripper != GripperState::kClosing && gripper != GripperState::kHolding;
  if (open_hand && o.pad_touch_N >= gripper_.options().contact_force) touching = true;
  hand_history_.push_back({o.time_s, p_WE, touching});
  while (hand_history_.size() > 1 &&
         hand_history_.front().time_s < o.time_s - model_.definition().hearing().hand_history_s) {
    hand_history_.pop_front();
  }
}

const TaskExecutive::HandSample& TaskExecutive::HandAt(double time_s) const {
  for (auto it = hand_history_.rbegin(); it != hand_history_.rend(); ++it) {
    if (it->time_s <= time_s) return *it;
  }
  return hand_history_.front();
}

bool TaskExecutive::OwnContact(const HeardSound& sound) const {
  const HearingOptions& h = model_.definition().hearing();
  // a sound from the direction of the hand while the hand grasped or put down is the robot's
  // own doing (an efference copy), judged by where the hand was at the sound's onset
  const HandSample& then = HandAt(sound.time_s);
  const Eigen::Vector3d to_hand = (then.p_WE - sound.p_WM).normalized();
  const double angle_deg = std::acos(std::clamp(to_hand.dot(sound.u_W), -1.0, 1.0)) * 180.0 / M_PI;
  // ...unless the hand has lost what it carried since (not let it go at the place): then the
  // sound is likely the object landing (a fall soon after the grasp rings into the same sound
  // event)
  const bool dropped = belief_.carrying && !gripper_.holding() && !belief_.released;
  // (a sound whose direction is too blunt to tell is taken for the contact it coincides with)
  const bool blunt = sound.peak_sharpness < h.blunt_sharpness;
  const bool put_down = sound.time_s > belief_.last_contact_s - h.contact_before_s &&
                        sound.time_s < belief_.last_contact_s + h.contact_after_s;
  // a contact that begins within a tick is felt at the pads by the next one
  bool felt_next = false;
  for (const HandSample& s : hand_history_) {
    if (s.time_s > sound.time_s) {
      felt_next = s.touching;
      break;
    }
  }
  const bool touching = then.touching || felt_next || put_down;
  const double match_deg =
      h.match_deg * (1.0 + std::max(0.0, h.sharp_peak - sound.peak_sharpness) / h.sharp_peak);
  return touching && !dropped && (blunt || angle_deg < match_deg);
}

void TaskExecutive::Hear(const TaskObservation& o) {
  belief_.sound_this_tick = false;
  belief_.sound_refined = false;
  for (const HeardSound& sound : o.sounds) {
    const bool known_own =
        std::find(own_sounds_.begin(), own_sounds_.end(), sound.id) != own_sounds_.end();
    // the final report of the sound acted on: its class from the whole event
    if (sound.id >= 0 && belief_.sound && belief_.sound->id == sound.id) {
      belief_.sound_refined = belief_.sound->sound_class != sound.sound_class;
      belief_.sound->sound_class = sound.sound_class;
      belief_.sound->confidence = sound.confidence;
      belief_.sound->final = sound.final;
      continue;
    }
    if (known_own || OwnContact(sound)) {
      if (!known_own) {
        belief_.notes.push_back("own contact heard (" + sound.sound_class + "), ignored");
        if (sound.id >= 0) own_sounds_.push_back(sound.id);
      }
      continue;
    }
    belief_.sound_this_tick = true;
    belief_.sound = sound;
  }
}

// --- guards -------------------------------------------------------------------------------------

int TaskExecutive::FirstTaskInput(int transition) const {
  for (const petri::Arc& a : model_.net().transitions()[transition].inputs) {
    if (!IsPermit(model_.net(), a.place)) return a.place;
  }
  return -1;
}

bool TaskExecutive::GuardHolds(int t, const TickContext& tick,
                               const std::vector<char>& leaves) const {
  const petri::Transition& tr = model_.net().transitions()[t];
  switch (tr.guard.kind) {
    case petri::GuardKind::kAlways:
      return true;
    case petri::GuardKind::kLeave:
      return std::any_of(tr.inputs.begin(), tr.inputs.end(),
                         [&](const petri::Arc& a) { return leaves[a.place] != 0; });
    case petri::GuardKind::kEvent:
      switch (model_.definition().transition(t).event) {
        case TaskEvent::kSound:
          return tick.belief.sound_this_tick;
        case TaskEvent::kSoundRefined:
          return tick.belief.sound_refined;
      }
      return false;
    case petri::GuardKind::kCondition: {
      const int place = FirstTaskInput(t);
      return model_.definition().transition(t).condition->Holds(tick, runs_[place].context);
    }
  }
  return false;
}

petri::NetSignals TaskExecutive::Guards(const TickContext& tick) {
  const petri::PetriNet& net = model_.net();
  const std::vector<int>& skill_of = model_.definition().skill_of_place();
  // the leave condition of every marked skill
  std::vector<char> leaves(marking_.size(), 0);
  for (int p = 0; p < static_cast<int>(marking_.size()); ++p) {
    if (marking_[p] > 0 && skill_of[p] >= 0) {
      leaves[p] = model_.skill(skill_of[p]).leave->Holds(tick, runs_[p].context) ? 1 : 0;
    }
  }
  petri::NetSignals signals;
  signals.guard_holds.assign(net.transitions().size(), 0);
  for (int t = 0; t < static_cast<int>(net.transitions().size()); ++t) {
    if (net.IsTokenEnabled(marking_, t)) signals.guard_holds[t] = GuardHolds(t, tick, leaves);
  }
  return signals;
}

// --- policies -----------------------------------------------------------------------------------

std::vector<decision::PlaceScore> TaskExecutive::PolicyScores(
    const std::vector<decision::PlaceScore>& scores, double time_s) {
  std::vector<decision::PlaceScore> out = scores;
  const std::vector<int>& skill_of = model_.definition().skill_of_place();
  // a fixed-sensor baseline rules out the skills that cannot work without the sensors it
  // ignores: those with a column of eq. (7) whose resources it ignores all
  const auto& ignored = policy_.ignored_resources;
  for (int p = 0; p < static_cast<int>(out.size()) && !ignored.empty(); ++p) {
    if (skill_of[p] < 0) continue;
    for (const ResourceColumn& column : model_.library().skills()[skill_of[p]].resources) {
      const bool all_ignored =
          std::all_of(column.cooperative.begin(), column.cooperative.end(), [&](const auto& r) {
            return std::find(ignored.begin(), ignored.end(), model_.resources().IndexOf(r.id)) !=
                   ignored.end();
          });
      if (all_ignored) out[p].excluded = true;
    }
  }
  if (!policy_.random) return out;
  // the random baseline: skills that rely on a camera get uniform random utilities
  if (time_s - random_drawn_s_ >= policy_.random_period_s) {
    random_scores_.resize(out.size());
    for (double& v : random_scores_) v = random_.Uniform(0.0, 1.0);
    random_drawn_s_ = time_s;
  }
  for (int p = 0; p < static_cast<int>(out.size()); ++p) {
    if (skill_of[p] >= 0 && model_.skill(skill_of[p]).camera >= 0) {
      out[p].efficiency = random_scores_[p];
      out[p].affinity = 1.0;
    }
  }
  return out;
}

// --- fire ---------------------------------------------------------------------------------------

void TaskExecutive::Enter(int place, TickContext& tick) {
  PlaceRun& run = runs_[place];
  const int skill = model_.definition().skill_of_place()[place];
  run.context = PlaceContext{place, skill, tick.time_s(), tick.p_WE()};
  run.motion.reset();
  run.active_s = 0.0;
  if (skill < 0) return;
  // a skill that holds the hand holds it where it is now, not where an earlier skill left it
  belief_.X_WE_hold = tick.X_WE;
  run.motion = model_.skill(skill).controller->Start(tick, run.context);
  for (const SkillCommand& command : model_.library().skills()[skill].commands) {
    if (command.verb == "open") gripper_.Open();
    if (command.verb == "close") gripper_.Close();
  }
}

void TaskExecutive::FireAll(const std::vector<int>& transitions, TickContext& tick) {
  const petri::PetriNet& net = model_.net();
  const std::vector<int>& skill_of = model_.definition().skill_of_place();
  for (const int t : transitions) {
    const petri::Transition& tr = net.transitions()[t];
    Fired f{t, tr.name, "", ""};
    // the memory factor (sec. 3.2): a run that reached its goal raises it, a run left before
    // its goal, for whatever cause, lowers it
    for (const petri::Arc& a : tr.inputs) {
      if (IsPermit(net, a.place)) {
        // a preemption: the preempted process's running skills are left before their goal
        const bool taken = std::none_of(tr.outputs.begin(), tr.outputs.end(),
                                        [&](const petri::Arc& o) { return o.place == a.place; });
        for (int p = 0; taken && p < static_cast<int>(marking_.size()); ++p) {
          if (marking_[p] > 0 && skill_of[p] >= 0 &&
              net.places()[p].process == net.places()[a.place].process) {
            state_.OnAbort(skill_of[p]);
          }
        }
        continue;
      }
      f.from += (f.from.empty() ? "" : "+") + net.places()[a.place].name;
      const int s = skill_of[a.place];
      if (s < 0) continue;
      if (tr.completes) {
        state_.OnSuccess(s);
      } else {
        state_.OnAbort(s);
      }
    }
    net.Fire(marking_, t);
    for (const petri::Arc& a : tr.outputs) {
      if (IsPermit(net, a.place)) continue;
      f.to += (f.to.empty() ? "" : "+") + net.places()[a.place].name;
      Enter(a.place, tick);
    }
    for (const auto& effect : model_.definition().transition(t).effects) effect->Apply(tick);
    fired_.push_back(f);
  }
}

bool TaskExecutive::IsGoalFinal(const TickContext& tick) const {
  const petri::PetriNet& net = model_.net();
  const int goal = net.processes().front().goal;
  if (marking_[goal] == 0) return false;
  const std::vector<char> no_leaves(marking_.size(), 0);
  for (int t = 0; t < static_cast<int>(net.transitions().size()); ++t) {
    if (FirstTaskInput(t) != goal || !net.IsTokenEnabled(marking_, t)) continue;
    if (GuardHolds(t, tick, no_leaves)) return false;
  }
  return true;
}

// A skill held longer than its timeout (counting only while its process ran) ends the task.
void TaskExecutive::CheckTimeouts(double dt) {
  const petri::PetriNet& net = model_.net();
  const std::vector<int>& skill_of = model_.definition().skill_of_place();
  for (int p = 0; p < static_cast<int>(marking_.size()); ++p) {
    if (marking_[p] == 0 || skill_of[p] < 0 || net.IsSuspended(marking_, net.places()[p].process)) {
      continue;
    }
    runs_[p].active_s += dt;
    const Skill& skill = model_.library().skills()[skill_of[p]];
    if (failure_.empty() && skill.timeout_s && runs_[p].active_s > *skill.timeout_s) {
      failure_ = "timeout in " + skill.name;
      state_.OnAbort(skill_of[p]);
    }
  }
}

// --- the tick -----------------------------------------------------------------------------------

TaskCommand TaskExecutive::Tick(const TaskObservation& o, double dt) {
  fired_.clear();
  decisions_.clear();
  belief_.notes.clear();
  TickContext tick = Context(o, dt);
  if (!started_) {
    // the arm holds where it starts until a skill moves it; the initially marked skills start
    // with the episode (t = 0)
    belief_.X_WE_hold = tick.X_WE;
    belief_.p_W_look = belief_.p_W_search;
    for (int p = 0; p < static_cast<int>(marking_.size()); ++p) {
      if (marking_[p] == 0) continue;
      Enter(p, tick);
      runs_[p].context.entered_s = 0.0;
    }
    started_ = true;
  }
  BuildReadings(o);
  RecordHand(o, tick.p_WE());
  FeelHeldObject(o, tick.X_WE);
  const std::vector<SkillUtility>& utilities = state_.Evaluate(readings_);
  Hear(o);
  for (PlaceRun& run : runs_) {
    if (run.motion && marking_[run.context.place] > 0) run.motion->Observe(tick, run.context);
  }
  const petri::NetSignals signals = Guards(tick);
  const auto scores = PolicyScores(
      decision::ScorePlaces(model_.definition().skill_of_place(), utilities), o.time_s);
  const decision::DecisionStep step = decision_.Decide(marking_, signals, scores, o.time_s);
  decisions_ = step.records;
  FireAll(step.fire, tick);
  decision_.OnFired(step.fire, o.time_s);
  const double motion_start_s = motion_clock_ ? motion_clock_() : 0.0;
  const TaskCommand command = Move(tick);
  if (motion_clock_) *motion_s_ += motion_clock_() - motion_start_s;
  done_ = IsGoalFinal(tick);
  CheckTimeouts(dt);
  return command;
}

TaskCommand TaskExecutive::Move(TickContext& tick) {
  const TaskObservation& o = tick.observation;
  const KinematicModel& kinematics = model_.kinematics();
  const Eigen::Isometry3d X_BW = o.X_WB.inverse();
  const Eigen::Vector3d p_WE = tick.p_WE();
  TaskCommand cmd;
  cmd.q = o.q;
  cmd.v = Eigen::VectorXd::Zero(o.q.size());

  // the process that moves: the highest-priority one not suspended whose skill moves
  MotionCommand motion;
  motion.X_WD = belief_.X_WE_hold;
  const std::vector<int>& skill_of = model_.definition().skill_of_place();
  for (const int p : model_.net().ActiveSkillPlaces(marking_)) {
    if (skill_of[p] < 0 || !runs_[p].motion || !model_.skill(skill_of[p]).controller->moves()) {
      continue;
    }
    motion = runs_[p].motion->Step(tick, runs_[p].context);
    break;
  }
  if (motion.look_at) belief_.p_W_look = *motion.look_at;

  // arm: a carrot on the line to the set-point keeps the tcp at the commanded speed
  Eigen::Isometry3d X_WC = motion.X_WD;
  const Eigen::Vector3d e = motion.X_WD.translation() - p_WE;
  const double max_step =
      model_.robot_names().max_tcp_speed_mps * motion.speed_fraction / motion.position_gain;
  if (e.norm() > max_step) X_WC.translation() = p_WE + e * (max_step / e.norm());
  arm_.set_gains(motion.position_gain, motion.orientation_gain);
  const Eigen::VectorXd qdot_arm = arm_.Step(o.q, X_BW * X_WC, Vector6d::Zero(), tick.dt);
  head_.set_rate_gain(motion.head_gain > 0.0 ? motion.head_gain : model_.robot_names().head_gain);
  // from the last solution: the point looked at moves little between ticks (one forward pass
  // to confirm it, where starting from the head's joints takes three or four iterations)
  Eigen::VectorXd q_look = o.q;
  if (look_q_.size() == o.q.size()) {
    for (const int i : head_.chain().position_indices) q_look[i] = look_q_[i];
  }
  const LookAtResult look = head_.PointAt(q_look, X_BW * belief_.p_W_look);
  look_q_ = look.q;
  const Eigen::VectorXd qdot_head = head_.Rate(o.q, look.q);
  cmd.v = qdot_arm + qdot_head;
  cmd.q = kinematics.ClampToLimits(o.q + cmd.v * tick.dt);

  // gripper
  const GripperCommand gc =
      gripper_.Update(GripperReading{o.time_s, o.gripper_width_m, o.pad_force_N});
  cmd.gripper_width_m = gc.target_width;
  cmd.gripper_force_N = gc.max_force;
  cmd.gripper_speed_mps = gc.max_speed;
  return cmd;
}

}  // namespace kitchensim::control
