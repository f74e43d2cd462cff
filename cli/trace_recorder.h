#pragma once

#include <string>
#include <vector>

namespace kitchensim::cli {

/// Builds trace.csv: columns are declared once, then one row per control tick is filled by
/// column index. Unfilled cells are written empty (for example an estimate while a camera is
/// down), so that every row has every column.
class TraceRecorder {
 public:
  /// Declares a column. @returns its index. @pre no row has been started.
  int AddColumn(const std::string& name);
  int column_count() const { return static_cast<int>(names_.size()); }

  /// Starts a new row; cells default to empty.
  void BeginRow();
  /// NaN, a value that does not exist, is an empty cell.
  void Set(int column, double value);
  void Set(int column, const std::string& text);

  std::size_t row_count() const { return rows_.size(); }
  /// The CSV text with its header.
  std::string ToCsv() const;

 private:
  std::vector<std::string> names_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace kitchensim::cli
