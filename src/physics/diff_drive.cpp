#include "physics/diff_drive.hpp"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/numerical_error.hpp"

namespace swarmnav::physics {

namespace {
constexpr double kPi = 3.14159265358979323846;
btVector3 v3(double x, double y, double z) { return btVector3(btScalar(x), btScalar(y), btScalar(z)); }

// the chassis' centre of mass sits this far behind the axle, over the caster's side: with it
// on the axle (a box centred there) the chassis balanced on the axle and tipped onto its nose
// at every start and stop, and a robot turning in place swung its top corners 1 cm out of its
// footprint and scrubbed its nose on the floor (it touched walls a slot's margin away)
constexpr double kMassBehindAxle = 0.01;
btTransform shifted(const btTransform& frame, double x, double y, double z) {
  return frame * btTransform(btQuaternion::getIdentity(), v3(x, y, z));
}

// a body with the shape's own inertia, or `given` (a wheel: a disc's, whatever its contact shape)
std::unique_ptr<btRigidBody> make_body(btCollisionShape* shape, double mass, const btTransform& at, double friction,
                                       const btVector3* given = nullptr) {
  btVector3 inertia(0, 0, 0);
  if (given)
    inertia = *given;
  else
    shape->calculateLocalInertia(btScalar(mass), inertia);
  btRigidBody::btRigidBodyConstructionInfo info(btScalar(mass), new btDefaultMotionState(at), shape, inertia);
  info.m_friction = btScalar(friction);
  auto body = std::make_unique<btRigidBody>(info);
  body->setActivationState(DISABLE_DEACTIVATION);  // sleeping bodies ignore their motors
  return body;
}
}  // namespace

double wrap_angle(double a) {
  while (a > kPi) a -= 2 * kPi;
  while (a < -kPi) a += 2 * kPi;
  return a;
}

// u uniform on [-sqrt(3) s, sqrt(3) s]: standard deviation s
static double uniform_spread(Rng& rng, double s) { return std::sqrt(3.0) * s * (2.0 * rng.uniform01() - 1.0); }

DiffDriveRobot::DiffDriveRobot(Arena& arena, const RobotDef& def, Pose start, int index, const RobotNoise& noise, Rng rng)
    : arena_(&arena),
      def_(def),
      max_wheel_speed_(def.max_speed / def.wheel_radius),
      noise_(noise),
      noise_rng_(rng),
      odometry_(start) {
  // a wheel built a little off its specification stays so for the run
  for (double& r : wheel_radius_)
    r = def.wheel_radius * (noise.wheel_radius_error > 0.0 ? 1.0 + uniform_spread(noise_rng_, noise.wheel_radius_error) : 1.0);
  const double z0 = chassis_z();  // chassis centre above the floor
  // the chassis box and the caster ball under its rear, one rigid body
  chassis_shape_ = std::make_unique<btCompoundShape>();
  shapes_.push_back(std::make_unique<btBoxShape>(v3(def.chassis_length / 2, def.chassis_width / 2, def.chassis_height / 2)));
  // (the body's origin is its centre of mass, behind the axle: the shapes sit ahead of it)
  btTransform local;
  local.setIdentity();
  local.setOrigin(v3(kMassBehindAxle, 0, 0));
  chassis_shape_->addChildShape(local, shapes_.back().get());
  shapes_.push_back(std::make_unique<btSphereShape>(btScalar(def.caster_radius)));
  local.setOrigin(v3(kMassBehindAxle - (def.chassis_length / 2 - def.caster_radius), 0, def.caster_radius - z0));
  chassis_shape_->addChildShape(local, shapes_.back().get());

  const btTransform at = axle_frame(start);
  // the chassis touches the floor only through the caster: its friction is the caster's
  chassis_ = make_body(chassis_shape_.get(), def.chassis_mass, shifted(at, -kMassBehindAxle, 0, 0), def.caster_friction);
  arena.world().addRigidBody(chassis_.get());
  arena.register_robot_body(chassis_.get(), index);

  // wheels: cylinders about the axle (local y), at +-track/2 beside the centre, axle at radius
  for (int side = 0; side < 2; ++side) {
    const double r = wheel_radius_[side];
    // the wheel rolls on a sphere of its radius: one contact point with the floor, the same
    // kinematics as a thin disc, and about a fifth less work a step than a cylinder's patch
    // (README, speed); its inertia is the disc's
    shapes_.push_back(std::make_unique<btSphereShape>(btScalar(r)));
    const double offset = (side == 0 ? 1.0 : -1.0) * def.track / 2;  // left is +y in the robot frame
    btTransform w = at * btTransform(btQuaternion::getIdentity(), v3(0, offset, axle_z()));
    // a disc of radius r and width w: m r^2 / 2 about its axle (y), m (3 r^2 + w^2) / 12 across
    const double m = def.wheel_mass, across = m * (3 * r * r + def.wheel_width * def.wheel_width) / 12;
    const btVector3 disc = v3(across, m * r * r / 2, across);
    wheels_[side] = make_body(shapes_.back().get(), m, w, def.wheel_friction, &disc);
    arena.world().addRigidBody(wheels_[side].get(), kWheelGroup, kFloorGroup);
    arena.register_robot_body(wheels_[side].get(), index);
    hinges_[side] = std::make_unique<btHingeConstraint>(*chassis_, *wheels_[side], v3(kMassBehindAxle, offset, axle_z()),
                                                        v3(0, 0, 0), v3(0, 1, 0), v3(0, 1, 0));
    arena.world().addConstraint(hinges_[side].get(), true);  // no collisions between the joined bodies
  }
  set_wheel_speeds(0, 0);
}

DiffDriveRobot::~DiffDriveRobot() {
  for (auto& h : hinges_) arena_->world().removeConstraint(h.get());
  for (auto& w : wheels_) {
    arena_->world().removeRigidBody(w.get());
    delete w->getMotionState();
  }
  arena_->world().removeRigidBody(chassis_.get());
  delete chassis_->getMotionState();
}

void DiffDriveRobot::integrate_odometry(double dt) {
  // encoders see the wheels turn; a slipping wheel turns without carrying the robot, which
  // is exactly the error dead reckoning cannot see
  double left = 0.0, right = 0.0;
  wheel_speeds(left, right);
  const double v = def_.wheel_radius * (left + right) / 2;
  // the controller's belief uses the model's radius: a wheel off its specification is an
  // error odometry cannot see
  // heading: from the gyro (the TurtleBot3's fusion) or from the encoders alone
  const double w = noise_.localization == Localization::encoders ? def_.wheel_radius * (right - left) / def_.track
                                                                 : turn_rate();
  // midpoint rule: move along the heading halfway through the step
  const double mid = odometry_.heading + w * dt / 2;
  odometry_.x += v * dt * std::cos(mid);
  odometry_.y += v * dt * std::sin(mid);
  odometry_.heading = wrap_angle(odometry_.heading + w * dt);
}

void DiffDriveRobot::rest() {
  set_wheel_speeds(0, 0);
  for (btRigidBody* b : {chassis_.get(), wheels_[0].get(), wheels_[1].get()}) {
    b->setLinearVelocity(btVector3(0, 0, 0));
    b->setAngularVelocity(btVector3(0, 0, 0));
    b->forceActivationState(ISLAND_SLEEPING);
  }
  resting_ = true;
}

void DiffDriveRobot::wake() {
  if (!resting_) return;
  for (btRigidBody* b : {chassis_.get(), wheels_[0].get(), wheels_[1].get()}) b->forceActivationState(DISABLE_DEACTIVATION);
  resting_ = false;
}

void DiffDriveRobot::set_wheel_speeds(double left, double right) {
  // rolling forward (+x) turns a wheel about +y, but Bullet's hinge motor drives the chassis
  // (body A) relative to the wheel (body B): measured, a positive target rolls backwards,
  // so the target is the negated wheel speed (tested: DiffDrive.PositiveWheelSpeedsDriveForward)
  const double limit = max_wheel_speed_;
  const double impulse = def_.max_wheel_torque * kStep;
  if (noise_.wheel_noise > 0.0) {
    left *= 1.0 + uniform_spread(noise_rng_, noise_.wheel_noise);
    right *= 1.0 + uniform_spread(noise_rng_, noise_.wheel_noise);
  }
  hinges_[0]->enableAngularMotor(true, btScalar(-std::clamp(left, -limit, limit)), btScalar(impulse));
  hinges_[1]->enableAngularMotor(true, btScalar(-std::clamp(right, -limit, limit)), btScalar(impulse));
}

void DiffDriveRobot::drive(double speed, double turn_rate) {
  speed = std::clamp(speed, -def_.max_speed, def_.max_speed);
  turn_rate = std::clamp(turn_rate, -def_.max_turn_rate, def_.max_turn_rate);
  const double half = def_.track / 2;
  set_wheel_speeds((speed - turn_rate * half) / def_.wheel_radius, (speed + turn_rate * half) / def_.wheel_radius);
}

btTransform DiffDriveRobot::axle_frame(Pose at) const {
  // the axle's midpoint at the chassis centre's height, facing the heading
  btTransform t;
  t.setIdentity();
  t.setOrigin(v3(at.x, at.y, chassis_z()));
  t.setRotation(btQuaternion(btVector3(0, 0, 1), btScalar(at.heading)));
  return t;
}

Pose DiffDriveRobot::pose() const {
  const btTransform t = shifted(chassis_->getWorldTransform(), kMassBehindAxle, 0, 0);
  const btVector3 forward = t.getBasis() * btVector3(1, 0, 0);
  return {t.getOrigin().x(), t.getOrigin().y(), std::atan2(double(forward.y()), double(forward.x()))};
}

double DiffDriveRobot::speed() const {
  const btVector3 v = chassis_->getLinearVelocity();
  return std::hypot(double(v.x()), double(v.y()));
}

double DiffDriveRobot::turn_rate() const { return chassis_->getAngularVelocity().z(); }

namespace {
bool finite(const btVector3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }
std::string text(const btVector3& v) {
  std::string t = "(";
  t += number_text(v.x());
  t += ", ";
  t += number_text(v.y());
  t += ", ";
  t += number_text(v.z());
  t += ")";
  return t;
}
}  // namespace

std::string DiffDriveRobot::non_finite_state() const {
  // every body of the robot: a NaN in a wheel reaches the chassis through the hinge a step later
  const btRigidBody* bodies[3] = {chassis_.get(), wheels_[0].get(), wheels_[1].get()};
  const char* names[3] = {"chassis", "left wheel", "right wheel"};
  for (int b = 0; b < 3; ++b) {
    const btTransform& t = bodies[b]->getWorldTransform();
    const btMatrix3x3& r = t.getBasis();  // the basis itself: a quaternion read from a NaN basis may look finite
    const btVector3 v = bodies[b]->getLinearVelocity(), w = bodies[b]->getAngularVelocity();
    std::string m = names[b];
    if (!finite(t.getOrigin()) || !finite(r[0]) || !finite(r[1]) || !finite(r[2])) {
      m += " pose: position ";
      m += text(t.getOrigin());
      m += ", heading ";
      m += number_text(pose().heading);
      return m;
    }
    if (!finite(v) || !finite(w)) {
      m += " velocity: linear ";
      m += text(v);
      m += " m/s, angular ";
      m += text(w);
      m += " rad/s";
      return m;
    }
  }
  return {};
}

std::string DiffDriveRobot::implausible_state(double lo, double hi, double top_speed) const {
  const btVector3 at = chassis_->getWorldTransform().getOrigin();
  if (!(at.x() >= lo && at.x() <= hi && at.y() >= lo && at.y() <= hi))
    return "chassis position " + text(at) + " is outside the arena [" + number_text(lo) + ", " + number_text(hi) + "]²";
  if (speed() > top_speed)
    return "chassis speed " + number_text(speed()) + " m/s is above the " + number_text(top_speed) + " m/s a robot of this model can reach";
  return {};
}

double DiffDriveRobot::noisy_top_speed() const {
  // a uniform draw of standard deviation s reaches s * sqrt(3)
  const double root3 = std::sqrt(3.0);
  return def_.max_speed * (1.0 + root3 * noise_.wheel_noise) * (1.0 + root3 * noise_.wheel_radius_error);
}

void DiffDriveRobot::wheel_speeds(double& left, double& right) const {
  // the axle in world coordinates is the chassis' local +y; a wheel rolling forward spins
  // about +y relative to the chassis
  const btVector3 axle = chassis_->getWorldTransform().getBasis() * btVector3(0, 1, 0);
  const btVector3 base = chassis_->getAngularVelocity();
  left = (wheels_[0]->getAngularVelocity() - base).dot(axle);
  right = (wheels_[1]->getAngularVelocity() - base).dot(axle);
}

double DiffDriveRobot::axle_z() const { return def_.wheel_radius - (def_.clearance + def_.chassis_height / 2); }

double DiffDriveRobot::chassis_z() const {
  // the larger wheel stands on the floor and lifts the chassis by its extra radius
  const double lift = std::max(0.0, std::max(wheel_radius_[0], wheel_radius_[1]) - def_.wheel_radius);
  return def_.clearance + def_.chassis_height / 2 + lift;
}

bool DiffDriveRobot::owns(const void* body) const {
  return body == chassis_.get() || body == wheels_[0].get() || body == wheels_[1].get();
}

void DiffDriveRobot::teleport(Pose at) {
  wake();  // it settles onto the floor where it is put
  const btTransform t = axle_frame(at), body = shifted(t, -kMassBehindAxle, 0, 0);
  chassis_->setWorldTransform(body);
  chassis_->getMotionState()->setWorldTransform(body);
  for (int side = 0; side < 2; ++side) {
    const double offset = (side == 0 ? 1.0 : -1.0) * def_.track / 2;
    const btTransform w = t * btTransform(btQuaternion::getIdentity(), v3(0, offset, axle_z()));
    wheels_[side]->setWorldTransform(w);
    wheels_[side]->getMotionState()->setWorldTransform(w);
  }
  for (btRigidBody* b : {chassis_.get(), wheels_[0].get(), wheels_[1].get()}) {
    b->setLinearVelocity(btVector3(0, 0, 0));
    b->setAngularVelocity(btVector3(0, 0, 0));
    b->clearForces();
  }
  set_wheel_speeds(0, 0);
  odometry_ = at;
  if (noise_.wheel_slip > 0.0) {
    // friction variation: each wheel's grip drawn anew, never below a tenth of the model's
    for (auto& wheel : wheels_) {
      const double scale = std::max(0.1, 1.0 + uniform_spread(noise_rng_, noise_.wheel_slip));
      wheel->setFriction(btScalar(def_.wheel_friction * scale));
    }
  }
}

}  // namespace swarmnav::physics
