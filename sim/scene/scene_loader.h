#pragma once

#include <filesystem>
#include <string>

#include "sim/scene/mesh_loader.h"
#include "sim/scene/scene.h"

namespace kitchensim::sim {

/// Loads a scene file (YAML). Format:
///
///   name: kitchen                 optional
///   gravity: [0, 0, -9.81]        optional [m/s^2]
///   nodes:                        the roots of the scene graph
///     - name: counter             unique in the whole scene
///       pose: {xyz: [..], rpy: [..]}           relative to the parent (see ReadPose)
///       shape: {box: [sx, sy, sz]} | {sphere: r} | {cylinder: {radius: r, length: l}}
///            | {capsule: {radius: r, length: l}}
///            | {mesh: {file: f, scale: s | [sx, sy, sz], up_axis: x|y|z, decomposition: f}}
///       body: {type: static|dynamic|kinematic, mass: kg, inertia: [ixx, iyy, izz],
///              friction: mu, rolling_friction: m, spinning_friction: m, restitution: e,
///              linear_damping: 1/s, angular_damping: 1/s}
///       look: {rgb: [r, g, b], texture: image}
///       acoustic: wood|ceramic|metal|glass|plastic|cardboard|stone
///       tags: [graspable, occluder, surface, ...]
///       light: {type: point|directional, intensity: i, rgb: [..]}
///       children: [ ...nodes... ]
///     - include: props.yaml       a file whose `nodes:` list is inserted here
///   robots:
///     - {name: robot, urdf: ../robots/kitchen_robot.urdf, pose: {...},
///        sensors: ../robots/kitchen_robot_sensors.yaml}   see sim/scene/robot_sensors.h
///
/// Relative paths resolve against the folder of the file that names them.
/// @throws InputError with file, line and key path for every malformed input, unknown keys,
///         duplicate names, missing or empty meshes and cyclic includes.
Scene LoadScene(const std::filesystem::path& path, MeshCache& meshes);

/// The same from text; `name` stands for the file in messages and `directory` resolves paths.
Scene LoadSceneFromString(const std::string& text, const std::string& name, MeshCache& meshes);

}  // namespace kitchensim::sim
