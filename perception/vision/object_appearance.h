#pragma once

#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace kitchensim::perception {

/// The pixels an object's surface may take, in HSV with hue in degrees [0, 360) and saturation
/// and value in [0, 1]. Hue and saturation are what change little when the light dims, so they
/// carry the detection; value only rejects pixels too dark to have a meaningful hue.
///
/// When `value_relative` is set (achromatic objects such as a white plate, whose only cue is
/// being brighter than their surroundings), value_min and value_max are fractions of a bright
/// reference (a 99th-percentile value, BrightReference) rather than absolute values: of the
/// whole image's when nothing better is known, of the object's surroundings where it was last
/// seen while it is tracked (WithValueReference; cli's PerceptionStage).
struct ColourRange {
  double hue_lo_deg = 0.0;  ///< hue interval start; the interval wraps through 0 when lo > hi
  double hue_hi_deg = 360.0;
  double saturation_min = 0.0;
  double saturation_max = 1.0;
  double value_min = 0.0;
  double value_max = 1.0;
  bool value_relative = false;

  /// True when the hue interval covers every hue (an achromatic object).
  bool AnyHue() const { return hue_hi_deg - hue_lo_deg >= 360.0; }
};

/// A target prop as the cameras see it.
struct ObjectAppearance {
  std::string name;
  cv::Vec3b rgb;        ///< the prop's colour under white light, 0-255 per channel
  double size_m = 0.0;  ///< characteristic diameter [m]: the diameter of a circle with the
                        ///< object's silhouette area as the palm camera sees it (for a mug seen
                        ///< from above, its rim diameter; for a ball, its diameter)
  ColourRange colour;   ///< derived from rgb by ColourRangeFromRgb unless the file overrides it
};

/// A relative range (value_relative) made absolute against `reference`, the bright reference
/// in [0, 1] (BrightReference): value_min and value_max become fractions of it, a value_max of 1
/// still meaning "up to the brightest". An absolute range is returned as it is.
ColourRange WithValueReference(const ColourRange& range, double reference);

/// The default pixel range for a colour: hue within +-14 deg of the colour's hue (+-10 deg is the
/// spread of hue under the image noise at 30% light for a saturated colour), saturation at least
/// half the colour's own, value above 0.04 (darker pixels carry no usable hue in 8 bits).
/// Colours with saturation below 0.25 are treated as achromatic (see ColourRange).
ColourRange ColourRangeFromRgb(const cv::Vec3b& rgb);

/// Parses "h_lo,h_hi,s_min,s_max,v_min,v_max" (hue in degrees, the others in [0, 1]).
/// @throws InputError with `source` and `key` on a malformed range.
ColourRange ParseColourRange(const std::string& text, const std::string& source,
                             const std::string& key);

/// The look table of target props (YAML):
///   objects:
///     - name: red_cup          required, unique
///       rgb: [200, 30, 30]     required, 0-255
///       size_m: 0.08           required, > 0
///       hsv_range: [h_lo, h_hi, s_min, s_max, v_min, v_max]   optional override
class ObjectCatalogue {
 public:
  /// @throws InputError with file, line and key on a malformed table.
  static ObjectCatalogue Load(const std::filesystem::path& path);

  /// @throws InputError (file = the catalogue, key = name) when the object is not listed.
  const ObjectAppearance& Find(const std::string& name) const;
  const std::vector<ObjectAppearance>& objects() const { return objects_; }
  /// The file the catalogue was loaded from.
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::vector<ObjectAppearance> objects_;
};

}  // namespace kitchensim::perception
