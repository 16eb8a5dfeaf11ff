// robot model files: JSON -> validated RobotDef (format in README "Robot models")
#pragma once

#include <string>
#include <string_view>

#include "core/robot_def.hpp"

namespace swarmnav {

// throws InputError naming the file and the field
RobotDef load_robot(const std::string& path);
RobotDef parse_robot(std::string_view text, const std::string& source);

}  // namespace swarmnav
