#include "perception/audio/sound_classifier.h"

#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "common/csv.h"
#include "common/input_error.h"
#include "common/yaml_node.h"

namespace kitchensim::perception {

std::string_view SoundClassName(SoundClass sound_class) {
  switch (sound_class) {
    case SoundClass::kImpact:
      return "impact";
    case SoundClass::kAlarm:
      return "alarm";
    case SoundClass::kUnknown:
      return "unknown";
  }
  return "unknown";
}

std::optional<SoundClass> SoundClassFromName(std::string_view name) {
  for (SoundClass c : {SoundClass::kImpact, SoundClass::kAlarm, SoundClass::kUnknown}) {
    if (SoundClassName(c) == name) return c;
  }
  return std::nullopt;
}

namespace {

using Components = std::vector<SoundClassifier::Component>;

SoundClassification ClassifyVector(const Components& components, const std::vector<double>& x) {
  // log-likelihoods per component, then a softmax within each class's equal prior share
  std::vector<double> log_likelihood(components.size());
  std::array<int, kSoundClassCount> per_class{};
  for (const SoundClassifier::Component& c : components) {
    ++per_class[static_cast<int>(c.sound_class)];
  }
  double best = -1e300;
  for (std::size_t k = 0; k < components.size(); ++k) {
    const SoundClassifier::Component& c = components[k];
    double ll = -std::log(static_cast<double>(per_class[static_cast<int>(c.sound_class)]));
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double z = (x[i] - c.mean[i]) / c.stddev[i];
      ll += -0.5 * z * z - std::log(c.stddev[i]);
    }
    log_likelihood[k] = ll;
    best = std::max(best, ll);
  }
  SoundClassification result;
  double total = 0.0;
  for (std::size_t k = 0; k < components.size(); ++k) {
    const double p = std::exp(log_likelihood[k] - best);
    result.posteriors[static_cast<int>(components[k].sound_class)] += p;
    total += p;
  }
  int winner = 0;
  for (int c = 0; c < kSoundClassCount; ++c) {
    result.posteriors[c] /= total;
    if (result.posteriors[c] > result.posteriors[winner]) winner = c;
  }
  result.sound_class = static_cast<SoundClass>(winner);
  result.confidence = result.posteriors[winner];
  return result;
}

// the feature names and the components of one stage
Components ParseStage(const YamlNode& stage, const std::vector<std::string>& expected) {
  const YamlNode names = stage.Get("features");
  if (!names.IsSequence() || names.size() != expected.size()) {
    names.Fail("expected the " + std::to_string(expected.size()) + " feature names in order");
  }
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const YamlNode name = names.Elements()[i];
    if (name.AsString() != expected[i]) {
      name.Fail("expected feature '" + expected[i] + "', found '" + name.AsString() + "'");
    }
  }
  const YamlNode list = stage.Get("components");
  if (!list.IsSequence() || list.size() == 0) list.Fail("expected a list of components");
  Components components;
  std::array<int, kSoundClassCount> per_class{};
  for (const YamlNode& item : list.Elements()) {
    item.ExpectKeys({"name", "class", "mean", "stddev"});
    SoundClassifier::Component c;
    c.name = item.Get("name").AsString();
    const YamlNode class_node = item.Get("class");
    const auto sound_class = SoundClassFromName(class_node.AsString());
    if (!sound_class) {
      class_node.Fail("expected impact, alarm or unknown, found '" + class_node.AsString() + "'");
    }
    c.sound_class = *sound_class;
    c.mean = item.Get("mean").AsDoubles(expected.size());
    const YamlNode stddev = item.Get("stddev");
    c.stddev = stddev.AsDoubles(expected.size());
    for (double s : c.stddev) {
      if (!(s > 0)) stddev.Fail("expected positive standard deviations");
    }
    ++per_class[static_cast<int>(c.sound_class)];
    components.push_back(std::move(c));
  }
  for (int c = 0; c < kSoundClassCount; ++c) {
    if (per_class[c] == 0) {
      list.Fail("expected at least one component of class " +
                std::string(SoundClassName(static_cast<SoundClass>(c))));
    }
  }
  return components;
}

SoundClassifier ParseRoot(const YamlNode& root) {
  if (!root.IsMap()) {
    root.Fail("expected a map with the keys 'features', 'components' and 'early'");
  }
  root.ExpectKeys({"features", "components", "early", "description"});
  SoundClassifier classifier;
  classifier.components = ParseStage(root, SoundFeatures::FeatureNames());
  if (!root.Has("early")) {
    root.Fail(
        "expected the early classifier under 'early' (window_s, features, components): the "
        "detector's early report classifies the first window_s of every event with it");
  }
  const YamlNode early = root.Get("early");
  if (!early.IsMap()) early.Fail("expected a map with window_s, features and components");
  early.ExpectKeys({"window_s", "features", "components"});
  classifier.early.window_s = early.Get("window_s").AsDoubleIn(1e-3, 0.5);
  classifier.early.components = ParseStage(early, EarlySoundFeatures::FeatureNames());
  return classifier;
}

std::string Vector(const std::vector<double>& v) {
  std::string text = "[";
  for (std::size_t i = 0; i < v.size(); ++i) text += (i ? ", " : "") + FormatDouble(v[i]);
  return text + "]";
}

void WriteStage(const std::vector<std::string>& names, const Components& components,
                const std::string& indent, std::ostringstream& out) {
  out << indent << "features: [";
  for (std::size_t i = 0; i < names.size(); ++i) out << (i ? ", " : "") << names[i];
  out << "]\n" << indent << "components:\n";
  for (const auto& c : components) {
    out << indent << "  - name: " << c.name << "\n"
        << indent << "    class: " << SoundClassName(c.sound_class) << "\n"
        << indent << "    mean: " << Vector(c.mean) << "\n"
        << indent << "    stddev: " << Vector(c.stddev) << "\n";
  }
}

// one component per distinct name, in order of first appearance, from the rows of its samples
Components FitStage(const std::vector<LabelledFeatures>& samples,
                    std::vector<double> (*features)(const LabelledFeatures&), double min_stddev) {
  Components components;
  std::map<std::string, std::size_t> index;
  std::vector<std::vector<std::vector<double>>> data;
  for (const LabelledFeatures& s : samples) {
    auto [it, inserted] = index.try_emplace(s.component, components.size());
    if (inserted) {
      components.push_back({s.component, s.sound_class, {}, {}});
      data.emplace_back();
    }
    data[it->second].push_back(features(s));
  }
  for (std::size_t k = 0; k < components.size(); ++k) {
    const auto& rows = data[k];
    const std::size_t dims = rows.front().size();
    std::vector<double> mean(dims, 0.0), stddev(dims, 0.0);
    for (const auto& r : rows) {
      for (std::size_t i = 0; i < dims; ++i) mean[i] += r[i] / rows.size();
    }
    for (const auto& r : rows) {
      for (std::size_t i = 0; i < dims; ++i) stddev[i] += std::pow(r[i] - mean[i], 2) / rows.size();
    }
    for (double& s : stddev) s = std::max(std::sqrt(s), min_stddev);
    components[k].mean = mean;
    components[k].stddev = stddev;
  }
  return components;
}

}  // namespace

SoundClassification SoundClassifier::Classify(const SoundFeatures& features) const {
  return ClassifyVector(components, features.AsVector());
}

SoundClassification SoundClassifier::ClassifyEarly(const EarlySoundFeatures& features) const {
  return ClassifyVector(early.components, features.AsVector());
}

SoundClassifier UninformativeSoundClassifier(double early_window_s) {
  SoundClassifier classifier;
  classifier.early.window_s = early_window_s;
  const std::size_t dims = SoundFeatures::FeatureNames().size();
  const std::size_t early_dims = EarlySoundFeatures::FeatureNames().size();
  for (int c = 0; c < kSoundClassCount; ++c) {
    const auto sound_class = static_cast<SoundClass>(c);
    classifier.components.push_back(
        {"neutral", sound_class, std::vector<double>(dims, 0.0), std::vector<double>(dims, 1.0)});
    classifier.early.components.push_back({"neutral", sound_class,
                                           std::vector<double>(early_dims, 0.0),
                                           std::vector<double>(early_dims, 1.0)});
  }
  return classifier;
}

SoundClassifier LoadSoundClassifier(const std::filesystem::path& path) {
  return ParseRoot(YamlNode::LoadFile(path));
}

SoundClassifier ParseSoundClassifier(const std::string& yaml_text, const std::string& name) {
  return ParseRoot(YamlNode::LoadString(yaml_text, name));
}

std::string SoundClassifierToYaml(const SoundClassifier& classifier, const std::string& comment) {
  std::ostringstream out;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
  WriteStage(SoundFeatures::FeatureNames(), classifier.components, "", out);
  out << "early:\n  window_s: " << FormatDouble(classifier.early.window_s) << "\n";
  WriteStage(EarlySoundFeatures::FeatureNames(), classifier.early.components, "  ", out);
  return out.str();
}

SoundClassifier FitSoundClassifier(const std::vector<LabelledFeatures>& samples,
                                   double min_stddev) {
  if (samples.empty()) throw std::invalid_argument("FitSoundClassifier: no samples");
  SoundClassifier classifier;
  classifier.early.window_s = samples.front().early_features.window_s;
  for (const LabelledFeatures& s : samples) {
    if (s.early_features.window_s != classifier.early.window_s) {
      throw std::invalid_argument("FitSoundClassifier: samples of different early windows");
    }
  }
  classifier.components = FitStage(
      samples, [](const LabelledFeatures& s) { return s.features.AsVector(); }, min_stddev);
  classifier.early.components = FitStage(
      samples, [](const LabelledFeatures& s) { return s.early_features.AsVector(); }, min_stddev);
  return classifier;
}

}  // namespace kitchensim::perception
