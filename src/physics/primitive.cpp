#include "physics/primitive.hpp"

#include <algorithm>
#include <cmath>

namespace swarmnav::physics {

void MotionPrimitive::start(Pose target, double now) {
  target_ = target;
  phase_ = Phase::turn;
  started_ = now;
  still_steps_ = 0;
}

PrimitiveStatus MotionPrimitive::update(DiffDriveRobot& robot, double now) {
  if (now - started_ > params_.timeout) {
    robot.drive(0, 0);
    return PrimitiveStatus::timeout;
  }
  const Pose p = robot.pose();
  const double dx = target_.x - p.x, dy = target_.y - p.y;
  const double distance = std::hypot(dx, dy);
  switch (phase_) {
    case Phase::turn: {
      // face the target slot (or, when already on it, the action's heading)
      const double want = distance > 4 * params_.position_tolerance ? std::atan2(dy, dx) : target_.heading;
      const double e = wrap_angle(want - p.heading);
      robot.drive(0, params_.turn_gain * e);
      if (std::abs(e) < params_.heading_tolerance && std::abs(robot.turn_rate()) < 0.05)
        phase_ = distance > 4 * params_.position_tolerance ? Phase::drive : Phase::align;
      break;
    }
    case Phase::drive: {
      // forward along the heading, slowing into the slot, steering onto the bearing
      const double along = dx * std::cos(p.heading) + dy * std::sin(p.heading);
      const double bearing = wrap_angle(std::atan2(dy, dx) - p.heading);
      const double steer = distance > 0.02 ? params_.steer_gain * bearing : 0.0;
      robot.drive(params_.drive_gain * along, steer);
      if (along < params_.position_tolerance) phase_ = Phase::align;
      break;
    }
    case Phase::align: {
      const double e = wrap_angle(target_.heading - p.heading);
      robot.drive(0, params_.turn_gain * e);
      if (std::abs(e) < params_.heading_tolerance) phase_ = Phase::settle;
      break;
    }
    case Phase::settle: {
      robot.drive(0, 0);
      still_steps_ = robot.speed() < params_.settle_speed && std::abs(robot.turn_rate()) < params_.settle_speed
                         ? still_steps_ + 1
                         : 0;
      if (still_steps_ >= 5) return PrimitiveStatus::arrived;
      break;
    }
  }
  return PrimitiveStatus::running;
}

}  // namespace swarmnav::physics
