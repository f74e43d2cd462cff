#include "cli/load_warnings.h"

namespace kitchensim::cli {

void PrintUrdfWarnings(const RobotDescription& robot, std::ostream& err) {
  for (const std::string& w : robot.warnings) {
    err << "kitchensim: " << robot.file.string() << ": urdfdom: " << w << "\n";
  }
}

void PrintUrdfWarnings(const sim::Scene& scene, std::ostream& err) {
  for (const sim::RobotPlacement& r : scene.robots()) PrintUrdfWarnings(*r.description, err);
}

}  // namespace kitchensim::cli
