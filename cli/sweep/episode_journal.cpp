#include "cli/sweep/episode_journal.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "common/atomic_file.h"
#include "common/input_error.h"

namespace kitchensim::cli {
namespace {

[[noreturn]] void Fail(const std::filesystem::path& path, const char* what) {
  throw std::runtime_error(path.string() + ": " + what + ": " + std::strerror(errno));
}

void WriteAll(int fd, const std::string& text, const std::filesystem::path& path) {
  // one write() for a line: O_APPEND makes it land at the end whole; a short write (disk full)
  // is finished so the line is never left torn by us
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      Fail(path, "write failed");
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) Fail(path, "fsync failed");
}

void SyncDirectory(const std::filesystem::path& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;  // best effort: the file itself is synced
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

EpisodeJournal::EpisodeJournal(std::filesystem::path path, const std::string& header)
    : path_(std::move(path)) {
  std::error_code ec;
  std::string text;
  if (std::filesystem::exists(path_, ec)) text = ReadFile(path_);

  // keep whole lines only: what follows the last newline is a torn write
  const std::size_t whole = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
  const bool has_header = whole >= header.size() && text.compare(0, header.size(), header) == 0;
  if (whole > 0 && !has_header) {
    throw InputError(path_.string(), 1, "",
                     "this journal belongs to another sweep (its header differs): use another "
                     "--out folder or remove it");
  }
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) Fail(path_, "cannot open");
  if (whole != text.size() || !has_header) {
    if (::ftruncate(fd_, static_cast<off_t>(whole)) != 0) Fail(path_, "cannot truncate");
  }
  if (!has_header) {
    WriteAll(fd_, header, path_);
    SyncDirectory(path_.parent_path());
    return;
  }
  std::size_t start = header.size();
  while (start < whole) {
    const std::size_t end = text.find('\n', start);
    recovered_.push_back(text.substr(start, end + 1 - start));
    start = end + 1;
  }
}

EpisodeJournal::~EpisodeJournal() {
  if (fd_ >= 0) ::close(fd_);
}

void EpisodeJournal::Append(const std::string& line) {
  const std::lock_guard<std::mutex> lock(mutex_);
  WriteAll(fd_, line, path_);
}

}  // namespace kitchensim::cli
