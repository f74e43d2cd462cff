// Controllers that point the head and keep the arm where it is: hold, look_for_object, and the
// three that look along a sound's direction (head_look_at searches there, head_scan sweeps about
// it, report looks at it while a report is made).

#include <cmath>

#include "control/task/vocabulary.h"
#include "control/task/vocabulary/standard_vocabulary.h"
#include "control/task/vocabulary/vocabulary_support.h"

namespace kitchensim::control::vocabulary {
namespace {

using internal::IsFinite;
using internal::SkillSighting;

// The arm where a holding skill keeps it, no new look target.
MotionCommand HoldCommand(const TickContext& tick) {
  MotionCommand c;
  c.X_WD = tick.belief.X_WE_hold;
  c.speed_fraction = 1.0;
  return c;
}

class HoldRun : public MotionRun {
 public:
  MotionCommand Step(TickContext& tick, const PlaceContext&) override { return HoldCommand(tick); }
};

struct NoParameters {};

class Hold : public MotionController {
 public:
  explicit Hold(const NoParameters&) {}
  std::unique_ptr<MotionRun> Start(TickContext&, const PlaceContext&) const override {
    return std::make_unique<HoldRun>();
  }
  bool moves() const override { return false; }
};

// The head looks where the task expects the object; each fresh sighting of the skill's camera
// becomes the target.
struct LookForObjectParameters {
  double head_gain = 5.0;
  double target_drift_mps = TargetFusion{}.drift_mps;
  double target_gate_sigma = TargetFusion{}.gate_sigma;
  int target_restart_count = TargetFusion{}.restart_count;
};
Schema<LookForObjectParameters> LookForObjectSchema() {
  Schema<LookForObjectParameters> s;
  s.Number("head_gain", "gains", "1/s", 0.01, 100.0,
           "the head's pan-tilt rate gain (its joint error's time constant is its inverse)",
           &LookForObjectParameters::head_gain);
  internal::AddTargetFusionKeys(s);
  return s;
}

class LookForObjectRun : public MotionRun {
 public:
  explicit LookForObjectRun(const LookForObjectParameters& p) : p_(p) {}
  MotionCommand Step(TickContext& tick, const PlaceContext& place) override {
    MotionCommand c = HoldCommand(tick);
    c.head_gain = p_.head_gain;
    c.look_at = tick.belief.p_W_search;
    internal::FuseSkillSighting(tick, place, internal::FusionOf(p_));
    return c;
  }

 private:
  LookForObjectParameters p_;
};

class LookForObject : public MotionController {
 public:
  explicit LookForObject(const LookForObjectParameters& p) : p_(p) {}
  std::unique_ptr<MotionRun> Start(TickContext&, const PlaceContext&) const override {
    return std::make_unique<LookForObjectRun>(p_);
  }

 private:
  LookForObjectParameters p_;
};

// Looking along the newest sound's direction: a search, a sweep or a report.
struct LookAtSoundParameters {
  double head_gain = 5.0;
  double scan_amplitude_deg = 25.0;
  double scan_period_s = 2.0;
  double down_threshold = 0.05;
  double default_range_m = 1.5;
  double min_range_m = 0.2;
  double max_range_m = 3.0;
  // the search's audio-visual consistency (sec. 5.2)
  double settle_s = 1.0;
  int consistent_frames = 3;
  double consistent_spread_m = 0.02;
  double known_object_radius_m = 0.06;
  double hand_radius_m = 0.1;
  double widened_factor = 2.0;
};

enum class SoundLook { kSearch, kScan, kReport };

Schema<LookAtSoundParameters> SoundRaySchema() {
  Schema<LookAtSoundParameters> s;
  s.Number("head_gain", "gains", "1/s", 0.01, 100.0,
           "the head's pan-tilt rate gain (its joint error's time constant is its inverse)",
           &LookAtSoundParameters::head_gain)
      .Number("down_threshold", "set_points", "", 0.0, 1.0,
              "a sound direction whose z is below minus this points at the support surface",
              &LookAtSoundParameters::down_threshold)
      .Number("default_range_m", "set_points", "m", 0.01, 20.0,
              "look this far along a direction that does not meet the surface",
              &LookAtSoundParameters::default_range_m)
      .Number("min_range_m", "set_points", "m", 0.0, 20.0,
              "a surface point nearer than this along the direction is not believed",
              &LookAtSoundParameters::min_range_m)
      .Number("max_range_m", "set_points", "m", 0.01, 100.0, "nor one farther than this",
              &LookAtSoundParameters::max_range_m);
  return s;
}

Schema<LookAtSoundParameters> SearchSchema() {
  Schema<LookAtSoundParameters> s = SoundRaySchema();
  s.Number("settle_s", "set_points", "s", 0.0, 60.0,
           "sightings count as evidence once the head has turned for this long",
           &LookAtSoundParameters::settle_s)
      .Integer("consistent_frames", "set_points", 1, 1000,
               "a fallen object is found after this many consistent frames in a row at one place",
               &LookAtSoundParameters::consistent_frames)
      .Number("consistent_spread_m", "set_points", "m", 0.0, 1.0,
              "... each within this of the first (an occlusion's jump is larger)",
              &LookAtSoundParameters::consistent_spread_m)
      .Number("known_object_radius_m", "set_points", "m", 0.0, 1.0,
              "a sighting this near (on the support's plane) to the target, a placed or a queued "
              "object is that object, not a fallen one",
              &LookAtSoundParameters::known_object_radius_m)
      .Number("hand_radius_m", "set_points", "m", 0.0, 1.0,
              "a sighting this near the hand while it holds something is what it holds",
              &LookAtSoundParameters::hand_radius_m)
      .Number("widened_factor", "set_points", "", 1.0, 10.0,
              "a widened search (T3) accepts this many times the direction tolerance",
              &LookAtSoundParameters::widened_factor);
  return s;
}

Schema<LookAtSoundParameters> ScanSchema() {
  Schema<LookAtSoundParameters> s = SoundRaySchema();
  s.Number("scan_amplitude_deg", "set_points", "deg", 0.0, 180.0,
           "the head sweeps this far either side of the sound's direction",
           &LookAtSoundParameters::scan_amplitude_deg)
      .Number("scan_period_s", "set_points", "s", 0.1, 60.0, "one sweep there and back",
              &LookAtSoundParameters::scan_period_s);
  return s;
}

// The audio-visual consistency's tolerance: a sighting whose direction from the array lies
// within this of the sound's explains it [deg]. A blunt direction peak leaves the direction
// uncertain (up to twice the nominal match); a widened search accepts widened_factor times it.
double ToleranceDeg(const LookAtSoundParameters& p, const TaskModel& model, const TaskBelief& b,
                    const HeardSound& sound) {
  const HearingOptions& hearing = model.definition().hearing();
  const double sharp = hearing.sharp_peak;
  const double match_scale = 1.0 + std::max(0.0, sharp - sound.peak_sharpness) / sharp;
  return hearing.match_deg * match_scale * (b.widened_searches > 0 ? p.widened_factor : 1.0);
}

class LookAtSoundRun : public MotionRun {
 public:
  LookAtSoundRun(const LookAtSoundParameters& p, SoundLook kind) : p_(p), kind_(kind) {}

  void Observe(TickContext& tick, const PlaceContext& place) override {
    if (kind_ == SoundLook::kSearch) Associate(tick, place);
  }

  MotionCommand Step(TickContext& tick, const PlaceContext& place) override {
    MotionCommand c = HoldCommand(tick);
    c.head_gain = p_.head_gain;
    if (!tick.belief.sound) return c;
    const internal::SoundRay ray{p_.down_threshold, p_.default_range_m, p_.min_range_m,
                                 p_.max_range_m};
    const Eigen::Vector3d& m = tick.belief.sound->p_WM;
    Eigen::Vector3d p =
        internal::SoundTarget(*tick.belief.sound, tick.model.spec().surface_z_m, ray);
    if (kind_ == SoundLook::kScan) {
      const double phase = std::sin(2.0 * M_PI * tick.held_s(place) / p_.scan_period_s) *
                           p_.scan_amplitude_deg * M_PI / 180.0;
      const Eigen::Vector3d d = p - m;
      p = m + Eigen::AngleAxisd(phase, Eigen::Vector3d::UnitZ()) * d;
    }
    c.look_at = p;
    return c;
  }

 private:
  // Audio-visual consistency (sec. 5.2): the stereo sighting against the sound's direction, the
  // gripper's state and what the task already knows stands where; a finding must hold in one
  // place for consistent_frames frames (one frame of an object half hidden by a sliding occluder
  // was matched 6 cm off it, outside the known-object radius, and fired T2 on the task's own can).
  void Associate(TickContext& tick, const PlaceContext& place) {
    TaskBelief& b = tick.belief;
    SearchEvidence& e = b.search;
    e.updated_s = tick.time_s();
    e.active = false;
    e.found = false;
    e.held_s = tick.held_s(place);
    if (!b.sound || !(tick.held_s(place) > p_.settle_s)) return;
    e.active = true;
    const ObjectSighting* sighting = SkillSighting(tick, place);
    if (!sighting) return;
    const ObjectSighting& s = *sighting;
    const HeardSound& sound = *b.sound;
    const bool sighted = s.estimate.features.fresh && IsFinite(s.p_WO);
    bool consistent = false;
    if (sighted) {
      const double tolerance_deg = ToleranceDeg(p_, tick.model, b, sound);
      const Eigen::Vector3d d = (s.p_WO - sound.p_WM).normalized();
      const double angle_deg = std::acos(std::clamp(d.dot(sound.u_W), -1.0, 1.0)) * 180 / M_PI;
      consistent = angle_deg < tolerance_deg;
    }
    // compared on the support's plane: the palm camera's estimate is of the object's top, the
    // stereo camera's of its centre
    const auto near = [&](const Eigen::Vector3d& p) {
      return (s.p_WO - p).head<2>().norm() < p_.known_object_radius_m;
    };
    if (sighted && !b.carrying && IsFinite(b.target.p_W()) && near(b.target.p_W()))
      consistent = false;
    for (int k = 0; k < b.objects_placed && k < static_cast<int>(b.places.size()); ++k) {
      if (sighted && near(b.places[k])) consistent = false;
    }
    for (const Eigen::Vector3d& p : b.pending) {
      if (sighted && near(p)) consistent = false;
    }
    if (sighted && tick.gripper.holding() && (s.p_WO - tick.p_WE()).norm() < p_.hand_radius_m) {
      consistent = false;
    }
    // count the frames in a row with a consistent sighting in one place
    if (s.last_detection_s != e.frame_s) {
      e.frame_s = s.last_detection_s;
      if (!consistent) {
        e.frames = 0;
      } else if (e.frames > 0 && (s.p_WO - e.p_WO).norm() < p_.consistent_spread_m) {
        ++e.frames;
      } else {
        e.frames = 1;
        e.p_WO = s.p_WO;
      }
    }
    if (!sighted) e.frames = 0;
    e.consistent = consistent;
    e.found = consistent && e.frames >= p_.consistent_frames;
    if (e.found) b.p_W_fallen = s.p_WO;
  }

  LookAtSoundParameters p_;
  SoundLook kind_;
};

class LookAtSound : public MotionController {
 public:
  LookAtSound(const LookAtSoundParameters& p, SoundLook kind) : p_(p), kind_(kind) {}
  std::unique_ptr<MotionRun> Start(TickContext& tick, const PlaceContext&) const override {
    if (kind_ == SoundLook::kSearch) tick.belief.search = SearchEvidence{};
    return std::make_unique<LookAtSoundRun>(p_, kind_);
  }
  std::optional<ExpectedObject> Expectation(const TaskBelief& belief,
                                            const TaskModel& model) const override {
    // searching after a sound: whatever lies where the head looks; the search that checks
    // sightings against the sound tells perception the cone of those that would explain it
    if (kind_ == SoundLook::kReport) return std::nullopt;
    ExpectedObject e{belief.p_W_look, std::numeric_limits<double>::infinity(), std::nullopt};
    if (kind_ == SoundLook::kSearch && belief.sound) {
      const double half_angle_deg = ToleranceDeg(p_, model, belief, *belief.sound);
      e.cone = ExpectedObject::Cone{belief.sound->p_WM, belief.sound->u_W.normalized(),
                                    half_angle_deg * M_PI / 180.0};
    }
    return e;
  }
  bool observes() const override { return true; }

 private:
  LookAtSoundParameters p_;
  SoundLook kind_;
};

template <SoundLook kKind>
class LookAtSoundAs : public LookAtSound {
 public:
  explicit LookAtSoundAs(const LookAtSoundParameters& p) : LookAtSound(p, kKind) {}
};

}  // namespace

void RegisterLookControllers(Vocabulary& v) {
  v.Register<Hold, MotionController>(
      "hold", "keep the arm where it is and move nothing (a process running it lets others move)",
      Schema<NoParameters>(), "B");
  v.Register<LookForObject, MotionController>(
      "look_for_object",
      "point the head where the task expects its object; every fresh sighting of the skill's "
      "camera is fused into the target",
      LookForObjectSchema(), "H");
  v.Register<LookAtSoundAs<SoundLook::kSearch>, MotionController>(
      "head_look_at",
      "point the head along the newest sound's direction, where it meets the support, and "
      "check what the skill's camera sees there against the sound (audio-visual consistency)",
      SearchSchema(), "H");
  v.Register<LookAtSoundAs<SoundLook::kScan>, MotionController>(
      "head_scan", "sweep the head about the newest sound's direction (a widened search)",
      ScanSchema(), "H");
  v.Register<LookAtSoundAs<SoundLook::kReport>, MotionController>(
      "report", "look along the newest sound's direction while a report is made", SoundRaySchema(),
      "H");
}

}  // namespace kitchensim::control::vocabulary
