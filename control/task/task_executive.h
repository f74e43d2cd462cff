#pragma once

#include <Eigen/Geometry>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/random.h"
#include "control/arm/gripper_logic.h"
#include "control/arm/look_at_controller.h"
#include "control/arm/resolved_rate_controller.h"
#include "control/decision/decision_unit.h"
#include "control/petri/net.h"
#include "control/skills/skill_state.h"
#include "control/task/task_belief.h"
#include "control/task/task_model.h"
#include "control/task/task_observation.h"

namespace kitchensim::control {

/// The discrete and the continuous layer of a task (sec. 4, Fig. 3), tick by tick, as named
/// stages:
///   readings     each resource's availability and quality features (eq. 5) from the observation
///   efficiency   SkillState: fuzzy quality, eqs. (5)-(7), affinity, E*a
///   hearing      a sound that is not the robot's own contact becomes the `sound` event
///   observe      running skills observe (a search's audio-visual evidence)
///   guards       every token-enabled transition's guard: its condition, event or leave condition
///   decide       the decision unit resolves the conflicts by E*a or 1 - E*a (eq. 8, sec. 4.1)
///   fire         memory factors, the net's marking, the entered skills' hybrid motions start,
///                the transitions' effects
///   move         the moving skill's hybrid motion -> arm and head controllers -> joint commands
/// Per-episode state (task state: marking, memory factors, timers, runs, knowledge); the model
/// is shared read-only and must outlive it. Nothing here names a place, transition, skill,
/// sensor or link: the task model binds them.
class TaskExecutive {
 public:
  /// @param policy one of model.definition().policies(); must outlive the executive.
  /// @param memory initial memory factor per skill (library order), e.g. carried over from an
  ///        earlier episode; empty: each skill's configured initial value.
  TaskExecutive(const TaskModel& model, const TaskPolicy& policy, std::uint64_t seed,
                const std::vector<double>& memory = {});

  /// One control tick of period dt [s]. Returns the joint and gripper commands.
  TaskCommand Tick(const TaskObservation& observation, double dt);

  /// For a profile of the tick: from now on the time the arm and head controllers take in each
  /// tick (from the moving skill's step to the joint commands), read with `clock` [s], is added
  /// to `*seconds`. Off (null) by default; nothing of the tick depends on it.
  void ProfileMotion(std::function<double()> clock, double* seconds) {
    motion_clock_ = std::move(clock);
    motion_s_ = seconds;
  }

  /// What happened in the last tick, for the recorders.
  struct Fired {
    int transition = -1;
    std::string name, from, to;
  };
  const std::vector<Fired>& fired() const { return fired_; }
  const std::vector<decision::DecisionRecord>& decisions() const { return decisions_; }
  const std::vector<SkillUtility>& utilities() const { return state_.utilities(); }
  const ResourceReadings& readings() const { return readings_; }
  const petri::Marking& marking() const { return marking_; }
  const TaskBelief& belief() const { return belief_; }
  /// The skill of process `process`'s marked place ("" when none is marked or it has no skill).
  std::string process_skill(int process) const;
  /// Every object of the task is placed: the first process's goal is marked and no transition
  /// leaves it (the net's guards say whether more is to do).
  bool done() const { return done_; }
  /// A skill held past its timeout_s ended the task: "timeout in <skill>" (empty while none).
  const std::string& failure() const { return failure_; }
  int objects_placed() const { return belief_.objects_placed; }
  /// The place of every object taken on so far: B, then one per object picked after a T2 [m].
  const std::vector<Eigen::Vector3d>& places() const { return belief_.places; }
  /// Where the object the executive is after should be, for perception's data association: what
  /// a running skill's controller expects (a head searching after a sound: anything where it
  /// looks), else the hand while it holds the object, else the approach's target, else where the
  /// task expects its object (radii from the task's `association:`).
  ExpectedObject expected_object() const;
  /// The resources (per task resource, 1 or 0) whose measurements the next Tick() may read at
  /// the current marking: those of the skills of the active places (not suspended), of every
  /// place whose score the decision unit may compare (DecisionUnit::ReadPlaces: the alternatives,
  /// inactive ones included), of marked places whose controller observes, and those the
  /// token-enabled transitions' guard conditions name. A camera resource not here need not
  /// render: nothing it delivered could change the tick. Before the first Tick(): all.
  std::vector<char> ReadResources() const;
  /// Notes for events.csv (T4 reports, alarm notes, own contacts heard); cleared every tick.
  const std::vector<std::string>& notes() const { return belief_.notes; }
  const GripperLogic& gripper() const { return gripper_; }
  /// The memory factor m of each skill (library order).
  std::vector<double> memory_factors() const;

 private:
  // where the hand was and whether it was touching something, for sounds heard late
  struct HandSample {
    double time_s = 0.0;
    Eigen::Vector3d p_WE = Eigen::Vector3d::Zero();
    bool touching = false;
  };
  // a marked place's skill run
  struct PlaceRun {
    PlaceContext context;
    std::unique_ptr<MotionRun> motion;
    double active_s = 0.0;  // time held while its process ran (not suspended), for timeouts
  };

  TickContext Context(const TaskObservation& o, double dt);
  void BuildReadings(const TaskObservation& o);
  void FeelHeldObject(const TaskObservation& o, const Eigen::Isometry3d& X_WE);
  void RecordHand(const TaskObservation& o, const Eigen::Vector3d& p_WE);
  void Hear(const TaskObservation& o);
  bool OwnContact(const HeardSound& sound) const;
  void CheckTimeouts(double dt);
  const HandSample& HandAt(double time_s) const;
  petri::NetSignals Guards(const TickContext& tick);
  bool GuardHolds(int transition, const TickContext& tick, const std::vector<char>& leaves) const;
  std::vector<decision::PlaceScore> PolicyScores(const std::vector<decision::PlaceScore>& s,
                                                 double time_s);
  void FireAll(const std::vector<int>& transitions, TickContext& tick);
  void Enter(int place, TickContext& tick);
  bool IsGoalFinal(const TickContext& tick) const;
  TaskCommand Move(TickContext& tick);
  int FirstTaskInput(int transition) const;

  const TaskModel& model_;
  const TaskPolicy& policy_;
  RandomStream random_;
  SkillState state_;
  decision::DecisionUnit decision_;
  petri::Marking marking_;
  ResourceReadings readings_;
  TaskBelief belief_;
  std::vector<PlaceRun> runs_;  // per place
  ResolvedRateController arm_;
  LookAtController head_;
  Eigen::VectorXd look_q_;  // the head's last look-at solution: the next one starts there
  GripperLogic gripper_;
  std::vector<Fired> fired_;
  std::vector<decision::DecisionRecord> decisions_;
  std::vector<double> random_scores_;
  double random_drawn_s_ = -1e300;
  std::deque<HandSample> hand_history_;
  std::vector<int> own_sounds_;  // ids of sound events judged the robot's own
  bool started_ = false;
  std::function<double()> motion_clock_;  // ProfileMotion
  double* motion_s_ = nullptr;
  bool done_ = false;
  std::string failure_;
};

}  // namespace kitchensim::control
