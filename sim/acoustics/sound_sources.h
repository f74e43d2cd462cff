#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "common/random.h"

namespace kitchensim::sim {

/// An alarm such as a microwave's: periodic tonal beeps. Level and times are the user's.
struct AlarmSource {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< [m]
  double start_time_s = 0.0;
  double frequency_hz = 2500.0;    ///< the beeper's fundamental (piezo beepers: 2-4 kHz)
  double harmonic_fraction = 0.1;  ///< amplitude of the second harmonic, of the fundamental's
  double beep_s = 0.2;
  double gap_s = 0.2;
  int beep_count = 4;
  double amplitude_pa = 0.2;  ///< tone amplitude at 1 m [Pa] (0.2 Pa: 77 dB SPL)
};

/// A sound the robot has no model for, from outside its workspace.
struct UnknownSource {
  enum class Kind {
    kClatter,  ///< a train of short irregular broadband bursts (something rattling, cutlery)
    kSpeech,   ///< speech-like: band-limited noise (200-3500 Hz) with a syllabic envelope
  };
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< [m]
  double start_time_s = 0.0;
  Kind kind = Kind::kSpeech;
  double duration_s = 1.0;
  double amplitude_pa = 0.1;  ///< peak envelope amplitude at 1 m [Pa]
};

/// A source signal: pressure at 1 m [Pa] from global sample `first_sample` on.
struct SourceSignal {
  std::int64_t first_sample = 0;
  std::vector<float> pressure_pa;
};

/// The alarm's signal: beeps with 5 ms raised-cosine ramps (a beeper's driver switches softly).
SourceSignal SynthesizeAlarm(const AlarmSource& alarm, double sample_rate_hz);

/// The unknown sound's signal, drawn from `random` (burst times and levels, syllable lengths).
SourceSignal SynthesizeUnknown(const UnknownSource& source, double sample_rate_hz,
                               RandomStream& random);

/// White noise of zero mean and unit variance, cheaply: each 64-bit draw of the stream gives four
/// samples, each uniformly distributed (its 16-bit quarters), a tenth of the cost of a
/// Box-Muller normal. For the noise a scene renders, millions of samples per episode: low-passed
/// (the background) it is Gaussian by the central limit theorem, and what a microphone hears sums
/// it over many sources (background waves, incoherent background, self-noise). Every other draw
/// uses RandomStream::Normal.
class NoiseSampler {
 public:
  explicit NoiseSampler(RandomStream random);
  double Next() {
    if (spare_count_ == 0) Refill();
    return spare_[--spare_count_];
  }

 private:
  void Refill();
  RandomStream random_;
  double spare_[4] = {0.0, 0.0, 0.0, 0.0};
  int spare_count_ = 0;
};

/// Low-passed Gaussian noise of unit variance, block by block: the diffuse background's
/// spectrum falls off above `corner_hz` as kitchen noise (fridge, ventilation) does.
class ColouredNoise {
 public:
  ColouredNoise(double corner_hz, double sample_rate_hz, RandomStream random);
  void Generate(float* out, std::int64_t count, double rms);

 private:
  double a_;
  double scale_;
  double state_ = 0.0;
  NoiseSampler noise_;
};

}  // namespace kitchensim::sim
