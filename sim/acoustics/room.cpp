#include "sim/acoustics/room.h"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace kitchensim::sim {

bool Room::Contains(const Eigen::Vector3d& p_W) const {
  return (p_W.array() >= min_W.array()).all() && (p_W.array() <= max_W.array()).all();
}

void Room::SetWallAbsorption(double alpha) {
  for (int s = kWallXMin; s <= kWallYMax; ++s) absorption[s] = alpha;
}

Room StandardKitchenRoom() {
  Room room;
  room.min_W = Eigen::Vector3d(0.0, 0.0, 0.0);
  room.max_W = Eigen::Vector3d(5.0, 4.0, 2.6);
  room.absorption = {0.02, 0.10, 0.12, 0.12, 0.12, 0.12};
  return room;
}

std::vector<ImageSource> ImageSources(const Room& room, const Eigen::Vector3d& p_WS,
                                      int max_order) {
  if (max_order < 0) throw std::invalid_argument("ImageSources: max_order >= 0");
  std::vector<ImageSource> images;
  images.push_back({p_WS, 1.0, 0});
  if (!room.Contains(p_WS) || max_order == 0) return images;

  // per axis, surfaces at the low and the high end
  const int low_surface[3] = {Room::kWallXMin, Room::kWallYMin, Room::kFloor};
  const int high_surface[3] = {Room::kWallXMax, Room::kWallYMax, Room::kCeiling};
  double beta_low[3], beta_high[3];
  for (int a = 0; a < 3; ++a) {
    beta_low[a] = std::sqrt(1.0 - room.absorption[low_surface[a]]);
    beta_high[a] = std::sqrt(1.0 - room.absorption[high_surface[a]]);
  }
  const Eigen::Vector3d size = room.max_W - room.min_W;
  const Eigen::Vector3d s = p_WS - room.min_W;

  // Along one axis an image is x = (1 - 2q) s + 2 n L (q in {0, 1}, n integer); it has reflected
  // |n - q| times off the low surface and |n| times off the high one.
  struct AxisImage {
    double coordinate;
    double gain;
    int order;
  };
  std::vector<AxisImage> axis[3];
  for (int a = 0; a < 3; ++a) {
    for (int n = -max_order; n <= max_order; ++n) {
      for (int q = 0; q <= 1; ++q) {
        const int low = std::abs(n - q);
        const int high = std::abs(n);
        if (low + high > max_order) continue;
        axis[a].push_back({(1 - 2 * q) * s[a] + 2 * n * size[a] + room.min_W[a],
                           std::pow(beta_low[a], low) * std::pow(beta_high[a], high), low + high});
      }
    }
  }
  for (const AxisImage& x : axis[0]) {
    for (const AxisImage& y : axis[1]) {
      for (const AxisImage& z : axis[2]) {
        const int order = x.order + y.order + z.order;
        if (order == 0 || order > max_order) continue;
        images.push_back({Eigen::Vector3d(x.coordinate, y.coordinate, z.coordinate),
                          x.gain * y.gain * z.gain, order});
      }
    }
  }
  return images;
}

}  // namespace kitchensim::sim
