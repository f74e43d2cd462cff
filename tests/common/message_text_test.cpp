#include "common/message_text.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <string>

namespace kitchensim {
namespace {

TEST(MessageTextTest, QuotesPrintableTextAndEscapesEveryOtherByte) {
  EXPECT_EQ(QuoteInput("abc"), "'abc'");
  EXPECT_EQ(QuoteInput(std::string("a\0b\x1b[2J\xff", 8)), "'a\\x00b\\x1b[2J\\xff'");
  EXPECT_EQ(QuoteInput("line\nnext\t"), "'line\\nnext\\t'");
}

TEST(MessageTextTest, CutsLongTextWithAnEllipsis) {
  const std::string quoted = QuoteInput(std::string(1000, 'x'), 10);
  EXPECT_EQ(quoted, "'xxxxxxxxxx...'");
}

// the CLI's last line of defence: a message that echoed raw bytes keeps its lines, and its length
TEST(MessageTextTest, AWholeMessageKeepsItsLinesAndEscapesTheRest) {
  EXPECT_EQ(PrintableMessage(std::string("f.yaml:3: a: unknown '\x1b[2J\0'\nsee also", 37)),
            "f.yaml:3: a: unknown '\\x1b[2J\\x00'\nsee also");
  EXPECT_EQ(PrintableMessage(std::string(500, 'x')), std::string(500, 'x'));
  EXPECT_EQ(PrintableMessage(""), "");
  EXPECT_EQ(PrintableMessage("a\n"), "a\n");
}

TEST(MessageTextTest, NumbersAreShortAndReadable) {
  EXPECT_EQ(FormatNumber(DBL_MAX), "1.79769e+308");
  EXPECT_EQ(FormatNumber(-DBL_MAX), "-1.79769e+308");
  EXPECT_EQ(FormatNumber(1e12), "1000000000000");
  EXPECT_EQ(FormatNumber(0.001), "0.001");
  EXPECT_EQ(FormatNumber(1e-12), "1e-12");
  EXPECT_EQ(FormatNumber(9.81), "9.81");
  EXPECT_EQ(FormatNumber(std::nan("")), "nan");
  EXPECT_EQ(FormatNumber(-1.0 / 0.0), "-inf");
  EXPECT_EQ(FormatRange(0, 1, "m/s"), "[0, 1] m/s");
  EXPECT_EQ(FormatRange(30, 1e4, ""), "[30, 10000]");
}

}  // namespace
}  // namespace kitchensim
