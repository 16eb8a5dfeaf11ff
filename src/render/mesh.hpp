// a triangle mesh read with assimp (the robot's drawing mesh from models/), flattened into
// one list: what the GL back end draws and the glTF exporter writes
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace swarmnav::render {

struct Mesh {
  std::vector<std::array<float, 3>> positions;  // metres, in the model's frame
  std::vector<std::array<float, 3>> normals;    // one per position
  std::vector<std::uint32_t> indices;           // three per triangle
  std::vector<std::string> parts;               // names of the meshes it was merged from
};

// every mesh of the file, triangulated, with normals; throws std::runtime_error naming the
// file when assimp cannot read it
Mesh load_mesh(const std::string& path);

}  // namespace swarmnav::render
