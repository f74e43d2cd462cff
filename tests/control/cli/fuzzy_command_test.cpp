#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/app.h"
#include "common/atomic_file.h"
#include "common/csv.h"

namespace kitchensim::cli {
namespace {

const std::string kCamera = std::string(KITCHENSIM_SOURCE_DIR) + "/assets/fuzzy/camera_quality.fll";

int RunCli(std::vector<std::string> args, std::string* out = nullptr, std::string* err = nullptr) {
  args.insert(args.begin(), "kitchensim");
  std::ostringstream o, e;
  const int code = RunCommandLine(args, o, e);
  if (out) *out = o.str();
  if (err) *err = e.str();
  return code;
}

std::filesystem::path TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("kitchensim_control_cli_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(FuzzyCommandTest, PrintsTheOutputs) {
  std::string out;
  ASSERT_EQ(RunCli({"fuzzy", kCamera, "--set", "illumination=0.8", "--set", "noise=0.001", "--set",
                    "range=0.5"},
                   &out),
            0);
  EXPECT_EQ(out, "quality = 1\n");
}

TEST(FuzzyCommandTest, TableSweepsOneInputAsCsv) {
  std::string out;
  ASSERT_EQ(RunCli({"fuzzy", kCamera, "--set", "illumination=0.8", "--set", "range=0.5", "--table",
                    "noise=0.004:0.015:3"},
                   &out),
            0);
  // noise 0.004 (all low), 0.0095 (halfway), 0.015 (all high): q = 1, 0.5, 0
  EXPECT_EQ(out, "noise,quality\n0.004,1\n0.0095,0.5\n0.015,0\n");
}

TEST(FuzzyCommandTest, TableGoesToAFileWhenAsked) {
  const auto file = TempDir("table") / "sweep.csv";
  std::string out;
  ASSERT_EQ(RunCli({"fuzzy", kCamera, "--set", "illumination=0.8", "--set", "noise=0.001",
                    "--table", "range=-1:2:4", "--out", file.string()},
                   &out),
            0);
  EXPECT_TRUE(out.empty());
  // range -1 and 2: too close / too far, q = 0; range 0 and 1: good = 0.4 and the bad rule
  // 0.6, q = 0.4 up to the rounding of (1.2 - 1) / 0.5
  std::istringstream csv(ReadFile(file));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "range,quality");
  for (const auto& [range, quality] :
       std::vector<std::pair<double, double>>{{-1.0, 0.0}, {0.0, 0.4}, {1.0, 0.4}, {2.0, 0.0}}) {
    ASSERT_TRUE(std::getline(csv, line));
    const std::vector<std::string> fields = SplitCsvRow(line);
    ASSERT_EQ(fields.size(), 2u);
    EXPECT_EQ(std::stod(fields[0]), range);
    EXPECT_NEAR(std::stod(fields[1]), quality, 1e-12);
  }
  EXPECT_FALSE(std::getline(csv, line));
}

TEST(FuzzyCommandTest, BadRuleFilesAndBadValuesExitWithCode2) {
  const auto dir = TempDir("bad");
  const auto bad = dir / "bad.fll";
  WriteFileAtomically(bad, "Engine: e\nInputVariable: x\n  range: 0 1\n  term: a Rump 0 1\n");
  std::string err;
  EXPECT_EQ(RunCli({"fuzzy", bad.string(), "--set", "x=1"}, nullptr, &err), 2);
  EXPECT_NE(err.find(bad.string() + ":4: "), std::string::npos) << err;
  EXPECT_EQ(RunCli({"fuzzy", (dir / "missing.fll").string()}, nullptr, &err), 2);
  EXPECT_EQ(RunCli({"fuzzy", kCamera, "--set", "illumination=bright"}, nullptr, &err), 2);
  EXPECT_EQ(RunCli({"fuzzy", kCamera, "--set", "illumination=0.5"}, nullptr, &err), 2);
  EXPECT_NE(err.find("missing a value for input 'noise'"), std::string::npos) << err;
  EXPECT_EQ(RunCli({"fuzzy", kCamera, "--set", "colour=1"}, nullptr, &err), 2);
  EXPECT_EQ(RunCli({"fuzzy", kCamera, "--set", "illumination=0.8", "--set", "noise=0.001",
                    "--table", "range=0:1:1"},
                   nullptr, &err),
            2);
}

TEST(FuzzyCommandTest, ValuesOutsideAnUnlockedRangeAndHugeTablesAreRefused) {
  const auto dir = TempDir("ranges");
  const auto rules = dir / "heater.fll";
  WriteFileAtomically(rules, R"(Engine: heater
InputVariable: temperature
  range: 0.000 40.000
  lock-range: false
  term: cold Ramp 20.000 0.000
  term: hot Ramp 20.000 40.000
OutputVariable: power
  range: 0.000 1.000
  aggregation: Maximum
  defuzzifier: Centroid 100
  default: nan
  term: low Triangle 0.000 0.000 1.000
  term: high Triangle 0.000 1.000 1.000
RuleBlock: rules
  implication: Minimum
  activation: General
  rule: if temperature is cold then power is high
  rule: if temperature is hot then power is low
)");
  std::string err;
  EXPECT_EQ(RunCli({"fuzzy", rules.string(), "--set", "temperature=1e300"}, nullptr, &err), 2);
  EXPECT_NE(err.find("<command line>: --set: expected a value of input 'temperature' in its range "
                     "[0, 40], found 1e+300"),
            std::string::npos)
      << err;
  EXPECT_EQ(RunCli({"fuzzy", rules.string(), "--table", "temperature=-5:10:3"}, nullptr, &err), 2);
  // a billion rows once built a gigabyte-sized CSV in memory before writing anything
  EXPECT_EQ(RunCli({"fuzzy", kCamera, "--set", "noise=0.001", "--set", "range=0.5", "--table",
                    "illumination=0:1:1000000000"},
                   nullptr, &err),
            2);
  EXPECT_NE(err.find("expected STEPS to be a whole number in [2, 10000000]"), std::string::npos)
      << err;
}

TEST(FuzzyCommandTest, ALongTableIsStreamedRowByRow) {
  std::string out;
  ASSERT_EQ(RunCli({"fuzzy", kCamera, "--set", "noise=0.001", "--set", "range=0.5", "--table",
                    "illumination=0:1:100001"},
                   &out),
            0);
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 100002);
  EXPECT_EQ(out.substr(out.rfind('\n', out.size() - 2) + 1), "1,1\n");
}

}  // namespace
}  // namespace kitchensim::cli
