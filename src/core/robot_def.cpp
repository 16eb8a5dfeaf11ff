#include "core/robot_def.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace swarmnav {

double RobotDef::footprint_radius() const {
  const double width = std::max(chassis_width, track + wheel_width);
  return 0.5 * std::hypot(chassis_length, width);
}

std::optional<FieldError> validate(const RobotDef& r) {
  // every size, mass and limit is a finite positive number within reason (a robot of at most 2 m)
  const std::pair<const char*, double> positive[] = {
      {"chassis.length", r.chassis_length}, {"chassis.width", r.chassis_width},   {"chassis.height", r.chassis_height},
      {"chassis.mass", r.chassis_mass},     {"wheel.radius", r.wheel_radius},     {"wheel.width", r.wheel_width},
      {"wheel.mass", r.wheel_mass},         {"wheel.track", r.track},             {"wheel.friction", r.wheel_friction},
      {"caster.radius", r.caster_radius},   {"motor.max_speed", r.max_speed},     {"motor.max_turn_rate", r.max_turn_rate},
      {"motor.max_wheel_torque", r.max_wheel_torque}};
  for (const auto& [field, value] : positive)
    if (!std::isfinite(value) || value <= 0.0 || value > 1000.0)
      return FieldError{field, "must be a finite number in (0, 1000] (got " + std::to_string(value) + ")"};
  if (!std::isfinite(r.caster_friction) || r.caster_friction < 0.0 || r.caster_friction > 10.0)
    return FieldError{"caster.friction", "must be in [0, 10]"};
  if (!std::isfinite(r.clearance) || r.clearance < 0.0 || r.clearance > 1.0)
    return FieldError{"chassis.clearance", "must be in [0, 1]"};
  if (r.chassis_length > 2.0 || r.track > 2.0) return FieldError{"chassis.length", "a robot larger than 2 m is refused"};
  if (r.track <= r.wheel_width) return FieldError{"wheel.track", "must be wider than a wheel"};
  if (r.wheel_radius < r.clearance) return FieldError{"wheel.radius", "the wheels must reach the floor below the chassis"};
  if (r.caster_radius > r.chassis_length / 2.0) return FieldError{"caster.radius", "larger than half the chassis"};
  return std::nullopt;
}

RobotDef with_motor_limits(RobotDef robot, const RobotNoise& noise) {
  if (noise.motor_torque > 0.0) robot.max_wheel_torque = noise.motor_torque;
  if (noise.motor_speed > 0.0) robot.max_speed = noise.motor_speed;
  return robot;
}

}  // namespace swarmnav
