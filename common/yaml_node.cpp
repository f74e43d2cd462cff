#include "common/yaml_node.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <utility>

#include "common/input_error.h"

namespace kitchensim {
namespace {

std::string Describe(const YAML::Node& node) {
  if (!node) return "nothing";
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "null";
    case YAML::NodeType::Scalar:
      return "'" + node.Scalar() + "'";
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
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), 0, "", "cannot open the file");
  std::stringstream text;
  text << in.rdbuf();
  return LoadString(text.str(), path.string());
}

YamlNode YamlNode::LoadString(const std::string& text, const std::string& name) {
  try {
    return YamlNode(YAML::Load(text), name, "");
  } catch (const YAML::Exception& e) {
    throw InputError(name, e.mark.is_null() ? 0 : e.mark.line + 1, "", "invalid YAML: " + e.msg);
  }
}

int YamlNode::line() const {
  if (!node_) return 0;
  const YAML::Mark mark = node_.Mark();
  return mark.is_null() ? 0 : mark.line + 1;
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
  if (ec != std::errc() || ptr != end) Fail("expected a number, found '" + s + "'");
  if (!std::isfinite(value)) Fail("expected a finite number, found '" + s + "'");
  return value;
}

std::int64_t YamlNode::AsInt() const {
  if (!node_.IsScalar()) Fail("expected an integer, found " + Describe(node_));
  const std::string& s = node_.Scalar();
  std::int64_t value = 0;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || ptr != s.data() + s.size()) {
    Fail("expected an integer, found '" + s + "'");
  }
  return value;
}

bool YamlNode::AsBool() const {
  if (!node_.IsScalar()) Fail("expected true or false, found " + Describe(node_));
  const std::string& s = node_.Scalar();
  if (s == "true" || s == "True" || s == "yes" || s == "on") return true;
  if (s == "false" || s == "False" || s == "no" || s == "off") return false;
  Fail("expected true or false, found '" + s + "'");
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
  const double v = AsDouble();
  if (v < lo || v > hi) {
    std::ostringstream msg;
    msg << "expected a number in [" << lo << ", " << hi << "], found " << v;
    Fail(msg.str());
  }
  return v;
}

}  // namespace kitchensim
