#include "common/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace kitchensim {
namespace {

TEST(AtomicFileTest, NothingAppearsUntilCommit) {
  const auto dir = std::filesystem::temp_directory_path() / "kitchensim_atomic_test";
  std::filesystem::remove_all(dir);
  const auto path = dir / "out.csv";
  {
    AtomicFile file(path);
    file.stream() << "half";
    EXPECT_FALSE(std::filesystem::exists(path));
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_TRUE(std::filesystem::is_empty(dir)) << "the abandoned temporary file must be removed";
  WriteFileAtomically(path, "whole\n");
  EXPECT_EQ(ReadFile(path), "whole\n");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace kitchensim
