#pragma once
// What the case-study tests share: a fresh folder per test and the transitions a run fired.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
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

/// Columns of a CSV file with a header row (trace.csv), by name: the cells of each row as text,
/// empty where a row has none.
inline std::map<std::string, std::vector<std::string>> TraceColumns(
    const std::filesystem::path& csv, const std::vector<std::string>& wanted) {
  std::istringstream in(ReadFile(csv));
  std::string header, line;
  std::getline(in, header);
  std::vector<std::string> names;
  std::stringstream h(header);
  for (std::string c; std::getline(h, c, ',');) names.push_back(c);
  std::map<std::string, std::vector<std::string>> out;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream l(line);
    for (std::string c; std::getline(l, c, ',');) cells.push_back(c);
    cells.resize(names.size());
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (std::find(wanted.begin(), wanted.end(), names[i]) != wanted.end()) {
        out[names[i]].push_back(cells[i]);
      }
    }
  }
  return out;
}

}  // namespace kitchensim::cli::testing_support
