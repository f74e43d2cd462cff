// The classifier file: both stages read back what was written, and a malformed file names file,
// line and key (the early section included).
#include "perception/audio/sound_classifier.h"

#include <gtest/gtest.h>

#include "common/input_error.h"

namespace kitchensim::perception {
namespace {

// a classifier whose stages tell the classes apart by their first feature
SoundClassifier TwoStageClassifier() {
  SoundClassifier classifier;
  classifier.early.window_s = 0.064;
  const std::size_t dims = SoundFeatures::FeatureNames().size();
  const std::size_t early_dims = EarlySoundFeatures::FeatureNames().size();
  for (int c = 0; c < kSoundClassCount; ++c) {
    const auto sound_class = static_cast<SoundClass>(c);
    std::vector<double> mean(dims, 0.0), early_mean(early_dims, 0.0);
    mean[0] = -c;  // log10 flatness 1, 0.1, 0.01
    early_mean[0] = -c;
    classifier.components.push_back(
        {"k" + std::to_string(c), sound_class, mean, std::vector<double>(dims, 0.2)});
    classifier.early.components.push_back(
        {"k" + std::to_string(c), sound_class, early_mean, std::vector<double>(early_dims, 0.2)});
  }
  return classifier;
}

TEST(SoundClassifierTest, BothStagesRoundTripThroughYaml) {
  const SoundClassifier written = TwoStageClassifier();
  const SoundClassifier read =
      ParseSoundClassifier(SoundClassifierToYaml(written, "a test"), "test.yaml");
  EXPECT_EQ(read.early.window_s, 0.064);
  ASSERT_EQ(read.components.size(), 3u);
  ASSERT_EQ(read.early.components.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(read.components[k].mean, written.components[k].mean);
    EXPECT_EQ(read.early.components[k].stddev, written.early.components[k].stddev);
    EXPECT_EQ(read.early.components[k].sound_class, written.early.components[k].sound_class);
  }
  // each stage classifies with its own components
  EarlySoundFeatures early;
  early.flatness = 0.01;
  EXPECT_EQ(read.ClassifyEarly(early).sound_class, static_cast<SoundClass>(2));
  SoundFeatures whole;
  whole.flatness = 0.1;
  EXPECT_EQ(read.Classify(whole).sound_class, static_cast<SoundClass>(1));
}

TEST(SoundClassifierTest, FitGivesBothStagesAndTheSamplesWindow) {
  std::vector<LabelledFeatures> samples;
  for (int i = 0; i < 4; ++i) {
    LabelledFeatures s{"impact_wood", SoundClass::kImpact, {}, {}};
    s.early_features.window_s = 0.048;
    s.early_features.tonality = 0.1 * (i + 1);
    samples.push_back(s);
    s.component = "alarm";
    s.sound_class = SoundClass::kAlarm;
    samples.push_back(s);
  }
  const SoundClassifier fitted = FitSoundClassifier(samples);
  EXPECT_EQ(fitted.early.window_s, 0.048);
  ASSERT_EQ(fitted.early.components.size(), 2u);
  EXPECT_EQ(fitted.early.components[1].name, "alarm");
  // the mean of log10 0.1, 0.2, 0.3, 0.4
  EXPECT_NEAR(fitted.early.components[0].mean[1], -0.6549, 1e-4);
  samples.back().early_features.window_s = 0.064;
  EXPECT_THROW(FitSoundClassifier(samples), std::invalid_argument);
}

// the file as SoundClassifierToYaml writes it, with `from` replaced by `to`
std::string Edited(const std::string& from, const std::string& to) {
  std::string text = SoundClassifierToYaml(TwoStageClassifier(), "");
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(SoundClassifierTest, MalformedEarlySectionNamesFileLineAndKey) {
  struct Case {
    std::string text;
    std::string where;  // what() starts with "file:line: key"
  };
  const std::string whole = SoundClassifierToYaml(TwoStageClassifier(), "");
  const std::vector<Case> cases = {
      {whole.substr(0, whole.find("early:")), "c.yaml:1: "},
      {Edited("window_s: 0.064", "window_s: 0"), "c.yaml:16: early.window_s"},
      {Edited("window_s: 0.064", "window_s: 0.9"), "c.yaml:16: early.window_s"},
      {Edited("window_s: 0.064", "window: 0.064"), "c.yaml:16: early.window"},
      {Edited("decay_rate_db_per_100ms", "decay_rate_db_per_ms"), "c.yaml:17: early.features[3]"},
      {Edited("    - name: k2\n      class: unknown", "    - name: k2\n      class: alarm"),
       "c.yaml:19: early.components"},
  };
  for (const Case& c : cases) {
    try {
      ParseSoundClassifier(c.text, "c.yaml");
      ADD_FAILURE() << "accepted:\n" << c.text;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(c.where, 0), 0u) << e.what();
    }
  }
}

}  // namespace
}  // namespace kitchensim::perception
