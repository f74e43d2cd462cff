#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

namespace kitchensim::sim {

class PhysicsWorld;

/// What the physics monitor watches for. A fault means the simulation no longer describes a
/// kitchen: a body fell through the floor or left the room (tunnelling, an explosion), moved
/// faster than anything in a kitchen, gained energy nothing gave it, or lost its pose to NaN.
struct PhysicsLimits {
  double max_speed_mps = 50.0;           ///< a body's centre of mass [m/s]
  double max_angular_speed_radps = 1e3;  ///< a body's spin [rad/s]
  /// A passive system's energy may rise above its lowest value by at most this much plus
  /// `energy_gain_fraction` of its highest [J]: contact resolution and restitution leave small
  /// numerical gains; an integration blow-up gains orders of magnitude more.
  double energy_gain_J = 1.0;
  double energy_gain_fraction = 0.25;
  /// How far beyond the room's static geometry a body may be [m] (the floor: below its bottom).
  double room_margin_m = 1.0;
  double floor_margin_m = 0.05;
  /// How far a robot joint may be beyond a limit its articulation enforces [m for a prismatic
  /// joint, rad for a revolute one]. Bullet's limit is a velocity-level constraint whose
  /// position error is corrected over a few steps, so a joint driven into its stop sits a little
  /// beyond it: at most 0.54 mm (a finger at its open stop) and 5.1 mrad (arm_joint6) in 16
  /// episodes of the case study. Ten times that: a joint further out has broken through.
  double joint_limit_margin_m = 0.005;
  double joint_limit_margin_rad = 0.05;
};

/// A fault the monitor found, for events.csv and the episode's failure reason.
struct PhysicsFault {
  enum class Kind {
    kNonFinitePose,
    kBelowFloor,
    kOutsideRoom,
    kTooFast,
    kEnergyGain,
    kJointBeyondLimit
  };
  Kind kind = Kind::kNonFinitePose;
  double time_s = 0.0;
  std::string node;  ///< the body or robot link at fault (empty for the energy of the system)
  /// z [m], distance [m], speed [m/s or rad/s], energy gained [J] or how far a joint is beyond
  /// its limit [m or rad]
  double value = 0.0;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< where the body was
  std::string reason;  ///< a sentence: what happened, with the numbers and the limit

  /// "non_finite_pose", "below_floor", "outside_room", "too_fast", "energy_gain",
  /// "joint_beyond_limit".
  const char* kind_name() const;
};

/// Watches a PhysicsWorld step by step (call Check() after every PhysicsWorld::Step()).
///
/// The room is the bounding box of the scene's static geometry (floor, walls, furniture), the
/// floor its lowest face; a scene without static geometry has neither. Dynamic bodies are
/// checked against them and against the speed limits; every node's pose must stay finite. Every
/// joint limit an articulation enforces (a btMultiBodyJointLimitConstraint in the world) holds
/// to its margin, and such a joint's rate to the speed limits (m/s for a prismatic joint, rad/s
/// for a revolute one): a drive cannot push a joint through its stop or to such rates, a
/// diverging solver can. (Robot links' speeds in the world would need Bullet's tree velocities
/// every step: a quarter of the monitor's cost again.) The
/// energy E = sum of (m v^2 / 2 + w^T I w / 2 - m g . p) counts the dynamic bodies that nothing
/// does work on in a step: bodies touching a robot link or a kinematic body, and every body
/// touching those (transitively), are driven; a body placed by a disturbance is skipped in the
/// step it was placed. Costs about 2 % of a kitchen step with its robot (bench/sim/physics_bench:
/// 2.9 us per step, 2.1 %; 1.95 % before the robot checks, measured back to back).
class PhysicsMonitor {
 public:
  /// @param world the world to watch; only read, and it must outlive the monitor.
  explicit PhysicsMonitor(const PhysicsWorld& world, const PhysicsLimits& limits = {});

  /// The first fault of the last step, if any. Once a fault is found the episode should stop:
  /// later steps are not meaningful.
  std::optional<PhysicsFault> Check();

  /// The room's box in the world frame [m], if the scene has static geometry.
  const std::optional<Eigen::AlignedBox3d>& room() const { return room_; }

 private:
  std::optional<PhysicsFault> CheckBodies();
  std::optional<PhysicsFault> CheckRobots();
  std::optional<PhysicsFault> CheckEnergy();

  const PhysicsWorld& world_;
  PhysicsLimits limits_;
  std::optional<Eigen::AlignedBox3d> room_;
  std::vector<int> dynamic_bodies_;  // indices into BulletWorld::bodies
  std::vector<double> energy_J_;     // per body at the last check, NaN: not counted
  double energy_sum_J_ = 0.0;        // the passive system's energy changes, summed
  double energy_low_J_ = 0.0;        // the lowest that sum has been
  double energy_high_J_ = 0.0;       // the highest total energy of counted bodies seen
  std::vector<char> driven_;         // per body: did work reach it this step
};

}  // namespace kitchensim::sim
