#include "cli/trace_recorder.h"

#include <stdexcept>

#include "common/csv.h"

namespace kitchensim::cli {

int TraceRecorder::AddColumn(const std::string& name) {
  if (!rows_.empty()) throw std::logic_error("trace columns must be declared before any row");
  for (const auto& n : names_) {
    if (n == name) throw std::logic_error("duplicate trace column " + name);
  }
  names_.push_back(name);
  return static_cast<int>(names_.size()) - 1;
}

void TraceRecorder::BeginRow() { rows_.emplace_back(names_.size()); }

void TraceRecorder::Set(int column, double value) {
  rows_.back().at(column) = FormatOptionalDouble(value);
}

void TraceRecorder::Set(int column, const std::string& text) { rows_.back().at(column) = text; }

std::string TraceRecorder::ToCsv() const {
  std::string out = CsvRow(names_);
  for (const auto& row : rows_) out += CsvRow(row);
  return out;
}

}  // namespace kitchensim::cli
