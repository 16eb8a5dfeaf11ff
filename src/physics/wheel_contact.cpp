#include "physics/wheel_contact.hpp"

#include <algorithm>
#include <cmath>

namespace swarmnav::physics {

namespace {
constexpr double kGravity = 9.81;
// Gauss–Seidel sweeps over the eight rows, until a sweep changes no impulse by more than
// kSettled (N s; a millionth of a wheel's grip in one step) or kMaxSweeps have run
constexpr int kMaxSweeps = 16;
constexpr double kSettled = 1e-9;

// an impulse accumulated over the sweeps, kept within [-bound, bound]; returns this sweep's part
double accumulate(double& total, double wanted, double bound) {
  const double before = total;
  total = std::clamp(total + wanted, -bound, bound);
  return total - before;
}
// the part `wanted` would add to `total` within [-bound, bound], without adding it
double accumulate_preview(double total, double wanted, double bound) { return std::clamp(total + wanted, -bound, bound) - total; }
}  // namespace

WheelContact::WheelContact(const WheelGeometry& g) : g_(g) {
  // moments about the axle: the caster carries the weight's lever behind it
  const double weight = g.mass * kGravity;
  const double caster_lever = g.axle_ahead + g.caster_behind;
  caster_load_ = caster_lever > 0.0 ? weight * g.axle_ahead / caster_lever : 0.0;
  wheel_load_ = (weight - caster_load_) / 2;
  const double inv_m = 1.0 / g.mass, inv_i = 1.0 / g.yaw_inertia;
  const double a = g.axle_ahead, c = g.caster_behind, y = g.half_track;
  for (int s = 0; s < 2; ++s) along_mass_[s] = 1.0 / (inv_m + y * y * inv_i + g.radius[s] * g.radius[s] / g.wheel_inertia[s]);
  held_along_mass_ = 1.0 / (inv_m + y * y * inv_i);
  across_mass_ = 1.0 / (inv_m + a * a * inv_i);
  caster_along_mass_ = g.mass;
  caster_across_mass_ = 1.0 / (inv_m + c * c * inv_i);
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
  const double grip[2] = {g_.wheel_friction * friction_scale_[0] * wheel_load_ * dt,
                          g_.wheel_friction * friction_scale_[1] * wheel_load_ * dt};
  for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
    double largest = 0.0;  // the largest impulse this sweep applied
    const auto applied = [&largest](double p) {
      largest = std::max(largest, std::abs(p));
      return p;
    };
    for (int s = 0; s < 2; ++s) {
      const double y = s == 0 ? g_.half_track : -g_.half_track;  // left is +y in the body frame
      const double r = g_.radius[s], j = g_.wheel_inertia[s];
      // a wheel's motor and grip together, as one block: solved one after the other, the light
      // wheel would take nearly all of each impulse and the pair would converge over hundreds
      // of sweeps. The motor holds the wheel at its target while its torque allows; then the
      // floor meets a rim of known speed and pushes the body alone
      const double held = accumulate_preview(along[s], -(v.forward - v.turn * y - target_[s] * r) * held_along_mass_, grip[s]);
      const double needed = (target_[s] - omega_[s]) * j + held * r;  // spin up and hold against the floor
      double p = 0.0;
      if (std::abs(motor[s] + needed) <= motor_bound) {
        motor[s] += applied(needed);
        along[s] += applied(held);
        omega_[s] = target_[s];
        p = held;
      } else {
        // the torque limit binds: the motor gives what it can, the wheel spins free against the floor
        omega_[s] += applied(accumulate(motor[s], needed, motor_bound)) / j;
        const double slip = v.forward - v.turn * y - omega_[s] * r;
        p = applied(accumulate(along[s], -slip * along_mass_[s], grip[s]));
        omega_[s] -= p * r / j;
      }
      // the floor's push forward on the body is a push backward on the rim
      v.forward += p * inv_m;
      v.turn -= p * y * inv_i;
      // across: the wheel does not skid sideways
      const double q = applied(accumulate(across[s], -(v.lateral + v.turn * a) * across_mass_, grip[s]));
      v.lateral += q * inv_m;
      v.turn += q * a * inv_i;
    }
    // the caster slides where it is pushed, against its small friction
    const double p = applied(accumulate(caster_along, -v.forward * caster_along_mass_, caster_bound));
    v.forward += p * inv_m;
    const double q = applied(accumulate(caster_across, -(v.lateral - v.turn * c) * caster_across_mass_, caster_bound));
    v.lateral += q * inv_m;
    v.turn -= q * c * inv_i;
    if (largest < kSettled) break;
  }
  return v;
}

}  // namespace swarmnav::physics
