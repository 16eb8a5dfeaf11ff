#include "cli/robot_drawing.hpp"

#include <filesystem>
#include <stdexcept>
#include <utility>

#include "io/input_error.hpp"
#include "io/robot_json.hpp"
#include "render/robot_mesh.hpp"

namespace swarmnav::cli {

namespace fs = std::filesystem;

namespace {
// a URDF model's visuals, the shapes and mesh files it names; the built-in robot's mesh files,
// named bare, are found only when run from the source tree (models/), else footprint boxes
RobotDrawing visuals_drawing(RobotDrawing r, bool built_in, const std::string& source) {
  std::string drawn;
  for (RobotVisual& v : r.def.visuals) {
    std::string name = v.shape == RobotVisual::Shape::box        ? "box"
                       : v.shape == RobotVisual::Shape::cylinder ? "cylinder"
                       : v.shape == RobotVisual::Shape::sphere   ? "sphere"
                                                                 : v.mesh;
    if (v.shape == RobotVisual::Shape::mesh && built_in) {
      const fs::path path = fs::path("models") / v.mesh;
      std::error_code ec;
      if (!fs::is_regular_file(path, ec)) {
        r.note = "robots as chassis boxes (the built-in robot's " + v.mesh + " is not in ./models; use --robot)";
        return r;
      }
      name = v.mesh = path.string();
    }
    drawn += (drawn.empty() ? "" : ", ") + name;
  }
  try {
    r.mesh = render::visuals_mesh(r.def.visuals);
  } catch (const std::runtime_error& e) {
    throw InputError(source, "visual", e.what());
  }
  r.note = "robots drawn with the model's visuals (" + drawn + ")";
  return r;
}
}  // namespace

// the model's visuals (a URDF's), or the model file's mesh (load_robot resolved it beside the file)
RobotDrawing robot_drawing(const std::string& file) {
  RobotDrawing r{robot_for(file), std::nullopt, ""};
  const std::string source = file.empty() ? kEmbeddedRobotSource : file;
  if (!r.def.visuals.empty()) return visuals_drawing(std::move(r), file.empty(), source);
  if (r.def.mesh.empty()) {
    r.note = "robots as chassis boxes (" + source + " names no mesh)";
    return r;
  }
  std::string path = r.def.mesh;
  std::error_code ec;
  if (file.empty()) {
    path = (fs::path("models") / r.def.mesh).string();
    if (!fs::is_regular_file(path, ec)) {
      r.note = "robots as chassis boxes (the built-in robot's " + r.def.mesh + " is not in ./models; use --robot)";
      return r;
    }
  }
  try {
    r.mesh = render::load_mesh(path);
  } catch (const std::runtime_error& e) {
    throw InputError(source, "mesh", e.what());
  }
  r.note = "robots drawn with " + path;
  return r;
}

}  // namespace swarmnav::cli
