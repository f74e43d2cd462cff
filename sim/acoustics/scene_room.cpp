#include "sim/acoustics/scene_room.h"

#include <limits>

#include "common/input_error.h"

namespace kitchensim::sim {
namespace {

// how far beyond the tagged boxes an open side of the room lies [m]
constexpr double kOpenSideDistance = 100.0;

struct SurfaceBox {
  Eigen::Vector3d min_W;
  Eigen::Vector3d max_W;
  AcousticMaterial material;
  int forced_side = 0;  ///< -1: tagged floor (low z), +1: tagged ceiling (high z), 0: geometry
};

}  // namespace

double SurfaceAbsorption(AcousticMaterial material) {
  switch (material) {
    case AcousticMaterial::kStone:
    case AcousticMaterial::kCeramic:
      return 0.02;
    case AcousticMaterial::kMetal:
      return 0.03;
    case AcousticMaterial::kGlass:
      return 0.04;
    case AcousticMaterial::kPlastic:
      return 0.05;
    case AcousticMaterial::kWood:
      return 0.10;
    case AcousticMaterial::kCardboard:
      return 0.30;
    case AcousticMaterial::kNone:
      return 0.10;
  }
  return 0.10;
}

std::optional<Room> RoomFromScene(const Scene& scene) {
  // the world-axis bounds of every tagged box
  std::vector<SurfaceBox> boxes;
  Eigen::Vector3d all_min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d all_max = -all_min;
  for (int i = 0; i < static_cast<int>(scene.nodes().size()); ++i) {
    const SceneNode& node = scene.node(i);
    if (!node.HasTag("room") && !node.HasTag("wall")) continue;
    if (!node.shape || node.shape->kind != Shape::Kind::kBox) {
      throw InputError(
          node.file, node.line, "shape",
          "node '" + node.name + "' is tagged room or wall, so the acoustics need it to be a box");
    }
    const Eigen::Isometry3d& X_WN = scene.initial_world_poses()[i];
    const Eigen::Vector3d half = 0.5 * node.shape->size;
    SurfaceBox box{Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()),
                   Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity()),
                   node.acoustic,
                   node.HasTag("floor")     ? -1
                   : node.HasTag("ceiling") ? 1
                                            : 0};
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d p_N((corner & 1 ? 1 : -1) * half.x(), (corner & 2 ? 1 : -1) * half.y(),
                                (corner & 4 ? 1 : -1) * half.z());
      const Eigen::Vector3d p_W = X_WN * p_N;
      box.min_W = box.min_W.cwiseMin(p_W);
      box.max_W = box.max_W.cwiseMax(p_W);
    }
    all_min = all_min.cwiseMin(box.min_W);
    all_max = all_max.cwiseMax(box.max_W);
    boxes.push_back(box);
  }
  if (boxes.empty()) return std::nullopt;

  // per axis: the low surface's face (largest inner face below the middle) and the high one's
  const Eigen::Vector3d middle = 0.5 * (all_min + all_max);
  const int low_surface[3] = {Room::kWallXMin, Room::kWallYMin, Room::kFloor};
  const int high_surface[3] = {Room::kWallXMax, Room::kWallYMax, Room::kCeiling};
  Room room;
  room.min_W = all_min - Eigen::Vector3d::Constant(kOpenSideDistance);
  room.max_W = all_max + Eigen::Vector3d::Constant(kOpenSideDistance);
  room.absorption.fill(1.0);
  bool have_low[3] = {false, false, false};
  bool have_high[3] = {false, false, false};
  for (const SurfaceBox& box : boxes) {
    int axis = 2;
    if (box.forced_side == 0) (box.max_W - box.min_W).minCoeff(&axis);
    const double centre = 0.5 * (box.min_W[axis] + box.max_W[axis]);
    const bool low = box.forced_side != 0 ? box.forced_side < 0 : centre < middle[axis];
    if (low) {
      if (!have_low[axis] || box.max_W[axis] > room.min_W[axis]) {
        room.min_W[axis] = box.max_W[axis];
        room.absorption[low_surface[axis]] = SurfaceAbsorption(box.material);
        have_low[axis] = true;
      }
    } else if (!have_high[axis] || box.min_W[axis] < room.max_W[axis]) {
      room.max_W[axis] = box.min_W[axis];
      room.absorption[high_surface[axis]] = SurfaceAbsorption(box.material);
      have_high[axis] = true;
    }
  }
  return room;
}

}  // namespace kitchensim::sim
