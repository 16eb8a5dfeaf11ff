#include "physics/primitive.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "io/robot_json.hpp"

using namespace swarmnav;
using namespace swarmnav::physics;

namespace {
constexpr double kPi = 3.14159265358979323846;
RobotDef burger() { return load_robot(std::string(SWARMNAV_MODELS_DIR) + "/turtlebot3-burger.json"); }

// runs one primitive to its end; returns the steps it took
int run(Arena& arena, DiffDriveRobot& robot, MotionPrimitive& m, Pose target) {
  m.start(target, arena.time());
  for (int k = 1; k < 100000; ++k) {
    arena.step();
    if (m.update(robot, arena.time()) != PrimitiveStatus::running) return k;
  }
  return -1;
}
}  // namespace

TEST(DiffDrive, PositiveWheelSpeedsDriveForward) {
  // the trap of hinge motors: a positive target may turn the wheel backwards with one body order
  Arena arena(default_world(3), 1);
  DiffDriveRobot robot(arena, burger(), {0.75, 0.75, 0.0});
  for (int k = 0; k < 240; ++k) {
    robot.drive(0.1, 0.0);
    arena.step();
  }
  const Pose p = robot.pose();
  EXPECT_GT(p.x, 0.75 + 0.05);  // one second at up to 0.1 m/s, after the start-up
  EXPECT_NEAR(p.y, 0.75, 0.01);
  EXPECT_NEAR(robot.speed(), 0.1, 0.01);
}

TEST(Primitive, EndsWithinFiveMillimetresAndOneDegreeOfTheSlot) {
  Arena arena(default_world(3), 1);
  DiffDriveRobot robot(arena, burger(), {0.75, 0.75, 0.0});
  MotionPrimitive m;
  // up, left, down, right around the room and back: each from the previous slot
  const Pose targets[] = {{0.75, 1.25, kPi / 2}, {0.25, 1.25, kPi}, {0.25, 0.75, -kPi / 2}, {0.75, 0.75, 0.0}};
  for (const Pose& t : targets) {
    const int steps = run(arena, robot, m, t);
    ASSERT_GT(steps, 0);
    const Pose p = robot.pose();
    EXPECT_LT(std::hypot(p.x - t.x, p.y - t.y), 0.005) << t.x << "," << t.y;
    EXPECT_LT(std::abs(wrap_angle(p.heading - t.heading)), kPi / 180) << t.heading;
    // a 0.5 m move at 0.22 m/s and a turn take some seconds, not more than the timeout
    EXPECT_LT(steps * kStep, 10.0);
  }
}

TEST(Primitive, TheEngineMovesTheRobotWithinItsLimitsAndTheOdometryAgrees) {
  // every pose comes from Bullet: no physics step moves the robot farther than its top speed
  // allows, and dead reckoning from the wheel speeds (what encoders give) follows the pose
  const RobotDef def = burger();
  Arena arena(default_world(3), 1);
  DiffDriveRobot robot(arena, def, {0.75, 0.75, 0.0});
  MotionPrimitive m;
  Pose odometry = robot.pose();
  double worst = 0.0;  // the largest step, as a multiple of what the top speed allows
  const Pose targets[] = {{0.75, 1.25, kPi / 2}, {1.25, 1.25, 0.0}, {1.25, 0.75, -kPi / 2}, {0.75, 0.75, kPi}};
  for (const Pose& t : targets) {
    m.start(t, arena.time());
    for (int k = 0; k < 10000; ++k) {
      const Pose before = robot.pose();
      arena.step();
      const Pose after = robot.pose();
      worst = std::max(worst, std::hypot(after.x - before.x, after.y - before.y) / (def.max_speed * kStep));
      double wl = 0, wr = 0;
      robot.wheel_speeds(wl, wr);
      const double v = def.wheel_radius * (wl + wr) / 2, w = def.wheel_radius * (wr - wl) / def.track;
      odometry.x += v * std::cos(odometry.heading) * kStep;
      odometry.y += v * std::sin(odometry.heading) * kStep;
      odometry.heading = wrap_angle(odometry.heading + w * kStep);
      if (m.update(robot, arena.time()) != PrimitiveStatus::running) break;
    }
  }
  // the pose's point, the axle's midpoint, moves at the wheels' mean rim speed: an engine that
  // teleported or tunnelled would break the bound
  EXPECT_LE(worst, 1.0 + 1e-3);
  // after a 2 m loop with four turns, the encoders' estimate is within 3 cm and 3 degrees
  const Pose p = robot.pose();
  EXPECT_LT(std::hypot(p.x - odometry.x, p.y - odometry.y), 0.03);
  EXPECT_LT(std::abs(wrap_angle(p.heading - odometry.heading)), 3 * kPi / 180);
}

TEST(DiffDrive, ANonFiniteWheelSpeedShowsAsANonFiniteState) {
  // the guard PhysicsEnv runs after every physics step: finite at rest, and it names the body
  // once a NaN motor target has reached the engine
  Arena arena(default_world(3), 1);
  DiffDriveRobot robot(arena, burger(), {0.75, 0.75, 0.0});
  EXPECT_EQ(robot.non_finite_state(), "");
  robot.set_wheel_speeds(std::nan(""), std::nan(""));
  std::string bad;
  for (int k = 0; k < 10 && bad.empty(); ++k) {
    arena.step();
    bad = robot.non_finite_state();
  }
  // the motors' NaN reaches a wheel's velocity and, in the same step, its position
  EXPECT_TRUE(bad.find(" velocity: linear (") != std::string::npos || bad.find(" pose: position (") != std::string::npos) << bad;
  EXPECT_NE(bad.find("nan"), std::string::npos) << bad;
}

TEST(Primitive, TurningInPlaceBesideAWallNeverTouchesIt) {
  // a 2 x 2 slot lattice on 0.5 m cells leaves the TurtleBot3 12 mm beyond its footprint radius:
  // on the slot by the left wall it turns through every heading and back about its axle, and
  // never touches it
  const RobotDef def = burger();
  Arena arena(default_world(4), 1);
  ASSERT_LT(0.125 - def.footprint_radius(), 0.013);
  DiffDriveRobot robot(arena, def, {0.125, 1.125, 0.0});
  MotionPrimitive m;
  Arena::Contacts contacts;
  contacts.hit.assign(1, 0);
  contacts.touched.assign(1, 0);
  int touching = 0;
  for (double heading : {kPi / 2, 0.0, -kPi / 2, kPi, kPi / 2, 0.0}) {
    m.start({0.125, 1.125, heading}, arena.time());
    for (int k = 0; k < 2000; ++k) {
      arena.step();
      arena.collect_contacts(contacts);
      touching += contacts.hit[0];
      if (m.update(robot, arena.time()) != PrimitiveStatus::running) break;
    }
  }
  EXPECT_EQ(touching, 0);
  const Pose p = robot.pose();
  EXPECT_LT(std::hypot(p.x - 0.125, p.y - 1.125), 0.005);
}
