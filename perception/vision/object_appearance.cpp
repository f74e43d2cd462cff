#include "perception/vision/object_appearance.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/input_error.h"
#include "common/yaml_node.h"

namespace kitchensim::perception {
namespace {

constexpr double kHueToleranceDeg = 14.0;
constexpr double kAchromaticSaturation = 0.25;

double WrapHue(double hue_deg) {
  double h = std::fmod(hue_deg, 360.0);
  return h < 0.0 ? h + 360.0 : h;
}

ColourRange RangeFromValues(const std::vector<double>& v, const std::string& source,
                            const std::string& key, int line) {
  auto fail = [&](const std::string& message) { throw InputError(source, line, key, message); };
  if (v.size() != 6) fail("expected 6 numbers h_lo,h_hi,s_min,s_max,v_min,v_max");
  for (int i = 0; i < 2; ++i) {
    if (v[i] < 0.0 || v[i] > 360.0) fail("expected hue bounds in [0, 360] degrees");
  }
  for (int i = 2; i < 6; ++i) {
    if (v[i] < 0.0 || v[i] > 1.0) fail("expected saturation and value bounds in [0, 1]");
  }
  if (v[2] > v[3] || v[4] > v[5]) fail("expected min <= max for saturation and value");
  ColourRange range;
  range.hue_lo_deg = v[0];
  range.hue_hi_deg = v[1];
  if (v[0] == 0.0 && v[1] == 360.0) range.hue_hi_deg = 360.0;
  range.saturation_min = v[2];
  range.saturation_max = v[3];
  range.value_min = v[4];
  range.value_max = v[5];
  return range;
}

}  // namespace

ColourRange WithValueReference(const ColourRange& range, double reference) {
  if (!range.value_relative) return range;
  ColourRange absolute = range;
  absolute.value_relative = false;
  absolute.value_min = range.value_min * reference;
  // a value_max of 1 means "up to the brightest", not "up to the reference"
  absolute.value_max = range.value_max >= 1.0 ? 1.0 : std::min(1.0, range.value_max * reference);
  return absolute;
}

ColourRange ColourRangeFromRgb(const cv::Vec3b& rgb) {
  const double r = rgb[0] / 255.0, g = rgb[1] / 255.0, b = rgb[2] / 255.0;
  const double max = std::max({r, g, b});
  const double min = std::min({r, g, b});
  const double saturation = max > 0.0 ? (max - min) / max : 0.0;
  ColourRange range;
  if (saturation < kAchromaticSaturation) {
    // an achromatic prop: low saturation and among the brightest things in view
    range.saturation_max = std::max(kAchromaticSaturation, saturation + 0.1);
    range.value_min = 0.75;
    range.value_max = 1.0;
    range.value_relative = true;
    return range;
  }
  double hue = 0.0;
  const double delta = max - min;
  if (max == r) {
    hue = 60.0 * std::fmod((g - b) / delta, 6.0);
  } else if (max == g) {
    hue = 60.0 * ((b - r) / delta + 2.0);
  } else {
    hue = 60.0 * ((r - g) / delta + 4.0);
  }
  hue = WrapHue(hue);
  range.hue_lo_deg = WrapHue(hue - kHueToleranceDeg);
  range.hue_hi_deg = WrapHue(hue + kHueToleranceDeg);
  range.saturation_min = 0.5 * saturation;
  range.value_min = 0.04;
  return range;
}

ColourRange ParseColourRange(const std::string& text, const std::string& source,
                             const std::string& key) {
  std::vector<double> values;
  std::istringstream in(text);
  std::string field;
  while (std::getline(in, field, ',')) {
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(field, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || field.find_first_not_of(" \t", used) != std::string::npos ||
        !std::isfinite(value)) {
      throw InputError(source, 0, key, "expected a number, found '" + field + "'");
    }
    values.push_back(value);
  }
  return RangeFromValues(values, source, key, 0);
}

ObjectCatalogue ObjectCatalogue::Load(const std::filesystem::path& path) {
  const YamlNode root = YamlNode::LoadFile(path);
  if (!root.IsMap()) root.Fail("expected a map with the key 'objects'");
  root.ExpectKeys({"objects"});
  const YamlNode list = root.Get("objects");
  if (!list.IsSequence()) list.Fail("expected a list of objects");
  ObjectCatalogue catalogue;
  catalogue.file_ = path.string();
  for (const YamlNode& entry : list.Elements()) {
    if (!entry.IsMap()) entry.Fail("expected a map with name, rgb and size_m");
    entry.ExpectKeys({"name", "rgb", "size_m", "hsv_range", "description"});
    ObjectAppearance object;
    object.name = entry.Get("name").AsString();
    for (const ObjectAppearance& other : catalogue.objects_) {
      if (other.name == object.name)
        entry.Get("name").Fail("duplicate object '" + object.name + "'");
    }
    const YamlNode rgb_node = entry.Get("rgb");
    const std::vector<double> rgb = rgb_node.AsDoubles(3);
    for (int i = 0; i < 3; ++i) {
      if (rgb[i] < 0.0 || rgb[i] > 255.0 || rgb[i] != std::floor(rgb[i])) {
        rgb_node.Fail("expected three integers in [0, 255]");
      }
      object.rgb[i] = static_cast<unsigned char>(rgb[i]);
    }
    const YamlNode size_node = entry.Get("size_m");
    object.size_m = size_node.AsDouble();
    if (!(object.size_m > 0.0)) size_node.Fail("expected a positive diameter in metres");
    object.colour = ColourRangeFromRgb(object.rgb);
    if (auto range = entry.Find("hsv_range")) {
      object.colour =
          RangeFromValues(range->AsDoubles(), range->file(), range->key_path(), range->line());
    }
    catalogue.objects_.push_back(object);
  }
  return catalogue;
}

const ObjectAppearance& ObjectCatalogue::Find(const std::string& name) const {
  for (const ObjectAppearance& object : objects_) {
    if (object.name == name) return object;
  }
  std::string known;
  for (const ObjectAppearance& object : objects_)
    known += (known.empty() ? "" : ", ") + object.name;
  throw InputError(file_, 0, name, "unknown object (known: " + known + ")");
}

}  // namespace kitchensim::perception
