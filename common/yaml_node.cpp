#include "common/yaml_node.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <utility>
#include <vector>

#include "common/input_error.h"
#include "common/input_limits.h"
#include "common/message_text.h"

namespace kitchensim {
namespace {

// yaml-cpp keeps both entries of a duplicated key and answers lookups with the first, so a
// typo'd second value would be ignored without a word. Aliases share nodes (an alias inside its
// own anchor makes a cycle), so the walk is bounded in depth and in nodes visited.
constexpr std::size_t kMaxVisitedNodes = 1'000'000;

int LineOf(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.is_null() ? 0 : mark.line + 1;
}

void CheckTree(const YAML::Node& node, const std::string& file, const std::string& path, int depth,
               std::size_t& visited) {
  if (++visited > kMaxVisitedNodes) {
    throw InputError(
        file, LineOf(node), path,
        "more than " + std::to_string(kMaxVisitedNodes) + " values once aliases are expanded");
  }
  if (depth > limits::kMaxNesting) {
    throw InputError(file, LineOf(node), "nesting",
                     "more than " + std::to_string(limits::kMaxNesting) +
                         " levels of nesting once aliases are expanded (an alias inside its own "
                         "anchor?)");
  }
  if (node.IsSequence()) {
    std::size_t i = 0;
    for (const auto& element : node) {
      CheckTree(element, file, path + "[" + std::to_string(i++) + "]", depth + 1, visited);
    }
  } else if (node.IsMap()) {
    std::vector<std::pair<std::string, int>> seen;
    for (const auto& entry : node) {
      if (!entry.first.IsScalar()) {
        throw InputError(file, LineOf(entry.first), path,
                         "expected a plain text key, found a list or map used as a key");
      }
      const std::string& key = entry.first.Scalar();
      const std::string child = path.empty() ? key : path + "." + key;
      for (const auto& [other, line] : seen) {
        if (other == key) {
          throw InputError(file, LineOf(entry.first), child,
                           "duplicate key " + QuoteInput(key) + " (the first is on line " +
                               std::to_string(line) + ")");
        }
      }
      seen.emplace_back(key, LineOf(entry.first));
      CheckTree(entry.second, file, child, depth + 1, visited);
    }
  }
}

std::string Describe(const YAML::Node& node) {
  if (!node) return "nothing";
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "null";
    case YAML::NodeType::Scalar:
      return QuoteInput(node.Scalar());
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a map";
    default:
      return "an undefined value";
  }
}

}  // namespace

YamlNode::YamlNode(YAML::Node node, std::string file, std::string key_path)
    : node_(std::move(node)), file_(std::move(file)), key_path_(std::move(key_path)) {}

YamlNode YamlNode::LoadFile(const std::filesystem::path& path) {
  return LoadString(ReadInputFile(path, limits::kMaxTextBytes, "YAML"), path.string());
}

YamlNode YamlNode::LoadString(const std::string& text, const std::string& name) {
  CheckInputSize(text, name, limits::kMaxTextBytes, "YAML");
  CheckYamlNesting(text, name);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(name, e.mark.is_null() ? 1 : e.mark.line + 1, "",
                     "invalid YAML: " + EscapeInput(e.msg, 200));
  }
  std::size_t visited = 0;
  CheckTree(root, name, "", 0, visited);
  return YamlNode(std::move(root), name, "");
}

int YamlNode::line() const {
  // the root of an empty file has no mark: what is wrong with it is on its first line
  if (!node_) return key_path_.empty() ? 1 : 0;
  const YAML::Mark mark = node_.Mark();
  if (mark.is_null()) return key_path_.empty() ? 1 : 0;
  return mark.line + 1;
}

std::filesystem::path YamlNode::directory() const {
  return std::filesystem::path(file_).parent_path();
}

std::filesystem::path YamlNode::ResolvePath(const std::string& relative) const {
  const std::filesystem::path p(relative);
  if (p.is_absolute()) return p;
  return (directory() / p).lexically_normal();
}

void YamlNode::Fail(const std::string& message) const {
  throw InputError(file_, line(), key_path_, message);
}

std::string YamlNode::ChildPath(const std::string& key) const {
  return key_path_.empty() ? key : key_path_ + "." + key;
}

YamlNode YamlNode::Get(const std::string& key) const {
  std::optional<YamlNode> child = Find(key);
  if (!child) Fail("missing required key '" + key + "'");
  return *child;
}

std::optional<YamlNode> YamlNode::Find(const std::string& key) const {
  if (!node_.IsMap()) Fail("expected a map, found " + Describe(node_));
  for (const auto& entry : node_) {
    if (entry.first.Scalar() == key) return YamlNode(entry.second, file_, ChildPath(key));
  }
  return std::nullopt;
}

bool YamlNode::Has(const std::string& key) const { return Find(key).has_value(); }

void YamlNode::ExpectKeys(std::initializer_list<const char*> allowed) const {
  std::vector<std::string> names(allowed.begin(), allowed.end());
  ExpectKeys(names);
}

void YamlNode::ExpectKeys(const std::vector<std::string>& allowed) const {
  if (!node_.IsMap()) Fail("expected a map, found " + Describe(node_));
  for (const auto& entry : node_) {
    const std::string& key = entry.first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      const YAML::Mark mark = entry.first.Mark();
      throw InputError(file_, mark.is_null() ? line() : mark.line + 1, ChildPath(key),
                       "unknown key (expected one of: " + list + ")");
    }
  }
}

std::vector<std::string> YamlNode::Keys() const {
  if (!node_.IsMap()) Fail("expected a map, found " + Describe(node_));
  std::vector<std::string> keys;
  for (const auto& entry : node_) keys.push_back(entry.first.Scalar());
  return keys;
}

std::vector<YamlNode> YamlNode::Elements() const {
  if (!node_.IsSequence()) Fail("expected a list, found " + Describe(node_));
  std::vector<YamlNode> out;
  out.reserve(node_.size());
  for (std::size_t i = 0; i < node_.size(); ++i) {
    out.emplace_back(node_[i], file_, key_path_ + "[" + std::to_string(i) + "]");
  }
  return out;
}

std::string YamlNode::AsString() const {
  if (!node_.IsScalar()) Fail("expected a text value, found " + Describe(node_));
  return node_.Scalar();
}

double YamlNode::AsDouble() const {
  if (!node_.IsScalar()) Fail("expected a number, found " + Describe(node_));
  const std::string& s = node_.Scalar();
  double value = 0.0;
  const char* begin = s.data();
  const char* end = s.data() + s.size();
  if (!s.empty() && *begin == '+') ++begin;
  auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr != end) Fail("expected a number, found " + QuoteInput(s));
  if (!std::isfinite(value)) Fail("expected a finite number, found " + QuoteInput(s));
  return value;
}

std::int64_t YamlNode::AsInt() const {
  if (!node_.IsScalar()) Fail("expected an integer, found " + Describe(node_));
  const std::string& s = node_.Scalar();
  std::int64_t value = 0;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec == std::errc::result_out_of_range) {
    Fail("expected an integer from -9223372036854775808 to 9223372036854775807, found " +
         QuoteInput(s));
  }
  if (ec != std::errc() || ptr != s.data() + s.size()) {
    Fail("expected an integer, found " + QuoteInput(s));
  }
  return value;
}

std::uint64_t YamlNode::AsUint64() const {
  if (!node_.IsScalar()) Fail("expected a whole number, found " + Describe(node_));
  const std::string& s = node_.Scalar();
  if (!s.empty() && s.front() == '-') {
    Fail("expected a whole number from 0 to 18446744073709551615, found the negative " +
         QuoteInput(s));
  }
  std::uint64_t value = 0;
  const char* begin = s.data() + (!s.empty() && s.front() == '+' ? 1 : 0);
  auto [ptr, ec] = std::from_chars(begin, s.data() + s.size(), value);
  if (ec == std::errc::result_out_of_range) {
    Fail("expected a whole number from 0 to 18446744073709551615, found " + QuoteInput(s));
  }
  if (ec != std::errc() || ptr != s.data() + s.size() || begin == ptr) {
    Fail("expected a whole number, found " + QuoteInput(s));
  }
  return value;
}

std::int64_t YamlNode::AsIntIn(std::int64_t lo, std::int64_t hi, std::string_view unit) const {
  const std::int64_t v = AsInt();
  if (v < lo || v > hi) {
    std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    if (!unit.empty()) range += " " + std::string(unit);
    Fail("expected a whole number in " + range + ", found " + std::to_string(v));
  }
  return v;
}

bool YamlNode::AsBool() const {
  if (!node_.IsScalar()) Fail("expected true or false, found " + Describe(node_));
  const std::string& s = node_.Scalar();
  if (s == "true" || s == "True" || s == "yes" || s == "on") return true;
  if (s == "false" || s == "False" || s == "no" || s == "off") return false;
  Fail("expected true or false, found " + QuoteInput(s));
}

std::vector<double> YamlNode::AsDoubles(std::size_t n) const {
  if (!node_.IsSequence()) {
    Fail("expected a list of " + (n ? std::to_string(n) + " " : std::string()) + "numbers, found " +
         Describe(node_));
  }
  if (n != 0 && node_.size() != n) {
    Fail("expected a list of " + std::to_string(n) + " numbers, found " +
         std::to_string(node_.size()));
  }
  std::vector<double> out;
  for (const YamlNode& e : Elements()) out.push_back(e.AsDouble());
  return out;
}

Eigen::Vector3d YamlNode::AsVector3() const {
  const std::vector<double> v = AsDoubles(3);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

double YamlNode::GetDouble(const std::string& key, double fallback) const {
  auto child = Find(key);
  return child ? child->AsDouble() : fallback;
}

std::int64_t YamlNode::GetInt(const std::string& key, std::int64_t fallback) const {
  auto child = Find(key);
  return child ? child->AsInt() : fallback;
}

bool YamlNode::GetBool(const std::string& key, bool fallback) const {
  auto child = Find(key);
  return child ? child->AsBool() : fallback;
}

std::string YamlNode::GetString(const std::string& key, const std::string& fallback) const {
  auto child = Find(key);
  return child ? child->AsString() : fallback;
}

double YamlNode::AsDoubleIn(double lo, double hi) const {
  return AsDoubleIn(lo, hi, UnitOfKey(key_path_));
}

double YamlNode::AsDoubleIn(double lo, double hi, std::string_view unit) const {
  const double v = AsDouble();
  if (v < lo || v > hi) {
    Fail("expected a number in " + FormatRange(lo, hi, unit) + ", found " +
         QuoteInput(node_.Scalar()));
  }
  return v;
}

std::string_view UnitOfKey(std::string_view key_path) {
  // the last key of the path, without list indices
  std::string_view key = key_path.substr(key_path.rfind('.') + 1);
  key = key.substr(0, key.find('['));
  static constexpr std::pair<std::string_view, std::string_view> kSuffixes[] = {
      {"_hz", "Hz"}, {"_mps", "m/s"},       {"_Ns", "N s"},  {"_kgm2", "kg m^2"},
      {"_kg", "kg"}, {"_deg", "deg"},       {"_rad", "rad"}, {"_px", "px"},
      {"_pa", "Pa"}, {"_db_spl", "dB SPL"}, {"_db", "dB"},   {"_ms", "ms"},
      {"_m", "m"},   {"_s", "s"},           {"_n", "N"},     {"_N", "N"}};
  for (const auto& [suffix, unit] : kSuffixes) {
    if (key.size() > suffix.size() && key.substr(key.size() - suffix.size()) == suffix) {
      return unit;
    }
  }
  return {};
}

}  // namespace kitchensim
