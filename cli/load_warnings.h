#pragma once

#include <ostream>

#include "common/robot_description.h"
#include "sim/scene/scene.h"

namespace kitchensim::cli {

/// Prints what urdfdom warned about while loading a robot, once per message:
/// `kitchensim: FILE: urdfdom: MESSAGE`.
void PrintUrdfWarnings(const RobotDescription& robot, std::ostream& err);

/// PrintUrdfWarnings for every robot a scene places.
void PrintUrdfWarnings(const sim::Scene& scene, std::ostream& err);

}  // namespace kitchensim::cli
