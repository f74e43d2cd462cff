#include "sim/acoustics/modal_model.h"

#include <algorithm>
#include <cmath>

namespace kitchensim::sim {
namespace {

MaterialModel Model(std::vector<double> f, std::vector<double> a, double eta, double scale,
                    double youngs, double contact_noise) {
  return {std::move(f), std::move(a), eta, scale, youngs, 0.3, contact_noise};
}

// relative amplitude of the contact click, of the modal radiation scale
constexpr double kClickFraction = 0.25;
// a static (infinitely massive) body, such as a counter or the floor, rings more weakly than
// the light object that struck it: it is large and clamped
constexpr double kStaticBodyGain = 0.5;

}  // namespace

const MaterialModel& MaterialModelFor(AcousticMaterial material) {
  // frequencies [Hz], relative amplitudes, loss factor, Pa/(N s) at 1 m, Young's modulus [Pa]
  static const MaterialModel kNone = Model({}, {}, 0.03, 0.0, 1.0e10, 0.0);
  static const MaterialModel kWood =
      Model({220, 520, 940, 1600}, {1.0, 0.7, 0.45, 0.25}, 0.03, 0.6, 1.0e10, 0.3);
  static const MaterialModel kCeramic =
      Model({1250, 2750, 4300, 5900}, {1.0, 0.8, 0.6, 0.35}, 0.002, 1.0, 1.0e11, 0.1);
  static const MaterialModel kMetal =
      Model({650, 1720, 2900, 4500, 6200}, {1.0, 0.8, 0.6, 0.4, 0.25}, 0.0006, 1.0, 2.0e11, 0.1);
  static const MaterialModel kGlass =
      Model({1550, 3200, 5100, 6900}, {1.0, 0.7, 0.5, 0.3}, 0.0012, 0.9, 7.0e10, 0.1);
  static const MaterialModel kPlastic =
      Model({480, 1150, 2100, 3300}, {1.0, 0.8, 0.5, 0.3}, 0.012, 0.6, 2.5e9, 0.3);
  static const MaterialModel kCardboard =
      Model({140, 330, 610, 1050}, {1.0, 0.6, 0.35, 0.2}, 0.08, 0.3, 3.0e8, 0.6);
  static const MaterialModel kStone =
      Model({900, 2100, 3700, 5400}, {1.0, 0.6, 0.4, 0.25}, 0.008, 0.6, 5.0e10, 0.2);
  switch (material) {
    case AcousticMaterial::kNone:
      return kNone;
    case AcousticMaterial::kWood:
      return kWood;
    case AcousticMaterial::kCeramic:
      return kCeramic;
    case AcousticMaterial::kMetal:
      return kMetal;
    case AcousticMaterial::kGlass:
      return kGlass;
    case AcousticMaterial::kPlastic:
      return kPlastic;
    case AcousticMaterial::kCardboard:
      return kCardboard;
    case AcousticMaterial::kStone:
      return kStone;
  }
  return kNone;
}

std::vector<Mode> RandomiseModes(AcousticMaterial material, double sample_rate_hz,
                                 RandomStream& random) {
  const MaterialModel& model = MaterialModelFor(material);
  const double size_factor = std::exp(random.Normal(0.0, 0.10));
  const double eta = model.loss_factor * std::exp(random.Normal(0.0, 0.20));
  std::vector<Mode> modes;
  for (std::size_t i = 0; i < model.frequencies_hz.size(); ++i) {
    // draw every mode's numbers even when it is dropped, so that the stream does not depend on
    // the sample rate
    const double f = model.frequencies_hz[i] * size_factor * std::exp(random.Normal(0.0, 0.03));
    const double a = model.relative_amplitudes[i] * std::exp(random.Normal(0.0, 0.35));
    if (f >= 0.45 * sample_rate_hz) continue;
    modes.push_back({f, 1.0 / (M_PI * f * eta), a * model.amplitude_pa_per_ns});
  }
  return modes;
}

double ContactDuration(const ImpactEvent& impact) {
  const double ma = impact.mass_a_kg, mb = impact.mass_b_kg;
  double m_eff;
  if (ma > 0 && mb > 0) {
    m_eff = ma * mb / (ma + mb);
  } else if (ma > 0 || mb > 0) {
    m_eff = std::max(ma, mb);
  } else {
    m_eff = 1.0;  // two static or kinematic bodies: a nominal kilogram
  }
  const MaterialModel& a = MaterialModelFor(impact.material_a);
  const MaterialModel& b = MaterialModelFor(impact.material_b);
  const double e_star = 1.0 / ((1 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus_pa +
                               (1 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus_pa);
  double v = impact.normal_speed_mps;
  if (!(v > 0)) v = impact.impulse_Ns / m_eff;
  v = std::max(v, 0.05);
  constexpr double kRadius = 0.02;
  const double tau = 2.87 * std::pow(m_eff * m_eff / (kRadius * e_star * e_star * v), 0.2);
  return std::clamp(tau, 1e-4, 5e-3);
}

ImpactSound SynthesizeImpact(const ImpactEvent& impact, double sample_rate_hz, double floor_pa,
                             double max_duration_s, RandomStream& random) {
  ImpactSound sound;
  sound.contact_duration_s = ContactDuration(impact);
  sound.first_sample = static_cast<std::int64_t>(std::ceil(impact.time_s * sample_rate_hz));
  const double j = std::max(impact.impulse_Ns, 0.0);

  // modes of both bodies
  RandomStream random_a = random.Derive("body_a");
  RandomStream random_b = random.Derive("body_b");
  std::vector<Mode> modes_a = RandomiseModes(impact.material_a, sample_rate_hz, random_a);
  std::vector<Mode> modes_b = RandomiseModes(impact.material_b, sample_rate_hz, random_b);
  if (impact.mass_a_kg <= 0) {
    for (Mode& m : modes_a) m.amplitude_pa_per_ns *= kStaticBodyGain;
  }
  if (impact.mass_b_kg <= 0) {
    for (Mode& m : modes_b) m.amplitude_pa_per_ns *= kStaticBodyGain;
  }
  sound.modes = modes_a;
  sound.modes.insert(sound.modes.end(), modes_b.begin(), modes_b.end());

  // the length: until the envelope bound falls below the floor
  const double dt = 1.0 / sample_rate_hz;
  double length_s = sound.contact_duration_s + 0.005;
  for (const Mode& m : sound.modes) {
    const double peak = m.amplitude_pa_per_ns * j;
    if (peak > floor_pa && floor_pa > 0) {
      length_s = std::max(length_s, m.decay_s * std::log(peak / floor_pa));
    } else if (floor_pa <= 0) {
      length_s = std::max(length_s, m.decay_s * std::log(1e4));  // 80 dB down
    }
  }
  length_s = std::min(length_s, max_duration_s);
  const std::size_t count = static_cast<std::size_t>(std::ceil(length_s * sample_rate_hz)) + 1;

  // the sampled contact force: a half sine whose samples integrate to the impulse exactly
  const double t0 = sound.first_sample * dt - impact.time_s;  // in [0, dt)
  const double tau = sound.contact_duration_s;
  std::vector<double> force;
  for (double t = t0; t < tau; t += dt) force.push_back(std::sin(M_PI * t / tau));
  double integral = 0.0;
  for (double f : force) integral += f * dt;
  if (force.empty() || integral <= 0) {
    force.assign(1, 1.0);
    integral = dt;
  }
  for (double& f : force) f *= j / integral;

  std::vector<double> pressure(count, 0.0);
  // modes: y[n] = 2 r cos(w) y[n-1] - r^2 y[n-2] + r sin(w) x[n-1] has the impulse response
  // r^n sin(w n); x is the impulse per sample, F dt
  for (const Mode& m : sound.modes) {
    const double w = 2.0 * M_PI * m.frequency_hz * dt;
    const double r = std::exp(-dt / m.decay_s);
    const double a1 = 2.0 * r * std::cos(w), a2 = -r * r, b1 = r * std::sin(w);
    double y1 = 0.0, y2 = 0.0, x1 = 0.0;
    for (std::size_t n = 0; n < count; ++n) {
      const double y = a1 * y1 + a2 * y2 + b1 * x1;
      pressure[n] += m.amplitude_pa_per_ns * y;
      y2 = y1;
      y1 = y;
      x1 = n < force.size() ? force[n] * dt : 0.0;
    }
  }
  // click: the force's derivative, scaled so that its peak is kClickFraction of the modal scale
  double scale = 0.0;
  for (const Mode& m : sound.modes) scale = std::max(scale, m.amplitude_pa_per_ns);
  if (scale > 0 && force.size() >= 2) {
    const double peak_force = j * M_PI / (2.0 * tau);
    for (std::size_t n = 0; n + 1 < force.size() + 1 && n < count; ++n) {
      const double next = n + 1 < force.size() ? force[n + 1] : 0.0;
      const double prev = n == 0 ? 0.0 : force[n - 1];
      pressure[n] += kClickFraction * scale * j * 0.5 * (next - prev) / peak_force;
    }
  }
  // contact noise of both bodies: white noise decaying with a 2 ms time constant
  const double noise_level = j * (MaterialModelFor(impact.material_a).contact_noise_fraction *
                                      MaterialModelFor(impact.material_a).amplitude_pa_per_ns +
                                  MaterialModelFor(impact.material_b).contact_noise_fraction *
                                      MaterialModelFor(impact.material_b).amplitude_pa_per_ns *
                                      (impact.mass_b_kg > 0 ? 1.0 : kStaticBodyGain));
  RandomStream noise = random.Derive("contact_noise");
  const double decay_samples = 0.002 * sample_rate_hz;
  for (std::size_t n = 0; n < count && n < static_cast<std::size_t>(10 * decay_samples); ++n) {
    pressure[n] += noise_level * std::exp(-double(n) / decay_samples) * noise.Normal(0.0, 1.0);
  }
  sound.pressure_pa.assign(pressure.begin(), pressure.end());
  return sound;
}

}  // namespace kitchensim::sim
