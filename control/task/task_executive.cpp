#include "control/task/task_executive.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "common/input_error.h"

namespace kitchensim::control {
namespace {

constexpr double kNaN = perception::VisualEstimate::kNaN;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
// How far above the grasp height the tcp must be for the fingers to clear the object's top:
// the pads reach 15 mm below the tcp, the case study's objects (a 12.2 cm can grasped 8.7 cm
// up) stand 3.5 cm above it, and 1 cm is margin.
constexpr double kFingersClearAboveGrasp_m = 0.06;
// Audio-visual consistency holds only on a sighting that stays put over this many stereo frames
// in a row (0.2 s at 10 Hz): one frame of a can half hidden by an occluder sliding in was
// matched 6 cm off the can's place, outside the "the task's object did not fall" guard, and
// fired T2 on the task's own can (ranking sweep, episode 56).
constexpr int kConsistentFrames = 3;
// ... within this distance of the first of them [m]: well above the stereo estimate's frame to
// frame spread at the counter (about 1 mm), well below an occlusion's jump
constexpr double kConsistentSpread_m = 0.02;

// The hybrid-motion controllers the executive knows (assets/skills name them).
const std::set<std::string>& KnownControllers() {
  static const std::set<std::string> kNames = {"look_for_object",
                                               "cartesian_servo",
                                               "vertical_correction",
                                               "lateral_correction",
                                               "grasp",
                                               "transport",
                                               "guarded_move",
                                               "place_blind",
                                               "retreat",
                                               "hold",
                                               "head_look_at",
                                               "head_scan",
                                               "report",
                                               "touch_probe"};
  return kNames;
}

double Param(const std::map<std::string, double>& m, const std::string& key, double fallback) {
  const auto it = m.find(key);
  return it == m.end() ? fallback : it->second;
}

double SetPoint(const HybridMotion& hm, const std::string& key, double fallback) {
  const auto it = hm.set_points.find(key);
  return it == hm.set_points.end() || it->second.empty() ? fallback : it->second.front();
}

bool IsFinite(const Eigen::Vector3d& p) { return p.allFinite(); }

// The top-down grasp orientation: the approach axis (tcp z) points down, the fingers close
// along world y.
Eigen::Matrix3d GraspRotation() {
  Eigen::Matrix3d R;
  R << -1, 0, 0, 0, 1, 0, 0, 0, -1;
  return R;
}

}  // namespace

std::optional<TaskPolicy> TaskPolicyFromName(const std::string& name) {
  if (name == "global") return TaskPolicy::kGlobal;
  if (name == "local") return TaskPolicy::kLocal;
  if (name == "head-only") return TaskPolicy::kHeadOnly;
  if (name == "hand-only") return TaskPolicy::kHandOnly;
  if (name == "random") return TaskPolicy::kRandom;
  return std::nullopt;
}

const char* TaskPolicyName(TaskPolicy policy) {
  switch (policy) {
    case TaskPolicy::kGlobal:
      return "global";
    case TaskPolicy::kLocal:
      return "local";
    case TaskPolicy::kHeadOnly:
      return "head-only";
    case TaskPolicy::kHandOnly:
      return "hand-only";
    case TaskPolicy::kRandom:
      return "random";
  }
  return "?";
}

namespace {
decision::DecisionOptions DecisionOptionsFor(TaskPolicy policy, const TaskSpec& spec) {
  decision::DecisionOptions o;
  o.hysteresis = spec.switch_hysteresis;
  o.policy = policy == TaskPolicy::kGlobal ? decision::DecisionPolicy::kGlobal
                                           : decision::DecisionPolicy::kLocal;
  return o;
}

ResolvedRateOptions ArmOptions() {
  ResolvedRateOptions o;
  o.position_gain = 4.0;
  o.orientation_gain = 4.0;
  o.max_linear_speed = 0.3;
  return o;
}
}  // namespace

TaskExecutive::TaskExecutive(const petri::PetriNet& net, const SkillLibrary& library,
                             const KinematicModel& model, TaskSpec spec, TaskPolicy policy,
                             std::uint64_t seed)
    : net_(net),
      library_(library),
      model_(model),
      spec_(std::move(spec)),
      policy_(policy),
      random_(seed),
      state_(library),
      skill_of_place_(decision::BindSkills(net, library)),
      decision_(net, DecisionOptionsFor(policy, spec_)),
      marking_(net.InitialMarking()),
      base_link_(model.LinkIndex(model.links().front().name)),
      tcp_link_(model.LinkIndex("tcp")),
      head_camera_link_(model.LinkIndex("head_left")),
      arm_(model, base_link_, tcp_link_, ArmOptions()),
      head_(model, head_camera_link_),
      entered_s_(net.places().size(), 0.0) {
  places_.push_back(spec_.p_W_place);
  for (const Skill& skill : library_.skills()) {
    if (!KnownControllers().count(skill.hybrid_motion.controller)) {
      std::string known;
      for (const std::string& n : KnownControllers()) known += (known.empty() ? "" : ", ") + n;
      throw InputError(
          skill.file, skill.line, "hybrid_motion.controller",
          "expected one of " + known + ", found '" + skill.hybrid_motion.controller + "'");
    }
  }
}

std::string TaskExecutive::main_skill() const {
  for (int p = 0; p < static_cast<int>(marking_.size()); ++p) {
    if (marking_[p] > 0 && net_.places()[p].process == 0 && !net_.places()[p].skill.empty()) {
      return net_.places()[p].skill;
    }
  }
  return "";
}

std::string TaskExecutive::listener_skill() const {
  for (int p = 0; p < static_cast<int>(marking_.size()); ++p) {
    if (marking_[p] > 0 && net_.places()[p].process == 1) return net_.places()[p].skill;
  }
  return "";
}

bool TaskExecutive::done() const {
  const int goal = net_.processes().front().goal;
  return marking_[goal] > 0 && pending_.empty();
}

ExpectedObject TaskExecutive::expected_object() const {
  for (const int p : net_.ActiveSkillPlaces(marking_)) {
    const int s = skill_of_place_[p];
    if (s < 0 || net_.places()[p].process != 1) continue;
    const std::string& c = library_.skills()[s].hybrid_motion.controller;
    // searching after a sound: whatever lies where the head looks
    if (c == "head_look_at" || c == "head_scan") return {p_W_look_, kInfinity};
  }
  // the object in the hand moves with it
  if (carrying_ && gripper_.holding() && !hand_history_.empty()) {
    return {hand_history_.back().p_WE, 0.15};
  }
  if (IsFinite(p_W_target_)) return {p_W_target_, 0.15};
  return {spec_.p_W_search, 0.3};
}

bool TaskExecutive::camera_occluded(const std::string& resource) const {
  const auto it = readings_.find(resource + "_occluded");
  return it != readings_.end() && it->second.fresh;
}

void TaskExecutive::BuildReadings(const TaskObservation& o) {
  readings_.clear();
  auto camera = [&](const std::string& id, const ObjectSighting& s) {
    ResourceReading r;
    r.link_up = s.link_up;
    r.fresh = s.estimate.features.fresh;
    r.features["illumination"] = s.estimate.features.illumination;
    r.features["noise"] = s.estimate.features.noise_m;
    r.features["range"] = s.estimate.features.range_normalized;
    readings_[id] = r;
    // occlusion evidence: the camera works and has seen the object, but not in its last frames
    ResourceReading occluded;
    occluded.fresh = s.link_up && s.seen && s.expected_in_view && s.missed_frames >= 2 &&
                     !(s.last_range_normalized < 0.0);
    readings_[id + "_occluded"] = occluded;
  };
  camera("head_stereo_camera", o.head_stereo);
  camera("palm_camera", o.palm);
  readings_["arm"] = {true, true, {}};
  readings_["gripper"] = {true, true, {}};
  // the microphones are judged by the newest sound's SNR and peak sharpness; they stay fresh
  // while the sound is recent (2 s), which is how long the listener acts on it
  ResourceReading mics;
  mics.link_up = o.microphones_up;
  if (last_sound_) {
    mics.fresh = o.time_s - last_sound_->time_s < 2.0;
    mics.features["snr_db"] = last_sound_->snr_db;
    mics.features["peak_sharpness"] = last_sound_->peak_sharpness;
  }
  readings_["microphone_array"] = mics;
  // force-torque: the reading against the sensor's noise (0.2 N) and its range (200 N)
  ResourceReading ft;
  ft.link_up = o.force_torque_up;
  ft.fresh = o.force_torque_up;
  ft.features["snr"] = 20.0 * std::log10(std::max(o.f_W.norm(), 0.2) / 0.2);
  ft.features["saturation"] = std::min(1.0, o.f_W.cwiseAbs().maxCoeff() / 200.0);
  readings_["wrist_force_torque"] = ft;
}

const ObjectSighting* TaskExecutive::SightingOf(const Skill& skill,
                                                const TaskObservation& o) const {
  for (const ResourceColumn& column : skill.resources) {
    for (const SkillResource& r : column.cooperative) {
      if (r.id == "palm_camera") return &o.palm;
      if (r.id == "head_stereo_camera") return &o.head_stereo;
    }
  }
  // a skill that does not localise but watches a camera (a corrective move) activates it
  for (const SkillCommand& command : skill.commands) {
    if (command.verb != "activate") continue;
    if (command.resource == "palm_camera") return &o.palm;
    if (command.resource == "head_stereo_camera") return &o.head_stereo;
  }
  return nullptr;
}

Eigen::Isometry3d TaskExecutive::GraspPose(const Eigen::Vector3d& p_WO) const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = GraspRotation();
  X.translation() = Eigen::Vector3d(p_WO.x(), p_WO.y(), spec_.surface_z_m + spec_.grasp_height_m);
  return X;
}

bool TaskExecutive::LeaveHolds(int place, const TaskObservation& o) const {
  const int s = skill_of_place_[place];
  if (s < 0) return false;
  const Skill& skill = library_.skills()[s];
  const LeaveCondition& lc = skill.leave_condition;
  const double held_s = o.time_s - entered_s_[place];
  const Eigen::Vector3d p_WE = (o.X_WB * model_.FramePose(o.q, tcp_link_)).translation();
  if (lc.condition == "object_localised") {
    const ObjectSighting* s_ = SightingOf(skill, o);
    return s_ && s_->estimate.features.fresh && IsFinite(s_->p_WO) && held_s > 0.2;
  }
  if (lc.condition == "object_touched") return touch_ && touch_->found();
  if (lc.condition == "target_reached") {
    if (!IsFinite(p_W_target_)) return false;
    const double tol = Param(lc.parameters, "tolerance_m", 0.01);
    return (p_WE - GraspPose(p_W_target_).translation()).norm() < tol;
  }
  if (lc.condition == "occlusion_cleared") {
    const ObjectSighting* s_ = SightingOf(skill, o);
    const bool sees = s_ && s_->estimate.features.fresh;
    // (a correction point the arm cannot reach ends the move after timeout_s: the approach
    // decides again from where the hand is)
    return held_s > 0.3 && (sees || (p_WE - p_W_correction_).norm() < 0.01 ||
                            held_s > Param(lc.parameters, "timeout_s", 3.0));
  }
  if (lc.condition == "holding") return gripper_.holding() && held_s > 0.4;
  if (lc.condition == "at_place") {
    if (!gripper_.holding()) return false;
    const Eigen::Vector3d above(spec_.p_W_place.x(), spec_.p_W_place.y(),
                                spec_.surface_z_m + spec_.carry_height_m);
    return (p_WE - above).norm() < Param(lc.parameters, "tolerance_m", 0.01);
  }
  if (lc.condition == "contact_established" || lc.condition == "released") {
    return released_ && gripper_.state() == GripperState::kOpen;
  }
  if (lc.condition == "retreated") {
    return p_WE.z() > spec_.surface_z_m + spec_.carry_height_m - 0.01 && held_s > 0.3;
  }
  if (lc.condition == "reported") return held_s > Param(lc.parameters, "duration_s", 1.0);
  if (lc.condition == "search_finished") {
    return held_s > Param(lc.parameters, "timeout_s", 3.0);
  }
  return false;
}

double TaskExecutive::MatchToleranceDeg(const HeardSound& sound) const {
  // a blunt direction peak (low peak sharpness) leaves the direction uncertain: up to twice the
  // nominal match
  const double blunt = std::max(0.0, 0.5 - sound.peak_sharpness) / 0.5;
  return spec_.sound_match_deg * (1.0 + blunt);
}

void TaskExecutive::RecordHand(const TaskObservation& o) {
  const std::string skill = main_skill();
  HandSample h;
  h.time_s = o.time_s;
  h.p_WE = (o.X_WB * model_.FramePose(o.q, tcp_link_)).translation();
  h.touching = skill == "grasp_tactile" || skill == "retreat" || skill == "localise_touch";
  hand_history_.push_back(h);
  // a sound ends at most 1.5 s plus a hangover after its onset
  while (hand_history_.size() > 1 && hand_history_.front().time_s < o.time_s - 3.0) {
    hand_history_.pop_front();
  }
}

const TaskExecutive::HandSample& TaskExecutive::HandAt(double time_s) const {
  for (auto it = hand_history_.rbegin(); it != hand_history_.rend(); ++it) {
    if (it->time_s <= time_s) return *it;
  }
  return hand_history_.front();
}

petri::NetSignals TaskExecutive::Signals(const TaskObservation& o) {
  petri::NetSignals signals;
  for (const HeardSound& sound : o.sounds) {
    // the robot's own contacts ring too: a sound from the direction of the hand while the hand
    // grasped or put down is the robot's own doing (an efference copy), not an event. A sound is
    // delivered when it has ended, up to 1.5 s after its onset: the hand is judged as it was at
    // the onset.
    const HandSample& then = HandAt(sound.time_s);
    const Eigen::Vector3d to_hand = (then.p_WE - sound.p_WM).normalized();
    const double angle_deg =
        std::acos(std::clamp(to_hand.dot(sound.u_W), -1.0, 1.0)) * 180.0 / M_PI;
    // ...unless the hand has lost what it carried since: then the sound is likely the object
    // landing (a fall soon after the grasp rings into the same sound event)
    const bool dropped = carrying_ && !gripper_.holding();
    // (a sound whose direction is too blunt to tell is taken for the contact it coincides with)
    const bool blunt = sound.peak_sharpness < 0.2;
    // the put-down's contact is detected a little after the object meets the surface
    const bool put_down =
        sound.time_s > last_contact_s_ - 0.3 && sound.time_s < last_contact_s_ + 0.5;
    const bool touching = then.touching || put_down;
    if (touching && !dropped && (blunt || angle_deg < MatchToleranceDeg(sound))) {
      notes_.push_back("own contact heard (" + sound.sound_class + "), ignored");
      continue;
    }
    signals.events.insert("sound");
    last_sound_ = sound;
  }
  if (readings_["head_stereo_camera_occluded"].fresh) {
    signals.conditions.insert("stereo_camera_occluded");
  }
  if (readings_["palm_camera_occluded"].fresh) signals.conditions.insert("palm_camera_occluded");
  if (last_sound_ && o.time_s - last_sound_->time_s < 2.0) {
    if (last_sound_->sound_class == "impact") signals.conditions.insert("object_fell");
    if (last_sound_->sound_class == "alarm") signals.conditions.insert("alarm_ringing");
    if (last_sound_->sound_class == "unknown") signals.conditions.insert("unknown_sound");
  }
  // audio-visual consistency after a search (sec. 5.2): the stereo camera's sighting against
  // the sound's direction, the gripper's state and the reach of the arm
  const int search = net_.PlaceIndex("search");
  if (search >= 0 && marking_[search] > 0 && last_sound_ && o.time_s - entered_s_[search] > 1.0) {
    const ObjectSighting& s = o.head_stereo;
    const bool sighted = s.estimate.features.fresh && IsFinite(s.p_WO);
    bool consistent = false;
    if (sighted) {
      // a widened search (T3) accepts twice the angle
      const double tolerance_deg =
          MatchToleranceDeg(*last_sound_) * (widened_searches_ > 0 ? 2.0 : 1.0);
      const Eigen::Vector3d d = (s.p_WO - last_sound_->p_WM).normalized();
      const double angle_deg =
          std::acos(std::clamp(d.dot(last_sound_->u_W), -1.0, 1.0)) * 180 / M_PI;
      consistent = angle_deg < tolerance_deg;
    }
    // the task's object still where it was seen last did not fall, nor did an object the robot
    // put down, nor one it already knows fell
    // (compared on the support's plane: the palm camera's estimate is of the object's top, the
    // stereo camera's of its centre)
    auto near = [&](const Eigen::Vector3d& p) { return (s.p_WO - p).head<2>().norm() < 0.06; };
    if (sighted && !carrying_ && IsFinite(p_W_target_) && near(p_W_target_)) consistent = false;
    for (int k = 0; k < objects_placed_ && k < static_cast<int>(places_.size()); ++k) {
      if (sighted && near(places_[k])) consistent = false;
    }
    for (const Eigen::Vector3d& p : pending_) {
      if (sighted && near(p)) consistent = false;
    }
    // the object in the hand is seen where the tcp is: while it is held it explains no fall
    const Eigen::Vector3d p_WE = (o.X_WB * model_.FramePose(o.q, tcp_link_)).translation();
    if (sighted && gripper_.holding() && (s.p_WO - p_WE).norm() < 0.1) consistent = false;
    // count the frames in a row with a consistent sighting in one place
    if (s.last_detection_s != fall_sighting_.frame_s) {
      fall_sighting_.frame_s = s.last_detection_s;
      if (!consistent) {
        fall_sighting_.frames = 0;
      } else if (fall_sighting_.frames > 0 &&
                 (s.p_WO - fall_sighting_.p_WO).norm() < kConsistentSpread_m) {
        ++fall_sighting_.frames;
      } else {
        fall_sighting_.frames = 1;
        fall_sighting_.p_WO = s.p_WO;
      }
    }
    if (!sighted) fall_sighting_.frames = 0;
    if (consistent && fall_sighting_.frames >= kConsistentFrames) {
      p_W_fallen_ = s.p_WO;
      // the shoulder: the child link of the arm chain's first moving joint
      const int shoulder =
          model_.joints()[model_.PositionJoint(arm_.chain().position_indices.front())].child_link;
      const Eigen::Vector3d p_WS = (o.X_WB * model_.FramePose(o.q, shoulder)).translation();
      if ((s.p_WO - p_WS).norm() > spec_.reach_m) {
        signals.conditions.insert("object_unreachable");
      } else if (carrying_ && !gripper_.holding()) {
        // the robot had the object in its hand and now does not: it is the one that fell
        signals.conditions.insert("carried_object_fell");
      } else {
        signals.conditions.insert("other_object_fell");
      }
    } else if (!consistent && o.time_s - entered_s_[search] > 2.5) {
      // T3 widens the search once; a widened search that finds nothing gives up and the
      // primary task resumes
      signals.conditions.insert(widened_searches_ > 0 ? "search_exhausted" : "nothing_found");
    }
  }
  if (!pending_.empty()) signals.conditions.insert("object_pending");
  // an object queued by T2 that the stereo camera does not find where it fell within 5 s is
  // given up (it rolled away, or what was seen was not one): the task ends with the others
  const int localise = net_.PlaceIndex("localise_object");
  if (localise >= 0 && marking_[localise] > 0 && places_.size() > 1 &&
      o.time_s - entered_s_[localise] > 5.0 && !o.head_stereo.estimate.features.fresh) {
    signals.conditions.insert("object_not_found");
  }
  // the stereo camera has looked for 1.5 s without a fresh sighting of the task's object (its
  // first frames take 0.2 s): touch becomes an alternative, chosen or not by E*a. Only where the
  // task says the object stands (A): an object seen falling that the camera cannot find again
  // is given up as above, not groped for.
  if (localise >= 0 && marking_[localise] > 0 && places_.size() == 1 &&
      o.time_s - entered_s_[localise] > 1.5 && !o.head_stereo.estimate.features.fresh) {
    signals.conditions.insert("localisation_stalled");
  }
  for (int p = 0; p < static_cast<int>(marking_.size()); ++p) {
    if (marking_[p] > 0 && LeaveHolds(p, o)) signals.left_skills.insert(net_.places()[p].skill);
  }
  return signals;
}

std::vector<decision::PlaceScore> TaskExecutive::PolicyScores(
    const std::vector<decision::PlaceScore>& scores, double time_s) {
  std::vector<decision::PlaceScore> out = scores;
  auto uses = [&](int place, const char* resource) {
    const int s = skill_of_place_[place];
    if (s < 0) return false;
    for (const ResourceColumn& c : library_.skills()[s].resources) {
      for (const SkillResource& r : c.cooperative) {
        if (r.id == resource && c.name == "localisation") return true;
      }
    }
    return false;
  };
  for (int p = 0; p < static_cast<int>(out.size()); ++p) {
    // an excluded skill scores below any real one (E in [0, 1]), so it is never chosen, not
    // even when every camera sees nothing
    if (policy_ == TaskPolicy::kHeadOnly && uses(p, "palm_camera")) out[p].efficiency = -1.0;
    if (policy_ == TaskPolicy::kHandOnly && uses(p, "head_stereo_camera")) {
      out[p].efficiency = -1.0;
    }
  }
  if (policy_ == TaskPolicy::kRandom) {
    if (time_s - random_drawn_s_ >= 1.0) {
      random_scores_.resize(out.size());
      for (double& v : random_scores_) v = random_.Uniform(0.0, 1.0);
      random_drawn_s_ = time_s;
    }
    for (int p = 0; p < static_cast<int>(out.size()); ++p) {
      if (uses(p, "palm_camera") || uses(p, "head_stereo_camera")) {
        out[p].efficiency = random_scores_[p];
        out[p].affinity = 1.0;
      }
    }
  }
  return out;
}

void TaskExecutive::OnEnter(int place, const TaskObservation& o) {
  entered_s_[place] = o.time_s;
  if (net_.places()[place].name == "search") fall_sighting_ = {};
  const Eigen::Isometry3d X_WE = o.X_WB * model_.FramePose(o.q, tcp_link_);
  p_W_entry_ = X_WE.translation();
  const int s = skill_of_place_[place];
  if (s < 0) return;
  const Skill& skill = library_.skills()[s];
  const std::string& c = skill.hybrid_motion.controller;
  if (c == "vertical_correction") {
    p_W_correction_ =
        p_W_entry_ + Eigen::Vector3d(0, 0, SetPoint(skill.hybrid_motion, "distance_m", 0.08));
  } else if (c == "lateral_correction") {
    // sideways, perpendicular to the head's line of sight to the object (to the tcp while no
    // object is known), away from the body. The distance is measured from the object, not from
    // where the hand is: corrections in a row go to the same point instead of walking the hand
    // ever further out (and the arm into the line of sight).
    const Eigen::Vector3d p_WH = (o.X_WB * model_.FramePose(o.q, head_camera_link_)).translation();
    const Eigen::Vector3d base = IsFinite(p_W_target_) ? p_W_target_ : p_W_entry_;
    Eigen::Vector3d sight = base - p_WH;
    sight.z() = 0;
    Eigen::Vector3d side = Eigen::Vector3d::UnitZ().cross(sight).normalized();
    if (side.y() * p_W_entry_.y() < 0) side = -side;
    p_W_correction_ = p_W_entry_;
    p_W_correction_.head<2>() =
        base.head<2>() + SetPoint(skill.hybrid_motion, "distance_m", 0.08) * side.head<2>();
    // low over the object, a sideways move would sweep the fingers into it: rise clear of it too
    p_W_correction_.z() =
        std::max(p_W_correction_.z(), spec_.surface_z_m + spec_.grasp_height_m + 0.1);
  } else if (c == "grasp") {
    gripper_.Close();
    last_contact_s_ = o.time_s;
  } else if (c == "guarded_move" || c == "place_blind") {
    released_ = false;
    contact_force_baseline_N_ = o.f_W.z();
  } else if (c == "touch_probe") {
    const HybridMotion& hm = skill.hybrid_motion;
    TouchProbeOptions options;
    options.grid_step_m = SetPoint(hm, "grid_step_m", options.grid_step_m);
    options.grid_size = static_cast<int>(SetPoint(hm, "grid_size", options.grid_size));
    options.descent_m = SetPoint(hm, "descent_m", options.descent_m);
    options.approach_speed_mps = SetPoint(hm, "approach_speed_mps", options.approach_speed_mps);
    options.contact_force_N = SetPoint(hm, "contact_force_n", options.contact_force_N);
    options.width_tolerance_m = SetPoint(hm, "width_tolerance_m", options.width_tolerance_m);
    options.pad_half_width_m = SetPoint(hm, "pad_half_width_m", options.pad_half_width_m);
    options.object_width_m = spec_.object_width_m;
    touch_.emplace(options, GraspPose(spec_.p_W_search).translation());
  }
  // a skill that holds the hand holds it where it is now, not where an earlier skill left it
  X_WE_hold_ = X_WE;
  if (c == "vertical_correction" || c == "lateral_correction") {
    X_WE_hold_.translation() = p_W_correction_;
  }
  for (const SkillCommand& command : skill.commands) {
    if (command.resource == "gripper" && command.verb == "open") gripper_.Open();
  }
}

TaskCommand TaskExecutive::Tick(const TaskObservation& o, double dt) {
  fired_.clear();
  decisions_.clear();
  notes_.clear();
  if (!started_) {
    // the arm holds where it starts until a skill moves it
    X_WE_hold_ = o.X_WB * model_.FramePose(o.q, tcp_link_);
    p_W_look_ = spec_.p_W_search;
    started_ = true;
  }
  BuildReadings(o);
  RecordHand(o);
  const std::vector<SkillUtility>& utilities = state_.Evaluate(readings_);
  const petri::NetSignals signals = Signals(o);
  const auto scores = PolicyScores(decision::ScorePlaces(skill_of_place_, utilities), o.time_s);
  const decision::DecisionStep step = decision_.Decide(marking_, signals, scores, o.time_s);
  decisions_ = step.records;
  for (const int t : step.fire) {
    const petri::Transition& tr = net_.transitions()[t];
    Fired f{tr.name, "", ""};
    for (const petri::Arc& a : tr.inputs) {
      if (net_.places()[a.place].name.find("permit") == std::string::npos) {
        f.from += (f.from.empty() ? "" : "+") + net_.places()[a.place].name;
        const int s = skill_of_place_[a.place];
        // an optional switch or a preemption aborts the skill's run; a leave is its success
        if (s >= 0) {
          if (tr.guard.kind == petri::GuardKind::kLeave)
            state_.OnSuccess(s);
          else if (tr.optional_switch)
            state_.OnAbort(s);
        }
      }
    }
    net_.Fire(marking_, t);
    for (const petri::Arc& a : tr.outputs) {
      if (net_.places()[a.place].name.find("permit") != std::string::npos) continue;
      f.to += (f.to.empty() ? "" : "+") + net_.places()[a.place].name;
      OnEnter(a.place, o);
    }
    if (tr.name.rfind("T4", 0) == 0) notes_.push_back("T4: the fallen object is out of reach");
    if (tr.name == "T3_nothing_found") ++widened_searches_;
    if (tr.name == "grasped" || tr.name == "regrasped") carrying_ = true;
    if (tr.name.rfind("put_down", 0) == 0) carrying_ = false;
    if (tr.name == "sound_heard") widened_searches_ = 0;
    if (tr.name == "T3_search_exhausted") notes_.push_back("T3: nothing found near the sound");
    if (tr.name.rfind("TC", 0) == 0) notes_.push_back("TC: alarm noted");
    if (tr.name.rfind("T2", 0) == 0) {
      pending_.push_back(p_W_fallen_);
      notes_.push_back("T2: another object fell within reach; it is picked next");
    }
    if (tr.name == "retreated") ++objects_placed_;
    if (tr.name.rfind("T1", 0) == 0) p_W_target_ = p_W_fallen_;  // approach it where it lies
    if (tr.name == "object_missing") {
      places_.pop_back();
      spec_.p_W_place.head<2>() -= spec_.place_step_W;
      notes_.push_back("T2: the fallen object is not where it fell; given up");
    }
    if (tr.name == "located_touch") {
      // the object is between the pads: where the tcp is, standing on the support
      p_W_target_ = touch_->p_W_found();
      p_W_target_.z() = spec_.surface_z_m + 0.5 * spec_.object_height_m;
    }
    if (tr.name == "next_object") {
      // the primary task again, for the fallen object, put beside the last one
      spec_.p_W_search = pending_.front();
      pending_.erase(pending_.begin());
      spec_.p_W_place.head<2>() += spec_.place_step_W;
      places_.push_back(spec_.p_W_place);
      p_W_target_ = Eigen::Vector3d::Constant(kNaN);
      p_W_look_ = spec_.p_W_search;
    }
    fired_.push_back(f);
  }
  decision_.OnFired(step.fire, o.time_s);
  return Move(o, dt);
}

TaskCommand TaskExecutive::Move(const TaskObservation& o, double dt) {
  const Eigen::Isometry3d X_BW = o.X_WB.inverse();
  const Eigen::Isometry3d X_WE = o.X_WB * model_.FramePose(o.q, tcp_link_);
  const Eigen::Vector3d p_WE = X_WE.translation();
  TaskCommand cmd;
  cmd.q = o.q;
  cmd.v = Eigen::VectorXd::Zero(o.q.size());

  // the process that moves: the listener when it is busy, else the main task
  const std::vector<int> active = net_.ActiveSkillPlaces(marking_);
  int place = -1;
  for (const int p : active) {
    const int s = skill_of_place_[p];
    if (s < 0) continue;
    const std::string& c = library_.skills()[s].hybrid_motion.controller;
    if (net_.places()[p].process == 1 && c == "hold") continue;  // listening moves nothing
    place = p;
    break;
  }
  Eigen::Isometry3d X_WD = X_WE_hold_;
  double speed_scale = 1.0;
  std::optional<Eigen::Vector3d> look_at;
  if (place >= 0) {
    const Skill& skill = library_.skills()[skill_of_place_[place]];
    const HybridMotion& hm = skill.hybrid_motion;
    const std::string& c = hm.controller;
    const double E = state_.utilities()[skill_of_place_[place]].efficiency;
    const double held_s = o.time_s - entered_s_[place];
    if (c == "look_for_object") {
      look_at = spec_.p_W_search;
      X_WD = X_WE_hold_;
      if (const ObjectSighting* s = SightingOf(skill, o); s && s->estimate.features.fresh) {
        p_W_target_ = s->p_WO;
      }
    } else if (c == "cartesian_servo") {
      const ObjectSighting* s = SightingOf(skill, o);
      if (s && s->estimate.features.fresh && IsFinite(s->p_WO)) p_W_target_ = s->p_WO;
      if (IsFinite(p_W_target_)) {
        // a funnel: the tcp descends only as it comes over the object, so the fingers never
        // sweep into it from the side
        const Eigen::Isometry3d X_WG = GraspPose(p_W_target_);
        const double e_xy = (p_WE - X_WG.translation()).head<2>().norm();
        X_WD = X_WG;
        X_WD.translation().z() += spec_.hover_m * std::clamp((e_xy - 0.005) / 0.03, 0.0, 1.0);
        // closed fingers would land on the object's top: descend once the gripper is open
        if (gripper_.state() != GripperState::kOpen) {
          X_WD.translation().z() = X_WG.translation().z() + spec_.hover_m;
        }
        look_at = p_W_target_;
      }
      // careful when E is low (sec. 4.3)
      speed_scale = std::max(E, 0.25) * Param(hm.gains, "max_speed_mps", 0.15) / 0.3;
    } else if (c == "vertical_correction" || c == "lateral_correction") {
      X_WD.translation() = p_W_correction_;
      // with the fingers still around the object, rise straight up first: the diagonal from
      // beside it swept a pad into it (a 0.3 m/s knock, heard as a fall)
      if (c == "lateral_correction" &&
          p_WE.z() < spec_.surface_z_m + spec_.grasp_height_m + kFingersClearAboveGrasp_m) {
        X_WD.translation().head<2>() = p_W_entry_.head<2>();
      }
      if (IsFinite(p_W_target_)) look_at = p_W_target_;
    } else if (c == "grasp") {
      X_WD = X_WE_hold_;
    } else if (c == "touch_probe" && touch_) {
      const TouchProbeOutput out =
          touch_->Step({p_WE, o.f_W.z(), gripper_.state(), gripper_.contact_width()});
      X_WD.linear() = GraspRotation();
      X_WD.translation() = out.p_WD;
      if (out.gripper == TouchProbeOutput::Gripper::kOpen) gripper_.Open();
      if (out.gripper == TouchProbeOutput::Gripper::kClose) {
        gripper_.Close();
        last_contact_s_ = o.time_s;
      }
      look_at = spec_.p_W_search;
      speed_scale = 0.6;
    } else if (c == "transport" && carrying_ && !gripper_.holding()) {
      // the object slipped out of the hand: there is nothing to carry, so the hand waits where
      // it is until the listener has found the object (T1) and grasped it again
      if (!lost_hold_) X_WE_hold_ = X_WE;
      lost_hold_ = true;
      X_WD = X_WE_hold_;
    } else if (c == "transport") {
      lost_hold_ = false;
      X_WD.linear() = GraspRotation();
      const double carry_z = spec_.surface_z_m + spec_.carry_height_m;
      if (p_WE.z() < carry_z - 0.03 && (p_WE - spec_.p_W_place).head<2>().norm() > 0.05) {
        X_WD.translation() = Eigen::Vector3d(p_WE.x(), p_WE.y(), carry_z);  // lift first
      } else {
        X_WD.translation() = Eigen::Vector3d(spec_.p_W_place.x(), spec_.p_W_place.y(), carry_z);
      }
      look_at = spec_.p_W_place;
      speed_scale = 0.6;
    } else if (c == "guarded_move" || c == "place_blind") {
      X_WD.linear() = GraspRotation();
      const double put_z = spec_.surface_z_m + spec_.grasp_height_m;
      const double speed = SetPoint(hm, "approach_speed_mps", 0.05);
      bool contact;
      if (c == "guarded_move") {
        // the table takes the object's weight off the wrist: the upward force change
        contact = o.f_W.z() - contact_force_baseline_N_ > SetPoint(hm, "contact_force_n", 2.0);
      } else {
        contact = p_WE.z() < put_z + 0.004;
      }
      if (!released_ && contact) {
        released_ = true;
        last_contact_s_ = o.time_s;
        gripper_.Open();
        X_WE_hold_ = X_WE;
      }
      if (released_) {
        X_WD = X_WE_hold_;
      } else {
        X_WD.translation() = Eigen::Vector3d(spec_.p_W_place.x(), spec_.p_W_place.y(),
                                             std::max(put_z - 0.02, p_WE.z() - speed * 0.25));
      }
      look_at = spec_.p_W_place;
    } else if (c == "retreat") {
      X_WD = X_WE;
      X_WD.translation() =
          Eigen::Vector3d(p_WE.x(), p_WE.y(), spec_.surface_z_m + spec_.carry_height_m);
    } else if (c == "head_look_at" || c == "head_scan" || c == "report") {
      X_WD = X_WE_hold_;
      if (last_sound_) {
        // the sound's ray meets the support surface (or the floor) where the object would lie
        const Eigen::Vector3d& u = last_sound_->u_W;
        const Eigen::Vector3d& m = last_sound_->p_WM;
        double plane_z = u.z() < -0.05 ? spec_.surface_z_m : 0.0;
        double t = u.z() < -0.05 ? (plane_z - m.z()) / u.z() : 1.5;
        if (t < 0.2 || t > 3.0) t = 1.5;
        Eigen::Vector3d p = m + t * u;
        if (c == "head_scan") {
          // sweep the head +-25 degrees about the sound direction, 2 s per sweep
          const double phase = std::sin(2.0 * M_PI * held_s / 2.0) * 25.0 * M_PI / 180.0;
          const Eigen::Vector3d d = p - m;
          p = m + Eigen::AngleAxisd(phase, Eigen::Vector3d::UnitZ()) * d;
        }
        look_at = p;
      }
    } else {  // hold
      X_WD = X_WE_hold_;
    }
  } else {
    X_WD = X_WE_hold_;
  }
  if (look_at) p_W_look_ = *look_at;

  // arm: a carrot on the line to the set-point keeps the tcp speed at speed_scale x the limit
  Eigen::Isometry3d X_WC = X_WD;
  const Eigen::Vector3d e = X_WD.translation() - p_WE;
  const double max_step = 0.3 * speed_scale / 4.0;
  if (e.norm() > max_step) X_WC.translation() = p_WE + e * (max_step / e.norm());
  const Eigen::VectorXd qdot_arm = arm_.Step(o.q, X_BW * X_WC, Vector6d::Zero(), dt);
  const LookAtResult look = head_.PointAt(o.q, X_BW * p_W_look_);
  const Eigen::VectorXd qdot_head = head_.Rate(o.q, look.q);
  cmd.v = qdot_arm + qdot_head;
  cmd.q = model_.ClampToLimits(o.q + cmd.v * dt);

  // gripper
  GripperReading g{o.time_s, o.gripper_width_m, o.pad_force_N};
  const GripperCommand gc = gripper_.Update(g);
  cmd.gripper_width_m = gc.target_width;
  cmd.gripper_force_N = gc.max_force;
  cmd.gripper_speed_mps = gc.max_speed;
  return cmd;
}

}  // namespace kitchensim::control
