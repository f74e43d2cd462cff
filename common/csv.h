#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kitchensim {

/// Formats a double for CSV: the shortest text that reads back to the same value, '.' decimal
/// point, independent of locale. NaN is written as "nan".
std::string FormatDouble(double value);

/// FormatDouble, except that NaN (a value that does not exist) is an empty field.
std::string FormatOptionalDouble(double value);

/// Quotes a CSV field when it holds a comma, quote or newline.
std::string CsvField(std::string_view text);

/// Joins fields with commas and ends the line.
std::string CsvRow(const std::vector<std::string>& fields);

/// Splits one CSV line (RFC 4180 quoting) into fields.
std::vector<std::string> SplitCsvRow(std::string_view line);

/// A CSV file read whole: the header and the rows, every row as long as the header.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;  ///< the file line each row starts on (1-based), for messages

  /// The index of a column, or nothing.
  std::optional<std::size_t> Column(std::string_view name) const;
};

/// Parses CSV text (RFC 4180: quoted fields may hold commas, quotes and newlines).
/// @throws InputError (`source`, the row's line) for a row whose field count differs from the
///         header's, or for text without a header.
CsvTable ParseCsvTable(std::string_view text, const std::string& source);

/// A field as a number: empty is NaN (a value that does not exist).
/// @throws InputError (`source`, `line`, `column`) for text that is no number.
double ParseCsvNumber(const std::string& field, const std::string& source, int line,
                      const std::string& column);

}  // namespace kitchensim
