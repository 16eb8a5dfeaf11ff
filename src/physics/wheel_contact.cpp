#include "physics/wheel_contact.hpp"

#include <algorithm>

namespace swarmnav::physics {

namespace {
constexpr double kGravity = 9.81;
// Gauss–Seidel sweeps over the eight rows: the motor and grip rows of a wheel converge in
// three (a wheel is light against the body), the rest is margin
constexpr int kSweeps = 8;

// an impulse accumulated over the sweeps, kept within [-bound, bound]; returns this sweep's part
double accumulate(double& total, double wanted, double bound) {
  const double before = total;
  total = std::clamp(total + wanted, -bound, bound);
  return total - before;
}
}  // namespace

WheelContact::WheelContact(const WheelGeometry& g) : g_(g) {
  // moments about the axle: the caster carries the weight's lever behind it
  const double weight = g.mass * kGravity;
  const double caster_lever = g.axle_ahead + g.caster_behind;
  caster_load_ = caster_lever > 0.0 ? weight * g.axle_ahead / caster_lever : 0.0;
  wheel_load_ = (weight - caster_load_) / 2;
}

void WheelContact::set_targets(double left, double right) {
  target_[0] = left;
  target_[1] = right;
}

void WheelContact::stop() {
  omega_[0] = omega_[1] = 0.0;
  target_[0] = target_[1] = 0.0;
}

PlanarVelocity WheelContact::solve(PlanarVelocity v, double dt) {
  const double inv_m = 1.0 / g_.mass, inv_i = 1.0 / g_.yaw_inertia;
  const double a = g_.axle_ahead, c = g_.caster_behind;
  double motor[2] = {0, 0}, along[2] = {0, 0}, across[2] = {0, 0}, caster_along = 0, caster_across = 0;
  const double motor_bound = g_.max_torque * dt;
  const double caster_bound = g_.caster_friction * caster_load_ * dt;
  for (int sweep = 0; sweep < kSweeps; ++sweep) {
    for (int s = 0; s < 2; ++s) {
      // the motor: the wheel towards its target, against the wheel's inertia alone
      const double j = g_.wheel_inertia[s];
      omega_[s] += accumulate(motor[s], (target_[s] - omega_[s]) * j, motor_bound) / j;
    }
    for (int s = 0; s < 2; ++s) {
      const double y = s == 0 ? g_.half_track : -g_.half_track;  // left is +y in the body frame
      const double r = g_.radius[s], j = g_.wheel_inertia[s];
      const double grip = g_.wheel_friction * friction_scale_[s] * wheel_load_ * dt;
      // along: the contact point's speed against the rim's; the floor's push forward on the
      // body is a push backward on the rim
      const double slip = v.forward - v.turn * y - omega_[s] * r;
      const double p = accumulate(along[s], -slip / (inv_m + y * y * inv_i + r * r / j), grip);
      v.forward += p * inv_m;
      v.turn -= p * y * inv_i;
      omega_[s] -= p * r / j;
      // across: the wheel does not skid sideways
      const double skid = v.lateral + v.turn * a;
      const double q = accumulate(across[s], -skid / (inv_m + a * a * inv_i), grip);
      v.lateral += q * inv_m;
      v.turn += q * a * inv_i;
    }
    // the caster slides where it is pushed, against its small friction
    const double p = accumulate(caster_along, -v.forward / inv_m, caster_bound);
    v.forward += p * inv_m;
    const double skid = v.lateral - v.turn * c;
    const double q = accumulate(caster_across, -skid / (inv_m + c * c * inv_i), caster_bound);
    v.lateral += q * inv_m;
    v.turn -= q * c * inv_i;
  }
  return v;
}

}  // namespace swarmnav::physics
