#include "cli/sweep/episode_table.h"

#include <string>
#include <vector>

#include "common/csv.h"
#include "common/input_error.h"
#include "tests/cli/sweep/sweep_test_support.h"
#include "tests/input_error_of.h"

namespace kitchensim::cli {
namespace {

namespace fs = std::filesystem;

class EpisodeTableTest : public testing::SweepTest {
 protected:
  SweepSpec Spec() {
    return ParseSweepSpec("scenario: scenario.yaml\nepisodes: 3\npolicies: [none]\n",
                          dir_ / "sweep.yaml");
  }
  // A row of this sweep for episode `index`, as a run writes it.
  std::string Row(const SweepSpec& spec, std::int64_t index) {
    EpisodeDraw draw;
    draw.index = index;
    draw.seed = 7;
    EpisodeSummary summary;
    summary.outcome = "completed";
    (void)spec;
    return EpisodeRow(draw, "none", summary);
  }
};

TEST_F(EpisodeTableTest, RowsThatDoNotFitNameTheirLineAndWhy) {
  const SweepSpec spec = Spec();
  const std::string good = Row(spec, 0);
  EXPECT_EQ(ParseEpisodeRows(spec, {good, Row(spec, 1), good}, "journal.csv", 2).size(), 2u);
  const auto error = [&](const std::vector<std::string>& lines) {
    return testing_support::InputErrorOf([&] { ParseEpisodeRows(spec, lines, "journal.csv", 2); });
  };
  const InputError short_row = error({good, "0,none,7\n"});
  EXPECT_EQ(short_row.file(), "journal.csv");
  EXPECT_EQ(short_row.line(), 3);
  EXPECT_NE(short_row.message().find("expected " + std::to_string(EpisodeHeader(spec).size()) +
                                     " fields (this sweep's columns), found 3"),
            std::string::npos)
      << short_row.what();
  std::string other_policy = good;
  other_policy.replace(other_policy.find(",none,"), 6, ",greedy,");
  EXPECT_NE(error({other_policy}).message().find("policies in the second field, found 'greedy'"),
            std::string::npos);
  std::string beyond = good;
  beyond.replace(0, 1, "99");
  const InputError index = error({good, good, beyond});
  EXPECT_EQ(index.line(), 4);
  EXPECT_NE(index.message().find("index in [0, 2] in the first field, found '99'"),
            std::string::npos)
      << index.what();
  std::string binary = good;
  binary.replace(0, 1, std::string("\x01\xfe", 2));
  EXPECT_NE(error({binary}).message().find("found '\\x01\\xfe'"), std::string::npos);
}

}  // namespace
}  // namespace kitchensim::cli
