#pragma once

#include <Eigen/Core>
#include <string>

#include "sim/scene/acoustic_material.h"

namespace kitchensim::sim {

/// One impact between two bodies: a new contact, or a sharp rise of the contact impulse, whose
/// normal impulse exceeds the world's threshold. sim/acoustics synthesises sounds from exactly
/// this stream.
struct ImpactEvent {
  double time_s = 0.0;            ///< simulation time of the physics step that resolved it
  Eigen::Vector3d p_W;            ///< contact point in the world [m] (impulse-weighted mean)
  Eigen::Vector3d n_W;            ///< contact normal in the world, pointing from b towards a
  double impulse_Ns = 0.0;        ///< summed normal impulse of the step [N s]
  double normal_speed_mps = 0.0;  ///< relative normal approach speed before the step [m/s]
  std::string node_a;             ///< scene node of the first body
  std::string node_b;             ///< scene node of the second body
  AcousticMaterial material_a = AcousticMaterial::kNone;
  AcousticMaterial material_b = AcousticMaterial::kNone;
  double mass_a_kg = 0.0;  ///< 0 for static and kinematic bodies (infinite mass)
  double mass_b_kg = 0.0;
};

}  // namespace kitchensim::sim
