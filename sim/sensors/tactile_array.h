#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "common/random.h"
#include "sim/robot/robot_articulation.h"
#include "sim/sensors/tactile_array_spec.h"

namespace kitchensim::sim {

/// What a pad's array reports: its centre of pressure, in the pad frame's x-y plane.
struct TactileReading {
  double total_N = 0.0;                     ///< summed taxel forces [N]
  std::optional<Eigen::Vector2d> centre_P;  ///< centre of pressure [m]; none below min_force_N
};

/// Samples the taxels under a pad's contacts: each contact's normal force spreads over the
/// cells by a Gaussian of spread_m integrated over each cell (loads off the grid are lost), every
/// taxel adds its noise and reads no less than zero, and the centre of pressure is the
/// force-weighted mean of the taxel centres.
TactileReading ReadTactileArray(const TactileArraySpec& spec,
                                const std::vector<PadContact>& contacts, RandomStream& noise);

}  // namespace kitchensim::sim
