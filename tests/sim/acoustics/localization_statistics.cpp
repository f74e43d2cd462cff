#include "tests/sim/acoustics/localization_statistics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "perception/audio/microphone_array.h"
#include "perception/audio/sound_event_detector.h"
#include "sim/acoustics/sound_event_generator.h"

namespace kitchensim::sim {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

}  // namespace

double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double index = std::clamp(q * (v.size() - 1), 0.0, v.size() - 1.0);
  const auto lo = static_cast<std::size_t>(std::floor(index));
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (index - lo) * (v[hi] - v[lo]);
}

double LocalizationErrors::MedianAzimuthDeg() const { return Percentile(azimuth_deg, 0.5); }
double LocalizationErrors::MedianElevationDeg() const { return Percentile(elevation_deg, 0.5); }
double LocalizationErrors::AnglePercentileDeg(double q) const { return Percentile(angle_deg, q); }

std::string LocalizationErrors::Summary() const {
  char text[256];
  std::snprintf(text, sizeof(text),
                "n %zu missed %d | median azimuth %.2f deg, elevation %.2f deg, angle %.2f deg | "
                "p95 azimuth %.2f, elevation %.2f, angle %.2f deg",
                angle_deg.size(), missed, MedianAzimuthDeg(), MedianElevationDeg(),
                MedianAngleDeg(), Percentile(azimuth_deg, 0.95), Percentile(elevation_deg, 0.95),
                AnglePercentileDeg(0.95));
  return text;
}

LocalizationErrors MeasureImpactLocalization(int count, double snr_db, double wall_absorption,
                                             std::uint64_t seed) {
  const auto array = perception::LoadMicrophoneArray(std::string(KITCHENSIM_SOURCE_DIR) +
                                                     "/assets/robots/head_mics.yaml");
  // the class does not matter here; any valid classifier will do
  const perception::SoundClassifier classifier = perception::UninformativeSoundClassifier(0.064);
  AcousticSceneConfig config;
  config.room.SetWallAbsorption(wall_absorption);
  const std::vector<std::string> components = SoundEventComponents();
  RandomStream random(seed);
  LocalizationErrors errors;
  for (int i = 0; i < count; ++i) {
    // localisation needs only the start of each event: 0.3 s keeps the run short
    const LabelledRecording rec =
        RenderRandomSoundEvent(components[i % 7], array, config, snr_db, random, 0.3);
    const auto event = MatchEvent(rec, perception::DetectSoundEvents(rec.audio, array, classifier));
    if (!event) {
      ++errors.missed;
      errors.azimuth_deg.push_back(180.0);
      errors.elevation_deg.push_back(180.0);
      errors.angle_deg.push_back(180.0);
      continue;
    }
    const auto truth = perception::AnglesFromDirection(rec.u_M);
    errors.azimuth_deg.push_back(
        std::abs(std::remainder(event->direction.azimuth_rad - truth.azimuth_rad, 2 * M_PI)) *
        kRadToDeg);
    errors.elevation_deg.push_back(std::abs(event->direction.elevation_rad - truth.elevation_rad) *
                                   kRadToDeg);
    errors.angle_deg.push_back(perception::AngleBetween(event->direction.u_M, rec.u_M) * kRadToDeg);
  }
  return errors;
}

}  // namespace kitchensim::sim
