#pragma once

#include <filesystem>
#include <fstream>
#include <string>

namespace kitchensim {

/// A file written under a temporary name and renamed into place on Commit(), so that a crash
/// never leaves a half-written output. Without Commit() the temporary file is removed.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  /// Flushes, syncs and renames the temporary file to the final path.
  /// @throws std::runtime_error on an I/O failure.
  void Commit();

 private:
  std::filesystem::path path_;
  std::filesystem::path tmp_path_;
  std::ofstream out_;
  bool committed_ = false;
};

/// Writes `content` to `path` atomically.
void WriteFileAtomically(const std::filesystem::path& path, const std::string& content);

/// Reads a whole file. @throws InputError when it cannot be opened.
std::string ReadFile(const std::filesystem::path& path);

}  // namespace kitchensim
