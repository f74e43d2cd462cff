#include "perception/audio/microphone_array.h"

#include <Eigen/Geometry>
#include <cmath>

#include "common/yaml_node.h"

namespace kitchensim::perception {

double MicrophoneArray::Aperture() const {
  double best = 0.0;
  for (std::size_t i = 0; i < p_MMic.size(); ++i) {
    for (std::size_t j = i + 1; j < p_MMic.size(); ++j) {
      best = std::max(best, (p_MMic[i] - p_MMic[j]).norm());
    }
  }
  return best;
}

MicrophoneArray LoadMicrophoneArray(const std::filesystem::path& path) {
  const YamlNode root = YamlNode::LoadFile(path);
  if (!root.IsMap()) root.Fail("expected a map with the key 'microphones'");
  root.ExpectKeys({"name", "microphones", "sample_rate_hz", "frame", "description"});
  MicrophoneArray array;
  array.name = root.GetString("name", path.stem().string());
  const YamlNode mics = root.Get("microphones");
  if (!mics.IsSequence()) mics.Fail("expected a list of [x, y, z] positions");
  for (const YamlNode& m : mics.Elements()) array.p_MMic.push_back(m.AsVector3());
  if (array.p_MMic.size() < 2) mics.Fail("expected at least 2 microphones");
  for (std::size_t i = 0; i < array.p_MMic.size(); ++i) {
    for (std::size_t j = i + 1; j < array.p_MMic.size(); ++j) {
      if ((array.p_MMic[i] - array.p_MMic[j]).norm() < 1e-6) {
        mics.Fail("microphones " + std::to_string(i) + " and " + std::to_string(j) +
                  " are at the same position");
      }
    }
  }
  if (auto rate = root.Find("sample_rate_hz"))
    array.sample_rate_hz = rate->AsDoubleIn(1000, 384000);
  return array;
}

Eigen::Vector3d DirectionFromAngles(double azimuth, double elevation) {
  return Eigen::Vector3d(std::cos(elevation) * std::cos(azimuth),
                         std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
}

DirectionAngles AnglesFromDirection(const Eigen::Vector3d& u) {
  const double horizontal = std::hypot(u.x(), u.y());
  return {std::atan2(u.y(), u.x()), std::atan2(u.z(), horizontal)};
}

double AngleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  // atan2 of cross and dot: accurate for small angles, where acos of the dot product is not
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace kitchensim::perception
