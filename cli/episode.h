#pragma once

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cli/episode_profile.h"
#include "cli/frame_sink.h"
#include "cli/scenario.h"
#include "perception/audio/wav_file.h"

namespace kitchensim::cli {

/// What an episode writes, and where.
struct EpisodeOutputs {
  std::filesystem::path dir;  ///< empty: write nothing
  bool trace = true;          ///< trace.csv
  bool events = true;         ///< events.csv
  bool run_json = true;       ///< run.json
  /// What the microphone array heard, as a WAV file (empty: none; EpisodeAudio). Written even
  /// without `dir`; a scenario without an array is then an InputError.
  std::filesystem::path wav;
  perception::WavSampleFormat wav_format = perception::WavSampleFormat::kFloat32;
  /// Receives every camera frame delivered to perception (null: none; see FrameSink).
  FrameSink* frames = nullptr;
  /// When set, also receives trace.csv's text (what `render` and `export` rebuild a time from).
  std::string* trace_text = nullptr;
};

/// The decision policies an episode of `scenario` can run under: `none` (the scenario's own), and
/// with a task, the task's (global, local, random and the task file's fixed-sensor baselines).
std::vector<std::string> PolicyNames(const Scenario& scenario);
/// @throws InputError ("--policy") when `policy` is not one of PolicyNames(scenario).
void CheckPolicy(const Scenario& scenario, const std::string& policy);

/// One episode's overrides of the scenario.
struct EpisodeOverrides {
  std::optional<std::uint64_t> seed;
  std::optional<double> duration_s;
  std::string policy = "none";  ///< one of PolicyNames(scenario)
  /// Initial memory factor per skill, carried over from an earlier episode (empty: the skills'
  /// configured initial values; sweep episodes stay independent).
  std::vector<double> memory;
  /// Cooperative limits, checked once per control tick: past the deadline (steady clock) or once
  /// `*cancel` is true the episode stops and is reported failed with the reason.
  std::optional<std::chrono::steady_clock::time_point> deadline = std::nullopt;
  const std::atomic<bool>* cancel = nullptr;
  /// Render every due frame in full, read or not (render on demand off): for comparisons.
  bool render_every_frame = false;
  /// Render every frame that is rendered whole (windows off): for the comparison that windows
  /// change no measurement. Exported frames (--frames) are always whole.
  bool full_frames = false;
  /// When set, the stages' wall times are added to it (the episode benchmark).
  EpisodeProfile* profile = nullptr;
};

/// What came of an episode: one summary row.
struct EpisodeSummary {
  std::uint64_t seed = 0;
  std::string policy;              ///< as resolved: the override, else the task's, else none
  std::string configuration_hash;  ///< ConfigurationHash of the episode (run.json's)
  std::string outcome;             ///< completed | failed
  std::string failure_reason;      ///< empty on success
  double sim_time_s = 0.0;
  long physics_steps = 0;
  long control_ticks = 0;
  std::size_t impacts = 0;
  std::size_t disturbances = 0;
  // the task's figures (scenarios with a `task:`)
  bool has_task = false;
  int switches = 0;                     ///< approach switches between the cameras
  int corrections = 0;                  ///< corrective vertical and lateral moves
  int transitions = 0;                  ///< Petri-net transitions fired
  int collisions = 0;                   ///< the robot's collisions (CollisionMonitor)
  double place_error_m = std::nan("");  ///< the object's horizontal distance from B at the end
  double task_time_s = std::nan("");    ///< when the task's goal was reached
  std::vector<std::pair<std::string, double>> sampled;  ///< every random draw of the scenario
  /// Every skill's memory factor at the end, by name (a task's; for --memory-out).
  std::vector<std::pair<std::string, double>> memory;
};

/// Runs one episode of a scenario: owns the loop and its time (see DESIGN.md "One control
/// tick"). The scenario and its scene are shared read-only; everything that changes lives in
/// the episode.
EpisodeSummary RunEpisode(const Scenario& scenario, const EpisodeOverrides& overrides,
                          const EpisodeOutputs& outputs);

}  // namespace kitchensim::cli
