#include "control/task/parameters.h"

#include <charconv>
#include <cmath>

#include "common/input_error.h"

namespace kitchensim::control {
namespace {

std::string Joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

// The map a spec's section names, if the source has it.
std::optional<YamlNode> Section(const ParameterSource& source, const std::string& section) {
  for (const auto& [name, node] : source.sections) {
    if (name == section) return node;
  }
  return std::nullopt;
}

}  // namespace

const char* ToString(ParameterKind kind) {
  switch (kind) {
    case ParameterKind::kNumber:
      return "number";
    case ParameterKind::kInteger:
      return "integer";
    case ParameterKind::kFlag:
      return "true|false";
    case ParameterKind::kVector3:
      return "[x, y, z]";
    case ParameterKind::kChoice:
      return "choice";
    case ParameterKind::kResource:
      return "resource";
    case ParameterKind::kText:
      return "text";
  }
  return "?";
}

std::string FormatBound(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  return ec == std::errc() ? std::string(buffer, end) : std::to_string(v);
}

int ChoiceIndex(const YamlNode& node, const std::vector<std::string>& names) {
  const std::string value = node.AsString();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == value) return static_cast<int>(i);
  }
  node.Fail("expected one of " + Joined(names) + ", found '" + value + "'");
}

std::optional<YamlNode> Find(const ParameterSource& source, const ParameterSpec& spec) {
  const std::optional<YamlNode> section = Section(source, spec.section);
  if (!section || section->IsNull()) return std::nullopt;
  return section->Find(spec.name);
}

void MissingKey(const ParameterSource& source, const ParameterSpec& spec) {
  std::optional<YamlNode> at = Section(source, spec.section);
  if (!at || at->IsNull())
    at = source.sections.empty() ? std::nullopt : std::optional(source.sections[0].second);
  const std::string where = spec.section.empty() ? "" : " in '" + spec.section + "'";
  const std::string message =
      source.entry + " needs '" + spec.name + "'" + where + ": " + DescribeParameter(spec);
  if (at) at->Fail(message);
  throw InputError("<task>", 0, spec.name, message);
}

void CheckKeys(const ParameterSource& source, const std::vector<ParameterSpec>& specs) {
  for (const auto& [section, node] : source.sections) {
    if (node.IsNull()) continue;
    if (!node.IsMap()) node.Fail("expected a map of parameters of " + source.entry);
    std::vector<std::string> known;
    for (const ParameterSpec& spec : specs) {
      if (spec.section == section) known.push_back(spec.name);
    }
    for (const std::string& key : node.Keys()) {
      if (section.empty() && source.reserved.count(key)) continue;
      if (std::find(known.begin(), known.end(), key) != known.end()) continue;
      const std::string where = section.empty() ? "" : " in '" + section + "'";
      node.Get(key).Fail("unknown parameter '" + key + "'" + where + " of " + source.entry +
                         " (its parameters" + where + " are: " + Joined(known) + ")");
    }
  }
}

std::string DescribeParameter(const ParameterSpec& spec) {
  std::string out = spec.name + " (";
  if (!spec.section.empty()) out += spec.section + ", ";
  switch (spec.kind) {
    case ParameterKind::kNumber:
    case ParameterKind::kInteger:
    case ParameterKind::kVector3:
      out += std::string(ToString(spec.kind));
      if (!spec.unit.empty()) out += " [" + spec.unit + "]";
      out += ", " + FormatBound(spec.min) + " to " + FormatBound(spec.max);
      break;
    case ParameterKind::kChoice:
      out += "one of " + Joined(spec.choices);
      break;
    default:
      out += ToString(spec.kind);
  }
  out += spec.required ? ", required" : (spec.fallback.empty() ? "" : ", default " + spec.fallback);
  return out + "): " + spec.description;
}

}  // namespace kitchensim::control
