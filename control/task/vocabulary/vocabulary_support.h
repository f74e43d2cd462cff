#pragma once

// What the standard vocabulary's entries share: the sighting of a skill's camera, its E, and the
// executive's derived kinematics. Not API.

#include <Eigen/Core>
#include <cmath>

#include "control/task/task_model.h"
#include "control/task/tick_context.h"

namespace kitchensim::control::vocabulary::internal {

inline bool IsFinite(const Eigen::Vector3d& p) { return p.allFinite(); }

/// The newest sighting of the camera the place's skill localises with (SkillBinding::camera),
/// or null when the skill has none.
inline const ObjectSighting* SkillSighting(const TickContext& tick, const PlaceContext& place) {
  if (place.skill < 0) return nullptr;
  const int camera = tick.model.skill(place.skill).camera;
  if (camera < 0 || camera >= static_cast<int>(tick.observation.sightings.size())) return nullptr;
  return &tick.observation.sightings[camera];
}

/// The sighting of resource `index` (a camera resource).
inline const ObjectSighting& Sighting(const TickContext& tick, int index) {
  static const ObjectSighting kNone;
  return index < static_cast<int>(tick.observation.sightings.size())
             ? tick.observation.sightings[index]
             : kNone;
}

/// This tick's E of the place's skill.
inline double SkillEfficiency(const TickContext& tick, const PlaceContext& place) {
  return place.skill < 0 ? 1.0 : tick.utilities[place.skill].efficiency;
}

/// Where a ray from the array along a sound's direction meets the support surface, or a point at
/// a default distance along it when it does not point down (or meets the surface too near or too
/// far): where a fallen object would lie.
struct SoundRay {
  double down_threshold = 0.05;  ///< a direction with z below -this points at the support
  double default_range_m = 1.5;
  double min_range_m = 0.2;
  double max_range_m = 3.0;
};
inline Eigen::Vector3d SoundTarget(const HeardSound& sound, double surface_z_m,
                                   const SoundRay& ray) {
  const Eigen::Vector3d& u = sound.u_W;
  const Eigen::Vector3d& m = sound.p_WM;
  double t = u.z() < -ray.down_threshold ? (surface_z_m - m.z()) / u.z() : ray.default_range_m;
  if (t < ray.min_range_m || t > ray.max_range_m) t = ray.default_range_m;
  return m + t * u;
}

}  // namespace kitchensim::control::vocabulary::internal
