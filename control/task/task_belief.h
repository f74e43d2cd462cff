#pragma once

#include <Eigen/Geometry>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "control/task/held_object_estimate.h"
#include "control/task/target_estimate.h"
#include "control/task/task_observation.h"

namespace kitchensim::control {

/// Where the object the task is after should be seen: a detection farther than radius_m from
/// p_W is another object (perception's data association).
struct ExpectedObject {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< [m, world]
  double radius_m = 0.0;                          ///< [m]; infinite: anywhere
  /// While a search after a sound runs: the cone of directions whose sightings explain the
  /// sound (audio-visual consistency), a hint to perception of where to look first. It does not
  /// narrow the association: a sighting outside it is still a sighting.
  struct Cone {
    Eigen::Vector3d p_W_apex = Eigen::Vector3d::Zero();  ///< the microphone array [m, world]
    Eigen::Vector3d u_W = Eigen::Vector3d::UnitX();      ///< the sound's direction, unit
    double half_angle_rad = 0.0;                         ///< the consistency tolerance [rad]
  };
  std::optional<Cone> cone;
};

/// What a search after a sound has seen so far (audio-visual consistency, sec. 5.2): a sighting
/// consistent with the sound's direction that holds in one place over consecutive frames.
struct SearchEvidence {
  bool active = false;      ///< a search is running and has settled (its evidence counts)
  bool consistent = false;  ///< this tick's sighting explains the sound
  int frames = 0;           ///< consistent frames in a row at one place
  Eigen::Vector3d p_WO = Eigen::Vector3d::Zero();  ///< where the first of them was [m]
  double frame_s = -1e300;                         ///< the newest counted frame's time [s]
  bool found = false;   ///< the search's frame count is reached: a fallen object is at p_W_fallen
  double held_s = 0.0;  ///< how long the search has run [s]
  double updated_s = -1e300;  ///< the tick this evidence is of [s]
};

/// The task's knowledge of the world (per-episode state): what the skills' hybrid motions aim
/// at and what the effects of transitions change. Generic pick-and-place notions, no names of a
/// particular task: the object being approached, where the task's object is expected, where it
/// goes, the objects queued after it, what was heard and what a search has seen. Positions are
/// in the world frame W [m].
struct TaskBelief {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  /// the object being approached: its localisations fused (NaN while unknown)
  TargetEstimate target;
  Eigen::Vector3d p_W_search = Eigen::Vector3d::Zero();  ///< where the task's object is expected
  Eigen::Vector3d p_W_place = Eigen::Vector3d::Zero();   ///< B: where it goes, on the support
  /// The place of every object taken on: B, then one per queued object picked after it.
  std::vector<Eigen::Vector3d> places;
  int objects_placed = 0;
  std::vector<Eigen::Vector3d> pending;  ///< fallen objects to pick after this one (T2)
  bool carrying = false;                 ///< grasped and not yet put down
  HeldObjectEstimate held;               ///< where what the hand holds sits in it
  /// The last consistent sighting of a fallen object (a search's finding).
  Eigen::Vector3d p_W_fallen = Eigen::Vector3d::Zero();
  SearchEvidence search;
  int widened_searches = 0;         ///< since the last sound
  std::optional<HeardSound> sound;  ///< the newest sound that was not the robot's own
  bool sound_this_tick = false;     ///< a foreign sound began this tick (the `sound` event)
  bool sound_refined = false;       ///< this tick's final report changed the sound's class
  double last_contact_s = -1e300;   ///< the hand's last own contact (a grasp, a put-down) [s]
  bool released = false;            ///< a put-down has let go of the object
  std::optional<Eigen::Vector3d> p_W_touched;  ///< a touch search's finding: the tcp then
  Eigen::Vector3d p_W_correction = Eigen::Vector3d::Zero();     ///< a corrective move's goal
  Eigen::Isometry3d X_WE_hold = Eigen::Isometry3d::Identity();  ///< where a holding skill keeps
                                                                ///< the tcp
  Eigen::Vector3d p_W_look = Eigen::Vector3d::Zero();           ///< where the head looks
  std::vector<std::string> notes;                               ///< for events.csv, this tick
};

}  // namespace kitchensim::control
