// A scenario's task block: what it takes from the scene about the task's object.
#include "cli/task_config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli/scenario.h"

namespace kitchensim::cli {
namespace {

namespace fs = std::filesystem;

// The grasp height comes from the object's shape: the pads 3.5 cm below its top, or half way
// up one shorter than 7 cm (a soda can of 12.2 cm: 8.7 cm, as the case study has always
// grasped it; the tomato tin of 11 cm: 7.5 cm; a 6 cm box: 3 cm, not 2.5 cm).
TEST(TaskConfigTest, TheGraspHeightComesFromTheObjectsShape) {
  const fs::path dir = fs::temp_directory_path() / "kitchensim_task_config_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path assets = fs::path(KITCHENSIM_SOURCE_DIR) / "assets";
  // the default kitchen with a small box
  const fs::path scenes = assets / "scenes";
  std::ofstream(dir / "small.yaml")
      << "name: small\nnodes:\n  - include: " << (scenes / "kitchen_room.yaml").string()
      << "\n  - include: " << (scenes / "kitchen_props.yaml").string() << R"(
  - name: tea_box
    pose: {xyz: [0.72, 0.3, 0.93]}
    shape: {box: [0.06, 0.06, 0.06]}
    body: {type: dynamic, mass: 0.1}
    look: {rgb: [0.9, 0.8, 0.1]}
robots:
  - name: robot
    urdf: )"
      << (assets / "robots/kitchen_robot.urdf").string()
      << "\n    sensors: " << (assets / "robots/kitchen_robot_sensors.yaml").string()
      << "\n    pose: {xyz: [0, 0, 0]}\n";
  struct Case {
    std::string object, look;
    double height_m, grasp_m;
  };
  for (const Case& c :
       {Case{"green_can", "green_can", 0.122, 0.087}, Case{"tomato_can", "green_can", 0.11, 0.075},
        Case{"tea_box", "yellow_box", 0.06, 0.03}}) {
    std::ofstream(dir / "scenario.yaml")
        << "scene: "
        << (c.object == "tea_box" ? dir / "small.yaml" : scenes / "kitchen.yaml").string()
        << "\nduration_s: 1\ntask:\n  file: " << (assets / "tasks/case_study.yaml").string()
        << "\n  object: " << c.object << "\n  look: " << c.look << "\n  place: [0.72, -0.22]\n";
    sim::MeshCache meshes;
    const Scenario s = LoadScenario(dir / "scenario.yaml", meshes);
    ASSERT_TRUE(s.task);
    const control::TaskSpec& spec = s.task->model->spec();
    EXPECT_NEAR(spec.object_height_m, c.height_m, 1e-12) << c.object;
    EXPECT_NEAR(spec.grasp_height_m, c.grasp_m, 1e-12) << c.object;
  }
}

}  // namespace
}  // namespace kitchensim::cli
