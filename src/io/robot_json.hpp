// robot model files: JSON -> validated RobotDef (format in README "Robot models")
#pragma once

#include <string>
#include <string_view>

#include "core/robot_def.hpp"

namespace swarmnav {

// throws InputError naming the file and the field
RobotDef load_robot(const std::string& path);
RobotDef parse_robot(std::string_view text, const std::string& source);

// models/turtlebot3-burger.json, compiled in: the robot of physics runs that name none
std::string_view embedded_default_robot();
inline constexpr const char* kEmbeddedRobotSource = "<embedded turtlebot3-burger>";
// the robot a plan names, or the built-in one
RobotDef robot_for(const std::string& path);

}  // namespace swarmnav
