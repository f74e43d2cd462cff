#include "control/decision/decision_record.h"

#include <gtest/gtest.h>

#include <limits>

#include "common/csv.h"

namespace kitchensim::control::decision {
namespace {

DecisionRecord Switch() {
  DecisionRecord r;
  r.time_s = 12.5;
  r.place = "approach_head";
  r.candidates = {
      {"head_to_hand", "approach_hand", 0.9, 1.0, 0.9, std::numeric_limits<double>::quiet_NaN()},
      {"", "approach_head", 1.0, 0.8, 0.8, std::numeric_limits<double>::quiet_NaN()}};
  r.chosen = 0;
  r.reason = "highest utility E*a";
  return r;
}

TEST(DecisionRecordTest, DescriptionNamesTheChoiceAndTheUtilitiesCompared) {
  EXPECT_EQ(DescribeDecision(Switch()),
            "local at approach_head: head_to_hand (approach_hand E*a=0.9) over stay "
            "(approach_head E*a=0.8); highest utility E*a");
  EXPECT_TRUE(Switch().fires());
}

TEST(DecisionRecordTest, CsvFieldsMatchTheHeader) {
  const std::vector<std::string> fields = DecisionCsvFields(Switch());
  ASSERT_EQ(fields.size(), DecisionCsvHeader().size());
  EXPECT_EQ(fields[0], "12.5");
  EXPECT_EQ(fields[3], "head_to_hand");
  EXPECT_EQ(fields[7], "head_to_hand=0.9;stay=0.8");
  EXPECT_EQ(SplitCsvRow(CsvRow(fields)), fields);
}

}  // namespace
}  // namespace kitchensim::control::decision
