#include "sim/disturbances/disturbance_schedule.h"

#include <gtest/gtest.h>

#include "sim/physics/physics_world.h"
#include "sim/scene/scene_loader.h"

namespace kitchensim::sim {
namespace {

// A sensor_off whose drawn 'to' comes before its 'from' is an empty interval (that is how a
// sweep says "no fault in this episode"): the sensor never goes down and the event log says
// nothing, where it once logged a sensor_on before a sensor_off that never ended.
TEST(DisturbanceScheduleTest, AnEmptyDrawnOffIntervalNeverTakesTheSensorDown) {
  MeshCache meshes;
  const Scene scene = LoadSceneFromString(R"(
nodes:
  - name: floor
    shape: {box: [1, 1, 0.1]}
    body: {type: static}
)",
                                          "inline.yaml", meshes);
  PhysicsWorld world(scene, PhysicsConfig{});
  DisturbanceSpecs specs;
  specs.sensor_off.push_back({"palm", RandomScalar::Fixed(2.0), RandomScalar::Fixed(1.0)});
  specs.sensor_off.push_back({"head_left", RandomScalar::Fixed(1.0), RandomScalar::Fixed(2.0)});
  DisturbanceSchedule schedule(specs, RandomStream(1));
  schedule.Begin(world);

  std::vector<DisturbanceRecord> records;
  while (world.time() < 3.0) {
    for (DisturbanceRecord& r : schedule.BeforeStep(world, world.time() + world.dt())) {
      records.push_back(r);
    }
    world.Step();
  }
  for (double t = 0.0; t < 3.0; t += 0.05) {
    EXPECT_FALSE(schedule.faults().IsDown("palm", t)) << t;
    EXPECT_EQ(schedule.faults().IsDown("head_left", t), t >= 1.0 && t < 2.0) << t;
  }
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0].kind, "sensor_off");
  EXPECT_EQ(records[0].subject, "head_left");
  EXPECT_DOUBLE_EQ(records[0].time_s, 1.0);
  EXPECT_EQ(records[1].kind, "sensor_on");
  EXPECT_DOUBLE_EQ(records[1].time_s, 2.0);
}

}  // namespace
}  // namespace kitchensim::sim
