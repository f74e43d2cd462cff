#pragma once

#include <optional>

#include "sim/acoustics/room.h"
#include "sim/scene/acoustic_material.h"
#include "sim/scene/scene.h"

namespace kitchensim::sim {

/// Random-incidence energy absorption of a room surface of this material, mid frequencies
/// (500 Hz - 2 kHz, handbook values): stone, tiles and ceramic 0.02, metal 0.03, glass 0.04,
/// plastic 0.05, wood panelling 0.10, cardboard 0.30; `none` counts as painted plaster (0.10).
double SurfaceAbsorption(AcousticMaterial material);

/// The room the scene's sound reflects in: the box between the inner faces of the static box
/// nodes tagged `room` or `wall` (the kitchen's floor, ceiling and walls), each surface absorbing
/// as its node's acoustic material does (SurfaceAbsorption()).
///
/// Each tagged box is one surface: a box also tagged `floor` or `ceiling` is that surface;
/// otherwise its thinnest world-axis extent names the axis, and the side
/// of the middle of all tagged boxes it lies on names the low or the high surface of that axis;
/// the surface is at the box's face towards that middle (the innermost box wins when several
/// give one surface). A surface no box gives is open: absorption 1 (nothing comes back), 100 m
/// beyond the tagged boxes, so that sources near the room still count as inside it.
/// Boxes use their pose at load time (walls do not move) and their world-axis bounding box.
/// @returns nothing when the scene has no node tagged `room` or `wall`.
/// @throws InputError (the node's file and line, key `shape`) for a tagged node without a box.
std::optional<Room> RoomFromScene(const Scene& scene);

}  // namespace kitchensim::sim
