#include "sim/acoustics/sound_event_generator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kitchensim::sim {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
constexpr double kEventStart = 0.15;  // s of noise before each event: the floor settles

struct PropClass {
  AcousticMaterial material;
  double min_mass_kg, max_mass_kg;
};

PropClass PropFor(const std::string& component) {
  if (component == "impact_wood") return {AcousticMaterial::kWood, 0.1, 0.6};
  if (component == "impact_ceramic") return {AcousticMaterial::kCeramic, 0.1, 0.5};
  if (component == "impact_metal") return {AcousticMaterial::kMetal, 0.05, 1.5};
  if (component == "impact_glass") return {AcousticMaterial::kGlass, 0.1, 0.5};
  if (component == "impact_plastic") return {AcousticMaterial::kPlastic, 0.02, 0.3};
  if (component == "impact_cardboard") return {AcousticMaterial::kCardboard, 0.05, 0.8};
  if (component == "impact_stone") return {AcousticMaterial::kStone, 0.2, 1.0};
  throw std::invalid_argument("RenderRandomSoundEvent: unknown component " + component);
}

Eigen::Vector3d ClampInside(const Room& room, Eigen::Vector3d p) {
  for (int a = 0; a < 2; ++a) p[a] = std::clamp(p[a], room.min_W[a] + 0.1, room.max_W[a] - 0.1);
  return p;
}

// a point at horizontal distance [lo, hi] from the array, within +-spread of the heading
Eigen::Vector3d DrawAround(const Eigen::Isometry3d& X_WM, double heading, double spread_rad,
                           double lo, double hi, double height, const Room& room,
                           RandomStream& random) {
  const double azimuth = heading + random.Uniform(-spread_rad, spread_rad);
  const double distance = random.Uniform(lo, hi);
  const Eigen::Vector3d p =
      X_WM.translation() + distance * Eigen::Vector3d(std::cos(azimuth), std::sin(azimuth), 0.0);
  return ClampInside(room, Eigen::Vector3d(p.x(), p.y(), height));
}

}  // namespace

std::vector<std::string> SoundEventComponents() {
  return {"impact_wood",      "impact_ceramic", "impact_metal", "impact_glass", "impact_plastic",
          "impact_cardboard", "impact_stone",   "alarm",        "clatter",      "speech"};
}

LabelledRecording RenderRandomSoundEvent(const std::string& component,
                                         const perception::MicrophoneArray& array,
                                         const AcousticSceneConfig& config,
                                         std::optional<double> snr_db, RandomStream& random,
                                         double max_event_s) {
  LabelledRecording out;
  out.component = component;
  const double heading = random.Uniform(-30.0, 30.0) * kDegToRad;
  out.X_WM = Eigen::Translation3d(2.0, 2.0, 1.35) *
             Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()) *
             Eigen::AngleAxisd(15.0 * kDegToRad, Eigen::Vector3d::UnitY());

  AcousticSceneConfig clean = config;
  if (snr_db) {
    clean.background_level_db_spl = -200.0;
    clean.self_noise_db_spl = -200.0;
  }
  const std::uint64_t scene_seed = random.engine()();
  AcousticScene scene(clean, scene_seed);
  const double start = kEventStart + random.Uniform(0.0, 0.01);
  double length_s = 0.0;
  if (component.rfind("impact_", 0) == 0) {
    out.sound_class = perception::SoundClass::kImpact;
    const PropClass prop = PropFor(component);
    ImpactEvent impact;
    impact.time_s = start;
    impact.material_a = prop.material;
    impact.mass_a_kg = random.Uniform(prop.min_mass_kg, prop.max_mass_kg);
    const int surface = static_cast<int>(random.Integer(0, 2));
    const double height = surface == 0 ? 0.0 : (surface == 1 ? 0.9 : 0.75);
    impact.material_b = surface == 2 ? AcousticMaterial::kWood : AcousticMaterial::kStone;
    const double drop = surface == 0 ? random.Uniform(0.5, 1.0) : random.Uniform(0.05, 0.4);
    impact.normal_speed_mps = std::sqrt(2.0 * 9.81 * drop);
    impact.impulse_Ns =
        impact.mass_a_kg * impact.normal_speed_mps * (1.0 + random.Uniform(0.1, 0.5));
    impact.n_W = Eigen::Vector3d::UnitZ();
    // at least 0.5 m in 3D from the array: the floor is 1.35 m below, the counter 0.45 m
    impact.p_W =
        DrawAround(out.X_WM, heading, 120.0 * kDegToRad, 0.5, 3.0, height, config.room, random);
    scene.AddImpact(impact);
    // Most falls go on: the prop bounces (restitution 0.1-0.45 against stone or wood; each
    // bounce returns at e times the speed after a flight of 2 v / g, irregular by +-30 % as the
    // prop tumbles) and may tip over onto its side or handle later. Trained on single impacts
    // only, the classifier took every fall with a bounce for a beeping alarm.
    if (random.Uniform(0.0, 1.0) < 0.7) {
      const double restitution = random.Uniform(0.1, 0.45);
      ImpactEvent bounce = impact;
      for (int b = 0; b < 4; ++b) {
        bounce.normal_speed_mps *= restitution;
        if (bounce.normal_speed_mps < 0.3) break;
        bounce.time_s += 2.0 * bounce.normal_speed_mps / 9.81 * random.Uniform(0.7, 1.3);
        bounce.impulse_Ns = impact.mass_a_kg * bounce.normal_speed_mps * (1.0 + restitution);
        scene.AddImpact(bounce);
      }
    }
    if (random.Uniform(0.0, 1.0) < 0.4) {
      ImpactEvent tip = impact;
      tip.time_s = start + random.Uniform(0.1, 0.4);
      tip.impulse_Ns = impact.impulse_Ns * random.Uniform(0.1, 0.5);
      tip.normal_speed_mps = impact.normal_speed_mps * random.Uniform(0.1, 0.4);
      scene.AddImpact(tip);
    }
    double end_s = start;
    for (const SoundSourceRecord& s : scene.sources()) end_s = std::max(end_s, s.end_time_s);
    length_s = std::min(end_s - start, max_event_s);
  } else if (component == "alarm") {
    out.sound_class = perception::SoundClass::kAlarm;
    AlarmSource alarm;
    alarm.start_time_s = start;
    alarm.frequency_hz = random.Uniform(1500.0, 4000.0);
    alarm.beep_s = random.Uniform(0.1, 0.4);
    alarm.gap_s = random.Uniform(0.1, 0.4);
    alarm.beep_count = static_cast<int>(random.Integer(3, 6));
    alarm.amplitude_pa = random.Uniform(0.05, 0.3);
    alarm.p_W = DrawAround(out.X_WM, heading, 120.0 * kDegToRad, 1.0, 3.0, random.Uniform(0.9, 1.5),
                           config.room, random);
    scene.AddAlarm(alarm);
    length_s = std::min(scene.sources().back().end_time_s - start, max_event_s);
  } else if (component == "clatter" || component == "speech") {
    out.sound_class = perception::SoundClass::kUnknown;
    UnknownSource source;
    source.start_time_s = start;
    source.kind =
        component == "clatter" ? UnknownSource::Kind::kClatter : UnknownSource::Kind::kSpeech;
    source.duration_s = random.Uniform(0.6, 1.8);
    source.amplitude_pa = random.Uniform(0.05, 0.3);
    source.p_W = DrawAround(out.X_WM, heading, M_PI, 2.5, 4.0, random.Uniform(0.8, 1.8),
                            config.room, random);
    scene.AddUnknown(source);
    length_s = std::min(source.duration_s, max_event_s);
  } else {
    throw std::invalid_argument("RenderRandomSoundEvent: unknown component " + component);
  }
  out.truth = scene.sources().front();  // an impact's first hit; its bounces follow
  const Eigen::Vector3d p_MS = out.X_WM.inverse() * out.truth.p_W;
  out.u_M = p_MS.normalized();

  // render: the event, its decay and the detector's hangover
  const double rate = config.sample_rate_hz;
  const int block = static_cast<int>(std::lround(0.01 * rate));
  const int blocks = static_cast<int>(std::ceil((start + length_s + 0.45) / 0.01));
  std::vector<Eigen::Vector3d> p_WMic;
  for (const auto& p : array.p_MMic) p_WMic.push_back(out.X_WM * p);
  out.audio = perception::MultichannelAudio(static_cast<int>(p_WMic.size()),
                                            static_cast<std::int64_t>(blocks) * block, rate);
  const auto render_into = [&](AcousticScene& s, perception::MultichannelAudio& target) {
    for (int b = 0; b < blocks; ++b) {
      const perception::MultichannelAudio part = s.Render(b * block / rate, block, p_WMic);
      for (int c = 0; c < part.channels; ++c) {
        std::copy(part.Channel(c), part.Channel(c) + block, target.Channel(c) + b * block);
      }
    }
  };
  render_into(scene, out.audio);

  double nearest = 1e9;
  for (const auto& p : p_WMic) nearest = std::min(nearest, (out.truth.p_W - p).norm());
  out.arrival_time_s = out.truth.start_time_s + nearest / config.speed_of_sound_mps;
  const auto window_power = [&](const perception::MultichannelAudio& a) {
    const auto from = static_cast<std::int64_t>(std::lround((out.arrival_time_s - 0.004) * rate));
    const auto length = static_cast<std::int64_t>(std::lround(0.032 * rate));
    double sum = 0.0;
    for (int c = 0; c < a.channels; ++c) {
      for (std::int64_t n = from; n < from + length; ++n)
        sum += double(a.Channel(c)[n]) * a.Channel(c)[n];
    }
    return sum / (a.channels * double(length));
  };

  // noise: the scene's background and self-noise alone, scaled to the requested SNR
  if (snr_db) {
    AcousticScene noise_scene(config, DeriveSeed(scene_seed, "noise"));
    perception::MultichannelAudio noise(out.audio.channels, out.audio.frames, rate);
    render_into(noise_scene, noise);
    double noise_power = 0.0;
    for (float v : noise.samples) noise_power += double(v) * v;
    noise_power /= static_cast<double>(noise.samples.size());
    const double signal_power = window_power(out.audio);
    const double gain = std::sqrt(signal_power / std::pow(10.0, *snr_db / 10.0) / noise_power);
    for (std::size_t i = 0; i < noise.samples.size(); ++i) {
      out.audio.samples[i] += static_cast<float>(gain * noise.samples[i]);
    }
    out.snr_db = *snr_db;
  } else {
    // the audio carries the config's noise: the window's excess power over the noise power
    const double noise_power = std::pow(scene.NoiseRms(), 2);
    const double excess = std::max(window_power(out.audio) - noise_power, 1e-3 * noise_power);
    out.snr_db = noise_power > 0 ? 10.0 * std::log10(excess / noise_power) : 200.0;
  }
  return out;
}

AcousticSceneConfig RandomKitchenConfig(const AcousticSceneConfig& base, RandomStream& random) {
  AcousticSceneConfig config = base;
  config.room.SetWallAbsorption(random.Uniform(0.05, 0.4));
  config.background_level_db_spl = random.Uniform(30.0, 50.0);
  config.background_coherence = random.Uniform(0.3, 0.9);
  return config;
}

LabelledRecording RenderSetRecording(const std::string& component, int index, std::uint64_t seed,
                                     const perception::MicrophoneArray& array,
                                     std::optional<double> snr_db, double max_event_s) {
  RandomStream random(DeriveSeed(DeriveSeed(seed, component), static_cast<std::uint64_t>(index)));
  const AcousticSceneConfig config = RandomKitchenConfig(AcousticSceneConfig{}, random);
  return RenderRandomSoundEvent(component, array, config, snr_db, random, max_event_s);
}

std::optional<perception::SoundEvent> MatchEvent(
    const LabelledRecording& recording, const std::vector<perception::SoundEvent>& events) {
  for (const auto& e : events) {
    if (std::abs(e.time_s - recording.arrival_time_s) < 0.05) return e;
  }
  return std::nullopt;
}

std::optional<perception::LabelledFeatures> DetectLabelledFeatures(
    const LabelledRecording& recording, const perception::MicrophoneArray& array,
    double early_window_s) {
  // features do not depend on the classifier: a neutral one serves the detection
  const auto event = MatchEvent(
      recording,
      perception::DetectSoundEvents(recording.audio, array,
                                    perception::UninformativeSoundClassifier(early_window_s)));
  if (!event) return std::nullopt;
  return perception::LabelledFeatures{recording.component, recording.sound_class, event->features,
                                      event->early_features};
}

std::vector<perception::LabelledFeatures> GenerateClassifierTrainingSet(
    const perception::MicrophoneArray& array, int per_component, std::uint64_t seed,
    double early_window_s) {
  std::vector<perception::LabelledFeatures> samples;
  for (const std::string& component : SoundEventComponents()) {
    for (int k = 0; k < per_component; ++k) {
      const LabelledRecording recording = RenderSetRecording(component, k, seed, array);
      if (auto sample = DetectLabelledFeatures(recording, array, early_window_s)) {
        samples.push_back(std::move(*sample));
      }
    }
  }
  return samples;
}

}  // namespace kitchensim::sim
