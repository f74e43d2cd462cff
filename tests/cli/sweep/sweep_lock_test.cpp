#include "cli/sweep/sweep_lock.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>

#include "common/input_error.h"
#include "tests/cli/sweep/sweep_test_support.h"

namespace kitchensim::cli {
namespace {

namespace fs = std::filesystem;
using testing::RunCli;

class SweepLockTest : public testing::SweepTest {};

TEST_F(SweepLockTest, ASecondHolderIsRefusedWithTheFirstsProcess) {
  const SweepLock first(dir_);
  EXPECT_FALSE(first.taken_over_from().has_value());
  try {
    const SweepLock second(dir_);
    FAIL() << "two locks on one folder";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (dir_ / "sweep.lock").string());
    EXPECT_NE(e.message().find("process " + std::to_string(::getpid()) + " on host"),
              std::string::npos)
        << e.what();
  }
}

// an --out that cannot hold the lock is the user's mistake (exit code 2), not "internal error";
// (a file where the folder should be: the tests run as root, who may write any folder)
TEST_F(SweepLockTest, AFolderThatCannotHoldTheLockIsAnInputError) {
  Write("not_a_folder", "x");
  try {
    const SweepLock lock(dir_ / "not_a_folder");
    FAIL() << "a lock inside a file";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (dir_ / "not_a_folder" / "sweep.lock").string());
    EXPECT_NE(e.message().find("cannot create the lock file"), std::string::npos) << e.what();
  }
}

TEST_F(SweepLockTest, TheLockFileGoesWithTheLock) {
  { const SweepLock lock(dir_); }
  EXPECT_FALSE(fs::exists(dir_ / "sweep.lock"));
  const SweepLock again(dir_);
  EXPECT_FALSE(again.taken_over_from().has_value());
}

TEST_F(SweepLockTest, TheLockOfAKilledSweepIsTakenOver) {
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const SweepLock lock(dir_);
    const char byte = 1;
    if (::write(ready[1], &byte, 1) != 1) ::_exit(1);
    ::pause();  // killed here, holding the lock
    ::_exit(0);
  }
  char byte = 0;
  ASSERT_EQ(::read(ready[0], &byte, 1), 1);
  EXPECT_THROW(SweepLock refused(dir_), InputError);
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  const SweepLock lock(dir_);
  ASSERT_TRUE(lock.taken_over_from().has_value());
  EXPECT_EQ(lock.taken_over_from()->rfind("process " + std::to_string(child) + " on host", 0), 0u)
      << *lock.taken_over_from();
  ::close(ready[0]);
  ::close(ready[1]);
}

TEST_F(SweepLockTest, ASecondSweepIntoAFolderInUseExitsWith2NamingTheHolder) {
  Write("sweep.yaml", "scenario: scenario.yaml\nepisodes: 1\n");
  fs::create_directories(dir_ / "out");
  std::string err;
  {
    const SweepLock running(dir_ / "out");
    EXPECT_EQ(RunCli({"sweep", (dir_ / "sweep.yaml").string(), "--out", (dir_ / "out").string()},
                     nullptr, &err),
              2);
    EXPECT_NE(err.find((dir_ / "out" / "sweep.lock").string() +
                       ": another sweep is writing into this folder (process " +
                       std::to_string(::getpid())),
              std::string::npos)
        << err;
    EXPECT_FALSE(fs::exists(dir_ / "out" / "journal.csv"));
  }
  // a lock left behind by a sweep that was killed
  std::ofstream(dir_ / "out" / "sweep.lock") << "process 4194304 on host gone\n";
  EXPECT_EQ(RunCli({"sweep", (dir_ / "sweep.yaml").string(), "--out", (dir_ / "out").string()},
                   nullptr, &err),
            0)
      << err;
  EXPECT_NE(err.find("took over the lock of process 4194304 on host gone"), std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "sweep.lock"));
}

}  // namespace
}  // namespace kitchensim::cli
