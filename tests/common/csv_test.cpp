#include "common/csv.h"

#include <gtest/gtest.h>

#include <cmath>

namespace kitchensim {
namespace {

TEST(CsvTest, DoublesRoundTripAndNegativeZeroFolds) {
  EXPECT_EQ(FormatDouble(0.1), "0.1");
  EXPECT_EQ(FormatDouble(-0.0), "0");
  EXPECT_EQ(FormatDouble(std::nan("")), "nan");
  EXPECT_EQ(std::stod(FormatDouble(1.0 / 3.0)), 1.0 / 3.0);
}

TEST(CsvTest, QuotesFieldsThatNeedIt) {
  EXPECT_EQ(CsvRow({"a", "b,c", "d\"e"}), "a,\"b,c\",\"d\"\"e\"\n");
  const auto fields = SplitCsvRow("a,\"b,c\",\"d\"\"e\"\n");
  ASSERT_EQ(fields.size(), 3u);
  EXPECT_EQ(fields[1], "b,c");
  EXPECT_EQ(fields[2], "d\"e");
}

}  // namespace
}  // namespace kitchensim
