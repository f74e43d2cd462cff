#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace kitchensim {

/// Formats a double for CSV: the shortest text that reads back to the same value, '.' decimal
/// point, independent of locale. NaN is written as "nan".
std::string FormatDouble(double value);

/// Quotes a CSV field when it holds a comma, quote or newline.
std::string CsvField(std::string_view text);

/// Joins fields with commas and ends the line.
std::string CsvRow(const std::vector<std::string>& fields);

/// Splits one CSV line (RFC 4180 quoting) into fields.
std::vector<std::string> SplitCsvRow(std::string_view line);

}  // namespace kitchensim
