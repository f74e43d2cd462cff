#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

namespace kitchensim::perception {

/// The geometry of a microphone array, shared by the simulator (which synthesises what each
/// microphone hears) and perception (which localises sources from it).
///
/// Array frame M: x forward, y left, z up. Azimuth is measured counter-clockwise from +x in the
/// x-y plane; elevation up from the x-y plane. Positions in metres.
///
/// File format (YAML map):
///   microphones: [[x, y, z], ...]   required, at least 2 microphones
///   name: text                      optional
///   sample_rate_hz: number          optional, the rate recordings are expected at
struct MicrophoneArray {
  std::string name;
  std::vector<Eigen::Vector3d> p_MMic;  ///< microphone positions in the array frame [m]
  double sample_rate_hz = 16000.0;

  /// The largest distance between two microphones [m].
  double Aperture() const;
};

/// Reads an array file. @throws InputError with file, line and key on a malformed file.
MicrophoneArray LoadMicrophoneArray(const std::filesystem::path& path);

/// Unit vector in the array frame for an azimuth and elevation [rad].
Eigen::Vector3d DirectionFromAngles(double azimuth, double elevation);

/// Azimuth in (-pi, pi] and elevation in [-pi/2, pi/2] [rad] of a direction (need not be unit;
/// must not be zero).
struct DirectionAngles {
  double azimuth_rad = 0.0;
  double elevation_rad = 0.0;
};
DirectionAngles AnglesFromDirection(const Eigen::Vector3d& u);

/// The angle between two directions [rad], in [0, pi].
double AngleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

}  // namespace kitchensim::perception
