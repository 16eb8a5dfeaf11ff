// a layering violation the check must report: experiment reading a robot file itself
#include "io/robot_json.hpp"
