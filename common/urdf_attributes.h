#pragma once

#include <string>

#include "common/xml_outline.h"

namespace kitchensim::internal {

/// Checks every number attribute urdfdom reads (origins, masses, inertias, geometry sizes, joint
/// axes, limits, dynamics, mimics, colours) before urdfdom sees the file: urdfdom reports a bad
/// number only on its log, with its own source line and not the file's, and accepts values no
/// simulator can use (a negative box size, a NaN limit). Each attribute must hold the right count
/// of finite numbers inside its range.
/// @throws InputError with the file, the element's line and a key such as
///         `link[arm].inertial.mass.value`, saying what was expected and what was found.
void CheckUrdfAttributes(const XmlOutline& xml, const std::string& file);

/// The key path of element `index` for messages: `link[arm].visual.geometry.box`.
std::string UrdfKeyPath(const XmlOutline& xml, int index);

}  // namespace kitchensim::internal
