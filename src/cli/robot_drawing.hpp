// the robot the figures and the glTF export draw, loaded at the door: its model file and the mesh
// files its visuals name
#pragma once

#include <string>

#include "experiment/figures.hpp"

namespace swarmnav::cli {

// `file` empty: the built-in robot, whose meshes are named bare and found only when run from the
// source tree (./models), else drawn as footprint boxes; InputError naming the file when its model
// or a mesh is unreadable
RobotDrawing robot_drawing(const std::string& file);

}  // namespace swarmnav::cli
