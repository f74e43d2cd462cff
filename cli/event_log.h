#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

namespace kitchensim::cli {

/// A value or point an event does not have (a transition has no position): an empty cell.
inline constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();
inline const Eigen::Vector3d kNoPoint = Eigen::Vector3d::Constant(kNoValue);

/// One row of events.csv. Columns:
///   time_s, category, kind, subject, other, value, x_m, y_m, z_m, then one column per key of
///   the `detail` pairs that any event has (sorted by name), then note
/// category: impact | disturbance | sound | transition | decision | collision | fault | physics |
///   note
/// `detail` is either `key=value;key=value` pairs, which become those columns (empty in rows
/// without the key), or prose, which goes to `note`. For impacts: subject and other are the two
/// nodes, value the normal impulse [N s], x/y/z the contact point in the world, detail
/// "speed_mps=..;materials=a/b".
struct EventRow {
  double time_s = 0.0;
  std::string category;
  std::string kind;
  std::string subject;
  std::string other;
  double value = kNoValue;
  Eigen::Vector3d p_W = kNoPoint;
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
