// Controllers of the hand: grasping, localising by touch, and the two put-downs (guarded by the
// wrist force-torque sensor, or by height alone).

#include <algorithm>
#include <optional>

#include "control/task/touch_probe.h"
#include "control/task/vocabulary.h"
#include "control/task/vocabulary/standard_vocabulary.h"
#include "control/task/vocabulary/vocabulary_support.h"

namespace kitchensim::control::vocabulary {
namespace {

MotionCommand HoldCommand(const TickContext& tick) {
  MotionCommand c;
  c.X_WD = tick.belief.X_WE_hold;
  return c;
}

// --- grasp ------------------------------------------------------------------------------------

struct GraspParameters {
  double grip_force_n = 40.0;
};

// The fingers close at the target's grasp pose: the approach ends within its tolerance of it
// (1 cm), and what is left of that would otherwise stay in the hand as an offset along the pads
// (the pads centre the object across them only).
class GraspRun : public MotionRun {
 public:
  MotionCommand Step(TickContext& tick, const PlaceContext&) override {
    MotionCommand c = HoldCommand(tick);
    if (internal::IsFinite(tick.belief.target.p_W())) {
      c.X_WD = tick.model.GraspPose(tick.belief.target.p_W());
    }
    return c;
  }
};

class Grasp : public MotionController {
 public:
  explicit Grasp(const GraspParameters& p) : p_(p) {}
  std::unique_ptr<MotionRun> Start(TickContext& tick, const PlaceContext&) const override {
    tick.gripper.set_grip_force(p_.grip_force_n);
    tick.gripper.Close();
    tick.belief.last_contact_s = tick.time_s();
    return std::make_unique<GraspRun>();
  }
  bool hand_in_contact() const override { return true; }

 private:
  GraspParameters p_;
};

// --- touch_probe ------------------------------------------------------------------------------

// The probe's options (control/task/touch_probe.h) and the speed of its moves.
struct TouchParameters : TouchProbeOptions {
  double speed_fraction = 0.6;
};

Schema<TouchParameters> TouchSchema() {
  Schema<TouchParameters> s;
  s.Number("grid_step_m", "set_points", "m", 0.001, 0.5,
           "grid spacing along the closing axis (twice that across it)",
           &TouchParameters::grid_step_m)
      .Integer("grid_size", "set_points", 1, 51, "grid points a side (odd: the expectation is one)",
               &TouchParameters::grid_size)
      .Number("descent_m", "set_points", "m", 0.0, 1.0,
              "the guarded descent to the grasp height starts this high",
              &TouchParameters::descent_m)
      .Number("approach_speed_mps", "set_points", "m/s", 0.001, 1.0, "descent speed",
              &TouchParameters::approach_speed_mps)
      .Number("contact_force_n", "set_points", "N", 0.01, 1000.0,
              "an upward force change this large at the wrist: the fingers landed on something",
              &TouchParameters::contact_force_N)
      .Number("width_tolerance_m", "set_points", "m", 0.0, 0.1,
              "fingers stopped within this of the object's width hold it",
              &TouchParameters::width_tolerance_m)
      .Number("pad_half_width_m", "set_points", "m", 0.0, 0.1,
              "half the pads' extent across the closing axis (the probe's accuracy across it)",
              &TouchParameters::pad_half_width_m)
      .Number("speed_fraction", "gains", "", 0.01, 1.0, "of the robot's tcp speed",
              &TouchParameters::speed_fraction);
  return s;
}

class TouchRun : public MotionRun {
 public:
  TouchRun(const TouchProbeOptions& options, const Eigen::Vector3d& p_W_grasp, double speed)
      : probe_(options, p_W_grasp), speed_fraction_(speed) {}
  MotionCommand Step(TickContext& tick, const PlaceContext&) override {
    const TouchProbeOutput out = probe_.Step({tick.p_WE(), tick.observation.f_W.z(),
                                              tick.gripper.state(), tick.gripper.contact_width()});
    MotionCommand c = HoldCommand(tick);
    c.X_WD.linear() = TopDownGraspRotation();
    c.X_WD.translation() = out.p_WD;
    if (out.gripper == TouchProbeOutput::Gripper::kOpen) tick.gripper.Open();
    if (out.gripper == TouchProbeOutput::Gripper::kClose) {
      tick.gripper.Close();
      tick.belief.last_contact_s = tick.time_s();
    }
    if (probe_.found()) tick.belief.p_W_touched = probe_.p_W_found();
    c.look_at = tick.belief.p_W_search;
    c.speed_fraction = speed_fraction_;
    return c;
  }

 private:
  TouchProbe probe_;
  double speed_fraction_;
};

class Touch : public MotionController {
 public:
  explicit Touch(const TouchParameters& p) : p_(p) {}
  std::unique_ptr<MotionRun> Start(TickContext& tick, const PlaceContext&) const override {
    TouchProbeOptions options = p_;
    options.object_width_m = tick.model.spec().object_width_m;
    tick.belief.p_W_touched.reset();
    return std::make_unique<TouchRun>(
        options, tick.model.GraspPose(tick.belief.p_W_search).translation(), p_.speed_fraction);
  }
  bool hand_in_contact() const override { return true; }

 private:
  TouchParameters p_;
};

// --- guarded_move, place_blind ----------------------------------------------------------------

// Lowering the held object at the place until it stands on the support, then letting go.
struct PutDownParameters {
  double approach_speed_mps = 0.03;
  double contact_force_n = 3.0;
  double release_height_m = 0.004;
  double lead_s = 0.25;
  double undershoot_m = 0.02;
};

enum class ContactBy { kForce, kHeight };

Schema<PutDownParameters> PutDownSchema(ContactBy by) {
  Schema<PutDownParameters> s;
  s.Number("approach_speed_mps", "set_points", "m/s", 0.001, 1.0, "descent speed",
           &PutDownParameters::approach_speed_mps)
      .Number("lead_s", "set_points", "s", 0.01, 10.0,
              "the set-point leads the tcp downwards by this long at the descent speed",
              &PutDownParameters::lead_s)
      .Number("undershoot_m", "set_points", "m", 0.0, 0.5,
              "... but goes no lower than this below the grasp height",
              &PutDownParameters::undershoot_m);
  if (by == ContactBy::kForce) {
    s.Number("contact_force_n", "set_points", "N", 0.01, 1000.0,
             "the support takes the object's weight: an upward change of the wrist force this "
             "large is contact",
             &PutDownParameters::contact_force_n);
  } else {
    s.Number("release_height_m", "set_points", "m", 0.0, 0.5,
             "contact is the tcp within this of the grasp height above the support (no force "
             "sensing)",
             &PutDownParameters::release_height_m);
  }
  return s;
}

class PutDownRun : public MotionRun {
 public:
  PutDownRun(const PutDownParameters& p, ContactBy by, double baseline_N)
      : p_(p), by_(by), baseline_N_(baseline_N) {}
  MotionCommand Step(TickContext& tick, const PlaceContext&) override {
    TaskBelief& b = tick.belief;
    const TaskSpec& spec = tick.model.spec();
    const Eigen::Vector3d p_WE = tick.p_WE();
    MotionCommand c = HoldCommand(tick);
    c.X_WD.linear() = TopDownGraspRotation();
    const double put_z = b.p_W_place.z() + spec.grasp_height_m;  // B's support
    const bool contact = by_ == ContactBy::kForce
                             ? tick.observation.f_W.z() - baseline_N_ > p_.contact_force_n
                             : p_WE.z() < put_z + p_.release_height_m;
    if (!b.released && contact) {
      b.released = true;
      b.last_contact_s = tick.time_s();
      tick.gripper.Open();
      b.X_WE_hold = tick.X_WE;
    }
    if (b.released) {
      c.X_WD = b.X_WE_hold;
    } else {
      // the tcp where the object, as it sits in the hand, comes down on B
      const Eigen::Vector3d p_W_tcp = b.held.TcpFor(b.p_W_place, c.X_WD.linear());
      c.X_WD.translation() = Eigen::Vector3d(
          p_W_tcp.x(), p_W_tcp.y(),
          std::max(put_z - p_.undershoot_m, p_WE.z() - p_.approach_speed_mps * p_.lead_s));
    }
    c.look_at = b.p_W_place;
    return c;
  }

 private:
  PutDownParameters p_;
  ContactBy by_;
  double baseline_N_;
};

class PutDown : public MotionController {
 public:
  PutDown(const PutDownParameters& p, ContactBy by) : p_(p), by_(by) {}
  std::unique_ptr<MotionRun> Start(TickContext& tick, const PlaceContext&) const override {
    tick.belief.released = false;
    return std::make_unique<PutDownRun>(p_, by_, tick.observation.f_W.z());
  }
  // the object meeting the support rings: the robot's own doing
  bool hand_in_contact() const override { return true; }

 private:
  PutDownParameters p_;
  ContactBy by_;
};

class GuardedMove : public PutDown {
 public:
  explicit GuardedMove(const PutDownParameters& p) : PutDown(p, ContactBy::kForce) {}
};
class PlaceBlind : public PutDown {
 public:
  explicit PlaceBlind(const PutDownParameters& p) : PutDown(p, ContactBy::kHeight) {}
};

}  // namespace

void RegisterHandControllers(Vocabulary& v) {
  Schema<GraspParameters> grasp;
  grasp.Number("grip_force_n", "gains", "N", 0.1, 1000.0, "the pads squeeze with at most this",
               &GraspParameters::grip_force_n);
  v.Register<Grasp, MotionController>(
      "grasp",
      "close the gripper at the target's grasp pose (where the hand is while none is known), "
      "until the pads hold the object",
      grasp, "E");
  v.Register<Touch, MotionController>(
      "touch_probe",
      "find the object by closing the open hand over a grid of points around where it is "
      "expected, nearest first, until the fingers stop at its width",
      TouchSchema(), "W");
  v.Register<GuardedMove, MotionController>(
      "guarded_move",
      "lower the held object above the place until the wrist force-torque sensor feels the "
      "support, then open",
      PutDownSchema(ContactBy::kForce), "W");
  v.Register<PlaceBlind, MotionController>(
      "place_blind", "lower the held object above the place to the grasp height, then open",
      PutDownSchema(ContactBy::kHeight), "W");
}

}  // namespace kitchensim::control::vocabulary
