#include "perception/audio/sound_event_detector.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <utility>

namespace kitchensim::perception {

namespace {

double Db(double power) { return 10.0 * std::log10(std::max(power, 1e-30)); }

}  // namespace

std::string_view SoundEventStageName(SoundEventStage stage) {
  return stage == SoundEventStage::kEarly ? "early" : "final";
}

WorldDirection ToWorld(const DirectionEstimate& direction, const Eigen::Isometry3d& X_WM) {
  WorldDirection world;
  world.u_W = X_WM.linear() * direction.u_M;
  world.azimuth_rad = std::atan2(world.u_W.y(), world.u_W.x());
  world.elevation_rad = std::asin(std::clamp(world.u_W.z(), -1.0, 1.0));
  return world;
}

namespace {
// the noise spectrum is updated every 4th quiet frame with the weight of 4 frames of a 0.1
// exponential average: 1 - 0.9^4
constexpr int kNoiseUpdateFrames = 4;
constexpr double kNoiseUpdateWeight = 0.3439;
}  // namespace

struct SoundEventDetector::State {
  State(const MicrophoneArray& a, double rate_hz, SoundClassifier c, Options o, double t0)
      : array(a),
        rate(rate_hz),
        classifier(std::move(c)),
        options(std::move(o)),
        start_time_s(t0),
        channels(static_cast<int>(a.p_MMic.size())),
        frame_length(static_cast<int>(std::lround(0.016 * rate_hz))),
        hop(static_cast<int>(std::lround(0.008 * rate_hz))),
        localisation_length(static_cast<int>(std::lround(options.localisation_window_s * rate_hz))),
        pre_onset(static_cast<int>(std::lround(options.pre_onset_s * rate_hz))),
        snr_length(static_cast<int>(std::lround(options.snr_window_s * rate_hz))),
        early_length(static_cast<int>(std::lround(classifier.early.window_s * rate_hz))),
        localizer(a, localisation_length, rate_hz, options.srp),
        history(channels) {
    window = cv::Mat(1, frame_length, CV_32F);
    for (int n = 0; n < frame_length; ++n) {
      window.at<float>(0, n) =
          static_cast<float>(0.5 - 0.5 * std::cos(2.0 * M_PI * (n + 0.5) / frame_length));
    }
    const double bin_hz = rate_hz / frame_length;
    first_bin =
        std::max(1, static_cast<int>(std::ceil(options.srp.band.min_frequency_hz / bin_hz)));
    end_bin =
        std::min(frame_length / 2,
                 static_cast<int>(std::floor(options.srp.band.max_frequency_hz / bin_hz)) + 1);
    for (int n = 0; n < frame_length; ++n) window_energy += std::pow(window.at<float>(0, n), 2);
    noise_spectrum.bin_hz = rate_hz / frame_length;
    noise_rise_per_frame = std::pow(10.0, options.noise_floor_rise_db_per_s * hop / rate_hz / 10.0);
  }

  const float* At(int c, std::int64_t global) const {
    return history[c].data() + (global - history_start);
  }

  // mean power over the array of [from, from + length)
  double Power(std::int64_t from, int length) const {
    double sum = 0.0;
    for (int c = 0; c < channels; ++c) {
      const float* x = At(c, from);
      for (int n = 0; n < length; ++n) sum += double(x[n]) * x[n];
    }
    return sum / (double(channels) * length);
  }

  // the mean power spectrum over the array of one frame, bins 0 .. frame_length / 2
  std::vector<double> FrameSpectrum(std::int64_t from) {
    std::vector<double> power(frame_length / 2 + 1, 0.0);
    cv::Mat frame(1, frame_length, CV_32F), spectrum;
    for (int c = 0; c < channels; ++c) {
      const float* x = At(c, from);
      float* f = frame.ptr<float>(0);
      for (int n = 0; n < frame_length; ++n) f[n] = x[n] * window.at<float>(0, n);
      cv::dft(frame, spectrum, cv::DFT_COMPLEX_OUTPUT);
      const cv::Vec2f* bins = spectrum.ptr<cv::Vec2f>(0);
      for (int k = 0; k <= frame_length / 2; ++k) {
        power[k] += (double(bins[k][0]) * bins[k][0] + double(bins[k][1]) * bins[k][1]) / channels;
      }
    }
    return power;
  }

  // the first sample of [from, to) whose short window rises over the onset threshold
  std::int64_t RefineOnset(std::int64_t from, std::int64_t to) const {
    const int length = std::max(4, static_cast<int>(std::lround(0.002 * rate)));
    const double threshold = noise_power * std::pow(10.0, options.onset_threshold_db / 10.0);
    from = std::max(from, history_start);
    for (std::int64_t i = from; i + length <= to; i += 2) {
      if (Power(i, length) > threshold) return i + length / 2;
    }
    return from;
  }

  void Localise(bool pad) {
    const std::int64_t from = std::max(event.onset_sample - pre_onset, history_start);
    const int needed = std::max(localisation_length, snr_length);
    std::vector<const float*> pointers(channels);
    std::vector<std::vector<float>> padded;
    if (from + needed > total) {
      if (!pad) return;
      padded.assign(channels, std::vector<float>(needed, 0.0f));
      for (int c = 0; c < channels; ++c) {
        std::copy(At(c, from), At(c, total), padded[c].begin());
        pointers[c] = padded[c].data();
      }
    } else {
      for (int c = 0; c < channels; ++c) pointers[c] = At(c, from);
    }
    event.direction = localizer.Localize(pointers, &noise_spectrum);
    double power = 0.0;
    for (int c = 0; c < channels; ++c) {
      for (int n = 0; n < snr_length; ++n) power += double(pointers[c][n]) * pointers[c][n];
    }
    power /= double(channels) * snr_length;
    const double floor = std::max(event.noise_power, 1e-30);
    event.snr_db = std::clamp(Db(std::max(power - floor, 1e-2 * floor)) - Db(floor), -20.0, 60.0);
    event.localised = true;
  }

  // the mean power spectrum over the band of the event's first `frames` frames
  std::vector<double> MeanBandSpectrum(int frames) const {
    std::vector<double> mean(end_bin - first_bin, 0.0);
    for (int f = 0; f < frames; ++f) {
      for (std::size_t k = 0; k < mean.size(); ++k) {
        mean[k] += event.spectra[f][first_bin + k] / frames;
      }
    }
    return mean;
  }

  // what both reports of the open event share: onset, direction, quality features
  SoundEvent Report(SoundEventStage stage) const {
    SoundEvent out;
    out.id = event.id;
    out.stage = stage;
    out.time_s = start_time_s + event.onset_sample / rate;
    out.direction = event.direction;
    out.snr_db = event.snr_db;
    out.peak_sharpness = event.direction.peak_sharpness;
    out.direction_confidence = out.peak_sharpness / (1.0 + std::exp(-(out.snr_db - 5.0) / 2.0));
    out.early_features = event.early_features;
    return out;
  }

  // the early report from the frames of the early window heard so far
  void ReportEarly() {
    const int frames = std::min<int>(event.early_frames, static_cast<int>(event.level_db.size()));
    const std::vector<double> level(event.level_db.begin(), event.level_db.begin() + frames);
    event.early_features =
        ComputeEarlySoundFeatures(level, MeanBandSpectrum(frames), hop / rate,
                                  event.onsets_by_frame[frames - 1], classifier.early.window_s);
    SoundEvent out = Report(SoundEventStage::kEarly);
    out.duration_s = classifier.early.window_s;
    out.classification = classifier.ClassifyEarly(out.early_features);
    ready.push_back(std::move(out));
    event.early_reported = true;
  }

  void Close() {
    if (!event.early_reported) ReportEarly();
    const int frames = event.last_active_offset + 1;
    const std::vector<double> level(event.level_db.begin(), event.level_db.begin() + frames);
    SoundEvent out = Report(SoundEventStage::kFinal);
    out.features =
        ComputeSoundFeatures(level, MeanBandSpectrum(frames), hop / rate, event.onset_count);
    out.duration_s = out.features.duration_s;
    out.classification = classifier.Classify(out.features);
    ready.push_back(std::move(out));
    open = false;
  }

  void ProcessFrame(std::int64_t from) {
    const double level = Db(Power(from, frame_length));
    // the spectrum (eight DFTs) only where it is used: the first frames, every kNoiseUpdateFrames
    // quiet frame for the noise spectrum, every frame of an open event
    std::vector<double> spectrum;
    const auto compute_spectrum = [&] {
      if (spectrum.empty()) spectrum = FrameSpectrum(from);
    };
    ++frame_index;
    if (noise_power < 0) noise_power = std::pow(10.0, level / 10.0);
    const double floor_db = Db(noise_power);
    noise_power = std::min(std::pow(10.0, level / 10.0), noise_power * noise_rise_per_frame);
    double recent_min = level;
    for (double r : recent) recent_min = std::min(recent_min, r);
    recent.push_back(level);
    if (recent.size() > 3) recent.erase(recent.begin());
    if (frame_index <= 3) {  // the floors need a few frames of history
      compute_spectrum();
      const double beta = noise_spectrum.density.empty() ? 1.0 : 0.5;
      noise_spectrum.density.resize(spectrum.size(), 0.0);
      for (std::size_t k = 0; k < spectrum.size(); ++k) {
        noise_spectrum.density[k] +=
            beta * (spectrum[k] / window_energy - noise_spectrum.density[k]);
      }
      return;
    }

    const bool active = level >= floor_db + options.active_threshold_db;
    const bool candidate =
        level >= floor_db + options.onset_threshold_db && level - recent_min >= options.rise_db;
    const bool rising_edge = candidate && !previous_candidate;
    previous_candidate = candidate;

    const auto begin_event = [&] {
      open = true;
      event = {};
      event.onset_frame = frame_index;
      event.onset_sample = RefineOnset(from - hop, from + frame_length);
      event.id = ++last_id;
      // the event's frames that end within the early window after the onset (at least one)
      const std::int64_t window_end = event.onset_sample + early_length;
      event.early_frames =
          1 + static_cast<int>(std::max<std::int64_t>(0, window_end - from - frame_length) / hop);
      event.noise_power = std::pow(10.0, floor_db / 10.0);
      region_busy = true;
      region_peak_db = level;
      region_last_active = frame_index;
    };
    // the busy region's reference level follows a ringing sound down (but not an alarm's short
    // gaps), so that a sound as loud as the first is heard once the first has faded
    region_peak_db -= options.region_decay_db_per_s * hop / rate;
    if (!open) {
      const bool allowed = !region_busy || level >= region_peak_db + options.retrigger_db;
      if (rising_edge && allowed) begin_event();
    } else if (rising_edge) {
      // a sound retrigger_db louder than all of the open event so far is another sound (a fall
      // while a glass still rings), not a bounce or a beep of the same one: it ends the open
      // event and begins its own
      const double open_peak_db =
          event.level_db.empty() ? level
                                 : *std::max_element(event.level_db.begin(), event.level_db.end());
      if (event.localised && level >= open_peak_db + options.retrigger_db) {
        Close();
        begin_event();
      } else {
        ++event.onset_count;
      }
    }
    if (active) {
      region_last_active = frame_index;
      region_peak_db = std::max(region_peak_db, level);
    }
    if (region_busy && (frame_index - region_last_active) * hop > options.hangover_s * rate) {
      region_busy = false;
    }
    if (!open && !active && frame_index % kNoiseUpdateFrames == 0) {
      // the noise spectrum, from frames without sound: an exponential average over ~10 frames
      // (80 ms), updated every kNoiseUpdateFrames frames with the weight of as many
      compute_spectrum();
      const double beta = noise_spectrum.density.empty() ? 1.0 : kNoiseUpdateWeight;
      noise_spectrum.density.resize(spectrum.size(), 0.0);
      for (std::size_t k = 0; k < spectrum.size(); ++k) {
        noise_spectrum.density[k] +=
            beta * (spectrum[k] / window_energy - noise_spectrum.density[k]);
      }
    }
    if (!open) return;

    compute_spectrum();
    event.level_db.push_back(level);
    event.spectra.push_back(std::move(spectrum));
    event.onsets_by_frame.push_back(event.onset_count);
    const int offset = frame_index - event.onset_frame;
    if (active) event.last_active_offset = offset;
    if (!event.localised) Localise(false);
    if (event.localised && !event.early_reported && offset + 1 >= event.early_frames) {
      ReportEarly();
    }
    const bool quiet = (offset - event.last_active_offset) * hop > options.hangover_s * rate;
    const bool too_long = (from + frame_length - event.onset_sample) >= options.max_event_s * rate;
    if (event.localised && (quiet || too_long)) Close();
  }

  // the reports made so far, stamped with the end of the audio heard
  std::vector<SoundEvent> TakeReady() {
    for (SoundEvent& e : ready) e.reported_s = start_time_s + total / rate;
    return std::exchange(ready, {});
  }

  void Trim() {
    std::int64_t keep = next_frame - hop - frame_length;
    if (open) keep = std::min(keep, event.onset_sample - pre_onset);
    const std::int64_t drop = keep - history_start;
    if (drop > 8192) {
      for (auto& h : history) h.erase(h.begin(), h.begin() + drop);
      history_start = keep;
    }
  }

  MicrophoneArray array;
  double rate;
  SoundClassifier classifier;
  Options options;
  double start_time_s;
  int channels;
  int frame_length;
  int hop;
  int localisation_length;
  int pre_onset;
  int snr_length;
  int early_length;  ///< the early window [samples]
  SrpPhatLocalizer localizer;
  cv::Mat window;
  int first_bin = 1, end_bin = 2;
  double noise_rise_per_frame = 1.0;
  double window_energy = 0.0;
  NoiseSpectrum noise_spectrum;

  std::vector<std::vector<float>> history;  ///< per channel, from history_start to total
  std::int64_t history_start = 0;
  std::int64_t total = 0;
  std::int64_t next_frame = 0;
  int frame_index = 0;
  double noise_power = -1.0;
  std::vector<double> recent;
  bool previous_candidate = false;
  bool region_busy = false;
  double region_peak_db = -300.0;
  int region_last_active = 0;
  std::int64_t last_id = 0;

  struct OpenEvent {
    std::int64_t id = 0;
    std::int64_t onset_sample = 0;
    int onset_frame = 0;
    double noise_power = 0.0;
    std::vector<double> level_db;
    std::vector<std::vector<double>> spectra;
    std::vector<int> onsets_by_frame;  ///< onset_count as of each frame
    int last_active_offset = 0;
    int onset_count = 1;
    bool localised = false;
    DirectionEstimate direction;
    double snr_db = 0.0;
    int early_frames = 1;  ///< frames in the early window
    bool early_reported = false;
    EarlySoundFeatures early_features;
  };
  bool open = false;
  OpenEvent event;
  std::vector<SoundEvent> ready;
};

SoundEventDetector::SoundEventDetector(const MicrophoneArray& array, double sample_rate_hz,
                                       SoundClassifier classifier, Options options,
                                       double start_time_s) {
  if (array.p_MMic.size() < 2 || !(sample_rate_hz > 0)) {
    throw std::invalid_argument("SoundEventDetector: two microphones and a positive rate");
  }
  if (classifier.components.empty() || classifier.early.components.empty() ||
      !(classifier.early.window_s > 0)) {
    throw std::invalid_argument(
        "SoundEventDetector: a classifier with both stages and a positive early window");
  }
  state_ = std::make_unique<State>(array, sample_rate_hz, std::move(classifier), std::move(options),
                                   start_time_s);
}

SoundEventDetector::~SoundEventDetector() = default;

std::vector<SoundEvent> SoundEventDetector::Push(const MultichannelAudio& block) {
  State& s = *state_;
  if (block.channels != s.channels) {
    throw std::invalid_argument("SoundEventDetector: expected " + std::to_string(s.channels) +
                                " channels, found " + std::to_string(block.channels));
  }
  if (std::abs(block.sample_rate_hz - s.rate) > 1e-9) {
    throw std::invalid_argument("SoundEventDetector: sample rate mismatch");
  }
  for (int c = 0; c < s.channels; ++c) {
    s.history[c].insert(s.history[c].end(), block.Channel(c), block.Channel(c) + block.frames);
  }
  s.total += block.frames;
  while (s.next_frame + s.frame_length <= s.total) {
    s.ProcessFrame(s.next_frame);
    s.next_frame += s.hop;
  }
  s.Trim();
  return s.TakeReady();
}

std::vector<SoundEvent> SoundEventDetector::Flush() {
  State& s = *state_;
  if (s.open) {
    if (!s.event.localised) s.Localise(true);
    s.Close();
  }
  return s.TakeReady();
}

void SelectReports(std::vector<SoundEvent>& reports, SoundEventReports which) {
  if (which == SoundEventReports::kFinal) {
    std::erase_if(reports, [](const SoundEvent& e) { return e.stage == SoundEventStage::kEarly; });
  }
}

std::vector<SoundEvent> DetectSoundEvents(const MultichannelAudio& recording,
                                          const MicrophoneArray& array,
                                          const SoundClassifier& classifier,
                                          const SoundEventDetector::Options& options,
                                          SoundEventReports reports) {
  SoundEventDetector detector(array, recording.sample_rate_hz, classifier, options);
  // the same path as the episode loop: 10 ms blocks, so that a recording of an episode gives
  // the events the episode saw
  const std::int64_t block =
      std::max<std::int64_t>(1, std::lround(0.01 * recording.sample_rate_hz));
  std::vector<SoundEvent> events;
  for (std::int64_t from = 0; from < recording.frames; from += block) {
    const std::int64_t count = std::min(block, recording.frames - from);
    MultichannelAudio part(recording.channels, count, recording.sample_rate_hz);
    for (int c = 0; c < recording.channels; ++c) {
      std::copy(recording.Channel(c) + from, recording.Channel(c) + from + count, part.Channel(c));
    }
    for (SoundEvent& e : detector.Push(part)) events.push_back(std::move(e));
  }
  for (SoundEvent& e : detector.Flush()) events.push_back(std::move(e));
  SelectReports(events, reports);
  return events;
}

}  // namespace kitchensim::perception
