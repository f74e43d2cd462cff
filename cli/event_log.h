#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace kitchensim::cli {

/// One row of events.csv. Columns:
///   time_s, category, kind, subject, other, value, x_m, y_m, z_m, detail
/// category: impact | disturbance | sound | transition | decision | fault | note
/// For impacts: subject and other are the two nodes, value the normal impulse [N s], x/y/z the
/// contact point in the world, detail "speed_mps=..;materials=a/b".
struct EventRow {
  double time_s = 0.0;
  std::string category;
  std::string kind;
  std::string subject;
  std::string other;
  double value = 0.0;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  std::string detail;
};

/// Collects events during an episode and writes them, time-sorted (stable), as CSV.
class EventLog {
 public:
  void Add(EventRow row) { rows_.push_back(std::move(row)); }
  const std::vector<EventRow>& rows() const { return rows_; }
  std::size_t Count(const std::string& category) const;
  /// The CSV text with its header.
  std::string ToCsv() const;

 private:
  std::vector<EventRow> rows_;
};

}  // namespace kitchensim::cli
