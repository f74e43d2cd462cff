#include "sim/acoustics/scene_room.h"

#include <gtest/gtest.h>

#include "common/input_error.h"
#include "sim/scene/mesh_loader.h"
#include "sim/scene/scene_loader.h"

namespace kitchensim::sim {
namespace {

Scene SceneFrom(const std::string& yaml) {
  MeshCache meshes;
  return LoadSceneFromString(yaml, "room_test.yaml", meshes);
}

TEST(SceneRoomTest, KitchenRoomIsBetweenTheInnerFacesOfItsWalls) {
  MeshCache meshes;
  const Scene kitchen =
      LoadScene(std::string(KITCHENSIM_SOURCE_DIR) + "/assets/scenes/kitchen.yaml", meshes);
  const std::optional<Room> room = RoomFromScene(kitchen);
  ASSERT_TRUE(room.has_value());
  // kitchen.yaml: the floor's top (z -0.05 + 0.05), the ceiling's underside (2.65 - 0.05), the
  // walls 0.1 m thick at x 1.35 and -3.75, y +-2.05: a 5 x 4 x 2.6 m room
  EXPECT_NEAR(room->min_W.x(), -3.7, 1e-12);
  EXPECT_NEAR(room->max_W.x(), 1.3, 1e-12);
  EXPECT_NEAR(room->min_W.y(), -2.0, 1e-12);
  EXPECT_NEAR(room->max_W.y(), 2.0, 1e-12);
  EXPECT_NEAR(room->min_W.z(), 0.0, 1e-12);
  EXPECT_NEAR(room->max_W.z(), 2.6, 1e-12);
  // every surface is stone
  for (double alpha : room->absorption)
    EXPECT_EQ(alpha, SurfaceAbsorption(AcousticMaterial::kStone));
  // the robot's head and the counter are inside
  EXPECT_TRUE(room->Contains(Eigen::Vector3d(0.0, 0.0, 1.4)));
  EXPECT_TRUE(room->Contains(Eigen::Vector3d(0.9, -0.3, 0.9)));
}

TEST(SceneRoomTest, SurfacesTakeTheirMaterialsAbsorptionAndMissingOnesAreOpen) {
  const Scene scene = SceneFrom(R"(
nodes:
  - name: floor
    pose: {xyz: [0, 0, -0.05]}
    shape: {box: [6, 4, 0.1]}
    acoustic: wood
    tags: [floor, room]
  - name: east
    pose: {xyz: [3.1, 0, 1]}
    shape: {box: [0.2, 4, 2]}
    acoustic: glass
    tags: [wall]
  - name: west
    pose: {xyz: [-2.05, 0, 1], rpy_deg: [0, 0, 90]}
    shape: {box: [4, 0.1, 2]}
    acoustic: cardboard
    tags: [wall]
)");
  const Room room = *RoomFromScene(scene);
  EXPECT_NEAR(room.min_W.z(), 0.0, 1e-12);
  EXPECT_NEAR(room.max_W.x(), 3.0, 1e-12);
  EXPECT_NEAR(room.min_W.x(), -2.0, 1e-9);  // rotated by 90 degrees: 0.1 m thick along x
  EXPECT_EQ(room.absorption[Room::kFloor], SurfaceAbsorption(AcousticMaterial::kWood));
  EXPECT_EQ(room.absorption[Room::kWallXMax], SurfaceAbsorption(AcousticMaterial::kGlass));
  EXPECT_EQ(room.absorption[Room::kWallXMin], SurfaceAbsorption(AcousticMaterial::kCardboard));
  // no ceiling and no walls along y: open, far away, and nothing comes back from them
  EXPECT_EQ(room.absorption[Room::kCeiling], 1.0);
  EXPECT_EQ(room.absorption[Room::kWallYMin], 1.0);
  EXPECT_GT(room.max_W.z(), 50.0);
  EXPECT_LT(room.min_W.y(), -50.0);
  // image sources through an open side have zero gain
  int open = 0;
  for (const ImageSource& image : ImageSources(room, Eigen::Vector3d(0, 0, 1), 1)) {
    if (image.gain == 0.0) ++open;
  }
  EXPECT_EQ(open, 3);  // ceiling, y min, y max
}

TEST(SceneRoomTest, SceneWithoutRoomTagsHasNoRoomAndATaggedMeshIsAnError) {
  EXPECT_FALSE(RoomFromScene(SceneFrom(R"(
nodes:
  - name: floor
    shape: {box: [4, 4, 0.1]}
    tags: [floor]
)"))
                   .has_value());
  const Scene bad = SceneFrom(R"(
nodes:
  - name: wall
    shape: {sphere: 1.0}
    tags: [wall]
)");
  EXPECT_THROW(RoomFromScene(bad), InputError);
}

TEST(SceneRoomTest, AbsorptionIsInTheUnitIntervalForEveryMaterial) {
  for (const std::string& name : AcousticMaterialNames()) {
    const double alpha = SurfaceAbsorption(*AcousticMaterialFromName(name));
    EXPECT_GT(alpha, 0.0) << name;
    EXPECT_LT(alpha, 1.0) << name;
  }
}

}  // namespace
}  // namespace kitchensim::sim
