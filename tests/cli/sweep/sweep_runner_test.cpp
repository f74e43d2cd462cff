#include "cli/sweep/sweep_runner.h"

#include <unistd.h>

#include <algorithm>
#include <set>

#include "cli/sweep/sweep_spec.h"
#include "common/atomic_file.h"
#include "common/csv.h"
#include "common/yaml_node.h"
#include "tests/cli/sweep/sweep_test_support.h"

namespace kitchensim::cli {
namespace {

namespace fs = std::filesystem;
using testing::RunCli;

// Six episodes of up to 0.5 s: small enough that the whole file runs in seconds.
constexpr const char* kSweep = R"(name: tiny
scenario: scenario.yaml
episodes: 6
seed: 11
parameters:
  duration_s: {uniform: [0.3, 0.5]}
  disturbances[0].drop.time: {normal: {mean: 0.2, stddev: 0.05, min: 0.1, max: 0.3}}
  physics.solver_iterations: {integers: [5, 20]}
)";

class SweepRunnerTest : public testing::SweepTest {
 protected:
  void SetUp() override {
    SweepTest::SetUp();
    spec_ = Write("sweep.yaml", kSweep);
  }
  std::string Run(const std::string& out, std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"sweep", spec_.string(), "--out", (dir_ / out).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    std::string text, err;
    EXPECT_EQ(RunCli(args, &text, &err), 0) << err;
    return ReadFile(dir_ / out / "episodes.csv");
  }
  fs::path spec_;
};

TEST_F(SweepRunnerTest, EachRowNamesItsConfigurationByTheHashOfItsReplaysRunJson) {
  const std::string episodes = Run("hashed", {"--jobs", "2"});
  const CsvTable table = ParseCsvTable(episodes, "episodes.csv");
  const std::size_t hash = *table.Column("configuration_hash");
  std::set<std::string> hashes;
  for (const auto& row : table.rows) {
    EXPECT_EQ(row[hash].size(), 64u) << "a SHA-256 in hex";
    hashes.insert(row[hash]);
  }
  EXPECT_EQ(hashes.size(), table.rows.size()) << "every episode draws its own configuration";
  std::string out, err;
  ASSERT_EQ(RunCli({"replay", (dir_ / "hashed").string(), "--episode", "3", "--out",
                    (dir_ / "replay3").string()},
                   &out, &err),
            0)
      << err;
  const YamlNode run = YamlNode::LoadFile(dir_ / "replay3" / "run.json");
  EXPECT_EQ(run.Get("configuration_hash").AsString(), table.rows[3][hash]);
}

TEST_F(SweepRunnerTest, AReplayedEpisodeWhoseTaskFailedIsExitCode3) {
  // the case study cut to 0.3 s: its task cannot finish, every row fails
  const fs::path spec =
      Write("failing.yaml",
            "name: failing\nscenario: " +
                (fs::path(KITCHENSIM_SOURCE_DIR) / "assets/scenarios/default.yaml").string() +
                "\nepisodes: 1\nseed: 3\npolicies: [global]\n"
                "parameters:\n  duration_s: {grid: [0.3]}\n");
  std::string out, err;
  ASSERT_EQ(RunCli({"sweep", spec.string(), "--out", (dir_ / "failing").string()}, &out, &err), 0)
      << "a sweep did its job, whatever its rows' outcomes: " << err;
  EXPECT_EQ(RunCli({"replay", (dir_ / "failing").string(), "--episode", "0", "--out",
                    (dir_ / "replay").string()},
                   &out, &err),
            3)
      << err;
  EXPECT_NE(out.find("summary row identical to the sweep's"), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(dir_ / "replay" / "trace.csv"));

  // replayed twice with the frames perception got: the same PNG bytes, and the summary row
  // still the sweep's (exporting frames changes nothing the episode measures)
  for (const char* name : {"frames_a", "frames_b"}) {
    ASSERT_EQ(RunCli({"replay", (dir_ / "failing").string(), "--episode", "0", "--out",
                      (dir_ / name).string(), "--frames", "head_left,palm"},
                     &out, &err),
              3)
        << err;
    EXPECT_NE(out.find("summary row identical to the sweep's"), std::string::npos) << out;
  }
  int frames = 0;
  for (const char* camera : {"head_left", "palm"}) {
    for (const auto& e : fs::directory_iterator(dir_ / "frames_a" / "frames" / camera)) {
      const fs::path twin = dir_ / "frames_b" / "frames" / camera / e.path().filename();
      EXPECT_EQ(ReadFile(e.path()), ReadFile(twin)) << e.path();
      frames += e.path().extension() == ".png";
    }
  }
  EXPECT_GE(frames, 6) << "0.3 s of a 10 Hz and a 15 Hz camera";
}

TEST_F(SweepRunnerTest, SameRowsForAnyThreadCountShardSplitAndResume) {
  const std::string one = Run("jobs1", {"--jobs", "1"});
  // the header and one row per episode (one policy)
  EXPECT_EQ(std::count(one.begin(), one.end(), '\n'), 7);
  EXPECT_EQ(one.substr(0, one.find('\n')),
            "index,policy,seed,duration_s,disturbances[0].drop.time,physics.solver_iterations,"
            "outcome,failure_reason,sim_time_s,physics_steps,control_ticks,impacts,disturbances,"
            "task_time_s,transitions,switches,corrections,collisions,place_error_m,"
            "scenario_draws,configuration_hash");
  EXPECT_NE(one.find("\n0,none,"), std::string::npos);
  EXPECT_NE(one.find("\n5,none,"), std::string::npos);
  EXPECT_EQ(Run("jobs2", {"--jobs", "2"}), one);
  EXPECT_EQ(ReadFile(dir_ / "jobs2" / "aggregate.csv"), ReadFile(dir_ / "jobs1" / "aggregate.csv"));
  EXPECT_EQ(ReadFile(dir_ / "jobs2" / "sweep.json"), ReadFile(dir_ / "jobs1" / "sweep.json"));

  // three shards merged give the bytes of one run
  std::vector<std::string> merge = {"merge"};
  for (int k = 0; k < 3; ++k) {
    const std::string shard = "shard" + std::to_string(k);
    const std::string rows = Run(shard, {"--jobs", "2", "--shard", std::to_string(k) + "/3"});
    EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 3);  // episodes k and k + 3
    merge.push_back((dir_ / shard).string());
  }
  merge.insert(merge.end(), {"--out", (dir_ / "merged").string()});
  std::string err;
  ASSERT_EQ(RunCli(merge, nullptr, &err), 0) << err;
  EXPECT_EQ(ReadFile(dir_ / "merged" / "episodes.csv"), one);
  EXPECT_EQ(ReadFile(dir_ / "merged" / "aggregate.csv"),
            ReadFile(dir_ / "jobs1" / "aggregate.csv"));
  EXPECT_EQ(ReadFile(dir_ / "merged" / "sweep.json"), ReadFile(dir_ / "jobs1" / "sweep.json"));
  // two shards of three are not the whole sweep
  EXPECT_EQ(RunCli({"merge", (dir_ / "shard0").string(), (dir_ / "shard1").string(), "--out",
                    (dir_ / "partial").string()},
                   nullptr, &err),
            2);
  EXPECT_NE(err.find("rows are missing"), std::string::npos) << err;

  // a run stopped after 4 rows with its last journal line torn, then run again: same rows
  SweepOptions options;
  options.jobs = 2;
  options.out = dir_ / "killed";
  options.stop_after_rows = 4;
  const SweepReport stopped = RunSweep(LoadSweepSpec(spec_), options);
  EXPECT_FALSE(stopped.finished);
  EXPECT_FALSE(fs::exists(dir_ / "killed" / "episodes.csv"));
  const fs::path journal = dir_ / "killed" / "journal.csv";
  const std::string text = ReadFile(journal);
  ASSERT_GE(std::count(text.begin(), text.end(), '\n'), 5);  // header + 4 rows
  // cut the last row in the middle, as a kill during its write() could leave it
  const std::size_t last_start = text.rfind('\n', text.size() - 2) + 1;
  ASSERT_EQ(::truncate(journal.c_str(), static_cast<off_t>(last_start + 7)), 0);
  // the other thread may have finished a fifth row before it saw the stop: count what is left
  const std::string cut = ReadFile(journal);
  const auto resumed = std::count(cut.begin(), cut.end(), '\n') - 1;
  std::string out;
  ASSERT_EQ(RunCli({"sweep", spec_.string(), "--jobs", "2", "--out", (dir_ / "killed").string()},
                   &out, &err),
            0)
      << err;
  EXPECT_NE(out.find(std::to_string(resumed) + " resumed, " + std::to_string(6 - resumed) + " run"),
            std::string::npos)
      << out;
  EXPECT_EQ(ReadFile(dir_ / "killed" / "episodes.csv"), one);
  EXPECT_EQ(ReadFile(dir_ / "killed" / "aggregate.csv"),
            ReadFile(dir_ / "jobs1" / "aggregate.csv"));
  // once finished, the same command again runs nothing and rewrites the same bytes
  ASSERT_EQ(RunCli({"sweep", spec_.string(), "--out", (dir_ / "killed").string()}, &out, &err), 0);
  EXPECT_NE(out.find("6 resumed, 0 run"), std::string::npos) << out;
  EXPECT_EQ(ReadFile(dir_ / "killed" / "episodes.csv"), one);

  // replay recomputes a row byte-identically and writes full traces
  ASSERT_EQ(RunCli({"replay", (dir_ / "jobs1").string(), "--episode", "4", "--out",
                    (dir_ / "replay").string()},
                   &out, &err),
            0)
      << err;
  EXPECT_NE(out.find("identical to the sweep's"), std::string::npos) << out;
  const std::string summary = ReadFile(dir_ / "replay" / "summary.csv");
  const std::size_t row4 = one.find("\n4,none,") + 1;
  EXPECT_EQ(summary.substr(summary.find('\n') + 1),
            one.substr(row4, one.find('\n', row4) + 1 - row4));
  for (const char* f : {"trace.csv", "events.csv", "run.json"}) {
    EXPECT_TRUE(fs::exists(dir_ / "replay" / f)) << f;
  }
}

TEST_F(SweepRunnerTest, AnotherSweepInTheSameFolderIsRefused) {
  Run("out", {"--jobs", "1"});
  Write("sweep.yaml",
        std::string(kSweep) + "  disturbances[0].drop.pose.xyz[0]: {uniform: [0.35, 0.45]}\n");
  std::string err;
  EXPECT_EQ(RunCli({"sweep", spec_.string(), "--out", (dir_ / "out").string()}, nullptr, &err), 2);
  EXPECT_NE(err.find("another sweep"), std::string::npos) << err;
}

TEST_F(SweepRunnerTest, WallLimitAndBadValuesAreRecordedAndTheSweepGoesOn) {
  // a 1 microsecond limit stops every episode at its first control tick
  Run("limited", {"--jobs", "2", "--wall-limit", "0.000001"});
  const std::string rows = ReadFile(dir_ / "limited" / "episodes.csv");
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 7);
  std::size_t limited = 0;
  for (std::size_t at = rows.find("failed,wall-time limit"); at != std::string::npos;
       at = rows.find("failed,wall-time limit", at + 1)) {
    ++limited;
  }
  EXPECT_EQ(limited, 6u);
  const std::string aggregate = ReadFile(dir_ / "limited" / "aggregate.csv");
  // all episodes: 0 of 6 succeeded, Wilson upper bound z^2 / (6 + z^2) = 0.3903
  EXPECT_NE(aggregate.find("all,all,,,none,6,0,0,0,0.390"), std::string::npos) << aggregate;
}

TEST_F(SweepRunnerTest, AggregateBinsEachParameterByEqualCounts) {
  Run("out", {"--jobs", "2"});
  const std::string aggregate = ReadFile(dir_ / "out" / "aggregate.csv");
  // 6 episodes, 6 distinct durations > 5 bins: ranks 0..5 in bins of sizes 1,1,1,1,2
  EXPECT_NE(aggregate.find("\nduration_s,4,"), std::string::npos) << aggregate;
  EXPECT_EQ(aggregate.find("\nduration_s,5,"), std::string::npos) << aggregate;
  // every episode of this world completes: success 6/6, Wilson lower bound 6 / (6 + z^2) = 0.6097
  EXPECT_NE(aggregate.find("all,all,,,none,6,6,1,0.609"), std::string::npos) << aggregate;
}

}  // namespace
}  // namespace kitchensim::cli
