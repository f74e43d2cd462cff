#pragma once
// What the case-study tests share: a fresh folder per test and the transitions a run fired.

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "common/atomic_file.h"

namespace kitchensim::cli::testing_support {

/// A fresh folder for the running test (ctest runs a binary's tests in parallel processes).
inline std::filesystem::path TestDir() {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "kitchensim_case_study" /
                       ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// The names of the transitions fired, in order (events.csv rows of category `transition`).
inline std::vector<std::string> Transitions(const std::filesystem::path& events_csv) {
  std::istringstream in(ReadFile(events_csv));
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    if (cells.size() > 2 && cells[1] == "transition") out.push_back(cells[2]);
  }
  return out;
}

}  // namespace kitchensim::cli::testing_support
