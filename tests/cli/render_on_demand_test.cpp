// Render on demand (issue 19): a camera skips the frames no skill can read, and that must not
// change what the task decides. A skipped frame still matters if what it would have left in
// perception's history (the quality monitor's spread and freshness, a camera's occlusion
// evidence) is read later, so for the same seed an episode that renders every due frame
// (--render-every-frame) must write the same events.csv byte for byte: every decision with its
// E*a, every transition, every note. (trace.csv differs by design: a camera that is not
// rendering has empty columns.)
//
// The default suite runs two episodes that a read set ignoring that history got wrong: episode 13
// of the default acceptance sweep, and episode 12 of the policy ranking under hand-only, where the
// palm camera, rendered while the listener searches, sees the occluder board close over the can
// and reports the occlusion when the approach resumes (rendering only what the next decision
// reads took 41 of the 100 acceptance episodes and 14 of hand-only's 100 ranking episodes
// elsewhere). The acceptance run adds seeds 1 to 20 of the default scenario and 1 to 10 of the
// ranking's scenario under hand-only.

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <string>

#include "cli/episode.h"
#include "cli/scenario.h"
#include "tests/cli/case_study_support.h"

namespace kitchensim::cli {
namespace {

namespace fs = std::filesystem;

void ExpectTheSameEventsAsEveryFrame(const std::string& scenario_file, std::uint64_t seed,
                                     const std::string& policy = "none") {
  sim::MeshCache meshes;
  const Scenario scenario =
      LoadScenario(fs::path(KITCHENSIM_SOURCE_DIR) / "assets/scenarios" / scenario_file, meshes);
  std::string events[2];
  long rays[2] = {0, 0};
  for (const bool every_frame : {false, true}) {
    EpisodeProfile profile;
    EpisodeOverrides overrides;
    overrides.seed = seed;
    overrides.policy = policy;
    overrides.render_every_frame = every_frame;
    overrides.profile = &profile;
    EpisodeOutputs outputs;
    outputs.dir = testing_support::TestDir() /
                  (scenario_file + "_" + std::to_string(seed) + (every_frame ? "_all" : "_read"));
    outputs.run_json = false;
    fs::create_directories(outputs.dir);
    RunEpisode(scenario, overrides, outputs);
    events[every_frame] = ReadFile(outputs.dir / "events.csv");
    rays[every_frame] = profile.camera_rays;
  }
  EXPECT_TRUE(events[0] == events[1]) << scenario_file << " seed " << seed << " " << policy;
  // on demand renders less
  EXPECT_LT(rays[0], rays[1]) << scenario_file << " seed " << seed;
}

#if KITCHENSIM_ACCEPTANCE
TEST(RenderOnDemandAcceptance, DefaultScenarioTwentySeedsDecideAsWithEveryFrame) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed)
    ExpectTheSameEventsAsEveryFrame("default.yaml", seed);
}

TEST(RenderOnDemandAcceptance, FaultsScenarioTenSeedsUnderHandOnlyDecideAsWithEveryFrame) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    ExpectTheSameEventsAsEveryFrame("occlusions_and_faults.yaml", seed, "hand-only");
  }
}
#else
TEST(RenderOnDemandTest, ASearchThatResumesTheApproachDecidesAsWithEveryFrame) {
  ExpectTheSameEventsAsEveryFrame("default.yaml", 3012907402300379615u);
}

TEST(RenderOnDemandTest, AnOcclusionSeenDuringASearchIsReportedAsWithEveryFrame) {
  ExpectTheSameEventsAsEveryFrame("occlusions_and_faults.yaml", 7757926451024861282u, "hand-only");
}
#endif

}  // namespace
}  // namespace kitchensim::cli
