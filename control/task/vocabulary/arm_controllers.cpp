// Controllers that move the arm: the visual-servo approach, the two corrective moves of Fig. 13,
// carrying to the place and rising off it.

#include <algorithm>
#include <cmath>

#include "control/task/vocabulary.h"
#include "control/task/vocabulary/standard_vocabulary.h"
#include "control/task/vocabulary/vocabulary_support.h"

namespace kitchensim::control::vocabulary {
namespace {

using internal::IsFinite;
using internal::SkillEfficiency;
using internal::SkillSighting;

// --- cartesian_servo ------------------------------------------------------------------------

// The approach of sec. 5.2, closing the loop with the skill's camera. Speed adapts to E (this
// project's extension; the paper gives no law): v = max(E, min_speed_fraction) * max_speed_mps.
// A skill whose measurement is poor approaches slower, a failing one keeps a crawl so that it
// can still be corrected; at E = 1 it moves at max_speed_mps.
struct ServoParameters {
  double max_speed_mps = 0.15;
  double min_speed_fraction = 0.25;
  double position_gain = 4.0;
  double orientation_gain = 4.0;
  double hover_m = 0.25;
  double funnel_start_m = 0.005;
  double funnel_width_m = 0.03;
  double target_drift_mps = TargetFusion{}.drift_mps;
  double target_gate_sigma = TargetFusion{}.gate_sigma;
  int target_restart_count = TargetFusion{}.restart_count;
  double finger_guard_n = 8.0;
  double finger_step_m = 0.003;
  double finger_lift_m = 0.01;
};

Schema<ServoParameters> ServoSchema() {
  Schema<ServoParameters> s;
  s.Number("max_speed_mps", "gains", "m/s", 0.001, 5.0, "tcp speed at E = 1",
           &ServoParameters::max_speed_mps)
      .Number("min_speed_fraction", "gains", "", 0.0, 1.0,
              "the speed never falls below this fraction of max_speed_mps, however low E is",
              &ServoParameters::min_speed_fraction)
      .Number("position_gain", "gains", "1/s", 0.01, 100.0,
              "resolved-rate position gain (the error's time constant is its inverse)",
              &ServoParameters::position_gain)
      .Number("orientation_gain", "gains", "1/s", 0.01, 100.0, "resolved-rate orientation gain",
              &ServoParameters::orientation_gain)
      .Number("hover_m", "set_points", "m", 0.0, 2.0,
              "the approach descends from this high above the grasp pose",
              &ServoParameters::hover_m)
      .Number("funnel_start_m", "set_points", "m", 0.0, 1.0,
              "the tcp descends to the grasp height once within this of the object horizontally",
              &ServoParameters::funnel_start_m)
      .Number("funnel_width_m", "set_points", "m", 1e-4, 2.0,
              "... and is at the full hover height this much farther out (a funnel: the fingers "
              "never sweep into the object from the side)",
              &ServoParameters::funnel_width_m)
      .Number("finger_guard_n", "set_points", "N", 0.01, 1000.0,
              "an open finger's pad pressed this hard has landed on the object: the tcp stops "
              "descending",
              &ServoParameters::finger_guard_n)
      .Number("finger_step_m", "set_points", "m", 0.0, 0.05,
              "... and the target moves this far toward that finger (the object is on its side "
              "of where it was believed)",
              &ServoParameters::finger_step_m)
      .Number("finger_lift_m", "set_points", "m", 0.0, 0.1,
              "... while the tcp rises this far above where it is until the finger is free",
              &ServoParameters::finger_lift_m);
  internal::AddTargetFusionKeys(s);
  return s;
}

class ServoRun : public MotionRun {
 public:
  explicit ServoRun(const ServoParameters& p) : p_(p) {}
  MotionCommand Step(TickContext& tick, const PlaceContext& place) override {
    TaskBelief& b = tick.belief;
    MotionCommand c;
    c.X_WD = b.X_WE_hold;
    c.position_gain = p_.position_gain;
    c.orientation_gain = p_.orientation_gain;
    internal::FuseSkillSighting(tick, place, internal::FusionOf(p_));
    const bool landed = FingerLanded(tick);
    const Eigen::Vector3d p_W_target = b.target.p_W();
    if (IsFinite(p_W_target)) {
      const Eigen::Isometry3d X_WG = tick.model.GraspPose(p_W_target);
      const double e_xy = (tick.p_WE() - X_WG.translation()).head<2>().norm();
      c.X_WD = X_WG;
      c.X_WD.translation().z() +=
          p_.hover_m * std::clamp((e_xy - p_.funnel_start_m) / p_.funnel_width_m, 0.0, 1.0);
      // closed fingers would land on the object's top: descend once the gripper is open
      if (tick.gripper.state() != GripperState::kOpen) {
        c.X_WD.translation().z() = X_WG.translation().z() + p_.hover_m;
      }
      if (landed) {
        c.X_WD.translation().z() =
            std::max(c.X_WD.translation().z(), tick.p_WE().z() + p_.finger_lift_m);
      }
      c.look_at = p_W_target;
    }
    const double E = SkillEfficiency(tick, place);
    c.speed_fraction = std::max(E, p_.min_speed_fraction) * p_.max_speed_mps /
                       tick.model.robot_names().max_tcp_speed_mps;
    return c;
  }

 private:
  // Whether an open finger presses on something (the approach came down on the object's rim: the
  // target is off by more than the fingers' clearance). As it lands, the target moves toward
  // that finger's side by finger_step_m, once per landing.
  bool FingerLanded(TickContext& tick) {
    const TaskObservation& o = tick.observation;
    const bool landed = tick.gripper.state() == GripperState::kOpen &&
                        o.pad_touch_N >= p_.finger_guard_n && o.p_W_touch.has_value();
    if (landed && !landed_ && IsFinite(tick.belief.target.p_W())) {
      Eigen::Vector3d d = *o.p_W_touch - tick.p_WE();
      d.z() = 0.0;
      if (d.norm() > 1e-6) tick.belief.target.Shift(p_.finger_step_m * d.normalized());
    }
    landed_ = landed;
    return landed;
  }

  ServoParameters p_;
  bool landed_ = false;
};

class Servo : public MotionController {
 public:
  explicit Servo(const ServoParameters& p) : p_(p) {}
  std::unique_ptr<MotionRun> Start(TickContext&, const PlaceContext&) const override {
    return std::make_unique<ServoRun>(p_);
  }

 private:
  ServoParameters p_;
};

// --- vertical_correction, lateral_correction -------------------------------------------------

struct CorrectionParameters {
  double distance_m = 0.08;
  double clearance_m = 0.1;
  double fingers_clear_m = 0.06;
};

Schema<CorrectionParameters> VerticalSchema() {
  Schema<CorrectionParameters> s;
  s.Number("distance_m", "set_points", "m", 0.0, 1.0, "rise this far above where the move began",
           &CorrectionParameters::distance_m);
  return s;
}

Schema<CorrectionParameters> LateralSchema() {
  Schema<CorrectionParameters> s;
  s.Number("distance_m", "set_points", "m", 0.0, 1.0,
           "go this far beside the object, across the head's line of sight to it, away from the "
           "body (measured from the object: corrections in a row go to one point)",
           &CorrectionParameters::distance_m)
      .Number("clearance_m", "set_points", "m", 0.0, 1.0,
              "... at least this high above the grasp height (a sideways move low over the "
              "object would sweep the fingers into it)",
              &CorrectionParameters::clearance_m)
      .Number("fingers_clear_m", "set_points", "m", 0.0, 1.0,
              "below this height above the grasp height the hand first rises straight up",
              &CorrectionParameters::fingers_clear_m);
  return s;
}

class CorrectionRun : public MotionRun {
 public:
  CorrectionRun(const CorrectionParameters& p, bool lateral) : p_(p), lateral_(lateral) {}
  MotionCommand Step(TickContext& tick, const PlaceContext& place) override {
    const TaskBelief& b = tick.belief;
    const TaskSpec& spec = tick.model.spec();
    MotionCommand c;
    c.X_WD = b.X_WE_hold;
    c.X_WD.translation() = b.p_W_correction;
    // with the fingers still around the object, rise straight up first: the diagonal from
    // beside it swept a pad into it (a 0.3 m/s knock, heard as a fall)
    if (lateral_ && tick.p_WE().z() < spec.surface_z_m + spec.grasp_height_m + p_.fingers_clear_m) {
      c.X_WD.translation().head<2>() = place.p_WE_entry.head<2>();
    }
    if (IsFinite(b.target.p_W())) c.look_at = b.target.p_W();
    return c;
  }

 private:
  CorrectionParameters p_;
  bool lateral_;
};

class Correction : public MotionController {
 public:
  Correction(const CorrectionParameters& p, bool lateral) : p_(p), lateral_(lateral) {}
  std::unique_ptr<MotionRun> Start(TickContext& tick, const PlaceContext& place) const override {
    TaskBelief& b = tick.belief;
    const Eigen::Vector3d& p_WE = place.p_WE_entry;
    if (!lateral_) {
      b.p_W_correction = p_WE + Eigen::Vector3d(0, 0, p_.distance_m);
    } else {
      // sideways, perpendicular to the head's line of sight to the object (to the tcp while no
      // object is known), away from the body
      const TaskSpec& spec = tick.model.spec();
      const Eigen::Vector3d base = IsFinite(b.target.p_W()) ? b.target.p_W() : p_WE;
      Eigen::Vector3d sight = base - tick.p_WH;
      sight.z() = 0;
      Eigen::Vector3d side = Eigen::Vector3d::UnitZ().cross(sight).normalized();
      if (side.y() * p_WE.y() < 0) side = -side;
      b.p_W_correction = p_WE;
      b.p_W_correction.head<2>() = base.head<2>() + p_.distance_m * side.head<2>();
      b.p_W_correction.z() =
          std::max(b.p_W_correction.z(), spec.surface_z_m + spec.grasp_height_m + p_.clearance_m);
    }
    b.X_WE_hold.translation() = b.p_W_correction;
    return std::make_unique<CorrectionRun>(p_, lateral_);
  }
  bool corrective() const override { return true; }

 private:
  CorrectionParameters p_;
  bool lateral_;
};

class VerticalCorrection : public Correction {
 public:
  explicit VerticalCorrection(const CorrectionParameters& p) : Correction(p, false) {}
};
class LateralCorrection : public Correction {
 public:
  explicit LateralCorrection(const CorrectionParameters& p) : Correction(p, true) {}
};

// --- transport --------------------------------------------------------------------------------

struct TransportParameters {
  double speed_fraction = 0.6;
  double lift_tolerance_m = 0.03;
  double place_radius_m = 0.05;
};

Schema<TransportParameters> TransportSchema() {
  Schema<TransportParameters> s;
  s.Number("speed_fraction", "gains", "", 0.01, 1.0, "of the robot's tcp speed",
           &TransportParameters::speed_fraction)
      .Number("lift_tolerance_m", "set_points", "m", 0.0, 1.0,
              "the hand rises straight up until within this of the carrying height",
              &TransportParameters::lift_tolerance_m)
      .Number("place_radius_m", "set_points", "m", 0.0, 1.0,
              "... unless it is already this near above the place",
              &TransportParameters::place_radius_m);
  return s;
}

class TransportRun : public MotionRun {
 public:
  explicit TransportRun(const TransportParameters& p) : p_(p) {}
  MotionCommand Step(TickContext& tick, const PlaceContext&) override {
    TaskBelief& b = tick.belief;
    const TaskSpec& spec = tick.model.spec();
    MotionCommand c;
    if (b.carrying && !tick.gripper.holding()) {
      // the object slipped out of the hand: there is nothing to carry, so the hand waits where
      // it is until the listener has found the object (T1) and grasped it again
      if (!lost_hold_) b.X_WE_hold = tick.X_WE;
      lost_hold_ = true;
      c.X_WD = b.X_WE_hold;
      return c;
    }
    lost_hold_ = false;
    const Eigen::Vector3d p_WE = tick.p_WE();
    c.X_WD = b.X_WE_hold;
    c.X_WD.linear() = TopDownGraspRotation();
    const double carry_z = spec.surface_z_m + spec.carry_height_m;
    // the tcp above B such that the object, as it sits in the hand, is above B
    const Eigen::Vector3d p_W_tcp = b.held.TcpFor(b.p_W_place, c.X_WD.linear());
    if (p_WE.z() < carry_z - p_.lift_tolerance_m &&
        (p_WE - p_W_tcp).head<2>().norm() > p_.place_radius_m) {
      c.X_WD.translation() = Eigen::Vector3d(p_WE.x(), p_WE.y(), carry_z);  // lift first
    } else {
      c.X_WD.translation() = Eigen::Vector3d(p_W_tcp.x(), p_W_tcp.y(), carry_z);
    }
    c.look_at = b.p_W_place;
    c.speed_fraction = p_.speed_fraction;
    return c;
  }

 private:
  TransportParameters p_;
  bool lost_hold_ = false;
};

class Transport : public MotionController {
 public:
  explicit Transport(const TransportParameters& p) : p_(p) {}
  std::unique_ptr<MotionRun> Start(TickContext&, const PlaceContext&) const override {
    return std::make_unique<TransportRun>(p_);
  }

 private:
  TransportParameters p_;
};

// --- retreat ----------------------------------------------------------------------------------

struct RetreatParameters {
  double speed_fraction = 1.0;
};

class RetreatRun : public MotionRun {
 public:
  explicit RetreatRun(const RetreatParameters& p) : p_(p) {}
  MotionCommand Step(TickContext& tick, const PlaceContext&) override {
    const TaskSpec& spec = tick.model.spec();
    const Eigen::Vector3d p_WE = tick.p_WE();
    MotionCommand c;
    c.X_WD = tick.X_WE;
    c.X_WD.translation() =
        Eigen::Vector3d(p_WE.x(), p_WE.y(), spec.surface_z_m + spec.carry_height_m);
    c.speed_fraction = p_.speed_fraction;
    return c;
  }

 private:
  RetreatParameters p_;
};

class Retreat : public MotionController {
 public:
  explicit Retreat(const RetreatParameters& p) : p_(p) {}
  std::unique_ptr<MotionRun> Start(TickContext&, const PlaceContext&) const override {
    return std::make_unique<RetreatRun>(p_);
  }
  bool hand_in_contact() const override { return true; }

 private:
  RetreatParameters p_;
};

}  // namespace

void RegisterArmControllers(Vocabulary& v) {
  v.Register<Servo, MotionController>(
      "cartesian_servo",
      "approach the target (the skill's camera's fresh estimates fused with the earlier ones) "
      "from above to the grasp pose; speed max(E, min_speed_fraction) * max_speed_mps",
      ServoSchema(), "W");
  v.Register<VerticalCorrection, MotionController>(
      "vertical_correction", "rise straight up (Fig. 13a: the palm camera's view is blocked)",
      VerticalSchema(), "W");
  v.Register<LateralCorrection, MotionController>(
      "lateral_correction",
      "move sideways across the head's line of sight to the object (Fig. 13b: the stereo "
      "camera's view is blocked)",
      LateralSchema(), "W");
  v.Register<Transport, MotionController>(
      "transport", "lift the held object to the carrying height and carry it above the place",
      TransportSchema(), "W");
  Schema<RetreatParameters> retreat;
  retreat.Number("speed_fraction", "gains", "", 0.01, 1.0, "of the robot's tcp speed",
                 &RetreatParameters::speed_fraction);
  v.Register<Retreat, MotionController>(
      "retreat", "raise the open hand straight up to the carrying height", retreat, "W");
}

}  // namespace kitchensim::control::vocabulary
