#pragma once

// What the standard vocabulary's entries share: the sighting of a skill's camera, its E, and the
// executive's derived kinematics. Not API.

#include <Eigen/Core>
#include <cmath>

#include "control/task/parameters.h"
#include "control/task/target_estimate.h"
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

/// Fuse the skill's camera's fresh detection into the task's target estimate, weighted by the
/// quality monitor's noise feature (the spread of the recent estimates, an RMS distance in 3-D:
/// per axis noise / sqrt(3); the predicted error before three estimates are at hand). Taking the
/// larger of spread and the estimator's predicted error instead was measured and is worse: on 24
/// seeds of the policy ranking the median place error rose from 0.71 to 0.94 mm (global) and
/// from 0.60 to 0.91 mm (head-only).
inline void FuseSkillSighting(TickContext& tick, const PlaceContext& place,
                              const TargetFusion& fusion) {
  const ObjectSighting* s = SkillSighting(tick, place);
  if (!s || !s->estimate.detected || !s->estimate.features.fresh || !IsFinite(s->p_WO)) return;
  double spread_m = s->estimate.features.noise_m;
  if (!std::isfinite(spread_m)) spread_m = std::sqrt(s->estimate.covariance.trace());
  // the frame-to-frame spread per axis, and the calibration's error, which it does not show
  const double calibration_m = std::isfinite(s->calibration_sigma_m) ? s->calibration_sigma_m : 0.0;
  tick.belief.target.Fuse(tick.model.skill(place.skill).camera, s->p_WO, spread_m / std::sqrt(3.0),
                          calibration_m, s->estimate.time_s, fusion);
}

/// A controller's TargetFusion, from the keys AddTargetFusionKeys declares.
template <class P>
TargetFusion FusionOf(const P& p) {
  return {p.target_drift_mps, p.target_gate_sigma, p.target_restart_count};
}

/// The three keys, in its gains, of a controller that fuses its camera's sightings into the
/// target (TargetFusion).
template <class P>
void AddTargetFusionKeys(Schema<P>& s) {
  s.Number("target_drift_mps", "gains", "m/s", 0.0, 1.0,
           "the target may creep this fast between measurements (the fused estimate's variance "
           "grows by (drift * dt)^2)",
           &P::target_drift_mps)
      .Number("target_gate_sigma", "gains", "", 1.0, 100.0,
              "a measurement this many sigmas of their combined spread off the estimate is "
              "inconsistent with it (target_restart_count says when that means a move)",
              &P::target_gate_sigma)
      .Integer("target_restart_count", "gains", 1, 1000,
               "this many inconsistent measurements in a row (or one at least as precise as the "
               "estimate) mean the object moved: the estimate restarts from the newest",
               &P::target_restart_count);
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
