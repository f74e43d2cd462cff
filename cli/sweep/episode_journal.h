#pragma once

#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

namespace kitchensim::cli {

/// The crash-safe record of a sweep's finished rows (DIR/journal.csv): a header line, then one
/// line per finished (episode, policy) in completion order. Each line goes to the file with a
/// single write() on an O_APPEND descriptor followed by fsync(), so after a kill -9 (or a power
/// cut) at any moment the file is the header, whole lines, and at most one torn last line.
/// episodes.csv is made from it, sorted, at the end of the sweep.
class EpisodeJournal {
 public:
  /// Opens or creates the journal. An existing journal is recovered: a torn last line (no
  /// newline) is cut off, whole lines are returned by recovered_lines().
  /// @throws InputError when the file's header is not `header` (another sweep's journal).
  /// @throws std::runtime_error on an I/O failure.
  EpisodeJournal(std::filesystem::path path, const std::string& header);
  ~EpisodeJournal();
  EpisodeJournal(const EpisodeJournal&) = delete;
  EpisodeJournal& operator=(const EpisodeJournal&) = delete;

  /// The rows found on opening (each with its newline), in file order.
  const std::vector<std::string>& recovered_lines() const { return recovered_; }

  /// Appends one line (ending in a newline) durably. Thread-safe.
  /// @throws std::runtime_error on an I/O failure.
  void Append(const std::string& line);

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::mutex mutex_;
  std::vector<std::string> recovered_;
};

}  // namespace kitchensim::cli
