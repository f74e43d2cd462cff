#include "common/atomic_file.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "common/temporary_file_cleanup.h"

namespace kitchensim {
namespace {

namespace fs = std::filesystem;

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // one folder per test: ctest runs the tests of this binary in parallel processes
    dir_ = fs::temp_directory_path() / "kitchensim_atomic_test" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // every file of the folder whose name marks it as one of our temporary files
  std::vector<fs::path> Temporaries(const fs::path& folder) const {
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(folder)) {
      if (e.path().filename().string().find(".kitchensim-tmp") != std::string::npos) {
        out.push_back(e.path());
      }
    }
    return out;
  }
  // our temporary files for a write-through target, in the system's temporary folder
  std::vector<fs::path> WriteThroughTemporaries(const fs::path& target) const {
    std::string flat = fs::absolute(target).string();
    for (char& c : flat) c = c == '/' ? '_' : c;
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(fs::temp_directory_path())) {
      if (e.path().filename().string().find(flat) != std::string::npos) out.push_back(e.path());
    }
    return out;
  }
  std::string ErrorOf(const fs::path& path, const std::string& content = "x") {
    try {
      WriteFileAtomically(path, content);
    } catch (const OutputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(AtomicFileTest, NothingAppearsUntilCommit) {
  const auto path = dir_ / "sub" / "out.csv";
  {
    AtomicFile file(path);
    file.stream() << "half";
    EXPECT_FALSE(fs::exists(path));
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(fs::is_empty(dir_ / "sub")) << "the abandoned temporary file must be removed";
  WriteFileAtomically(path, "whole\n");
  EXPECT_EQ(ReadFile(path), "whole\n");
  EXPECT_TRUE(Temporaries(dir_ / "sub").empty());
}

TEST_F(AtomicFileTest, DevNullIsWrittenThroughNotReplaced) {
  // root once replaced the machine's /dev/null with a regular file through the rename
  WriteFileAtomically("/dev/null", "discarded\n");
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  EXPECT_TRUE(WriteThroughTemporaries("/dev/null").empty());
}

TEST_F(AtomicFileTest, FifoIsWrittenThroughToItsReader) {
  const fs::path fifo = dir_ / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] {
    std::ifstream in(fifo);
    received.assign(std::istreambuf_iterator<char>(in), {});
  });
  WriteFileAtomically(fifo, "through the pipe\n");
  reader.join();
  EXPECT_EQ(received, "through the pipe\n");
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_TRUE(Temporaries(dir_).empty());
  EXPECT_TRUE(WriteThroughTemporaries(fifo).empty());
}

TEST_F(AtomicFileTest, SymlinksAreFollowedAndKept) {
  // to a regular file: the file is replaced, the link stays a link
  WriteFileAtomically(dir_ / "real.csv", "old\n");
  fs::create_symlink("real.csv", dir_ / "link.csv");
  WriteFileAtomically(dir_ / "link.csv", "new\n");
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.csv"));
  EXPECT_EQ(ReadFile(dir_ / "real.csv"), "new\n");
  // to a device: written through, the link and the device stay
  fs::create_symlink("/dev/null", dir_ / "null");
  WriteFileAtomically(dir_ / "null", "discarded\n");
  EXPECT_TRUE(fs::is_symlink(dir_ / "null"));
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_TRUE(Temporaries(dir_).empty());
}

TEST_F(AtomicFileTest, KeepsTheReplacedFilesPermissions) {
  WriteFileAtomically(dir_ / "script.sh", "#!/bin/sh\n");
  fs::permissions(dir_ / "script.sh", fs::perms(0750));
  WriteFileAtomically(dir_ / "script.sh", "#!/bin/sh\necho\n");
  EXPECT_EQ(fs::status(dir_ / "script.sh").permissions() & fs::perms::mask, fs::perms(0750));
}

TEST_F(AtomicFileTest, WriteFailuresNameThePathAndTheReason) {
  // a folder where the file should go
  fs::create_directories(dir_ / "taken");
  std::string e = ErrorOf(dir_ / "taken");
  EXPECT_NE(e.find((dir_ / "taken").string()), std::string::npos) << e;
  EXPECT_NE(e.find("folder"), std::string::npos) << e;
  EXPECT_TRUE(fs::is_directory(dir_ / "taken"));
  // a file where a folder should be
  WriteFileAtomically(dir_ / "plain", "x");
  e = ErrorOf(dir_ / "plain" / "out.csv");
  EXPECT_NE(e.find("is a file, not a folder"), std::string::npos) << e;
  // a full disk: /dev/full fails every write with ENOSPC
  e = ErrorOf("/dev/full", std::string(100000, 'x'));
  EXPECT_NE(e.find("/dev/full"), std::string::npos) << e;
  EXPECT_NE(e.find("No space left on device"), std::string::npos) << e;
  EXPECT_TRUE(WriteThroughTemporaries("/dev/full").empty());
  // a folder that takes no new files: read-only for a user; root passes permission bits, but
  // not sysfs, which refuses new files to everyone
  fs::path read_only = dir_ / "read_only";
  if (::geteuid() == 0) {
    read_only = "/sys/kernel";
  } else {
    fs::create_directories(read_only);
    fs::permissions(read_only, fs::perms(0555));
  }
  e = ErrorOf(read_only / "out.csv");
  EXPECT_NE(e.find((read_only / "out.csv").string() + ": cannot write: "), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(read_only / "out.csv"));
}

TEST_F(AtomicFileTest, ALiveWriterAndAStaleTemporaryFile) {
  const fs::path path = dir_ / "trace.csv";
  // two writers of one target at once take two temporary names; both commit
  {
    AtomicFile first(path), second(path);
    EXPECT_NE(first.temporary_path(), second.temporary_path());
    first.stream() << "first\n";
    second.stream() << "second\n";
    first.Commit();
    second.Commit();
  }
  EXPECT_EQ(ReadFile(path), "second\n");
  // a temporary file that nobody holds (its writer was killed) is reused by the next write
  std::ofstream(dir_ / ".trace.csv.kitchensim-tmp.csv") << "half a trace";
  WriteFileAtomically(path, "whole\n");
  EXPECT_EQ(ReadFile(path), "whole\n");
  EXPECT_TRUE(Temporaries(dir_).empty());
  // and one for another target is removed by a sweep of the folder, unless a live writer has it
  std::ofstream(dir_ / ".events.csv.kitchensim-tmp.csv") << "stale";
  AtomicFile live(dir_ / "run.json");
  EXPECT_EQ(RemoveStaleTemporaryFiles(dir_), 1);
  EXPECT_EQ(Temporaries(dir_), std::vector<fs::path>{live.temporary_path()});
}

// Runs `body` in a child process that is then killed with `signal`; returns how it ended.
int KillChildWhileWriting(const fs::path& path, int signal_number) {
  int ready[2];
  if (::pipe(ready) != 0) return -1;
  const pid_t child = ::fork();
  if (child == 0) {
    InstallTemporaryFileCleanup();
    AtomicFile file(path);
    file.stream() << "half" << std::flush;
    const char c = 1;
    if (::write(ready[1], &c, 1) != 1) ::_exit(3);
    for (;;) ::pause();
  }
  char c = 0;
  if (::read(ready[0], &c, 1) != 1) return -1;
  ::kill(child, signal_number);
  int status = 0;
  ::waitpid(child, &status, 0);
  ::close(ready[0]);
  ::close(ready[1]);
  return status;
}

TEST_F(AtomicFileTest, SigintAndSigtermRemoveTheTemporaryFile) {
  for (const int s : {SIGINT, SIGTERM}) {
    const int status = KillChildWhileWriting(dir_ / "out.csv", s);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the process ends by the signal, as without a handler";
    EXPECT_EQ(WTERMSIG(status), s);
    EXPECT_TRUE(Temporaries(dir_).empty()) << "signal " << s;
    EXPECT_FALSE(fs::exists(dir_ / "out.csv"));
  }
}

TEST_F(AtomicFileTest, AfterSigkillTheNextWriteReusesTheTemporaryFile) {
  const int status = KillChildWhileWriting(dir_ / "out.csv", SIGKILL);
  ASSERT_TRUE(WIFSIGNALED(status));
  ASSERT_EQ(Temporaries(dir_).size(), 1u) << "nothing can clean up after SIGKILL";
  WriteFileAtomically(dir_ / "out.csv", "whole\n");
  EXPECT_TRUE(Temporaries(dir_).empty());
  EXPECT_EQ(ReadFile(dir_ / "out.csv"), "whole\n");
}

TEST_F(AtomicFileTest, ALibraryMayWriteTheTemporaryPathItself) {
  // as libsndfile, assimp or ffmpeg do: by name, truncating or making a new file
  AtomicFile file(dir_ / "video.mp4");
  EXPECT_EQ(file.temporary_path().extension(), ".mp4");
  fs::remove(file.temporary_path());
  std::ofstream(file.temporary_path()) << "frames";
  file.Commit();
  EXPECT_EQ(ReadFile(dir_ / "video.mp4"), "frames");
  EXPECT_TRUE(Temporaries(dir_).empty());
}

}  // namespace
}  // namespace kitchensim
