#include "cli/commands/localize_command.h"

#include <cmath>
#include <memory>
#include <sstream>
#include <string>

#include "cli/asset_argument.h"
#include "cli/output_format.h"
#include "cli/scenario.h"
#include "common/atomic_file.h"
#include "common/csv.h"
#include "common/input_error.h"
#include "common/message_text.h"
#include "perception/audio/microphone_array.h"
#include "perception/audio/sound_classifier.h"
#include "perception/audio/sound_event_detector.h"
#include "perception/audio/wav_file.h"

namespace kitchensim::cli {
namespace {

struct LocalizeOptions {
  std::string recording;
  std::string array;
  std::string out;
  std::string classifier = (AssetsDirectory() / "audio" / "sound_classifier.yaml").string();
  bool early = false;
};

std::string EventsCsv(const std::vector<perception::SoundEvent>& events) {
  constexpr double kRadToDeg = 180.0 / M_PI;
  std::string csv = CsvRow({"time_s", "azimuth_deg", "elevation_deg", "class", "confidence",
                            "snr_db", "peak_sharpness", "direction_confidence", "duration_s",
                            "stage", "event_id", "reported_s"});
  for (const auto& e : events) {
    csv +=
        CsvRow({FormatDouble(e.time_s), FormatDouble(e.direction.azimuth_rad * kRadToDeg),
                FormatDouble(e.direction.elevation_rad * kRadToDeg),
                std::string(perception::SoundClassName(e.classification.sound_class)),
                FormatDouble(e.classification.confidence), FormatDouble(e.snr_db),
                FormatDouble(e.peak_sharpness), FormatDouble(e.direction_confidence),
                FormatDouble(e.duration_s), std::string(perception::SoundEventStageName(e.stage)),
                std::to_string(e.id), FormatDouble(e.reported_s)});
  }
  return csv;
}

void RunLocalize(const LocalizeOptions& options, CommandContext& context) {
  if (!options.out.empty()) CheckOutputExtension(options.out, "--out", {".csv"}, "CSV");
  const perception::MicrophoneArray array = perception::LoadMicrophoneArray(options.array);
  const perception::SoundClassifier classifier =
      perception::LoadSoundClassifier(options.classifier);
  const perception::MultichannelAudio recording = perception::ReadWav(options.recording);
  if (recording.channels != static_cast<int>(array.p_MMic.size())) {
    throw InputError(options.recording, 0, "channels",
                     "expected " + std::to_string(array.p_MMic.size()) +
                         " channels, one per microphone of " + options.array + ", found " +
                         std::to_string(recording.channels));
  }
  // the detector's delays and filters are in samples at the array's rate: a recording at
  // another rate would give wrong directions without a word
  if (recording.sample_rate_hz != array.sample_rate_hz) {
    throw InputError(options.recording, 0, "sample_rate",
                     "expected " + FormatNumber(array.sample_rate_hz) + " Hz, the rate of " +
                         options.array + " (its sample_rate_hz), found " +
                         FormatNumber(recording.sample_rate_hz) +
                         " Hz: resample the recording "
                         "or set the array's rate");
  }
  const auto events =
      perception::DetectSoundEvents(recording, array, classifier, {},
                                    options.early ? perception::SoundEventReports::kEarlyAndFinal
                                                  : perception::SoundEventReports::kFinal);
  const std::string csv = EventsCsv(events);
  if (options.out.empty()) {
    context.out << csv;
  } else {
    WriteFileAtomically(options.out, csv);
    context.out << events.size() << " sound events written to " << options.out << "\n";
  }
}

}  // namespace

void AddLocalizeCommand(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<LocalizeOptions>();
  CLI::App* command = app.add_subcommand(
      "localize",
      "Detect, localise and classify the sound events of a multichannel WAV recording.\n"
      "One CSV row per event: time_s, azimuth_deg, elevation_deg (array frame: x forward, y left,\n"
      "z up; azimuth counter-clockwise from x), class (impact, alarm, unknown), confidence (of "
      "the\n"
      "class), snr_db, peak_sharpness, direction_confidence, duration_s, stage (final),\n"
      "event_id, reported_s (when the detector reported it, in the recording's time). With\n"
      "--early, each event's early report too (stage early, the same event_id, the class from\n"
      "the classifier's early window after the onset), in the order they were made.");
  command->add_option("recording", options->recording, "the WAV file (one channel per microphone)")
      ->required();
  command->add_option("--array", options->array, "the microphone array file (YAML)")
      ->required()
      ->transform(AssetArgument());
  command->add_option("--out", options->out, "write the events here (CSV) instead of stdout");
  command->add_option("--classifier", options->classifier, "the sound classifier (YAML)")
      ->capture_default_str();
  command->add_flag("--early", options->early,
                    "also write each event's early report, made a fixed window after its onset");
  command->callback([options, &context] { RunLocalize(*options, context); });
}

}  // namespace kitchensim::cli
