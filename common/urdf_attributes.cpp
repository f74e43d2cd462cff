#include "common/urdf_attributes.h"

#include <charconv>
#include <cmath>
#include <string_view>
#include <vector>

#include "common/input_error.h"
#include "common/message_text.h"

namespace kitchensim::internal {
namespace {

// How one attribute of one element must read. Ranges are generous physical bounds: a robot in a
// kitchen is metres in size and kilograms to tonnes in mass; beyond them the solver loses all
// precision long before a user means the value.
struct AttributeRule {
  std::string_view element;
  std::string_view attribute;
  int count;  // how many numbers
  double lo, hi;
  std::string_view unit;
  bool nonzero = false;  // 0 itself is outside the range (sizes, scales)
};

constexpr AttributeRule kRules[] = {
    {"origin", "xyz", 3, -1e3, 1e3, "m"},
    {"origin", "rpy", 3, -1e3, 1e3, "rad"},
    {"mass", "value", 1, 0, 1e6, "kg"},
    {"inertia", "ixx", 1, -1e6, 1e6, "kg m^2"},
    {"inertia", "ixy", 1, -1e6, 1e6, "kg m^2"},
    {"inertia", "ixz", 1, -1e6, 1e6, "kg m^2"},
    {"inertia", "iyy", 1, -1e6, 1e6, "kg m^2"},
    {"inertia", "iyz", 1, -1e6, 1e6, "kg m^2"},
    {"inertia", "izz", 1, -1e6, 1e6, "kg m^2"},
    {"box", "size", 3, 0, 1e3, "m", true},
    {"sphere", "radius", 1, 0, 1e3, "m", true},
    {"cylinder", "radius", 1, 0, 1e3, "m", true},
    {"cylinder", "length", 1, 0, 1e3, "m", true},
    {"capsule", "radius", 1, 0, 1e3, "m", true},
    {"capsule", "length", 1, 0, 1e3, "m", true},
    {"mesh", "scale", 3, -1e3, 1e3, "", true},
    {"axis", "xyz", 3, -1e3, 1e3, ""},
    {"limit", "lower", 1, -1e6, 1e6, "rad or m"},
    {"limit", "upper", 1, -1e6, 1e6, "rad or m"},
    {"limit", "velocity", 1, 0, 1e6, "rad/s or m/s"},
    {"limit", "effort", 1, 0, 1e9, "N m or N"},
    {"dynamics", "damping", 1, 0, 1e6, "N m s/rad or N s/m"},
    {"dynamics", "friction", 1, 0, 1e6, "N m or N"},
    {"mimic", "multiplier", 1, -1e3, 1e3, ""},
    {"mimic", "offset", 1, -1e6, 1e6, "rad or m"},
    {"color", "rgba", 4, 0, 1, ""},
    {"safety_controller", "soft_lower_limit", 1, -1e6, 1e6, "rad or m"},
    {"safety_controller", "soft_upper_limit", 1, -1e6, 1e6, "rad or m"},
    {"safety_controller", "k_position", 1, -1e6, 1e6, ""},
    {"safety_controller", "k_velocity", 1, -1e6, 1e6, ""},
    {"calibration", "rising", 1, -1e6, 1e6, "rad or m"},
    {"calibration", "falling", 1, -1e6, 1e6, "rad or m"},
};

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

std::vector<std::string_view> SplitWords(std::string_view text) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && IsSpace(text[i])) ++i;
    const std::size_t begin = i;
    while (i < text.size() && !IsSpace(text[i])) ++i;
    if (i > begin) words.push_back(text.substr(begin, i - begin));
  }
  return words;
}

void CheckAttribute(const XmlElement& e, const AttributeRule& rule, const std::string& value,
                    const std::string& file, const std::string& key) {
  const auto fail = [&](const std::string& message) {
    throw InputError(file, e.line, key, message);
  };
  std::string expected = rule.count == 1 ? "a number" : std::to_string(rule.count) + " numbers";
  expected += " in " + FormatRange(rule.lo, rule.hi, rule.unit);
  if (rule.nonzero) expected += rule.lo == 0 ? ", above 0" : ", not 0";
  const std::vector<std::string_view> words = SplitWords(value);
  if (static_cast<int>(words.size()) != rule.count) {
    fail("expected " + expected + ", found " + std::to_string(words.size()) + " value" +
         (words.size() == 1 ? "" : "s") + " in " + QuoteInput(value));
  }
  for (const std::string_view word : words) {
    double v = 0.0;
    const char* begin = word.data();
    if (*begin == '+') ++begin;
    const auto [ptr, ec] = std::from_chars(begin, word.data() + word.size(), v);
    if (ec != std::errc() || ptr != word.data() + word.size() || !std::isfinite(v)) {
      fail("expected " + expected + ", found " + QuoteInput(word));
    }
    if (v < rule.lo || v > rule.hi || (rule.nonzero && v == 0.0)) {
      fail("expected " + expected + ", found " + FormatNumber(v));
    }
  }
}

}  // namespace

std::string UrdfKeyPath(const XmlOutline& xml, int index) {
  std::vector<int> chain;
  for (int i = index; i > xml.root(); i = xml.elements()[i].parent) chain.push_back(i);
  std::string key;
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const XmlElement& e = xml.elements()[*it];
    if (!key.empty()) key += ".";
    key += e.name;
    const auto name = e.Attribute("name");
    if (e.parent == xml.root() && name) key += "[" + EscapeInput(*name) + "]";
  }
  return key;
}

void CheckUrdfAttributes(const XmlOutline& xml, const std::string& file) {
  const auto& elements = xml.elements();
  for (int index = 0; index < static_cast<int>(elements.size()); ++index) {
    const XmlElement& e = elements[index];
    for (const AttributeRule& rule : kRules) {
      if (e.name != rule.element) continue;
      const auto value = e.Attribute(rule.attribute);
      if (!value) continue;  // a missing attribute is urdfdom's default or CheckStructure's error
      CheckAttribute(e, rule, *value, file,
                     UrdfKeyPath(xml, index) + "." + std::string(rule.attribute));
    }
  }
}

}  // namespace kitchensim::internal
