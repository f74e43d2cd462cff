#include "tests/sim/acoustics/report_statistics.h"

#include <cstdio>

#include "tests/sim/acoustics/localization_statistics.h"

namespace kitchensim::sim {
namespace {

// the class of a component, by the generator's naming: impact_* is an impact
std::string ClassOf(const std::string& component) {
  if (component.rfind("impact_", 0) == 0) return "impact";
  return component == "alarm" ? "alarm" : "unknown";
}

void AppendRow(const std::string& label, const std::map<std::string, int>& row, std::string& text) {
  char line[160];
  std::snprintf(line, sizeof(line), "  %-18s", label.c_str());
  text += line;
  for (const char* c : {"impact", "alarm", "unknown", "missed"}) {
    const auto it = row.find(c);
    std::snprintf(line, sizeof(line), " %s %3d", c, it == row.end() ? 0 : it->second);
    text += line;
  }
  text += "\n";
}

std::string Table(const std::map<std::string, std::map<std::string, int>>& confusion) {
  std::string text;
  std::map<std::string, std::map<std::string, int>> per_class;
  for (const auto& [component, row] : confusion) {
    for (const auto& [label, n] : row) per_class[ClassOf(component)][label] += n;
  }
  for (const auto& [sound_class, row] : per_class) AppendRow("[" + sound_class + "]", row, text);
  for (const auto& [component, row] : confusion) AppendRow(component, row, text);
  return text;
}

}  // namespace

void ReportStatistics::Add(const LabelledRecording& recording,
                           const std::vector<perception::SoundEvent>& reports) {
  std::vector<perception::SoundEvent> early_reports;
  for (const auto& r : reports) {
    if (r.stage == perception::SoundEventStage::kEarly) early_reports.push_back(r);
  }
  const auto early_report = MatchEvent(recording, early_reports);
  const perception::SoundEvent* final_report = nullptr;
  for (const auto& r : reports) {
    if (early_report && r.stage == perception::SoundEventStage::kFinal && r.id == early_report->id)
      final_report = &r;
  }
  const std::string truth(perception::SoundClassName(recording.sound_class));
  const auto label = [](const perception::SoundEvent* e) {
    return e ? std::string(perception::SoundClassName(e->classification.sound_class)) : "missed";
  };
  const std::string early_class = label(early_report ? &*early_report : nullptr);
  const std::string final_class = label(final_report);
  ++early[recording.component][early_class];
  ++final[recording.component][final_class];
  ++total;
  early_correct += early_class == truth;
  final_correct += final_class == truth;
  if (early_report) early_latency_s.push_back(early_report->reported_s - recording.arrival_time_s);
}

double ReportStatistics::LatencyPercentileS(double q) const {
  return Percentile(early_latency_s, q);
}

std::string ReportStatistics::Summary() const {
  char text[256];
  std::snprintf(text, sizeof(text),
                "early %d / %d (%.1f %%), final %d / %d (%.1f %%) | early latency median %.1f ms, "
                "p95 %.1f ms, max %.1f ms (%zu detected)",
                early_correct, total, 100.0 * early_correct / std::max(total, 1), final_correct,
                total, 100.0 * final_correct / std::max(total, 1), 1e3 * LatencyPercentileS(0.5),
                1e3 * LatencyPercentileS(0.95), 1e3 * LatencyPercentileS(1.0),
                early_latency_s.size());
  return text;
}

std::string ReportStatistics::ConfusionTable() const {
  return "early report (true -> reported)\n" + Table(early) + "final report (true -> reported)\n" +
         Table(final);
}

ReportStatistics MeasureReports(const perception::SoundClassifier& classifier, int per_component,
                                std::uint64_t seed, std::optional<double> snr_db,
                                const std::vector<std::string>& components, double max_event_s) {
  const perception::MicrophoneArray array = HeadArray();
  ReportStatistics statistics;
  for (const std::string& component : components) {
    for (int k = 0; k < per_component; ++k) {
      const LabelledRecording recording =
          RenderSetRecording(component, k, seed, array, snr_db, max_event_s);
      statistics.Add(recording,
                     perception::DetectSoundEvents(recording.audio, array, classifier, {},
                                                   perception::SoundEventReports::kEarlyAndFinal));
    }
  }
  return statistics;
}

perception::MicrophoneArray HeadArray() {
  return perception::LoadMicrophoneArray(std::string(KITCHENSIM_SOURCE_DIR) +
                                         "/assets/robots/head_mics.yaml");
}

}  // namespace kitchensim::sim
