#pragma once

#include <Eigen/Geometry>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/random.h"
#include "control/arm/gripper_logic.h"
#include "control/arm/kinematic_model.h"
#include "control/arm/look_at_controller.h"
#include "control/arm/resolved_rate_controller.h"
#include "control/decision/decision_unit.h"
#include "control/petri/net.h"
#include "control/skills/skill_library.h"
#include "control/skills/skill_state.h"
#include "control/task/task_observation.h"
#include "control/task/touch_probe.h"

namespace kitchensim::control {

/// Where an object should be seen: a detection farther than radius_m from p_W is another object.
struct ExpectedObject {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< [m, world]
  double radius_m = 0.0;                          ///< [m]; infinite: anywhere
};

/// How the executive resolves the approach alternatives (the CLI's --policy).
enum class TaskPolicy {
  kGlobal,    ///< Dijkstra on 1 - E*a to the goal (sec. 4.1)
  kLocal,     ///< max E*a among the enabled alternatives (eq. 8)
  kHeadOnly,  ///< the head stereo camera only: palm-camera skills are never chosen
  kHandOnly,  ///< the palm camera only: head-stereo approach skills are never chosen
  kRandom,    ///< the local rule on uniform random utilities, redrawn every second
};
/// "global", "local", "head-only", "hand-only", "random"; nullopt for anything else.
std::optional<TaskPolicy> TaskPolicyFromName(const std::string& name);
const char* TaskPolicyName(TaskPolicy policy);

/// The a-priori knowledge of a pick-and-place task (model): where to look, where to put the
/// object, the geometry of the grasp. Positions are in the world frame W [m].
struct TaskSpec {
  std::string object;                          ///< catalogue name of the object's look (perception)
  Eigen::Vector3d p_W_search{0.6, 0, 0.9};     ///< where the object is expected (A's region)
  Eigen::Vector3d p_W_place{0.6, -0.25, 0.9};  ///< B: the point on the surface to put it on
  double object_height_m = 0.122;              ///< the object stands this tall on its support
  double object_width_m = 0.066;  ///< its width between the pads (a touch search's check)
  double surface_z_m = 0.9;       ///< height of the support surface at A and B
  /// tcp above the surface while grasping: 3.5 cm below the object's top, where the pads hold
  /// it and the palm stays clear of its rim
  double grasp_height_m = 0.087;
  double hover_m = 0.25;        ///< height above the grasp pose where approaches descend from
                                ///< (the palm camera's best range above the object)
  double carry_height_m = 0.2;  ///< tcp above the surface while transporting
  double reach_m = 0.95;        ///< farthest object distance from the arm's shoulder [m]
  /// Optional switches between the approach cameras must beat staying by this margin in E*a
  /// (decision::DecisionOptions::hysteresis); 0, the paper's pure-utility switching, by default.
  double switch_hysteresis = 0.0;
  /// Another object like the task's that fell within reach (T2) is picked after this one and
  /// put this far from the previous object's place [m].
  Eigen::Vector2d place_step_W{0.0, -0.1};
  double sound_match_deg = 20.0;  ///< a sighting within this angle of a sound's direction
                                  ///< explains the sound (audio-visual consistency)
};

/// The discrete and the continuous layer of the case study (sec. 4, Fig. 3), tick by tick:
/// readings -> eqs. (5)-(7) -> place scores -> Petri net signals (leave conditions, events,
/// conditions) -> decision unit (eq. 8) -> fire -> the active skills' hybrid motions -> joint
/// commands. Per-episode state; the net, library and kinematic model are shared read-only and
/// must outlive it.
///
/// Each skill's hybrid motion is resolved by its controller name (assets/skills):
///   look_for_object, cartesian_servo, vertical_correction, lateral_correction, grasp, transport,
///   place_contact, place_blind, retreat, hold, align_head, head_scan, report, touch_probe.
/// The approach servo's gains follow the active skill's efficiency E (sec. 4.3: slower and more
/// careful when the measurement is poor): speed and gain are scaled by max(E, 0.25).
class TaskExecutive {
 public:
  /// @throws InputError (net or skill file) when a place names an unknown skill or a skill an
  ///         unknown controller.
  TaskExecutive(const petri::PetriNet& net, const SkillLibrary& library,
                const KinematicModel& model, TaskSpec spec, TaskPolicy policy, std::uint64_t seed);

  /// One control tick of period dt [s]. Returns the joint and gripper commands.
  TaskCommand Tick(const TaskObservation& observation, double dt);

  /// What happened in the last tick, for the recorders.
  struct Fired {
    std::string transition, from, to;
  };
  const std::vector<Fired>& fired() const { return fired_; }
  const std::vector<decision::DecisionRecord>& decisions() const { return decisions_; }
  const std::vector<SkillUtility>& utilities() const { return state_.utilities(); }
  const ResourceReadings& readings() const { return readings_; }
  const petri::Marking& marking() const { return marking_; }
  /// The skill of the main process's marked place ("" when the goal is reached).
  std::string main_skill() const;
  std::string listener_skill() const;
  bool done() const;  ///< every object of the task is placed (the goal, nothing pending)
  int objects_placed() const { return objects_placed_; }
  /// The place of every object taken on so far: B, then one per object picked after a T2 [m].
  const std::vector<Eigen::Vector3d>& places() const { return places_; }
  bool camera_occluded(const std::string& resource) const;
  /// Where the object the executive is after should be, for perception's data association: the
  /// place the head searches after a sound (any distance), else the approach's target (within
  /// 0.15 m: it does not move by itself), else the task's search point (within 0.3 m).
  ExpectedObject expected_object() const;
  /// Notes for events.csv (T4 reports, alarm notes): time, text; cleared every tick.
  const std::vector<std::string>& notes() const { return notes_; }
  const GripperLogic& gripper() const { return gripper_; }

 private:
  // where the hand was and whether it was touching something, for sounds heard late
  struct HandSample {
    double time_s = 0.0;
    Eigen::Vector3d p_WE = Eigen::Vector3d::Zero();
    bool touching = false;
  };
  void RecordHand(const TaskObservation& o);
  /// The angle [deg] within which a direction explains this sound.
  double MatchToleranceDeg(const HeardSound& sound) const;
  const HandSample& HandAt(double time_s) const;
  void BuildReadings(const TaskObservation& o);
  petri::NetSignals Signals(const TaskObservation& o);
  std::vector<decision::PlaceScore> PolicyScores(const std::vector<decision::PlaceScore>& s,
                                                 double time_s);
  void OnEnter(int place, const TaskObservation& o);
  bool LeaveHolds(int place, const TaskObservation& o) const;
  const ObjectSighting* SightingOf(const Skill& skill, const TaskObservation& o) const;
  Eigen::Isometry3d GraspPose(const Eigen::Vector3d& p_WO) const;
  TaskCommand Move(const TaskObservation& o, double dt);

  const petri::PetriNet& net_;
  const SkillLibrary& library_;
  const KinematicModel& model_;
  TaskSpec spec_;
  TaskPolicy policy_;
  RandomStream random_;
  SkillState state_;
  std::vector<int> skill_of_place_;
  decision::DecisionUnit decision_;
  petri::Marking marking_;
  ResourceReadings readings_;
  int base_link_ = -1, tcp_link_ = -1, head_camera_link_ = -1;
  ResolvedRateController arm_;
  LookAtController head_;
  GripperLogic gripper_;
  std::vector<Fired> fired_;
  std::vector<decision::DecisionRecord> decisions_;
  std::vector<std::string> notes_;
  std::vector<double> random_scores_;
  double random_drawn_s_ = -1e300;

  // per place: when it was entered and where the tcp was then
  std::vector<double> entered_s_;
  Eigen::Vector3d p_W_entry_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_W_correction_ = Eigen::Vector3d::Zero();  // target of a corrective move
  Eigen::Vector3d p_W_target_ = Eigen::Vector3d::Constant(perception::VisualEstimate::kNaN);
  Eigen::Isometry3d X_WE_hold_ = Eigen::Isometry3d::Identity();  // where hold keeps the tcp
  Eigen::Vector3d p_W_look_ = Eigen::Vector3d::Zero();           // where the head looks
  std::optional<HeardSound> last_sound_;
  double contact_force_baseline_N_ = 0.0;
  int objects_placed_ = 0;
  std::vector<Eigen::Vector3d> places_;   // B of each object taken on
  std::vector<Eigen::Vector3d> pending_;  // fallen objects to pick after this one (T2)
  Eigen::Vector3d p_W_fallen_ = Eigen::Vector3d::Zero();  // the last consistent sighting
  // the search's consistent sightings in a row: where the first was, how many frames, and the
  // newest frame's time
  struct FallSighting {
    Eigen::Vector3d p_WO = Eigen::Vector3d::Zero();
    int frames = 0;
    double frame_s = -1e300;
  };
  FallSighting fall_sighting_;
  int widened_searches_ = 0;  // since the last sound
  bool started_ = false;
  bool carrying_ = false;           // grasped and not yet put down
  double last_contact_s_ = -1e300;  // the hand's last own contact (grasp, put down)
  bool released_ = false;
  bool lost_hold_ = false;               // transport waits: the carried object slipped out
  std::deque<HandSample> hand_history_;  // the last 3 s
  std::optional<TouchProbe> touch_;      // the running touch search (localise_touch)
};

}  // namespace kitchensim::control
