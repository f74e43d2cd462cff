#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace kitchensim::cli {

/// The exclusive right to write a sweep's output folder, held for as long as the object lives.
///
/// Two sweeps into one folder would both run every episode and append to one journal. The lock
/// is an flock(2) on DIR/sweep.lock, which holds the holder's process id and host: the kernel
/// drops an flock when its process dies, however it dies, so the lock of a killed sweep is free
/// for the next one to take (and the note it left says whose it was).
class SweepLock {
 public:
  /// @throws InputError (exit code 2) naming the process that holds the lock, or when the lock
  /// file cannot be created (the folder is not writable).
  /// @throws std::runtime_error when the file cannot be locked or written once open (I/O).
  explicit SweepLock(const std::filesystem::path& dir);
  ~SweepLock();
  SweepLock(const SweepLock&) = delete;
  SweepLock& operator=(const SweepLock&) = delete;

  /// The note of a sweep that died holding the lock ("process 1234 on host h"), when this one
  /// took the lock over from it.
  const std::optional<std::string>& taken_over_from() const { return taken_over_from_; }

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::optional<std::string> taken_over_from_;
};

}  // namespace kitchensim::cli
