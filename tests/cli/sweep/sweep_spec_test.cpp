#include "cli/sweep/sweep_spec.h"

#include "cli/sweep/episode_draw.h"
#include "cli/sweep/parameter_path.h"
#include "common/atomic_file.h"
#include "common/input_error.h"
#include "common/random.h"
#include "tests/cli/sweep/sweep_test_support.h"

namespace kitchensim::cli {
namespace {

namespace fs = std::filesystem;
using testing::RunCli;

class SweepSpecTest : public testing::SweepTest {
 protected:
  // runs `sweep` on a spec whose parameters block is `parameters`; returns the exit code
  int RunSpec(const std::string& body, std::string* err) {
    const fs::path spec = Write("sweep.yaml", body);
    return RunCli({"sweep", spec.string(), "--out", (dir_ / "out").string()}, nullptr, err);
  }
};

TEST_F(SweepSpecTest, UnknownParameterPathIsAnInputErrorWithFileAndLine) {
  std::string err;
  EXPECT_EQ(RunSpec(R"(scenario: scenario.yaml
episodes: 2
parameters:
  duration_s: {uniform: [0.3, 0.5]}
  disturbances[3].drop.time: {uniform: [0.1, 0.2]}
)",
                    &err),
            2);
  EXPECT_NE(err.find("sweep.yaml:5:"), std::string::npos) << err;
  EXPECT_NE(err.find("does not exist in the base scenario"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "episodes.csv"));
}

TEST_F(SweepSpecTest, MinAboveMaxIsAnInputErrorWithFileAndLine) {
  std::string err;
  EXPECT_EQ(RunSpec(R"(scenario: scenario.yaml
episodes: 2
parameters:
  duration_s: {uniform: [0.6, 0.3]}
)",
                    &err),
            2);
  EXPECT_NE(err.find("sweep.yaml:4:"), std::string::npos) << err;
  EXPECT_NE(err.find("min 0.6 above max 0.3"), std::string::npos) << err;
  EXPECT_EQ(RunSpec(R"(scenario: scenario.yaml
episodes: 2
parameters:
  disturbances[0].drop.time: {normal: {mean: 0.2, stddev: 0.1, min: 0.3, max: 0.1}}
)",
                    &err),
            2);
  EXPECT_NE(err.find("sweep.yaml:4:"), std::string::npos) << err;
}

TEST_F(SweepSpecTest, NegativeEpisodeCountIsAnInputErrorWithFileAndLine) {
  std::string err;
  EXPECT_EQ(RunSpec("scenario: scenario.yaml\nseed: 3\nepisodes: -4\n", &err), 2);
  EXPECT_NE(err.find("sweep.yaml:3:"), std::string::npos) << err;
  EXPECT_NE(err.find("found -4"), std::string::npos) << err;
}

TEST_F(SweepSpecTest, UnknownPolicyAndUnknownKeyAreInputErrors) {
  std::string err;
  EXPECT_EQ(RunSpec("scenario: scenario.yaml\nepisodes: 2\npolicies: [none, greedy]\n", &err), 2);
  EXPECT_NE(err.find("sweep.yaml:3:"), std::string::npos) << err;
  EXPECT_NE(err.find("unknown policy 'greedy'"), std::string::npos) << err;
  EXPECT_EQ(RunSpec("scenario: scenario.yaml\nepisodes: 2\nepisode: 3\n", &err), 2);
  EXPECT_NE(err.find("sweep.yaml:3:"), std::string::npos) << err;
}

TEST_F(SweepSpecTest, ValueTheScenarioRejectsIsReportedAtTheParameter) {
  // the scenario loader takes 1 to 1000 solver iterations: the range end 0 is refused up front
  std::string err;
  EXPECT_EQ(RunSpec(R"(scenario: scenario.yaml
episodes: 2
parameters:
  physics.solver_iterations: {integers: [0, 20]}
)",
                    &err),
            2);
  EXPECT_NE(err.find("sweep.yaml:4:"), std::string::npos) << err;
  EXPECT_NE(err.find("rejected by the scenario"), std::string::npos) << err;
}

// The shipped sweeps (the acceptance, ranking and policy runs the README quotes) load; the
// 200-episode policy sweep's global episodes are the acceptance run's, draw for draw.
TEST(ShippedSweepsTest, EveryShippedSweepLoadsAndThePolicySweepExtendsTheAcceptanceRun) {
  const fs::path dir = fs::path(KITCHENSIM_SOURCE_DIR) / "assets/sweeps";
  int loaded = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    EXPECT_NO_THROW(LoadSweepSpec(entry.path())) << entry.path();
    ++loaded;
  }
  EXPECT_GE(loaded, 4);
  const SweepSpec acceptance = LoadSweepSpec(dir / "default_acceptance.yaml");
  const SweepSpec policies = LoadSweepSpec(dir / "default_policies.yaml");
  EXPECT_EQ(policies.scenario, acceptance.scenario);
  EXPECT_EQ(policies.seed, acceptance.seed);
  EXPECT_GE(policies.episodes, acceptance.episodes);
  EXPECT_TRUE(policies.parameters.empty() && acceptance.parameters.empty());
}

TEST(ParameterPathTest, ParsesKeysAndIndices) {
  const auto p = ParseParameterPath("disturbances[0].drop.pose.xyz[2]");
  ASSERT_TRUE(p);
  ASSERT_EQ(p->size(), 6u);
  EXPECT_EQ((*p)[0].key, "disturbances");
  EXPECT_EQ((*p)[1].index, 0);
  EXPECT_EQ((*p)[5].index, 2);
  for (const char* bad : {"", ".a", "a.", "a[", "a[x]", "a..b", "a b"}) {
    EXPECT_FALSE(ParseParameterPath(bad)) << bad;
  }
  YAML::Node tree = YAML::Load("a: {b: [1, {uniform: [0, 1]}]}");
  EXPECT_TRUE(HasPath(tree, *ParseParameterPath("a.b[1]")));
  EXPECT_FALSE(HasPath(tree, *ParseParameterPath("a.b[2]")));
  EXPECT_FALSE(HasPath(tree, *ParseParameterPath("a.c")));
  SetAtPath(tree, *ParseParameterPath("a.b[1]"), "0.25");
  EXPECT_EQ(tree["a"]["b"][1].as<double>(), 0.25);
  EXPECT_EQ(tree["a"]["b"][0].as<int>(), 1);  // nothing else changed
  EXPECT_EQ(tree["a"].size(), 1u);            // and no key was created by the look-ups
}

TEST_F(SweepSpecTest, DrawsDependOnSeedAndIndexOnlyAndGridWalksTheProduct) {
  const fs::path file = Write("sweep.yaml", R"(scenario: scenario.yaml
episodes: 12
seed: 4
parameters:
  duration_s: {uniform: [0.3, 0.5]}
  physics.solver_iterations: {grid: [5, 10, 20]}
  disturbances[0].drop.pose.xyz[0]: {grid: [0.35, 0.45]}
  control.rate_hz: {choice: [50, 100]}
)");
  // control is absent from the base scenario: a path must exist there
  EXPECT_THROW(LoadSweepSpec(file), InputError);
  Write("scenario.yaml", ReadFile(dir_ / "scenario.yaml") + "control: {rate_hz: 100}\n");
  const SweepSpec spec = LoadSweepSpec(file);
  for (std::int64_t k = 0; k < 12; ++k) {
    const EpisodeDraw d = DrawEpisode(spec, k);
    EXPECT_EQ(d.seed, DeriveSeed(4, static_cast<std::uint64_t>(k)));
    const double duration = std::stod(d.values[0]);
    EXPECT_GE(duration, 0.3);
    EXPECT_LT(duration, 0.5);
    EXPECT_EQ(d.values[1], (std::vector<std::string>{"5", "10", "20"})[k % 3]);
    EXPECT_EQ(d.values[2], (std::vector<std::string>{"0.35", "0.45"})[k / 3 % 2]);
    EXPECT_TRUE(d.values[3] == "50" || d.values[3] == "100");
    EXPECT_EQ(d.values, DrawEpisode(spec, k).values);  // a pure function of (seed, index)
  }
  EXPECT_NE(DrawEpisode(spec, 0).values[0], DrawEpisode(spec, 1).values[0]);
}

}  // namespace
}  // namespace kitchensim::cli
