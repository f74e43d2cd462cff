#include "control/fuzzy/rule_base.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include "common/input_error.h"
#include "tests/control/fuzzy/heater_rules.h"

namespace kitchensim::control::fuzzy {
namespace {

const std::string kAssets = std::string(KITCHENSIM_SOURCE_DIR) + "/assets/fuzzy/";

double CameraQuality(double illumination, double noise, double range) {
  static const RuleBase rules = RuleBase::LoadFile(kAssets + "camera_quality.fll");
  return rules.Evaluate({{"illumination", illumination}, {"noise", noise}, {"range", range}})
      .at("quality");
}

// The camera rule base is zero-order Takagi-Sugeno (constants 0 and 1, weighted average), so
// where only one rule fires the quality is exactly that rule's constant: 1e-12 allows only for
// rounding.
TEST(CameraQualityTest, LowNoiseGoodRangeHighIlluminationGiveFullQuality) {
  EXPECT_NEAR(CameraQuality(0.8, 0.001, 0.5), 1.0, 1e-12);
}

TEST(CameraQualityTest, EachOfThePapersLowConditionsGivesZeroQuality) {
  EXPECT_NEAR(CameraQuality(0.8, 0.03, 0.5), 0.0, 1e-12);    // noise is high
  EXPECT_NEAR(CameraQuality(0.8, 0.001, 1.8), 0.0, 1e-12);   // range is too far
  EXPECT_NEAR(CameraQuality(0.05, 0.001, 0.5), 0.0, 1e-12);  // illumination is low
  EXPECT_NEAR(CameraQuality(0.8, 0.001, -0.5), 0.0, 1e-12);  // extension: too close
}

TEST(CameraQualityTest, HalfwayNoiseBlendsBothRulesEqually) {
  // noise 0.0095 lies halfway down the low ramp (0.004 .. 0.015): low = high = 0.5, so both
  // rules fire with 0.5 and q = (0.5 * 0 + 0.5 * 1) / (0.5 + 0.5) = 0.5
  EXPECT_NEAR(CameraQuality(0.8, 0.0095, 0.5), 0.5, 1e-12);
  // range 0.95 lies halfway down the good ramp (0.7 .. 1.2): good = too_far = 0.5
  EXPECT_NEAR(CameraQuality(0.8, 0.001, 0.95), 0.5, 1e-12);
}

TEST(CameraQualityTest, InputsOutsideTheRangeAreClamped) {
  EXPECT_NEAR(CameraQuality(0.8, 0.5, 0.5), 0.0, 1e-12);    // noise beyond 0.05 m is high
  EXPECT_NEAR(CameraQuality(1.5, 0.001, 0.5), 1.0, 1e-12);  // brightness beyond full scale
}

TEST(ShippedRuleBasesTest, MicrophoneAndForceTorqueRuleBasesGiveTheirConstants) {
  const RuleBase mic = RuleBase::LoadFile(kAssets + "microphone_array_quality.fll");
  EXPECT_NEAR(mic.Evaluate({{"snr_db", 30.0}, {"peak_sharpness", 0.9}}).at("quality"), 1.0, 1e-12);
  EXPECT_NEAR(mic.Evaluate({{"snr_db", 8.0}, {"peak_sharpness", 0.9}}).at("quality"), 0.6, 1e-12);
  EXPECT_NEAR(mic.Evaluate({{"snr_db", 30.0}, {"peak_sharpness", 0.1}}).at("quality"), 0.0, 1e-12);
  EXPECT_NEAR(mic.Evaluate({{"snr_db", -5.0}, {"peak_sharpness", 0.9}}).at("quality"), 0.0, 1e-12);

  const RuleBase ft = RuleBase::LoadFile(kAssets + "force_torque_quality.fll");
  EXPECT_NEAR(ft.Evaluate({{"snr", 40.0}, {"saturation", 0.2}}).at("quality"), 1.0, 1e-12);
  EXPECT_NEAR(ft.Evaluate({{"snr", 14.0}, {"saturation", 0.2}}).at("quality"), 0.6, 1e-12);
  EXPECT_NEAR(ft.Evaluate({{"snr", 40.0}, {"saturation", 0.99}}).at("quality"), 0.0, 1e-12);
}

TEST(ThirdPartyRuleFilesTest, MamdaniInFllMatchesTheCentroidComputedByHand) {
  const RuleBase rules =
      RuleBase::LoadString(testing_support::kHeaterFll, RuleFormat::kFll, "heater.fll");
  // at 0 degrees only "high" fires, fully: the centroid of the triangle (0, 1, 1) is 2/3; at
  // 40 only "low": 1/3. Centroid 1000 integrates with 1000 samples, error well below 1e-3.
  EXPECT_NEAR(rules.Evaluate({{"temperature", 0.0}}).at("power"), 2.0 / 3.0, 1e-3);
  EXPECT_NEAR(rules.Evaluate({{"temperature", 40.0}}).at("power"), 1.0 / 3.0, 1e-3);
  // at 20 degrees neither ramp has any membership: no rule fires, the output is the default NaN
  EXPECT_TRUE(std::isnan(rules.Evaluate({{"temperature", 20.0}}).at("power")));
}

// A first-order Takagi-Sugeno engine: linear consequents, weighted average.
const char* kTakagiSugenoFll = R"(Engine: sugeno
InputVariable: x
  enabled: true
  range: 0.000 1.000
  lock-range: true
  term: low Ramp 1.000 0.000
  term: high Ramp 0.000 1.000
OutputVariable: y
  enabled: true
  range: -10.000 10.000
  lock-range: false
  aggregation: none
  defuzzifier: WeightedAverage TakagiSugeno
  default: nan
  lock-previous: false
  term: rising Linear 2.000 1.000
  term: flat Constant 5.000
RuleBlock: rules
  enabled: true
  conjunction: none
  disjunction: none
  implication: none
  activation: General
  rule: if x is low then y is rising
  rule: if x is high then y is flat
)";

TEST(ThirdPartyRuleFilesTest, TakagiSugenoInFllMatchesTheWeightedAverageByHand) {
  const RuleBase rules = RuleBase::LoadString(kTakagiSugenoFll, RuleFormat::kFll, "ts.fll");
  // x = 0.25: low = 0.75, high = 0.25; rising = 2 * 0.25 + 1 = 1.5; flat = 5
  // y = (0.75 * 1.5 + 0.25 * 5) / (0.75 + 0.25) = 2.375
  EXPECT_NEAR(rules.Evaluate({{"x", 0.25}}).at("y"), 2.375, 1e-12);
}

const char* kSugenoFis = R"([System]
Name='tipper'
Type='sugeno'
Version=2.0
NumInputs=1
NumOutputs=1
NumRules=2
AndMethod='prod'
OrMethod='probor'
ImpMethod='prod'
AggMethod='sum'
DefuzzMethod='wtaver'

[Input1]
Name='service'
Range=[0 10]
NumMFs=2
MF1='poor':'trimf',[-10 0 10]
MF2='good':'trimf',[0 10 20]

[Output1]
Name='tip'
Range=[0 30]
NumMFs=2
MF1='cheap':'constant',[5]
MF2='generous':'constant',[25]

[Rules]
1, 1 (1) : 1
2, 2 (1) : 1
)";

TEST(ThirdPartyRuleFilesTest, MatlabFisLoadsAndEvaluates) {
  const RuleBase rules = RuleBase::LoadString(kSugenoFis, RuleFormat::kFis, "tipper.fis");
  ASSERT_EQ(rules.inputs().size(), 1u);
  EXPECT_EQ(rules.inputs()[0].name, "service");
  // service 2.5: poor = 0.75, good = 0.25; tip = (0.75 * 5 + 0.25 * 25) / 1 = 10
  EXPECT_NEAR(rules.Evaluate({{"service", 2.5}}).at("tip"), 10.0, 1e-9);
}

const char* kFcl = R"(FUNCTION_BLOCK fan
VAR_INPUT
  temperature : REAL;
END_VAR
VAR_OUTPUT
  speed : REAL;
END_VAR
FUZZIFY temperature
  RANGE := (0.000 .. 40.000);
  TERM cold := Ramp 20.000 0.000;
  TERM hot := Ramp 20.000 40.000;
END_FUZZIFY
DEFUZZIFY speed
  RANGE := (0.000 .. 1.000);
  TERM slow := Constant 0.200;
  TERM fast := Constant 0.900;
  METHOD : WeightedAverage;
  DEFAULT := nan;
END_DEFUZZIFY
RULEBLOCK rules
  AND : Minimum;
  OR : Maximum;
  ACT : Minimum;
  RULE 1 : if temperature is cold then speed is slow
  RULE 2 : if temperature is hot then speed is fast
END_RULEBLOCK
END_FUNCTION_BLOCK
)";

TEST(ThirdPartyRuleFilesTest, FclLoadsAndEvaluates) {
  const RuleBase rules = RuleBase::LoadString(kFcl, RuleFormat::kFcl, "fan.fcl");
  // 40 degrees: only "hot" fires, speed = 0.9
  EXPECT_NEAR(rules.Evaluate({{"temperature", 40.0}}).at("speed"), 0.9, 1e-9);
}

TEST(RuleBaseEvaluatorTest, PrivateEngineGivesTheSameOutputsAsTheSharedRuleBase) {
  const RuleBase rules = RuleBase::LoadString(kTakagiSugenoFll, RuleFormat::kFll, "ts.fll");
  RuleBaseEvaluator evaluator = rules.NewEvaluator();
  for (double x : {0.0, 0.1, 0.5, 0.9, 1.0}) {
    evaluator.SetInput(0, x);
    evaluator.Process();
    EXPECT_EQ(evaluator.Output(0), rules.Evaluate({{"x", x}}).at("y"));
  }
}

TEST(RuleBaseTest, ConcurrentEvaluationsOfOneRuleBaseAgreeWithSequentialOnes) {
  const RuleBase rules = RuleBase::LoadFile(kAssets + "camera_quality.fll");
  constexpr int kThreads = 4;
  constexpr int kSamples = 200;
  const auto noise = [](int i) { return 0.02 * i / kSamples; };
  std::vector<double> expected(kSamples);
  for (int i = 0; i < kSamples; ++i) {
    expected[i] =
        rules.Evaluate({{"illumination", 0.8}, {"noise", noise(i)}, {"range", 0.5}}).at("quality");
  }
  std::vector<std::vector<double>> results(kThreads, std::vector<double>(kSamples));
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t]() {
      for (int i = 0; i < kSamples; ++i) {
        results[t][i] = rules.Evaluate({{"illumination", 0.8}, {"noise", noise(i)}, {"range", 0.5}})
                            .at("quality");
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  for (int t = 0; t < kThreads; ++t) EXPECT_EQ(results[t], expected) << "thread " << t;
}

TEST(RuleBaseErrorsTest, UnknownTermTypeNamesFileAndLine) {
  std::string text = testing_support::kHeaterFll;
  text.replace(text.find("Ramp 20.000 40.000"), 4, "Rump");
  try {
    RuleBase::LoadString(text, RuleFormat::kFll, "bad.fll");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.fll");
    EXPECT_EQ(e.line(), 7);  // the line with "term: hot Rump"
    EXPECT_NE(e.message().find("Rump"), std::string::npos);
  }
}

TEST(RuleBaseErrorsTest, RuleNamingAnUnknownTermNamesTheRuleLine) {
  std::string text = testing_support::kHeaterFll;
  text.replace(text.find("power is low"), 12, "power is lo");
  try {
    RuleBase::LoadString(text, RuleFormat::kFll, "bad.fll");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 25);
    EXPECT_NE(e.message().find("lo"), std::string::npos);
  }
}

TEST(RuleBaseErrorsTest, MisspelledKeyNumbersAndIncompleteEnginesAreInputErrors) {
  std::string misspelled = testing_support::kHeaterFll;
  misspelled.replace(misspelled.find("lock-range"), 10, "lock-rnge");
  EXPECT_THROW(RuleBase::LoadString(misspelled, RuleFormat::kFll, "a.fll"), InputError);
  std::string number = testing_support::kHeaterFll;
  number.replace(number.find("0.000 40.000"), 5, "zero!");
  EXPECT_THROW(RuleBase::LoadString(number, RuleFormat::kFll, "b.fll"), InputError);
  EXPECT_THROW(RuleBase::LoadString("Engine: empty\n", RuleFormat::kFll, "c.fll"), InputError);
  EXPECT_THROW(RuleBase::LoadFile("/nonexistent/rules.fll"), InputError);
  EXPECT_THROW(RuleBase::LoadFile(kAssets + "camera_quality.txt"), InputError);
}

TEST(RuleBaseErrorsTest, MissingUnknownAndNonFiniteInputsAreInputErrors) {
  const RuleBase rules = RuleBase::LoadString(kTakagiSugenoFll, RuleFormat::kFll, "ts.fll");
  EXPECT_THROW(rules.Evaluate({}), InputError);
  EXPECT_THROW(rules.Evaluate({{"x", 0.5}, {"z", 1.0}}), InputError);
  EXPECT_THROW(rules.Evaluate({{"x", std::nan("")}}), InputError);
}

}  // namespace
}  // namespace kitchensim::control::fuzzy
