// the robot model file parser and validator, then what the physics derives from a robot
#include "core/robot_def.hpp"
#include "fuzz_target.hpp"
#include "io/input_error.hpp"
#include "io/robot_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swarmnav;
  try {
    const RobotDef robot = parse_robot(fuzz::text_of(data, size), "fuzz.json");
    (void)robot.footprint_radius();
    (void)with_motor_limits(robot, RobotNoise{});
  } catch (const InputError&) {
  }
  return 0;
}
