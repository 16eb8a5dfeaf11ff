#include "io/robot_json.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "io/input_error.hpp"

using namespace swarmnav;
using ::testing::StartsWith;

namespace {
std::string robot_error(const std::string& text) {
  try {
    parse_robot(text, "r.json");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for " << text;
  return "";
}
}  // namespace

TEST(RobotFile, TheShippedTurtleBotLoadsWithItsDimensions) {
  const RobotDef r = load_robot(std::string(SWARMNAV_MODELS_DIR) + "/turtlebot3-burger.json");
  EXPECT_EQ(r.name, "turtlebot3-burger");
  EXPECT_DOUBLE_EQ(r.wheel_radius, 0.033);
  EXPECT_DOUBLE_EQ(r.track, 0.160);
  EXPECT_DOUBLE_EQ(r.max_speed, 0.22);
  EXPECT_DOUBLE_EQ(r.max_turn_rate, 2.84);
  // its footprint fits a quadrant slot of a 0.5 m cell (0.25 m square: radius 0.125)
  EXPECT_LT(r.footprint_radius(), 0.125);
}

TEST(RobotFile, BadFieldsAreNamed) {
  EXPECT_THAT(robot_error(R"({"name": "r", "wheel": {"radius": -1}})"), StartsWith("r.json: wheel.radius: "));
  EXPECT_THAT(robot_error(R"({"name": "r", "wheel": {"spokes": 5}})"), StartsWith("r.json: wheel.spokes: unknown key"));
  EXPECT_THAT(robot_error(R"({"name": "r", "motor": {"max_speed": "fast"}})"), StartsWith("r.json: motor.max_speed: "));
  EXPECT_THAT(robot_error(R"({"wheel": {}})"), StartsWith("r.json: name: missing"));
  EXPECT_THAT(robot_error(R"({"name": "r", "chassis": {"length": 5}})"), StartsWith("r.json: chassis.length: "));
  EXPECT_THAT(robot_error(R"({"name": "r", "wheel": {"track": 0.01}})"), StartsWith("r.json: wheel.track: "));
}
