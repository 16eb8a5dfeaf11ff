// DiffDriveRobot: a chassis with a ball caster and two wheels on hinge joints driven by
// velocity motors (DESIGN §4). What a controller sees is tiny: a pose and two wheel speeds.
#pragma once

#include <memory>
#include <vector>

#include "core/rng.hpp"
#include "core/robot_def.hpp"
#include "physics/arena.hpp"

class btHingeConstraint;
class btRigidBody;
class btCollisionShape;
class btCompoundShape;

namespace swarmnav::physics {

struct Pose {
  double x = 0.0, y = 0.0;  // metres
  double heading = 0.0;     // radians, 0 along +x, counter-clockwise
};

class DiffDriveRobot {
 public:
  // `index` names the robot in the arena's contact reports
  DiffDriveRobot(Arena& arena, const RobotDef& def, Pose start, int index = 0);
  ~DiffDriveRobot();
  DiffDriveRobot(const DiffDriveRobot&) = delete;
  DiffDriveRobot& operator=(const DiffDriveRobot&) = delete;

  // wheel angular speeds in rad/s (positive drives forward), clamped to the motor limits
  void set_wheel_speeds(double left, double right);
  // the same from a body velocity: forward m/s and turn rate rad/s, clamped to the robot's own
  void drive(double speed, double turn_rate);

  // seeded wheel-speed noise: every command scaled by 1 + u, u uniform with standard deviation
  // `spread` (0 turns it off)
  void set_noise(double spread, Rng rng) {
    noise_ = spread;
    noise_rng_ = rng;
  }

  Pose pose() const;
  double speed() const;       // of the chassis, m/s
  double turn_rate() const;   // about the vertical, rad/s
  // the wheels' angular speeds relative to the chassis about the axle, rad/s, forward positive
  // (what wheel encoders measure)
  void wheel_speeds(double& left, double& right) const;
  const RobotDef& def() const { return def_; }
  bool owns(const void* body) const;
  // puts the robot at rest at `at` (a reset between attempts; never used inside a primitive)
  void teleport(Pose at);

 private:
  Arena* arena_;
  RobotDef def_;
  double max_wheel_speed_;
  double noise_ = 0.0;
  Rng noise_rng_;
  std::unique_ptr<btCompoundShape> chassis_shape_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::unique_ptr<btRigidBody> chassis_;
  std::unique_ptr<btRigidBody> wheels_[2];  // left, right
  std::unique_ptr<btHingeConstraint> hinges_[2];
};

double wrap_angle(double a);

}  // namespace swarmnav::physics
