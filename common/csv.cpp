#include "common/csv.h"

#include <charconv>
#include <cmath>

#include "common/input_error.h"

namespace kitchensim {

std::string FormatDouble(double value) {
  if (std::isnan(value)) return "nan";
  if (value == 0.0) return "0";  // folds -0 into 0 so that traces compare equal
  char buf[64];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof(buf), value);
  (void)ec;
  return std::string(buf, ptr);
}

std::string FormatOptionalDouble(double value) {
  return std::isnan(value) ? std::string() : FormatDouble(value);
}

std::string CsvField(std::string_view text) {
  if (text.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string CsvRow(const std::vector<std::string>& fields) {
  std::string line;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) line += ',';
    line += CsvField(fields[i]);
  }
  return line + "\n";
}

std::vector<std::string> SplitCsvRow(std::string_view line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c != '\n' && c != '\r') {
      fields.back() += c;
    }
  }
  return fields;
}

std::optional<std::size_t> CsvTable::Column(std::string_view name) const {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return i;
  }
  return std::nullopt;
}

CsvTable ParseCsvTable(std::string_view text, const std::string& source) {
  CsvTable table;
  std::vector<std::string> record(1);
  bool quoted = false;
  bool any = false;  // the record holds something (a blank line is no record)
  int line = 1, record_line = 1;
  auto finish = [&] {
    if (any) {
      if (table.header.empty()) {
        table.header = std::move(record);
      } else if (record.size() != table.header.size()) {
        throw InputError(source, record_line, "",
                         "expected " + std::to_string(table.header.size()) +
                             " fields as in the header, found " + std::to_string(record.size()));
      } else {
        table.rows.push_back(std::move(record));
        table.lines.push_back(record_line);
      }
    }
    record.assign(1, std::string());
    any = false;
    record_line = line;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') ++line;
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        record.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        record.back() += c;
      }
      continue;
    }
    if (c == '"') {
      quoted = any = true;
    } else if (c == ',') {
      record.emplace_back();
      any = true;
    } else if (c == '\n') {
      finish();
    } else if (c != '\r') {
      record.back() += c;
      any = true;
    }
  }
  finish();
  if (table.header.empty()) throw InputError(source, 0, "", "expected a CSV header, found nothing");
  return table;
}

double ParseCsvNumber(const std::string& field, const std::string& source, int line,
                      const std::string& column) {
  if (field.empty()) return std::nan("");
  double value = 0.0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (ec != std::errc() || end != field.data() + field.size()) {
    throw InputError(source, line, column, "expected a number, found '" + field + "'");
  }
  return value;
}

}  // namespace kitchensim
