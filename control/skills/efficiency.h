#pragma once

#include <vector>

namespace kitchensim::control {

/// Eq. (5): E_k = av_k * q_k.
/// @param available av_k: the link to the sensor is up and a fresh measurement arrived.
/// @param quality q_k in [0, 1]; NaN (no fuzzy rule fired, the quality is unknown) counts as 0
///        because a resource whose quality cannot be told cannot be relied on; values outside
///        [0, 1] are clamped.
double ResourceEfficiency(bool available, double quality);

/// Eqs. (6) and (7): E = m * prod over columns of (max over the rows of the column).
/// @param columns the efficiency matrix by column: columns[j] holds the efficiencies E_ij of the
///        cooperative resources of complementary column j (columns may differ in length: the
///        zeros of eq. (7) need not be written). An empty column contributes 0 (a resource kind
///        with no resource cannot be supplied); a skill with no columns needs no resource and
///        has E = m.
/// @param memory_factor m in [0, 1].
double SkillEfficiency(const std::vector<std::vector<double>>& columns, double memory_factor);

}  // namespace kitchensim::control
