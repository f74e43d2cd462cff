#pragma once

#include <cstdint>
#include <vector>

#include "common/random.h"
#include "sim/physics/impact_event.h"
#include "sim/scene/acoustic_material.h"

namespace kitchensim::sim {

/// One vibration mode of a struck body as heard at 1 m: p(t) = amplitude * J * exp(-t / decay)
/// * sin(2 pi f t) for a unit-length impulse J.
struct Mode {
  double frequency_hz = 0.0;
  double decay_s = 0.0;              ///< amplitude time constant; T60 = 6.91 * decay_s
  double amplitude_pa_per_ns = 0.0;  ///< pressure at 1 m per newton-second of impulse [Pa/(N s)]
};

/// The sound model of a material: nominal modes of a typical kitchen object made of it, a loss
/// factor eta that sets every mode's decay (decay = 1 / (pi f eta), a frequency-independent
/// loss factor as for structural damping), and the elastic constants of Hertz contact.
///
/// Values are engineering handbook orders of magnitude (loss factors: steel 1e-4..1e-3, glass
/// ~1e-3, porcelain 1e-3..5e-3, stone ~1e-2, hard plastics 1e-2..5e-2, wood 1e-2..5e-2, paperboard
/// ~1e-1; Young's moduli: steel 200 GPa, porcelain 100, glass 70, granite 50, wood 10 along the
/// grain, ABS/PP 2.5, a cardboard box's effective wall stiffness well under 1 GPa), with mode
/// frequencies of mug-, glass-, pot-, board- and box-sized objects.
struct MaterialModel {
  std::vector<double> frequencies_hz;
  std::vector<double> relative_amplitudes;
  double loss_factor = 0.01;
  double amplitude_pa_per_ns = 1.0;  ///< overall radiation at 1 m per unit impulse [Pa/(N s)]
  double youngs_modulus_pa = 1e10;
  double poisson_ratio = 0.3;
  /// Level of the broadband contact noise (surface crackle, rattling contents, the slap of a
  /// panel), as a fraction of amplitude_pa_per_ns: high for cardboard, low for hard glazed bodies.
  double contact_noise_fraction = 0.1;
};

/// The model of a material. kNone has no modes (and wood's elasticity).
const MaterialModel& MaterialModelFor(AcousticMaterial material);

/// The modes one impact excites in a body of `material`, randomised: an object-size factor
/// scales all frequencies (log-normal, 10 %), each mode is detuned (3 %), its amplitude varies
/// with the strike point (log-normal, 35 %), and the loss factor varies (log-normal, 20 %).
/// Modes at or above 0.45 `sample_rate_hz` are dropped (they would alias).
std::vector<Mode> RandomiseModes(AcousticMaterial material, double sample_rate_hz,
                                 RandomStream& random);

/// The duration [s] of the half-sine contact force of an impact, from Hertz theory for two
/// spheres: tau = 2.87 (m^2 / (R E*^2 v))^(1/5) with the effective mass m of the two bodies (a
/// static body has infinite mass), a nominal contact radius of curvature R = 2 cm, the effective
/// modulus E* of the two materials and the normal approach speed v (from the impulse when the
/// event carries none). Heavier and softer give longer pulses; clamped to [0.1 ms, 5 ms].
double ContactDuration(const ImpactEvent& impact);

/// The pressure an impact radiates at 1 m [Pa], sampled at `sample_rate_hz` from sample index
/// `first_sample` = ceil(time_s * rate) on (global sample n is at time n / rate).
struct ImpactSound {
  std::int64_t first_sample = 0;
  std::vector<float> pressure_pa;
  double contact_duration_s = 0.0;
  std::vector<Mode> modes;  ///< of both bodies, for diagnostics
};

/// Synthesises an impact by modal synthesis: the half-sine contact force (its integral is the
/// impulse) drives each body's randomised modes (two-pole resonators, impulse invariant); a
/// static body rings at half the amplitude of a free one. A short click (the derivative of the
/// contact force, acceleration noise) and a 2 ms burst of broadband contact noise are added. The
/// sound ends once its envelope at 1 m has decayed below `floor_pa`, or after `max_duration_s`.
ImpactSound SynthesizeImpact(const ImpactEvent& impact, double sample_rate_hz, double floor_pa,
                             double max_duration_s, RandomStream& random);

}  // namespace kitchensim::sim
