// FieldError: the first problem found in an input, as the field it concerns and what is wrong
#pragma once

#include <string>

namespace swarmnav {

struct FieldError {
  std::string field;    // a path such as "obstacles[3]" or "moving_obstacles[0].region"
  std::string message;  // what is wrong, for a human
};

}  // namespace swarmnav
