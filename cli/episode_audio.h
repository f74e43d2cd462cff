#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "cli/event_log.h"
#include "cli/scenario.h"
#include "cli/scenario_audio.h"
#include "perception/audio/microphone_array.h"
#include "perception/audio/sound_event_detector.h"
#include "perception/audio/wav_file.h"
#include "sim/acoustics/acoustic_scene.h"
#include "sim/acoustics/audio_clock.h"
#include "sim/physics/impact_event.h"

namespace kitchensim::cli {

/// One report of a sound event of an episode: what perception made of it and the source that made
/// it. Every event is reported twice (perception::SoundEventDetector): early, a fixed window after
/// its onset (event.stage kEarly), and final, when it has ended (kFinal), both with the same
/// event.id; a listener acts on the early report and takes the final one as a refinement.
struct SoundEventRecord {
  /// Stage and id, onset time [s], reported_s (when the report was made), direction in the array
  /// frame M, class and confidence (early: the early classifier's), snr_db and peak_sharpness
  /// (the fuzzy quality's inputs), duration.
  perception::SoundEvent event;
  Eigen::Isometry3d X_WM = Eigen::Isometry3d::Identity();  ///< the array's pose at the onset
  perception::WorldDirection world;                        ///< the estimated direction in W
  /// The scene's source nearest in time (see EpisodeAudio::Advance); nothing when the episode
  /// had no source at all (the detector fired on noise).
  std::optional<sim::SoundSourceRecord> truth;
  /// When the truth's direct sound reached the array origin [s] (its start plus the travel
  /// time); NaN without a truth. event.reported_s minus this is the report's latency.
  double true_arrival_s = std::numeric_limits<double>::quiet_NaN();
  Eigen::Vector3d true_u_W = Eigen::Vector3d::UnitX();  ///< from the array origin to the source
  perception::DirectionAngles true_W;                   ///< azimuth, elevation about world z
  perception::DirectionAngles true_M;                   ///< the same in the array frame
  double error_rad = 0.0;  ///< angle between the estimated and the true direction
};

/// The events.csv row of a sound event: category `sound`, kind the class, subject the array node,
/// other the true source's label, value the class confidence, x/y/z the point 1 m from the array
/// origin along the estimated world direction, detail
/// `azimuth_deg=..;elevation_deg=..` (world) `;array_azimuth_deg=..;array_elevation_deg=..`
/// `;true_azimuth_deg=..;true_elevation_deg=..` (world) `;error_deg=..;snr_db=..;`
/// `peak_sharpness=..;direction_confidence=..;duration_s=..;true_kind=impact|alarm|unknown|none`
/// `;stage=early|final;event_id=..;reported_s=..` (`;true_arrival_s=..` with a truth). An event
/// has two rows, early then final, with one event_id and one time_s (its onset).
EventRow SoundEventRow(const SoundEventRecord& record, const std::string& array_node);

/// The episode's audio pipeline: the scene's sounds (impacts from the physics, the scenario's
/// alarms and unknown sounds, background and self-noise) rendered at the array in 10 ms blocks,
/// and the detector that finds, localises and classifies events in them (perception/audio).
/// Model: the ScenarioAudio (array, classifier, room, levels); state: everything here.
///
///   auto audio = EpisodeAudio::Create(scenario, seed, keep_recording,
///                                     perception::SoundEventReports::kEarlyAndFinal);
///   for (impact : world.TakeImpacts()) audio->AddImpact(impact);
///   sound_events = audio->Advance(t_tick, world.world_pose(audio->array_node()));
///
/// Reports: with kEarlyAndFinal, Advance() returns both reports of every event (see
/// SoundEventRecord); with kFinal (the default) only the final ones, as a listener that waits
/// for the end of a sound wants them. The detector makes the early reports either way.
///
/// Determinism: everything random draws from streams derived from the episode seed by name
/// ("audio"), so an episode's sound does not depend on what else the episode draws.
class EpisodeAudio {
 public:
  /// @param audio the scenario's audio (enabled), which must outlive the pipeline.
  /// @param keep_recording keep every rendered block (for a WAV file): 8 channels at 16 kHz cost
  ///        512 kB per simulated second.
  EpisodeAudio(const ScenarioAudio& audio, std::uint64_t episode_seed, bool keep_recording,
               perception::SoundEventReports reports = perception::SoundEventReports::kFinal);

  /// The pipeline of a scenario, or null when its audio is off (disabled, or no array node).
  static std::unique_ptr<EpisodeAudio> Create(
      const Scenario& scenario, std::uint64_t episode_seed, bool keep_recording,
      perception::SoundEventReports reports = perception::SoundEventReports::kFinal);

  /// The scene node whose frame is the array frame M.
  int array_node() const { return array_node_; }
  const std::string& array_node_name() const { return audio_.array_node; }

  /// Adds the sound of an impact. Impacts must come before the Advance() that renders their time.
  void AddImpact(const sim::ImpactEvent& impact);

  /// Renders every whole 10 ms block ending at or before `t_end_s` with the array at X_WM (the
  /// array node's world pose now; a tick moves a head by millimetres), feeds them to the
  /// detector and returns the reports made in them, in the order they were made: an event's
  /// early report (kEarlyAndFinal only) in the tick that completes its early window (64 ms after
  /// the onset with the shipped classifier), its final report in the tick it ends in. Each
  /// report's world direction uses the array pose of the tick its onset fell in. Its truth is the
  /// source whose sound (from its arrival at the array to its end) covers the onset, the
  /// latest-arriving one when several do; otherwise the one whose arrival is nearest to the
  /// onset.
  /// While `link_down` holds (at a block's middle) the array delivers nothing: the block reaches
  /// the detector, and the recording, as silence (zeros), so that a sound made then is not heard.
  /// @pre t_end_s does not decrease from call to call.
  std::vector<SoundEventRecord> Advance(double t_end_s, const Eigen::Isometry3d& X_WM,
                                        const std::function<bool(double t_s)>& link_down = {});

  /// Ends the episode: the reports of the event still open, if any (both, when it had not been
  /// reported early yet).
  std::vector<SoundEventRecord> Finish();

  /// What the array heard so far [Pa], [microphones x frames] from time 0 (empty unless
  /// keep_recording).
  perception::MultichannelAudio Recording() const { return recorder_.Recording(); }
  const std::vector<sim::SoundSourceRecord>& sources() const { return scene_.sources(); }
  const perception::MicrophoneArray& array() const { return audio_.array; }

 private:
  std::vector<SoundEventRecord> Describe(std::vector<perception::SoundEvent> events) const;
  Eigen::Isometry3d PoseAt(double t_s) const;

  const ScenarioAudio& audio_;
  int array_node_;
  sim::AcousticScene scene_;
  sim::AudioClock clock_;
  perception::SoundEventDetector detector_;
  bool keep_recording_;
  perception::SoundEventReports reports_;
  sim::AudioRecorder recorder_;
  /// (start time of a tick's audio [s], array pose during it), recent ticks only
  std::deque<std::pair<double, Eigen::Isometry3d>> poses_;
  double last_t_s_ = 0.0;
  std::int64_t frames_heard_ = 0;  ///< frames fed to the detector so far
};

/// Full scale of the WAV files the simulator writes [Pa]: 20 Pa (120 dB SPL, a MEMS microphone's
/// acoustic overload point), so that a sample of 1.0 is 20 Pa.
inline constexpr double kWavFullScalePa = 20.0;

/// Writes a recording in pascal as a WAV file in full-scale units (kWavFullScalePa), atomically.
/// 16-bit PCM resolves the default 36 dB SPL noise floor with only about 2 quantisation steps rms;
/// float is exact. @throws InputError when the recording is empty; std::runtime_error on I/O
/// failure.
void WriteRecordingWav(const std::filesystem::path& path,
                       const perception::MultichannelAudio& recording_pa,
                       perception::WavSampleFormat format);

}  // namespace kitchensim::cli
