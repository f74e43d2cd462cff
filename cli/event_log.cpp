#include "cli/event_log.h"

#include <algorithm>
#include <map>
#include <optional>
#include <set>

#include "common/csv.h"

namespace kitchensim::cli {
namespace {

bool IsKey(const std::string& text) {
  if (text.empty() || !(text[0] >= 'a' && text[0] <= 'z')) return false;
  return std::all_of(text.begin(), text.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

// `key=value;...` as pairs when every part is one (a key is a snake_case name), else nothing:
// prose that happens to hold an '=' stays prose.
std::optional<std::map<std::string, std::string>> DetailFields(const std::string& detail) {
  if (detail.empty()) return std::map<std::string, std::string>{};
  std::map<std::string, std::string> fields;
  std::size_t start = 0;
  while (start <= detail.size()) {
    const std::size_t end = std::min(detail.find(';', start), detail.size());
    const std::string part = detail.substr(start, end - start);
    const std::size_t eq = part.find('=');
    if (eq == std::string::npos || !IsKey(part.substr(0, eq))) return std::nullopt;
    fields[part.substr(0, eq)] = part.substr(eq + 1);
    start = end + 1;
  }
  return fields;
}

}  // namespace

std::size_t EventLog::Count(const std::string& category) const {
  return static_cast<std::size_t>(std::count_if(
      rows_.begin(), rows_.end(), [&](const EventRow& r) { return r.category == category; }));
}

std::string EventLog::ToCsv() const {
  std::vector<const EventRow*> sorted;
  for (const auto& r : rows_) sorted.push_back(&r);
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const EventRow* a, const EventRow* b) { return a->time_s < b->time_s; });
  // the detail columns: every key any event has
  std::vector<std::optional<std::map<std::string, std::string>>> details;
  std::set<std::string> keys;
  for (const EventRow* r : sorted) {
    details.push_back(DetailFields(r->detail));
    if (details.back()) {
      for (const auto& [key, value] : *details.back()) keys.insert(key);
    }
  }
  std::vector<std::string> header = {"time_s", "category", "kind", "subject", "other",
                                     "value",  "x_m",      "y_m",  "z_m"};
  header.insert(header.end(), keys.begin(), keys.end());
  header.push_back("note");
  std::string out = CsvRow(header);
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    const EventRow& r = *sorted[i];
    std::vector<std::string> fields = {FormatDouble(r.time_s),
                                       r.category,
                                       r.kind,
                                       r.subject,
                                       r.other,
                                       FormatOptionalDouble(r.value),
                                       FormatOptionalDouble(r.p_W.x()),
                                       FormatOptionalDouble(r.p_W.y()),
                                       FormatOptionalDouble(r.p_W.z())};
    for (const std::string& key : keys) {
      std::string value;
      if (details[i]) {
        if (const auto it = details[i]->find(key); it != details[i]->end()) value = it->second;
      }
      fields.push_back(value);
    }
    fields.push_back(details[i] ? "" : r.detail);
    out += CsvRow(fields);
  }
  return out;
}

}  // namespace kitchensim::cli
