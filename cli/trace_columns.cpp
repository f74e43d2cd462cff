#include "cli/trace_columns.h"

#include <stdexcept>

namespace kitchensim::cli {

std::array<std::string, 7> PoseColumnNames(const std::string& name) {
  return {name + "_x_m", name + "_y_m", name + "_z_m", name + "_qw",
          name + "_qx",  name + "_qy",  name + "_qz"};
}

std::string JointPositionColumn(const sim::RobotPlacement& robot, const std::string& joint) {
  for (const JointDescription& j : robot.description->joints) {
    if (j.name != joint) continue;
    return robot.name + "_" + joint +
           (j.type == JointType::kPrismatic ? "_position_m" : "_position_rad");
  }
  throw std::logic_error("robot " + robot.name + " has no joint " + joint);
}

}  // namespace kitchensim::cli
