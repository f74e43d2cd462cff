#include "cli/episode_audio.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "common/csv.h"
#include "common/input_error.h"
#include "common/random.h"

namespace kitchensim::cli {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;
// an onset this much before a source's arrival still belongs to it (the detector's frames are
// 8 ms apart and the onset is the frame's time)
constexpr double kOnsetSlack_s = 0.05;
// array poses older than this are forgotten: an event ends at most max_event_s plus the
// hangover after its onset
constexpr double kPoseHistory_s = 5.0;

std::string Field(const char* key, double value) {
  return std::string(key) + "=" + FormatDouble(value);
}

}  // namespace

EventRow SoundEventRow(const SoundEventRecord& r, const std::string& array_node) {
  const perception::SoundEvent& e = r.event;
  const perception::DirectionAngles array_angles{e.direction.azimuth_rad,
                                                 e.direction.elevation_rad};
  std::string detail = Field("azimuth_deg", r.world.azimuth_rad * kRadToDeg) + ";" +
                       Field("elevation_deg", r.world.elevation_rad * kRadToDeg) + ";" +
                       Field("array_azimuth_deg", array_angles.azimuth_rad * kRadToDeg) + ";" +
                       Field("array_elevation_deg", array_angles.elevation_rad * kRadToDeg);
  if (r.truth) {
    detail += ";" + Field("true_azimuth_deg", r.true_W.azimuth_rad * kRadToDeg) + ";" +
              Field("true_elevation_deg", r.true_W.elevation_rad * kRadToDeg) + ";" +
              Field("error_deg", r.error_rad * kRadToDeg);
  }
  detail += ";" + Field("snr_db", e.snr_db) + ";" + Field("peak_sharpness", e.peak_sharpness) +
            ";" + Field("direction_confidence", e.direction_confidence) + ";" +
            Field("duration_s", e.duration_s) +
            ";true_kind=" + (r.truth ? sim::SoundKindName(r.truth->kind) : std::string("none")) +
            ";stage=" + std::string(perception::SoundEventStageName(e.stage)) + ";" +
            "event_id=" + std::to_string(e.id) + ";" + Field("reported_s", e.reported_s);
  if (r.truth) detail += ";" + Field("true_arrival_s", r.true_arrival_s);
  EventRow row;
  row.time_s = e.time_s;
  row.category = "sound";
  row.kind = std::string(perception::SoundClassName(e.classification.sound_class));
  row.subject = array_node;
  row.other = r.truth ? r.truth->label : "";
  row.value = e.classification.confidence;
  row.p_W = r.X_WM.translation() + r.world.u_W;
  row.detail = std::move(detail);
  return row;
}

EpisodeAudio::EpisodeAudio(const ScenarioAudio& audio, std::uint64_t episode_seed,
                           bool keep_recording, perception::SoundEventReports reports)
    : audio_(audio),
      array_node_(audio.array_node_index),
      scene_(audio.acoustics, RandomStream(episode_seed).Derive("audio").seed()),
      clock_(audio.array),
      detector_(audio.array, audio.acoustics.sample_rate_hz, *audio.classifier,
                perception::SoundEventDetector::Options{}),
      keep_recording_(keep_recording),
      reports_(reports) {
  for (const ScenarioSound& sound : audio.sounds) {
    if (const auto* alarm = std::get_if<sim::AlarmSource>(&sound)) {
      scene_.AddAlarm(*alarm);
    } else {
      scene_.AddUnknown(std::get<sim::UnknownSource>(sound));
    }
  }
}

std::unique_ptr<EpisodeAudio> EpisodeAudio::Create(const Scenario& scenario,
                                                   std::uint64_t episode_seed, bool keep_recording,
                                                   perception::SoundEventReports reports) {
  if (!scenario.audio.enabled) return nullptr;
  return std::make_unique<EpisodeAudio>(scenario.audio, episode_seed, keep_recording, reports);
}

void EpisodeAudio::AddImpact(const sim::ImpactEvent& impact) { scene_.AddImpact(impact); }

Eigen::Isometry3d EpisodeAudio::PoseAt(double t_s) const {
  // the last tick that began at or before t_s; before the history, its oldest pose
  for (auto it = poses_.rbegin(); it != poses_.rend(); ++it) {
    if (it->first <= t_s) return it->second;
  }
  return poses_.empty() ? Eigen::Isometry3d::Identity() : poses_.front().second;
}

std::vector<SoundEventRecord> EpisodeAudio::Describe(
    std::vector<perception::SoundEvent> events) const {
  perception::SelectReports(events, reports_);
  const double c = audio_.acoustics.speed_of_sound_mps;
  std::vector<SoundEventRecord> out;
  for (const perception::SoundEvent& event : events) {
    SoundEventRecord r;
    r.event = event;
    r.X_WM = PoseAt(event.time_s);
    r.world = perception::ToWorld(event.direction, r.X_WM);
    const Eigen::Vector3d p_WM = r.X_WM.translation();

    // the source covering the onset that arrived last, else the one arriving nearest in time
    const sim::SoundSourceRecord* covering = nullptr;
    double covering_arrival = -std::numeric_limits<double>::infinity();
    const sim::SoundSourceRecord* nearest = nullptr;
    double nearest_gap = std::numeric_limits<double>::infinity();
    for (const sim::SoundSourceRecord& source : scene_.sources()) {
      const double travel_s = (source.p_W - p_WM).norm() / c;
      const double arrival = source.start_time_s + travel_s;
      if (event.time_s >= arrival - kOnsetSlack_s && event.time_s <= source.end_time_s + travel_s &&
          arrival > covering_arrival) {
        covering = &source;
        covering_arrival = arrival;
      }
      const double gap = std::abs(event.time_s - arrival);
      if (gap < nearest_gap) {
        nearest = &source;
        nearest_gap = gap;
      }
    }
    const sim::SoundSourceRecord* truth = covering ? covering : nearest;
    if (truth) {
      r.truth = *truth;
      r.true_arrival_s = truth->start_time_s + (truth->p_W - p_WM).norm() / c;
      const Eigen::Vector3d d_W = truth->p_W - p_WM;
      if (d_W.norm() > 1e-9) {
        r.true_u_W = d_W.normalized();
        r.true_W = perception::AnglesFromDirection(r.true_u_W);
        r.true_M = perception::AnglesFromDirection(r.X_WM.linear().transpose() * r.true_u_W);
        r.error_rad = perception::AngleBetween(r.world.u_W, r.true_u_W);
      }
    }
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<SoundEventRecord> EpisodeAudio::Advance(double t_end_s, const Eigen::Isometry3d& X_WM,
                                                    const std::function<bool(double)>& link_down) {
  poses_.emplace_back(last_t_s_, X_WM);
  while (poses_.size() > 1 && poses_[1].first < t_end_s - kPoseHistory_s) poses_.pop_front();
  last_t_s_ = t_end_s;
  std::vector<perception::SoundEvent> events;
  for (perception::MultichannelAudio& block : clock_.AdvanceTo(scene_, t_end_s, X_WM)) {
    const double middle_s =
        (static_cast<double>(frames_heard_) + 0.5 * static_cast<double>(block.frames)) /
        block.sample_rate_hz;
    frames_heard_ += block.frames;
    if (link_down && link_down(middle_s))
      std::fill(block.samples.begin(), block.samples.end(), 0.0f);
    if (keep_recording_) recorder_.Append(block);
    for (perception::SoundEvent& e : detector_.Push(block)) events.push_back(std::move(e));
  }
  return Describe(std::move(events));
}

std::vector<SoundEventRecord> EpisodeAudio::Finish() { return Describe(detector_.Flush()); }

void WriteRecordingWav(const std::filesystem::path& path,
                       const perception::MultichannelAudio& recording_pa,
                       perception::WavSampleFormat format) {
  perception::MultichannelAudio scaled = recording_pa;
  const auto scale = static_cast<float>(1.0 / kWavFullScalePa);
  for (float& s : scaled.samples) s *= scale;
  perception::WavWriteOptions options;
  options.format = format;
  perception::WriteWav(path, scaled, options);
}

}  // namespace kitchensim::cli
