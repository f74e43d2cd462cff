#pragma once

#include <chrono>
#include <cstddef>
#include <mutex>
#include <ostream>

namespace kitchensim::cli {

/// Progress of a sweep on a stream: on a terminal a bar redrawn in place (done/total, rate,
/// ETA, running success rate), otherwise a plain line every few seconds. Wall-clock time is
/// used for display only, never in results. Thread-safe.
class SweepProgress {
 public:
  /// @param out where to draw (nullptr: silent); @param terminal draw the bar in place.
  SweepProgress(std::ostream* out, bool terminal, std::size_t total, std::size_t already_done);

  /// One more row finished.
  void Add(bool success);
  /// The last line (ends the bar).
  void Finish();

 private:
  void Draw(bool final_line);

  std::ostream* out_;
  bool terminal_;
  std::size_t total_;
  std::size_t resumed_;
  std::size_t done_ = 0;
  std::size_t successes_ = 0;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
  std::mutex mutex_;
};

}  // namespace kitchensim::cli
