#include "common/csv.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/input_error.h"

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

TEST(CsvTest, TablesReadBackWhatIsWrittenAndMissingValuesAreEmpty) {
  EXPECT_EQ(FormatOptionalDouble(std::nan("")), "");
  EXPECT_EQ(FormatOptionalDouble(0.35), "0.35");
  const std::string text =
      CsvRow({"time_s", "note"}) + CsvRow({"0.5", "two\nlines, quoted"}) + "\n" + CsvRow({"", "x"});
  const CsvTable t = ParseCsvTable(text, "t.csv");
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0][1], "two\nlines, quoted");
  EXPECT_EQ(t.lines, (std::vector<int>{2, 5})) << "the file lines the rows start on";
  EXPECT_EQ(*t.Column("note"), 1u);
  EXPECT_FALSE(t.Column("detail"));
  EXPECT_TRUE(std::isnan(ParseCsvNumber(t.rows[1][0], "t.csv", 5, "time_s")));
  EXPECT_EQ(ParseCsvNumber(t.rows[0][0], "t.csv", 2, "time_s"), 0.5);
  try {
    ParseCsvTable("a,b\n1,2\n3\n", "t.csv");
    ADD_FAILURE() << "a short row is an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
  }
  EXPECT_THROW(ParseCsvNumber("abc", "t.csv", 1, "x"), InputError);
}

}  // namespace
}  // namespace kitchensim
