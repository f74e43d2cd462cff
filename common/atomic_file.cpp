#include "common/atomic_file.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <streambuf>

#include "common/temporary_file_cleanup.h"

namespace kitchensim {
namespace fs = std::filesystem;

namespace {

constexpr std::string_view kTemporarySuffix = ".kitchensim-tmp";
// a second writer of the same target at the same moment takes the next name
constexpr int kTemporaryNames = 16;

std::string Reason(int error) { return std::strerror(error); }

// The target with every symlink followed (relative links resolve against the link's folder).
fs::path FollowSymlinks(const fs::path& path) {
  fs::path target = path;
  for (int hops = 0; hops < 40; ++hops) {
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(target, ec))) return target;
    const fs::path link = fs::read_symlink(target, ec);
    if (ec) throw OutputError(path, "cannot read the symlink: " + ec.message());
    target = link.is_absolute() ? link : target.parent_path() / link;
  }
  throw OutputError(path, "too many levels of symbolic links");
}

// `folder/.NAME.kitchensim-tmp[.k]EXT`: EXT repeats the target's, for libraries that choose a
// format by the extension.
fs::path TemporaryName(const fs::path& folder, const fs::path& target, int k) {
  // appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "." + std::string at -O3
  std::string name = ".";
  name += target.filename().string();
  name += kTemporarySuffix;
  if (k > 0) {
    name += '.';
    name += std::to_string(k);
  }
  name += target.extension().string();
  return folder / name;
}

// The temporary files of targets that are written through live in the system's temporary
// folder (one cannot add files beside /dev/null), named after the target's whole path so that
// a killed run's file is reused.
fs::path WriteThroughFolder() {
  std::error_code ec;
  const fs::path tmp = fs::temp_directory_path(ec);
  return ec ? fs::path("/tmp") : tmp;
}

std::string FlattenedName(const fs::path& target) {
  std::string flat = fs::absolute(target).string();
  for (char& c : flat) {
    if (c == '/') c = '_';
  }
  return flat;
}

// Opens and locks the first free temporary name; the lock says "in use" to other processes and
// dies with the process, so a stale file (its writer killed) is free to reuse.
int OpenLockedTemporary(const fs::path& folder, const fs::path& target, const fs::path& path,
                        fs::path* tmp_path) {
  for (int k = 0; k < kTemporaryNames; ++k) {
    const fs::path candidate = TemporaryName(folder, target, k);
    const int fd = ::open(candidate.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0666);
    if (fd < 0) {
      if (errno == ELOOP) continue;  // someone put a symlink there: not ours to write through
      throw OutputError(path, Reason(errno));
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd);
      continue;  // a live writer of the same target
    }
    if (::ftruncate(fd, 0) != 0) {
      const int error = errno;
      ::close(fd);
      throw OutputError(path, Reason(error));
    }
    *tmp_path = candidate;
    return fd;
  }
  throw OutputError(path, "every temporary name is held by another kitchensim writing it");
}

bool WriteAll(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

void SyncFolder(const fs::path& folder) {
  const int fd = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // nothing to sync through (the rename itself has happened)
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

OutputError::OutputError(const fs::path& path, const std::string& reason)
    : InputError(path.string(), 0, "", "cannot write: " + reason) {}

// A stream buffer over a file descriptor that remembers the first write error (errno).
class AtomicFile::FdBuffer : public std::streambuf {
 public:
  explicit FdBuffer(int fd) : fd_(fd) { setp(buffer_, buffer_ + sizeof(buffer_)); }
  int error() const { return error_; }
  bool Flush() {
    const std::size_t n = static_cast<std::size_t>(pptr() - pbase());
    if (n > 0 && error_ == 0 && !WriteAll(fd_, pbase(), n)) error_ = errno;
    setp(buffer_, buffer_ + sizeof(buffer_));
    return error_ == 0;
  }

 protected:
  int_type overflow(int_type c) override {
    if (!Flush()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return Flush() ? 0 : -1; }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    if (n >= static_cast<std::streamsize>(sizeof(buffer_))) {
      if (!Flush()) return 0;
      if (!WriteAll(fd_, s, static_cast<std::size_t>(n))) {
        error_ = errno;
        return 0;
      }
      return n;
    }
    return std::streambuf::xsputn(s, n);
  }

 private:
  int fd_;
  int error_ = 0;
  char buffer_[1 << 16];
};

AtomicFile::AtomicFile(fs::path path) : path_(std::move(path)) {
  if (path_.empty()) throw OutputError(path_, "no file name given");
  target_ = FollowSymlinks(path_);
  std::error_code ec;
  const fs::file_status status = fs::status(target_, ec);
  fs::path folder = target_.parent_path();
  if (fs::is_directory(status)) throw OutputError(path_, "it is a folder");
  if (fs::exists(status) && !fs::is_regular_file(status)) {
    // a device, a FIFO or a socket: written into on Commit(), never replaced
    write_through_ = true;
    folder = WriteThroughFolder();
  } else if (!folder.empty()) {
    CreateOutputFolder(folder);
  }
  const fs::path named_after = write_through_ ? fs::path(FlattenedName(target_)) : target_;
  fd_ = OpenLockedTemporary(folder, named_after, path_, &tmp_path_);
  registration_ = internal::RegisterTemporaryFile(fs::absolute(tmp_path_).string());
}

AtomicFile::~AtomicFile() {
  if (!committed_) Abandon();
}

void AtomicFile::Abandon() noexcept {
  internal::UnregisterTemporaryFile(registration_);
  registration_ = -1;
  if (!tmp_path_.empty()) ::unlink(tmp_path_.c_str());
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

std::ostream& AtomicFile::stream() {
  if (!out_) {
    buffer_ = std::make_unique<FdBuffer>(fd_);
    out_ = std::make_unique<std::ostream>(buffer_.get());
  }
  return *out_;
}

void AtomicFile::Commit() {
  if (committed_) return;
  if (buffer_ && !buffer_->Flush()) throw OutputError(path_, Reason(buffer_->error()));
  // a library that wrote temporary_path() itself replaced nothing: the same inode, or a new
  // file under the same name (then sync that one)
  int data_fd = fd_;
  int own_fd = -1;
  struct stat ours {
  }, named{};
  if (::fstat(fd_, &ours) == 0 && ::stat(tmp_path_.c_str(), &named) == 0 &&
      (ours.st_ino != named.st_ino || ours.st_dev != named.st_dev)) {
    own_fd = ::open(tmp_path_.c_str(), O_RDONLY | O_CLOEXEC);
    if (own_fd < 0) throw OutputError(path_, Reason(errno));
    data_fd = own_fd;
  }
  auto close_own = [&] {
    if (own_fd >= 0) ::close(own_fd);
  };
  if (write_through_) {
    const int out = ::open(target_.c_str(), O_WRONLY | O_CLOEXEC);
    if (out < 0) {
      const int error = errno;
      close_own();
      throw OutputError(path_, Reason(error));
    }
    ::lseek(data_fd, 0, SEEK_SET);
    char chunk[1 << 16];
    for (;;) {
      const ssize_t n = ::read(data_fd, chunk, sizeof(chunk));
      if (n == 0) break;
      if (n < 0 && errno == EINTR) continue;
      if (n < 0 || !WriteAll(out, chunk, static_cast<std::size_t>(n))) {
        const int error = errno;
        ::close(out);
        close_own();
        throw OutputError(path_, Reason(error));
      }
    }
    ::close(out);
    close_own();
    Abandon();
    committed_ = true;
    return;
  }
  // the data on disk before the name points at it; then the name itself (the folder)
  if (::fsync(data_fd) != 0) {
    const int error = errno;
    close_own();
    throw OutputError(path_, Reason(error));
  }
  struct stat existing {};
  if (::stat(target_.c_str(), &existing) == 0) ::fchmod(data_fd, existing.st_mode & 07777);
  close_own();
  internal::UnregisterTemporaryFile(registration_);
  registration_ = -1;
  if (::rename(tmp_path_.c_str(), target_.c_str()) != 0) {
    const int error = errno;
    Abandon();
    throw OutputError(path_, Reason(error));
  }
  SyncFolder(target_.parent_path());
  ::close(fd_);
  fd_ = -1;
  committed_ = true;
}

void WriteFileAtomically(const fs::path& path, const std::string& content) {
  AtomicFile file(path);
  file.stream().write(content.data(), static_cast<std::streamsize>(content.size()));
  file.Commit();
}

int RemoveStaleTemporaryFiles(const fs::path& folder) {
  std::error_code ec;
  int removed = 0;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] != '.' || name.find(kTemporarySuffix) == std::string::npos) {
      continue;
    }
    const int fd = ::open(it->path().c_str(), O_RDWR | O_CLOEXEC | O_NOFOLLOW);
    if (fd < 0) continue;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0 && ::unlink(it->path().c_str()) == 0) ++removed;
    ::close(fd);
  }
  return removed;
}

void CreateOutputFolder(const fs::path& folder) {
  std::error_code ec;
  if (fs::is_directory(folder, ec)) return;
  // name the part of the path that is in the way
  for (fs::path p = folder; !p.empty(); p = p.parent_path()) {
    if (fs::exists(fs::symlink_status(p, ec)) && !fs::is_directory(p, ec)) {
      throw OutputError(folder, p == folder ? "it is a file, not a folder"
                                            : p.string() + " is a file, not a folder");
    }
    if (p == p.parent_path()) break;
  }
  fs::create_directories(folder, ec);
  if (ec) throw OutputError(folder, ec.message());
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), 0, "", "cannot open the file");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace kitchensim
