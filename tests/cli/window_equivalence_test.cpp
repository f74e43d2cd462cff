// Render a window, perceive a window (issue 19): for the same seed, an episode whose cameras
// render only the windows perception reads while they track the object decides exactly as one
// that renders whole frames. Every measurement perception hands to control is the same, so every
// decision's E*a, every transition (events.csv) and every trace row (estimates, quality features,
// E, a, E*a of every skill) are the same byte for byte. The default suite runs a few seeds of
// the default scenario; the acceptance run (ctest -L acceptance) 20 seeds of the default and of
// the occlusion scenario.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cli/episode.h"
#include "cli/scenario.h"
#include "common/atomic_file.h"
#include "tests/cli/case_study_support.h"

namespace kitchensim::cli {
namespace {

namespace fs = std::filesystem;

struct WindowRuns {
  long window_frames = 0;     // frames perceived through their windows alone, over all seeds
  long window_fallbacks = 0;  // frames whose window needed the whole frame
  long window_rays = 0, full_rays = 0;
};

// Runs `seeds` of `scenario` with windows on and off and expects the same outputs; `case_study`:
// and every episode completed, with most tracked frames perceived in windows.
WindowRuns ExpectSameWithAndWithoutWindows(const Scenario& scenario,
                                           const std::string& scenario_file, int first_seed,
                                           int seeds, bool case_study = true) {
  const fs::path dir = testing_support::TestDir();
  WindowRuns runs;
  for (int seed = first_seed; seed < first_seed + seeds; ++seed) {
    std::string files[2][2];
    for (const bool full : {false, true}) {
      EpisodeProfile profile;
      EpisodeOverrides overrides;
      overrides.seed = seed;
      overrides.full_frames = full;
      overrides.profile = &profile;
      EpisodeOutputs outputs;
      outputs.dir = dir / (std::to_string(seed) + (full ? "_full" : "_windows"));
      outputs.run_json = false;
      fs::create_directories(outputs.dir);
      const EpisodeSummary summary = RunEpisode(scenario, overrides, outputs);
      if (case_study) {
        EXPECT_EQ(summary.outcome, "completed") << scenario_file << " seed " << seed;
      }
      files[full][0] = ReadFile(outputs.dir / "events.csv");
      files[full][1] = ReadFile(outputs.dir / "trace.csv");
      if (full) {
        EXPECT_EQ(profile.window_frames + profile.window_fallbacks, 0);
        runs.full_rays += profile.camera_rays;
      } else {
        runs.window_frames += profile.window_frames;
        runs.window_fallbacks += profile.window_fallbacks;
        runs.window_rays += profile.camera_rays;
      }
    }
    // every decision with its E*a and every transition; every trace row
    EXPECT_TRUE(files[0][0] == files[1][0]) << scenario_file << " seed " << seed << ": events.csv";
    EXPECT_TRUE(files[0][1] == files[1][1]) << scenario_file << " seed " << seed << ": trace.csv";
  }
  // the windows did the work: most tracked frames are perceived in them, with fewer rays
  if (case_study) {
    EXPECT_GT(runs.window_frames, 2 * runs.window_fallbacks) << scenario_file;
    EXPECT_LT(runs.window_rays, runs.full_rays) << scenario_file;
  }
  std::printf("%s seeds %d-%d: %ld frames in windows, %ld fallbacks; %.2f M rays against %.2f M\n",
              scenario_file.c_str(), first_seed, first_seed + seeds - 1, runs.window_frames,
              runs.window_fallbacks, 1e-6 * static_cast<double>(runs.window_rays),
              1e-6 * static_cast<double>(runs.full_rays));
  return runs;
}

WindowRuns ExpectSameWithAndWithoutWindows(const std::string& scenario_file, int first_seed,
                                           int seeds) {
  sim::MeshCache meshes;
  const Scenario scenario =
      LoadScenario(fs::path(KITCHENSIM_SOURCE_DIR) / "assets/scenarios" / scenario_file, meshes);
  return ExpectSameWithAndWithoutWindows(scenario, scenario_file, first_seed, seeds);
}

#if KITCHENSIM_ACCEPTANCE
TEST(WindowEquivalenceAcceptance, DefaultScenarioTwentySeedsDecideAlikeWithAndWithoutWindows) {
  ExpectSameWithAndWithoutWindows("default.yaml", 1, 20);
}

TEST(WindowEquivalenceAcceptance, OcclusionScenarioTwentySeedsDecideAlikeWithAndWithoutWindows) {
  ExpectSameWithAndWithoutWindows("03_occlusions.yaml", 1, 20);
}

// Searches after a sound that find the fallen can in the sound's cone (T1, T2). Scenario 04 is
// not completed in every seed (seeds 3, 6, 8 and 9 fail alike with and without windows, as on
// main before the cone): its outcome is not asserted, only that windows change nothing.
TEST(WindowEquivalenceAcceptance, FallScenariosTenSeedsDecideAlikeWithAndWithoutWindows) {
  sim::MeshCache meshes;
  for (const char* file : {"04_carried_object_fell.yaml", "05_other_object_fell.yaml"}) {
    const Scenario scenario =
        LoadScenario(fs::path(KITCHENSIM_SOURCE_DIR) / "assets/scenarios" / file, meshes);
    const WindowRuns runs = ExpectSameWithAndWithoutWindows(scenario, file, 1, 10, false);
    EXPECT_LT(runs.window_rays, runs.full_rays) << file;
  }
}
#else
TEST(WindowEquivalenceTest, DefaultScenarioDecidesAlikeWithAndWithoutWindows) {
  ExpectSameWithAndWithoutWindows("default.yaml", 1, 2);
}

TEST(WindowEquivalenceTest, FallScenariosDecideAlikeWithAndWithoutWindows) {
  ExpectSameWithAndWithoutWindows("04_carried_object_fell.yaml", 1, 1);
  ExpectSameWithAndWithoutWindows("05_other_object_fell.yaml", 1, 1);
}

// The white plate as the task's object (it cannot be grasped: the episode ends at its time
// limit while the cameras track it): its relative brightness takes its reference from its
// surroundings where it was last seen, which a window holds, so a window can perceive it (it
// always fell back before), and windows change no measurement. Most of its windows still fall
// back: other bright achromatic regions (the white mug behind it, a pale surface) cross their
// edges, as any region of the object's colour would.
TEST(WindowEquivalenceTest, TheWhitePlateIsTrackedInWindows) {
  const fs::path source(KITCHENSIM_SOURCE_DIR);
  const fs::path file = testing_support::TestDir() / "white_plate.yaml";
  WriteFileAtomically(file, R"(name: white_plate
scene: )" + (source / "assets/scenes/kitchen.yaml").string() +
                                R"(
seed: 1
duration_s: 6
task:
  file: )" + (source / "assets/tasks/case_study.yaml").string() +
                                R"(
  object: white_plate
  start: {xyz: [0.72, 0.08, 0.905]}
  place: [0.72, -0.22]
cameras:
  head_left: {width_px: 320, height_px: 240, rate_hz: 10}
  head_right: {width_px: 320, height_px: 240, rate_hz: 10}
  palm: {rate_hz: 15}
)");
  sim::MeshCache meshes;
  const Scenario scenario = LoadScenario(file, meshes);
  const WindowRuns runs = ExpectSameWithAndWithoutWindows(scenario, "white_plate", 1, 1, false);
  EXPECT_GT(runs.window_frames, 0);
}
#endif

}  // namespace
}  // namespace kitchensim::cli
