// The conditions of leave conditions (lambda) and transition guards: predicates over this tick's
// measurements and the task's knowledge.

#include <cmath>
#include <functional>

#include "control/task/vocabulary.h"
#include "control/task/vocabulary/standard_vocabulary.h"
#include "control/task/vocabulary/vocabulary_support.h"

namespace kitchensim::control::vocabulary {
namespace {

using internal::IsFinite;
using internal::Sighting;
using internal::SkillSighting;

struct Parameters {
  double min_held_s = 0.0;
  double tolerance_m = 0.01;
  double timeout_s = 3.0;
  double duration_s = 1.0;
  double after_s = 0.0;
  bool after_widening = false;
  int resource = -1;
  int which = 0;
};

using Predicate = std::function<bool(const Parameters&, const TickContext&, const PlaceContext&)>;

// One condition: its parameters and the predicate over them.
class Condition : public TaskCondition {
 public:
  Condition(Parameters p, Predicate predicate) : p_(p), predicate_(std::move(predicate)) {}
  bool Holds(const TickContext& tick, const PlaceContext& place) const override {
    return predicate_(p_, tick, place);
  }
  std::vector<int> resources() const override {
    return p_.resource >= 0 ? std::vector<int>{p_.resource} : std::vector<int>{};
  }

 private:
  Parameters p_;
  Predicate predicate_;
};

void Add(Vocabulary& v, std::string name, std::string description, Schema<Parameters> schema,
         Predicate predicate) {
  VocabularyEntry<TaskCondition> entry{
      std::move(name), std::move(description), schema.specs(), "", {}};
  entry.build = [schema, predicate](const ParameterSource& source, const ParameterNames& names) {
    return std::unique_ptr<const TaskCondition>(
        std::make_unique<const Condition>(schema.Read(source, names), predicate));
  };
  v.Add(std::move(entry));
}

// A condition's parameters stand under `parameters:` in a skill's leave condition and inline in
// a guard (`guard: {condition: NAME, key: value}`): both are the source's unnamed section.
Schema<Parameters> MinHeld(double fallback_s) {
  Schema<Parameters> s(Parameters{.min_held_s = fallback_s});
  s.Number("min_held_s", "", "s", 0.0, 3600.0, "the skill must have run at least this long",
           &Parameters::min_held_s);
  return s;
}

double Held(const TickContext& tick, const PlaceContext& place) { return tick.held_s(place); }

bool SoundRecent(const TickContext& tick) {
  return tick.belief.sound &&
         tick.time_s() - tick.belief.sound->time_s < tick.model.definition().hearing().memory_s;
}

const std::vector<std::string> kSoundClasses = {"impact", "alarm", "unknown"};
const std::vector<std::string> kFallen = {"carried", "other", "unreachable"};

// Who the found fallen object is: beyond the arm's reach, the one the hand lost, or another.
int FallenKind(const TickContext& tick) {
  const TaskModel& m = tick.model;
  const Eigen::Vector3d p_WS =
      (tick.observation.X_WB *
       m.kinematics().FramePose(tick.observation.q, m.robot().shoulder_link))
          .translation();
  if ((tick.belief.p_W_fallen - p_WS).norm() > m.robot_names().reach_m) return 2;
  // the robot had the object in its hand and now does not: it is the one that fell
  if (tick.belief.carrying && !tick.gripper.holding()) return 0;
  return 1;
}

// Leave conditions of the approach: the object seen, touched or reached, an occlusion over.
void RegisterApproachConditions(Vocabulary& v) {
  Schema<Parameters> localised(Parameters{.min_held_s = 0.2});
  localised.Number("min_held_s", "", "s", 0.0, 3600.0,
                   "the skill must have looked at least this long (its camera's first frames)",
                   &Parameters::min_held_s);
  Add(v, "object_localised", "the skill's camera has a fresh estimate of the object", localised,
      [](const Parameters& p, const TickContext& tick, const PlaceContext& place) {
        const ObjectSighting* s = SkillSighting(tick, place);
        return s && s->estimate.features.fresh && IsFinite(s->p_WO) &&
               Held(tick, place) > p.min_held_s;
      });
  Add(v, "object_touched", "a touch search has the object between the pads", {},
      [](const Parameters&, const TickContext& tick, const PlaceContext&) {
        return tick.belief.p_W_touched.has_value();
      });
  Schema<Parameters> reached;
  reached.Number("tolerance_m", "", "m", 0.0, 1.0,
                 "the tcp is this near the grasp pose of the target", &Parameters::tolerance_m);
  Add(v, "target_reached", "the tcp is at the grasp pose of the target", reached,
      [](const Parameters& p, const TickContext& tick, const PlaceContext&) {
        const TaskBelief& b = tick.belief;
        if (!IsFinite(b.target.p_W())) return false;
        return (tick.p_WE() - tick.model.GraspPose(b.target.p_W()).translation()).norm() <
               p.tolerance_m;
      });
  Schema<Parameters> cleared(Parameters{.min_held_s = 0.3, .tolerance_m = 0.01, .timeout_s = 3.0});
  cleared
      .Number("min_held_s", "", "s", 0.0, 3600.0, "the move runs at least this long",
              &Parameters::min_held_s)
      .Number("tolerance_m", "", "m", 0.0, 1.0, "... and ends at its goal point, within this",
              &Parameters::tolerance_m)
      .Number("timeout_s", "", "s", 0.0, 3600.0,
              "... or after this long (a goal the arm cannot reach: the approach decides again "
              "from where the hand is)",
              &Parameters::timeout_s);
  Add(v, "occlusion_cleared",
      "the skill's camera sees the object again, or the corrective move is at its goal", cleared,
      [](const Parameters& p, const TickContext& tick, const PlaceContext& place) {
        const ObjectSighting* s = SkillSighting(tick, place);
        const bool sees = s && s->estimate.features.fresh;
        const double held = Held(tick, place);
        return held > p.min_held_s &&
               (sees || (tick.p_WE() - tick.belief.p_W_correction).norm() < p.tolerance_m ||
                held > p.timeout_s);
      });
}

// Leave conditions of the hand, of time and of hearing.
void RegisterHandConditions(Vocabulary& v) {
  Add(v, "holding", "the gripper holds an object", MinHeld(0.4),
      [](const Parameters& p, const TickContext& tick, const PlaceContext& place) {
        return tick.gripper.holding() && Held(tick, place) > p.min_held_s;
      });
  Add(v, "hand_empty",
      "the gripper holds nothing (it lost what it held, or closed on nothing) and the skill has "
      "run this long",
      MinHeld(1.0), [](const Parameters& p, const TickContext& tick, const PlaceContext& place) {
        return !tick.gripper.holding() && Held(tick, place) > p.min_held_s;
      });
  Schema<Parameters> at_place;
  at_place.Number("tolerance_m", "", "m", 0.0, 1.0,
                  "the held object is this near the carrying height above the place",
                  &Parameters::tolerance_m);
  Add(v, "at_place", "the held object is above the place at the carrying height", at_place,
      [](const Parameters& p, const TickContext& tick, const PlaceContext&) {
        if (!tick.gripper.holding()) return false;
        const TaskSpec& spec = tick.model.spec();
        const Eigen::Vector3d above(tick.belief.p_W_place.x(), tick.belief.p_W_place.y(),
                                    spec.surface_z_m + spec.carry_height_m);
        const Eigen::Vector3d p_W_tcp = tick.belief.held.TcpFor(above, TopDownGraspRotation());
        return (tick.p_WE() - p_W_tcp).norm() < p.tolerance_m;
      });
  Add(v, "released", "a put-down has let go of the object and the gripper is open", {},
      [](const Parameters&, const TickContext& tick, const PlaceContext&) {
        return tick.belief.released && tick.gripper.state() == GripperState::kOpen;
      });
  Schema<Parameters> retreated = MinHeld(0.3);
  retreated.Number("tolerance_m", "", "m", 0.0, 1.0,
                   "the tcp is within this below the carrying height", &Parameters::tolerance_m);
  Add(v, "retreated", "the hand is back at the carrying height", retreated,
      [](const Parameters& p, const TickContext& tick, const PlaceContext& place) {
        const TaskSpec& spec = tick.model.spec();
        return tick.p_WE().z() > spec.surface_z_m + spec.carry_height_m - p.tolerance_m &&
               Held(tick, place) > p.min_held_s;
      });
  Schema<Parameters> elapsed;
  elapsed
      .Number("duration_s", "", "s", 0.0, 3600.0, "how long the skill runs",
              &Parameters::duration_s)
      .Required();
  Add(v, "elapsed", "the skill has run for its duration", elapsed,
      [](const Parameters& p, const TickContext& tick, const PlaceContext& place) {
        return Held(tick, place) > p.duration_s;
      });
  Add(v, "sound_heard", "a sound that is not the robot's own arrived this tick", {},
      [](const Parameters&, const TickContext& tick, const PlaceContext&) {
        return tick.belief.sound_this_tick;
      });
  Add(v, "sound_classified", "the newest sound has a class and is recent (hearing.memory_s)", {},
      [](const Parameters&, const TickContext& tick, const PlaceContext&) {
        return SoundRecent(tick);
      });
}

void RegisterGuardConditions(Vocabulary& v) {
  Schema<Parameters> camera;
  camera.Resource("resource", "", "the camera resource", &Parameters::resource);
  Add(v, "camera_occluded",
      "the camera saw the object and points where it was, but has missed it in its last frames "
      "(the resource's occlusion_frames)",
      camera, [](const Parameters& p, const TickContext& tick, const PlaceContext&) {
        return Sighting(tick, p.resource).occluded;
      });
  Schema<Parameters> sound;
  sound.Choice("class", "", kSoundClasses, "the sound's class", &Parameters::which).Required();
  Add(v, "sound_class", "the newest sound is recent (hearing.memory_s) and of this class", sound,
      [](const Parameters& p, const TickContext& tick, const PlaceContext&) {
        return SoundRecent(tick) && tick.belief.sound->sound_class == kSoundClasses[p.which];
      });
  Schema<Parameters> fallen;
  fallen
      .Choice("which", "", kFallen,
              "carried: the hand lost what it carried; other: another object within reach; "
              "unreachable: beyond the arm's reach (robot.reach_m)",
              &Parameters::which)
      .Required();
  Add(v, "fallen_object",
      "the running search (head_look_at) has found a fallen object consistent with the sound, "
      "and it is this one",
      fallen, [](const Parameters& p, const TickContext& tick, const PlaceContext&) {
        const SearchEvidence& e = tick.belief.search;
        return e.updated_s == tick.time_s() && e.found && FallenKind(tick) == p.which;
      });
  Schema<Parameters> nothing(Parameters{.after_s = 2.5});
  nothing
      .Number("after_s", "", "s", 0.0, 3600.0, "the search has run this long", &Parameters::after_s)
      .Flag("after_widening", "",
            "true: only once the search was widened (T3) since the sound; false: only before",
            &Parameters::after_widening);
  Add(v, "nothing_found",
      "the running search (head_look_at) sees nothing consistent with the sound", nothing,
      [](const Parameters& p, const TickContext& tick, const PlaceContext& place) {
        const SearchEvidence& e = tick.belief.search;
        return e.updated_s == tick.time_s() && e.active && !e.consistent &&
               Held(tick, place) > p.after_s &&
               (tick.belief.widened_searches > 0) == p.after_widening;
      });
  Add(v, "own_object", "the object the task is after is its own, not one queued after a fall (T2)",
      {}, [](const Parameters&, const TickContext& tick, const PlaceContext&) {
        return tick.belief.places.size() == 1;
      });
  Add(v, "objects_pending", "fallen objects are queued to be picked after this one", {},
      [](const Parameters&, const TickContext& tick, const PlaceContext&) {
        return !tick.belief.pending.empty();
      });
  Schema<Parameters> lost(Parameters{.after_s = 5.0});
  lost.Resource("resource", "", "the camera resource that looks for it", &Parameters::resource)
      .Number("after_s", "", "s", 0.0, 3600.0, "after looking this long", &Parameters::after_s);
  Add(v, "queued_object_not_found",
      "a queued object (T2) is not where it fell: the camera has no fresh sighting of it", lost,
      [](const Parameters& p, const TickContext& tick, const PlaceContext& place) {
        return tick.belief.places.size() > 1 && Held(tick, place) > p.after_s &&
               !Sighting(tick, p.resource).estimate.features.fresh;
      });
  Add(v, "localisation_stalled",
      "the task's own object has not been sighted by the camera for this long", lost,
      [](const Parameters& p, const TickContext& tick, const PlaceContext& place) {
        return tick.belief.places.size() == 1 && Held(tick, place) > p.after_s &&
               !Sighting(tick, p.resource).estimate.features.fresh;
      });
}

}  // namespace

void RegisterConditions(Vocabulary& v) {
  RegisterApproachConditions(v);
  RegisterHandConditions(v);
  RegisterGuardConditions(v);
}

}  // namespace kitchensim::control::vocabulary
