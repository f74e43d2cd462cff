#include "cli/event_log.h"

#include <algorithm>

#include "common/csv.h"

namespace kitchensim::cli {

std::size_t EventLog::Count(const std::string& category) const {
  return static_cast<std::size_t>(std::count_if(
      rows_.begin(), rows_.end(), [&](const EventRow& r) { return r.category == category; }));
}

std::string EventLog::ToCsv() const {
  std::vector<const EventRow*> sorted;
  for (const auto& r : rows_) sorted.push_back(&r);
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const EventRow* a, const EventRow* b) { return a->time_s < b->time_s; });
  std::string out = CsvRow(
      {"time_s", "category", "kind", "subject", "other", "value", "x_m", "y_m", "z_m", "detail"});
  for (const EventRow* r : sorted) {
    out += CsvRow({FormatDouble(r->time_s), r->category, r->kind, r->subject, r->other,
                   FormatDouble(r->value), FormatDouble(r->p_W.x()), FormatDouble(r->p_W.y()),
                   FormatDouble(r->p_W.z()), r->detail});
  }
  return out;
}

}  // namespace kitchensim::cli
