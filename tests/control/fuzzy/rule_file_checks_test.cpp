#include "control/fuzzy/rule_file_checks.h"

#include <gtest/gtest.h>

#include <string>

#include "common/input_error.h"
#include "control/fuzzy/rule_base.h"
#include "tests/control/fuzzy/heater_rules.h"
#include "tests/input_error_of.h"

namespace kitchensim::control::fuzzy {
namespace {

using testing_support::kHeaterFll;

std::string Replaced(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

InputError LoadError(const std::string& text, RuleFormat format = RuleFormat::kFll) {
  return testing_support::InputErrorOf([&] { RuleBase::LoadString(text, format, "heater.fll"); });
}

TEST(RuleFileChecksTest, AReversedRangeNamesTheVariablesRangeLine) {
  const InputError e = LoadError(Replaced(kHeaterFll, "range: 0.000 40.000", "range: 40 0"));
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.key(), "inputs.temperature.range");
  EXPECT_NE(e.message().find("found [40, 0]"), std::string::npos) << e.what();
  EXPECT_EQ(LoadError(Replaced(kHeaterFll, "range: 0.000 1.000", "range: 0 inf")).line(), 10);
}

TEST(RuleFileChecksTest, ANonFiniteTermParameterNamesTheTermLine) {
  const InputError e = LoadError(Replaced(kHeaterFll, "Ramp 20.000 40.000", "Ramp nan 40"));
  EXPECT_EQ(e.line(), 7);
  EXPECT_EQ(e.key(), "inputs.temperature.term.hot");
}

TEST(RuleFileChecksTest, AnEmptyRuleBlockNamesItsLine) {
  std::string text = kHeaterFll;
  text.resize(text.find("  rule: if"));
  const InputError e = LoadError(text);
  EXPECT_EQ(e.line(), 18);
  EXPECT_EQ(e.key(), "rule_blocks.rules");
  EXPECT_NE(e.message().find("has no rules"), std::string::npos) << e.what();
}

TEST(RuleFileChecksTest, SyntaxErrorsNameTheLineFuzzyliteStoppedAt) {
  EXPECT_EQ(LoadError(Replaced(kHeaterFll, "aggregation:", "agregation:")).line(), 12);
  EXPECT_EQ(LoadError(Replaced(kHeaterFll, "RuleBlock:", "RuleBlok:")).line(), 18);
}

TEST(RuleFileChecksTest, DeepParenthesesAndHugeLinesAreRefusedBeforeFuzzylite) {
  const std::string deep = std::string(200, '(') + "temperature is cold" + std::string(200, ')');
  const InputError nested = LoadError(Replaced(kHeaterFll, "temperature is cold", deep));
  EXPECT_EQ(nested.line(), 24);
  EXPECT_EQ(nested.key(), "nesting");
  std::string chain = "temperature is cold";
  while (chain.size() < internal::kMaxLineChars) chain += " and temperature is cold";
  const InputError longest = LoadError(Replaced(kHeaterFll, "temperature is cold", chain));
  EXPECT_EQ(longest.line(), 24);
}

TEST(RuleFileChecksTest, FisRangesAreCheckedToo) {
  const std::string fis = R"([System]
Name='tipper'
Type='mamdani'
NumInputs=1
NumOutputs=1
NumRules=1
AndMethod='min'
OrMethod='max'
ImpMethod='min'
AggMethod='max'
DefuzzMethod='centroid'

[Input1]
Name='service'
Range=[10 0]
NumMFs=1
MF1='poor':'trimf',[0 0 5]

[Output1]
Name='tip'
Range=[0 30]
NumMFs=1
MF1='cheap':'trimf',[0 5 10]

[Rules]
1, 1 (1) : 1
)";
  const InputError e = LoadError(fis, RuleFormat::kFis);
  EXPECT_EQ(e.line(), 15);
  EXPECT_EQ(e.key(), "inputs.service.range");
}

TEST(RuleFileChecksTest, WholeWordsAreFoundOutsideComments) {
  const std::string text = "# noise is a word here\nInputVariable: noise\n";
  EXPECT_EQ(internal::LineOfWord(text, "noise"), 2);
  EXPECT_EQ(internal::LineOfWord(text, "nois"), 0);
}

}  // namespace
}  // namespace kitchensim::control::fuzzy
