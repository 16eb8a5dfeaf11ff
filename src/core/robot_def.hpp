// RobotDef: a differential-drive robot as plain numbers (README "Physics"); io reads it from
// models/*.json, physics builds its bodies from it
#pragma once

#include <optional>
#include <string>

#include "core/field_error.hpp"

namespace swarmnav {

struct RobotDef {
  std::string name = "robot";
  // chassis: a box (metres, kilograms); its bottom sits `clearance` above the floor
  double chassis_length = 0.138;
  double chassis_width = 0.178;
  double chassis_height = 0.192;
  double chassis_mass = 0.82;
  double clearance = 0.01;
  // two driven wheels on one axle through the chassis centre
  double wheel_radius = 0.033;
  double wheel_width = 0.018;
  double wheel_mass = 0.03;
  double track = 0.160;           // distance between the wheel centres
  double wheel_friction = 1.2;
  // a ball caster under the rear of the chassis
  double caster_radius = 0.01;
  double caster_friction = 0.02;
  // motor limits of the real robot
  double max_speed = 0.22;        // m/s
  double max_turn_rate = 2.84;    // rad/s
  double max_wheel_torque = 0.5;  // N m
  std::string mesh;               // drawing only: an OBJ named relative to the model file (load_robot
                                  // resolves it; the built-in robot keeps the bare name)

  // the footprint's half diagonal: the radius a slot must offer
  double footprint_radius() const;
};

std::optional<FieldError> validate(const RobotDef& robot);

// where a robot's controller takes its pose from: the engine's true pose (an external tracker,
// as in a motion-capture lab); odometry as the TurtleBot3 computes it (distance from the wheel
// encoders, heading from the gyro); or the wheel encoders alone (classic dead reckoning)
enum class Localization { truth, odometry, encoders };

// how a real robot differs from its model file; every draw is seeded per run and per robot
struct RobotNoise {
  double wheel_noise = 0.0;   // every wheel-speed command scaled by 1 + u, u uniform, this std
  double wheel_slip = 0.0;    // each wheel's friction scaled by 1 + u per attempt, u uniform, this std
  double wheel_radius_error = 0.0;  // each wheel's true radius scaled by 1 + u per run, u uniform,
                                    // this std; controller and odometry assume the model's
  double motor_torque = 0.0;  // N m, overrides the model's max_wheel_torque (0: the model's)
  double motor_speed = 0.0;   // m/s, overrides the model's max_speed (0: the model's)
  Localization localization = Localization::truth;
};

// the robot with the motor-limit overrides applied
RobotDef with_motor_limits(RobotDef robot, const RobotNoise& noise);

}  // namespace swarmnav
