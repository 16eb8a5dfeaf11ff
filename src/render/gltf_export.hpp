// the arena scene as a binary glTF 2.0 file (.glb) through assimp's exporter, for Blender and
// any other glTF viewer: one node per box, per robot and per trajectory under one root node
//
// axes: swarmnav's world is z up (x east, y north, metres); glTF is y up. The root node
// "swarmnav" carries the rotation (x, y, z) -> (x, z, -y), a -90 degree turn about x, so the
// nodes below it keep swarmnav's own coordinates and the arena stands upright in any viewer;
// Blender's importer turns y up back into z up, so there the world reads x, y, z as in swarmnav.
#pragma once

#include <cstdint>
#include <vector>

#include "core/robot_def.hpp"
#include "render/arena_scene.hpp"
#include "render/mesh.hpp"

namespace swarmnav::render {

// what export_glb puts in the file, counted from the scene alone
struct GltfSummary {
  int nodes = 0;      // the root, then boxes + robots + trajectories (with at least one point)
  int meshes = 0;     // one per box, per robot and per trajectory
  int materials = 0;  // one per distinct colour
};
GltfSummary gltf_summary(const ArenaScene& scene);

// the .glb bytes: boxes as box meshes of their size in their colour; each robot at its pose
// (z rotation = heading) drawn with `robot_mesh` (the model's frame: x forward, z up, origin
// on the floor under the axle), or, when it is null, as the chassis box of `robot`; each
// trajectory as a line strip (GL_LINES segments) in its colour. Colours are the palette's
// sRGB values, stored linear as glTF wants; materials are matte (metallic 0, roughness 0.8).
// The same input gives the same bytes. Throws std::runtime_error if assimp fails.
std::vector<std::uint8_t> export_glb(const ArenaScene& scene, const Mesh* robot_mesh, const RobotDef& robot = {});

}  // namespace swarmnav::render
