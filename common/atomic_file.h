#pragma once

#include <filesystem>
#include <memory>
#include <ostream>
#include <string>

#include "common/input_error.h"

namespace kitchensim {

/// An output that cannot be written: the path and the reason (a read-only folder, a full disk,
/// a folder where a file should go). The user's to fix, like an InputError: exit code 2.
class OutputError : public InputError {
 public:
  OutputError(const std::filesystem::path& path, const std::string& reason);
};

/// The one way kitchensim writes an output file (CSV, JSON, PNG, WAV, glTF, video): under a
/// temporary name in the target's folder, renamed into place on Commit(), so that a crash never
/// leaves a half-written output and a reader never sees one.
///
/// What the target is decides how it is written:
///   - absent or a regular file: the temporary file is renamed over it (its permission bits are
///     kept), then the file and its folder are fsynced;
///   - a symlink: followed; the file it points to is replaced, the link stays;
///   - not a regular file (a device such as /dev/null, a FIFO, a socket, or a symlink to one):
///     written through on Commit(), never replaced; the temporary file is then kept in the
///     system's temporary folder;
///   - a folder, or a path under a regular file: OutputError.
///
/// The temporary file's name is fixed per target (`.NAME.kitchensim-tmp`, locked with flock
/// while in use), so one left by a process killed with SIGKILL is reused by the next write to
/// the same target; SIGINT and SIGTERM remove it (InstallTemporaryFileCleanup). Without
/// Commit() the destructor removes it.
class AtomicFile {
 public:
  /// Creates the target's folder when missing. @throws OutputError when the target cannot be
  /// written.
  explicit AtomicFile(std::filesystem::path path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// The content, written to the temporary file.
  std::ostream& stream();
  /// The temporary file, for a library or program that writes a file by name itself (the
  /// stream must then be left unused). Its extension is the target's, for tools that pick
  /// their format by it.
  const std::filesystem::path& temporary_path() const { return tmp_path_; }
  /// The target as given.
  const std::filesystem::path& path() const { return path_; }

  /// Flushes, syncs and renames (or writes through) the temporary file to the target.
  /// @throws OutputError on any I/O failure; the target is then untouched.
  void Commit();

 private:
  class FdBuffer;
  void Abandon() noexcept;

  std::filesystem::path path_;      // as given, for messages
  std::filesystem::path target_;    // with symlinks followed
  std::filesystem::path tmp_path_;  // the temporary file
  bool write_through_ = false;
  int fd_ = -1;
  int registration_ = -1;  // slot in the signal-time cleanup list
  std::unique_ptr<FdBuffer> buffer_;
  std::unique_ptr<std::ostream> out_;
  bool committed_ = false;
};

/// Writes `content` to `path` through an AtomicFile. @throws OutputError.
void WriteFileAtomically(const std::filesystem::path& path, const std::string& content);

/// Removes the temporary files that no live process holds (left by a process killed with
/// SIGKILL) from `folder`; a missing folder is nothing to clean. Returns how many were removed.
int RemoveStaleTemporaryFiles(const std::filesystem::path& folder);

/// Creates `folder` (and its parents) for outputs. @throws OutputError when it cannot be made
/// or a regular file stands where it should be.
void CreateOutputFolder(const std::filesystem::path& folder);

/// Reads a whole file. @throws InputError when it cannot be opened.
std::string ReadFile(const std::filesystem::path& path);

}  // namespace kitchensim
