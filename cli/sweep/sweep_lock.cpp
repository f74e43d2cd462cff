#include "cli/sweep/sweep_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "common/input_error.h"
#include "common/message_text.h"

namespace kitchensim::cli {
namespace {

std::string ReadNote(int fd) {
  char text[256] = {};
  const ssize_t n = ::pread(fd, text, sizeof(text) - 1, 0);
  std::string note(text, n > 0 ? static_cast<std::size_t>(n) : 0);
  while (!note.empty() && (note.back() == '\n' || note.back() == '\0')) note.pop_back();
  return note;
}

std::string OwnNote() {
  char host[256] = {};
  if (::gethostname(host, sizeof(host) - 1) != 0) std::strcpy(host, "unknown");
  return "process " + std::to_string(::getpid()) + " on host " + host;
}

[[noreturn]] void SystemFailure(const std::filesystem::path& path, const char* what) {
  throw std::runtime_error(path.string() + ": " + what + ": " + std::strerror(errno));
}

}  // namespace

SweepLock::SweepLock(const std::filesystem::path& dir) : path_(dir / "sweep.lock") {
  // the file may be unlinked by the holder between our open() and flock(): then the lock we got
  // is on a file nobody else sees, and we try again on the path's current file
  for (int attempt = 0;; ++attempt) {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    // a folder the sweep may not write is the user's to fix (exit code 2), not a bug
    if (fd_ < 0) {
      throw InputError(path_.string(), 0, "",
                       std::string("cannot create the lock file (") + std::strerror(errno) +
                           "): the --out folder must be writable");
    }
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      const std::string holder = ReadNote(fd_);
      ::close(fd_);
      fd_ = -1;
      if (error != EWOULDBLOCK) {
        errno = error;
        SystemFailure(path_, "cannot lock");
      }
      throw InputError(path_.string(), 0, "",
                       "another sweep is writing into this folder (" +
                           (holder.empty() ? std::string("a process that has not said which")
                                           : EscapeInput(holder, 120)) +
                           "): wait for it to end, or use another --out folder");
    }
    struct stat held {};
    struct stat named {};
    if (::fstat(fd_, &held) == 0 && ::stat(path_.c_str(), &named) == 0 &&
        held.st_ino == named.st_ino && held.st_dev == named.st_dev) {
      break;
    }
    ::close(fd_);
    fd_ = -1;
    if (attempt == 10) SystemFailure(path_, "the lock file keeps being replaced");
  }
  const std::string previous = ReadNote(fd_);
  if (!previous.empty()) taken_over_from_ = EscapeInput(previous, 120);
  const std::string note = OwnNote() + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, note.data(), note.size(), 0) < 0) {
    SystemFailure(path_, "cannot write the lock file");
  }
}

SweepLock::~SweepLock() {
  if (fd_ < 0) return;
  // unlink while still holding the lock, so that nobody takes a lock on a file about to vanish
  // without noticing (see the constructor's check)
  ::unlink(path_.c_str());
  ::close(fd_);
}

}  // namespace kitchensim::cli
