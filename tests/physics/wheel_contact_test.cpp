#include "physics/wheel_contact.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace swarmnav::physics;

namespace {
constexpr double kG = 9.81, kDt = 0.005;

// a robot with round numbers: 1 kg, axle 0.1 m ahead of the centre of mass, caster 0.3 m behind
WheelGeometry round_robot() {
  WheelGeometry g;
  g.mass = 1.0;
  g.yaw_inertia = 0.02;
  g.axle_ahead = 0.1;
  g.caster_behind = 0.3;
  g.half_track = 0.1;
  g.radius[0] = g.radius[1] = 0.05;
  g.wheel_inertia[0] = g.wheel_inertia[1] = 1e-4;
  g.max_torque = 10.0;
  g.wheel_friction = 0.5;
  g.caster_friction = 0.0;
  return g;
}

// the round robot on weak DC motors (0.1 N m stall torque, 10 rad/s no-load) with a dragging
// caster (friction 0.02), and the top speed of its wheels worked out by hand: against the drag
// mu_c N_c alone (wheels rolling), 2 t_s (1 - w / w0) / r = mu_c N_c, so
// w = w0 (1 - mu_c N_c r / (2 t_s)) = 9.8774 rad/s
WheelGeometry weak_motors() {
  WheelGeometry g = round_robot();
  g.max_torque = 0.1;
  g.no_load_speed = 10.0;
  g.caster_friction = 0.02;
  return g;
}
double weak_top_speed(const WheelContact& w) { return 10.0 * (1.0 - 0.02 * w.caster_load() * 0.05 / (2 * 0.1)); }

// `steps` physics steps from `from` with both wheels told `left`, `right` rad/s
PlanarVelocity drive(WheelContact& w, double left, double right, int steps, PlanarVelocity from = {}) {
  w.set_targets(left, right);
  for (int k = 0; k < steps; ++k) from = w.solve(from, kDt);
  return from;
}
}  // namespace

TEST(WheelContact, TheWeightIsSharedByMomentsAboutTheAxle) {
  // by hand: the caster 0.4 m behind the axle carries m g 0.1 / 0.4, the wheels the rest
  const WheelContact w(round_robot());
  EXPECT_NEAR(w.caster_load(), kG * 0.1 / 0.4, 1e-12);
  EXPECT_NEAR(w.wheel_load(), (kG - kG * 0.1 / 0.4) / 2, 1e-12);
}

TEST(WheelContact, AWheelSpunFarAboveTheGroundSpeedPullsAtTheFrictionLimit) {
  // wheels told to spin at 100 rad/s (5 m/s at the rim) from rest: both slip, and each pushes
  // the body with mu N; the caster (friction 0.02 here) drags with mu_c N_c
  WheelGeometry g = round_robot();
  g.caster_friction = 0.02;
  WheelContact w(g);
  const PlanarVelocity v = drive(w, 100, 100, 10);
  const double accel = (2 * 0.5 * w.wheel_load() - 0.02 * w.caster_load()) / 1.0;
  EXPECT_NEAR(v.forward, accel * 10 * kDt, 1e-9);
  EXPECT_NEAR(v.lateral, 0.0, 1e-12);
  EXPECT_NEAR(v.turn, 0.0, 1e-12);
  EXPECT_GT(w.wheel_speed(0) * 0.05, v.forward);  // the rims run ahead of the ground: slip
}

TEST(WheelContact, ATorqueLimitedStartRollsWithoutSlip) {
  // a weak motor: each wheel's torque t gives m dv/dt = 2 (t - J dw/dt) / r with v = w r, so
  // dv/dt = (2 t / r) / (m + 2 J / r^2): by hand 0.0370 m/s², 1.85e-4 m/s a step
  WheelGeometry g = round_robot();
  g.max_torque = 0.001;
  WheelContact w(g);
  const PlanarVelocity v = drive(w, 100, 100, 1);
  const double accel = (2 * 0.001 / 0.05) / (1.0 + 2 * 1e-4 / (0.05 * 0.05));
  EXPECT_NEAR(v.forward, accel * kDt, 1e-9);
  EXPECT_NEAR(w.wheel_speed(0) * 0.05, v.forward, 1e-9);  // rolling
}

TEST(WheelContact, CommandedWheelSpeedsBecomeTheUnicycleMotion) {
  // left 2 rad/s, right 4 rad/s on 0.05 m wheels 0.2 m apart: the axle's midpoint goes
  // 0.15 m/s forward, the body turns (0.2 - 0.1) / 0.2 = 0.5 rad/s, and the axle does not skid,
  // so the centre of mass 0.1 m behind it moves sideways at -0.05 m/s
  WheelContact w(round_robot());
  const PlanarVelocity v = drive(w, 2, 4, 400);
  EXPECT_NEAR(v.turn, 0.5, 1e-6);
  EXPECT_NEAR(v.forward, 0.15, 1e-6);
  EXPECT_NEAR(v.lateral, -0.1 * 0.5, 1e-6);
  EXPECT_NEAR(w.wheel_speed(0), 2.0, 1e-6);
  EXPECT_NEAR(w.wheel_speed(1), 4.0, 1e-6);
}

TEST(WheelContact, ASidewaysShoveIsStoppedByTheWheelsGrip) {
  // pushed sideways at 1 m/s with the wheels held still: the wheels skid, each gripping with
  // mu N, and the caster too, until it stops
  WheelGeometry g = round_robot();
  g.caster_friction = 0.1;
  WheelContact w(g);
  PlanarVelocity v = drive(w, 0, 0, 1, {0.0, 1.0, 0.0});
  // every row saturates at its bound on the first step, all pushing the same way: the centre
  // of mass loses (2 mu N + mu_c N_c) dt / m, whatever turn the different levers give
  const double decel = 2 * 0.5 * w.wheel_load() + 0.1 * w.caster_load();
  EXPECT_NEAR(v.lateral, 1.0 - decel * kDt, 1e-9);
  v = drive(w, 0, 0, 200, v);
  EXPECT_NEAR(v.lateral, 0.0, 1e-9);
  EXPECT_NEAR(v.turn, 0.0, 1e-9);
}

TEST(WheelContact, TheTopSpeedIsWhereTheMotorsFallingTorqueMeetsTheDrag) {
  // a DC motor: torque t_s (1 - w / w0), asked for twice its no-load speed
  WheelContact w(weak_motors());
  const PlanarVelocity v = drive(w, 20, 20, 4000);
  const double top = weak_top_speed(w);
  EXPECT_NEAR(w.wheel_speed(0), top, 1e-6);
  EXPECT_NEAR(v.forward, top * 0.05, 1e-6);
}

TEST(WheelContact, ARobotPushedPastItsWheelsTopSpeedSlowsStraightToIt) {
  // both wheels told 12 rad/s, beyond the 10 rad/s no-load speed, the body moving at 0.55 m/s
  // (a rim speed of 11 rad/s: pushed): the motors brake it to the top speed of the test above,
  // the two alike, so that it never turns (the envelope's top itself brakes past the no-load
  // speed)
  WheelContact w(weak_motors());
  PlanarVelocity v = drive(w, 12, 12, 1, {0.55, 0.0, 0.0});
  EXPECT_LT(v.forward, 0.55);
  EXPECT_NEAR(v.turn, 0.0, 1e-9);
  v = drive(w, 12, 12, 4000, v);
  EXPECT_NEAR(v.forward, weak_top_speed(w) * 0.05, 1e-6);
  EXPECT_NEAR(v.turn, 0.0, 1e-9);
}
