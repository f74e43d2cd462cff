#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "common/random.h"
#include "perception/audio/multichannel_audio.h"
#include "sim/acoustics/room.h"
#include "sim/acoustics/sound_sources.h"
#include "sim/physics/impact_event.h"

namespace kitchensim::sim {

/// The acoustics of an episode: fixed at construction (model), then per episode state.
struct AcousticSceneConfig {
  double sample_rate_hz = 16000.0;
  double speed_of_sound_mps = 343.0;
  Room room = StandardKitchenRoom();
  int reflection_order = 2;  ///< image-source order; 0: free field
  /// Diffuse background noise at the microphones [dB SPL re 20 uPa, rms]; -inf or below -100:
  /// none. Low-passed (1 kHz corner) like fridge and ventilation noise.
  double background_level_db_spl = 35.0;
  /// Share of the background's power that arrives as plane waves from fixed random directions
  /// (coherent across the array, as in a diffuse field) rather than independently at each
  /// microphone; in [0, 1].
  double background_coherence = 0.7;
  int background_wave_count = 12;
  /// Self-noise of each microphone [dB SPL, rms], white (MEMS microphones: about 30 dB(A)).
  double self_noise_db_spl = 30.0;
  double max_impact_duration_s = 4.0;
  /// Taps of the direct sound's windowed-sinc fractional-delay filter (Blackman window, even,
  /// 4..64). Reflections use cubic Lagrange interpolation (4 taps), background waves linear.
  int fractional_delay_taps = 16;
};

/// What made a sound: the ground truth that sound events are compared against.
struct SoundSourceRecord {
  enum class Kind { kImpact, kAlarm, kUnknown };
  Kind kind = Kind::kImpact;
  std::string label;  ///< materials ("ceramic/wood"), "alarm", "clatter" or "speech"
  double start_time_s = 0.0;
  double end_time_s = 0.0;  ///< when the source signal ends (impacts: decayed to the floor)
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
};

std::string SoundKindName(SoundSourceRecord::Kind kind);

/// What the microphones hear, block by block: the sources of an episode propagated to each
/// microphone over the direct path and the room's image sources, plus background and self-noise.
///
/// Propagation: delay r / c rendered with a fractional delay (windowed sinc for the direct sound,
/// shorter interpolators for reflections and background; AcousticSceneConfig), 1/r spreading
/// (source signals are pressures at 1 m), image-source reflections (room.h), omnidirectional
/// sources and microphones. Geometry is evaluated once per block (a head moving 1 m/s moves a
/// microphone 1 cm in a 10 ms block: 0.5 sample of delay change at 16 kHz).
///
/// Sounds straddle blocks: each source keeps its signal until its last sample has reached every
/// microphone over every path; impacts end once decayed below the noise floor.
///
/// Determinism: impact k draws from a stream derived from the episode seed and k; the noise comes
/// from named streams, drawn block after block, so Render() must be called for non-overlapping
/// blocks in increasing time.
class AcousticScene {
 public:
  AcousticScene(AcousticSceneConfig config, std::uint64_t episode_seed);
  ~AcousticScene();
  AcousticScene(AcousticScene&&) noexcept;
  AcousticScene& operator=(AcousticScene&&) noexcept;

  /// Adds the sound of an impact (from sim::World's impact stream).
  void AddImpact(const ImpactEvent& impact);
  void AddAlarm(const AlarmSource& alarm);
  void AddUnknown(const UnknownSource& source);

  /// The pressure [Pa] at each microphone over [t_start, t_start + n_samples / rate), as
  /// [microphones x n_samples]; sample n is at time round(t_start * rate) / rate + n / rate.
  /// @param p_WMic microphone positions in the world [m] during this block (array order).
  /// @throws std::logic_error if the block starts before the end of the previous one.
  perception::MultichannelAudio Render(double t_start, int n_samples,
                                       const std::vector<Eigen::Vector3d>& p_WMic);

  const std::vector<SoundSourceRecord>& sources() const { return sources_; }
  /// Sources still sounding (background waves not counted).
  int active_voice_count() const;
  const AcousticSceneConfig& config() const { return config_; }
  /// The rms pressure of the background plus self-noise at one microphone [Pa].
  double NoiseRms() const;

 private:
  struct Voice;
  struct DelayFilter;
  struct DelayFilters;
  void AddVoice(std::int64_t first_sample, std::vector<float> signal, const Eigen::Vector3d& p_W,
                bool reflections);
  void RenderVoice(Voice& voice, std::int64_t n0, int n_samples,
                   const std::vector<Eigen::Vector3d>& p_WMic, perception::MultichannelAudio& out);

  AcousticSceneConfig config_;
  RandomStream random_;
  int impact_count_ = 0;
  int source_count_ = 0;
  std::int64_t next_sample_ = std::numeric_limits<std::int64_t>::min();
  std::vector<std::unique_ptr<Voice>> voices_;
  std::vector<std::unique_ptr<Voice>> background_;
  NoiseSampler self_noise_;
  RandomStream incoherent_random_;
  std::vector<ColouredNoise> incoherent_;  ///< per microphone
  std::vector<SoundSourceRecord> sources_;
  std::unique_ptr<DelayFilters> filters_;
};

/// Pressure [Pa rms] of a level in dB SPL re 20 uPa.
double PascalFromDbSpl(double level_db_spl);

}  // namespace kitchensim::sim
