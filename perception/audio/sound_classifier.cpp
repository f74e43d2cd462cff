#include "perception/audio/sound_classifier.h"

#include <cmath>
#include <map>
#include <sstream>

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

SoundClassification SoundClassifier::Classify(const SoundFeatures& features) const {
  const std::vector<double> x = features.AsVector();
  // log-likelihoods per component, then a softmax within each class's equal prior share
  std::vector<double> log_likelihood(components.size());
  std::array<int, kSoundClassCount> per_class{};
  for (const Component& c : components) ++per_class[static_cast<int>(c.sound_class)];
  double best = -1e300;
  for (std::size_t k = 0; k < components.size(); ++k) {
    const Component& c = components[k];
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

namespace {

SoundClassifier ParseRoot(const YamlNode& root) {
  if (!root.IsMap()) root.Fail("expected a map with the keys 'features' and 'components'");
  root.ExpectKeys({"features", "components", "description"});
  const std::vector<std::string> expected = SoundFeatures::FeatureNames();
  const YamlNode names = root.Get("features");
  if (!names.IsSequence() || names.size() != expected.size()) {
    names.Fail("expected the " + std::to_string(expected.size()) + " feature names in order");
  }
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const YamlNode name = names.Elements()[i];
    if (name.AsString() != expected[i]) {
      name.Fail("expected feature '" + expected[i] + "', found '" + name.AsString() + "'");
    }
  }
  const YamlNode list = root.Get("components");
  if (!list.IsSequence() || list.size() == 0) list.Fail("expected a list of components");
  SoundClassifier classifier;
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
    classifier.components.push_back(std::move(c));
  }
  for (int c = 0; c < kSoundClassCount; ++c) {
    if (per_class[c] == 0) {
      list.Fail("expected at least one component of class " +
                std::string(SoundClassName(static_cast<SoundClass>(c))));
    }
  }
  return classifier;
}

std::string Vector(const std::vector<double>& v) {
  std::string text = "[";
  for (std::size_t i = 0; i < v.size(); ++i) text += (i ? ", " : "") + FormatDouble(v[i]);
  return text + "]";
}

}  // namespace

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
  out << "features: [";
  const auto names = SoundFeatures::FeatureNames();
  for (std::size_t i = 0; i < names.size(); ++i) out << (i ? ", " : "") << names[i];
  out << "]\ncomponents:\n";
  for (const auto& c : classifier.components) {
    out << "  - name: " << c.name << "\n    class: " << SoundClassName(c.sound_class)
        << "\n    mean: " << Vector(c.mean) << "\n    stddev: " << Vector(c.stddev) << "\n";
  }
  return out.str();
}

SoundClassifier FitSoundClassifier(const std::vector<LabelledFeatures>& samples,
                                   double min_stddev) {
  SoundClassifier classifier;
  std::map<std::string, std::size_t> index;
  std::vector<std::vector<std::vector<double>>> data;
  for (const LabelledFeatures& s : samples) {
    auto [it, inserted] = index.try_emplace(s.component, classifier.components.size());
    if (inserted) {
      classifier.components.push_back({s.component, s.sound_class, {}, {}});
      data.emplace_back();
    }
    data[it->second].push_back(s.features.AsVector());
  }
  for (std::size_t k = 0; k < classifier.components.size(); ++k) {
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
    classifier.components[k].mean = mean;
    classifier.components[k].stddev = stddev;
  }
  return classifier;
}

}  // namespace kitchensim::perception
