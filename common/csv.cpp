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

namespace {

struct Record {
  std::vector<std::string> fields;
  int line = 1;  // where it starts
};

// The RFC 4180 records of `text`: quoted fields may hold commas, doubled quotes and newlines;
// a blank line is no record.
std::vector<Record> Records(std::string_view text) {
  std::vector<Record> records;
  Record record{{std::string()}, 1};
  bool quoted = false;
  bool any = false;  // the record holds something
  int line = 1;
  auto finish = [&] {
    if (any) records.push_back(std::move(record));
    record = Record{{std::string()}, line};
    any = false;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') ++line;
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        record.fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        record.fields.back() += c;
      }
    } else if (c == '"') {
      quoted = any = true;
    } else if (c == ',') {
      record.fields.emplace_back();
      any = true;
    } else if (c == '\n') {
      finish();
    } else if (c != '\r') {
      record.fields.back() += c;
      any = true;
    }
  }
  finish();
  return records;
}

}  // namespace

std::vector<std::string> SplitCsvRow(std::string_view line) {
  std::vector<Record> records = Records(line);
  return records.empty() ? std::vector<std::string>(1) : std::move(records.front().fields);
}

std::optional<std::size_t> CsvTable::Column(std::string_view name) const {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return i;
  }
  return std::nullopt;
}

CsvTable ParseCsvTable(std::string_view text, const std::string& source) {
  std::vector<Record> records = Records(text);
  if (records.empty()) throw InputError(source, 0, "", "expected a CSV header, found nothing");
  CsvTable table;
  table.header = std::move(records.front().fields);
  for (std::size_t r = 1; r < records.size(); ++r) {
    if (records[r].fields.size() != table.header.size()) {
      throw InputError(source, records[r].line, "",
                       "expected " + std::to_string(table.header.size()) +
                           " fields as in the header, found " +
                           std::to_string(records[r].fields.size()));
    }
    table.rows.push_back(std::move(records[r].fields));
    table.lines.push_back(records[r].line);
  }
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
