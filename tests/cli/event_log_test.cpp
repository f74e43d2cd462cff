#include "cli/event_log.h"

#include <gtest/gtest.h>

#include "common/csv.h"

namespace kitchensim::cli {
namespace {

TEST(EventLogTest, DetailPairsBecomeColumnsAndProseANote) {
  EventLog log;
  log.Add({0.5, "impact", "contact", "mug", "counter", 0.12, Eigen::Vector3d(1, 2, 3),
           "speed_mps=1.5;materials=ceramic/wood"});
  log.Add({0.2, "decision", "head_to_hand", "approach_head", "approach_hand", 0.8, kNoPoint,
           "global at approach_head: head_to_hand (E*a=0.8) over stay (E*a=0.6)"});
  log.Add({0.3, "transition", "located", "localise", "approach", kNoValue, kNoPoint, ""});
  const CsvTable t = ParseCsvTable(log.ToCsv(), "events.csv");
  EXPECT_EQ(t.header,
            (std::vector<std::string>{"time_s", "category", "kind", "subject", "other", "value",
                                      "x_m", "y_m", "z_m", "materials", "speed_mps", "note"}));
  ASSERT_EQ(t.rows.size(), 3u);
  // time-sorted; a prose detail with '=' in it stays whole, in the note
  EXPECT_EQ(t.rows[0][1], "decision");
  EXPECT_EQ(t.rows[0][11], "global at approach_head: head_to_hand (E*a=0.8) over stay (E*a=0.6)");
  EXPECT_EQ(t.rows[0][9], "");
  EXPECT_EQ(t.rows[0][6], "") << "a decision has no place";
  // what does not exist is empty, not 0
  EXPECT_EQ(t.rows[1][5], "");
  EXPECT_EQ(t.rows[1][8], "");
  EXPECT_EQ(t.rows[2][9], "ceramic/wood");
  EXPECT_EQ(t.rows[2][10], "1.5");
  EXPECT_EQ(t.rows[2][11], "");
  EXPECT_EQ(t.rows[2][6], "1");
}

}  // namespace
}  // namespace kitchensim::cli
