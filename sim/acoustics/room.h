#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

namespace kitchensim::sim {

/// The room a sound reflects in: an axis-aligned box in the world frame W (z up) with one
/// energy absorption coefficient per surface. The scene loader fills it from the kitchen's walls.
struct Room {
  /// Surfaces, in the order of `absorption`.
  enum Surface { kFloor = 0, kCeiling, kWallXMin, kWallXMax, kWallYMin, kWallYMax };

  Eigen::Vector3d min_W = Eigen::Vector3d(0.0, 0.0, 0.0);  ///< [m]
  Eigen::Vector3d max_W = Eigen::Vector3d(5.0, 4.0, 2.6);  ///< [m]
  /// Random-incidence energy absorption per surface, in [0, 1]. The pressure reflection factor
  /// of a surface is sqrt(1 - alpha) (frequency independent here).
  std::array<double, 6> absorption = {0.05, 0.10, 0.10, 0.10, 0.10, 0.10};

  bool Contains(const Eigen::Vector3d& p_W) const;
  /// The same absorption on all four walls.
  void SetWallAbsorption(double alpha);
};

/// A standard kitchen for tests and benches: 5 x 4 x 2.6 m from the world origin, a tiled floor
/// (alpha 0.02), plastered walls with cupboards (0.12), a plaster ceiling (0.10).
Room StandardKitchenRoom();

/// One image source: where a reflected copy of a source appears and its pressure gain (the
/// product of the reflection factors of the surfaces it bounced off).
struct ImageSource {
  Eigen::Vector3d p_W;
  double gain = 1.0;
  int order = 0;  ///< number of reflections
};

/// The image sources of a point source inside the room up to `max_order` reflections
/// (Allen and Berkley 1979), the direct path first. A source outside the room gets only its
/// direct path: its sound enters through an opening the box model does not have.
/// @pre max_order >= 0.
std::vector<ImageSource> ImageSources(const Room& room, const Eigen::Vector3d& p_WS, int max_order);

}  // namespace kitchensim::sim
