#include "physics/physics_env.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/numerical_error.hpp"

namespace swarmnav::physics {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kGlideSeconds = 0.5;  // a moving obstacle's glide to its next cell
double heading_of(Action a) {
  switch (a) {
    case Action::up: return kPi / 2;
    case Action::down: return -kPi / 2;
    case Action::left: return kPi;
    case Action::right: return 0.0;
  }
  return 0.0;
}
}  // namespace

double slot_side(int robots, double cell_size) {
  const int k = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(std::max(1, robots)))));
  return cell_size / k;
}

Slot slot_of(int robot, int robots, double cell_size) {
  const int k = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(std::max(1, robots)))));
  const double side = cell_size / k;
  return {((robot % k) + 0.5) * side - cell_size / 2, ((robot / k) + 0.5) * side - cell_size / 2};
}

PhysicsEnv::PhysicsEnv(const WorldDef& world, const GridModel& model, const RobotDef& robot, int agents,
                       std::uint64_t seed, std::uint64_t run, const PrimitiveParams& primitive, const RobotNoise& noise)
    : ShadowedEnv(model, agents, seed, run),
      model_(&model),
      arena_(world, static_cast<unsigned>(splitmix64(seed ^ run))),
      primitives_(agents, MotionPrimitive(primitive)) {
  contacts_.hit.assign(agents, 0);
  contacts_.touched.assign(agents, 0);
  const std::vector<int> starts = model.start_cells(agents);
  for (int i = 0; i < agents; ++i) {
    robots_.push_back(std::make_unique<DiffDriveRobot>(arena_, with_motor_limits(robot, noise), slot_pose(i, starts[i], 0.0),
                                                       i, noise, stream_rng(seed, run, stream::robot(i))));
  }
}

Pose PhysicsEnv::slot_pose(int agent, int cell, double heading) const {
  const Cell c = model_->grid.cell(cell);
  const Slot s = slot_of(agent, agent_count(), arena_.cell_size());
  return {arena_.centre_x(c.x) + s.dx, arena_.centre_y(c.y) + s.dy, heading};
}

int PhysicsEnv::discretize(Pose p) const { return model_->grid.index(cell_at(model_->grid, p.x, p.y, arena_.cell_size())); }

void PhysicsEnv::place_robots_at_start() {
  // a new attempt puts every robot back on its start slot at rest, facing +x (step 0 of a trace)
  for (int i = 0; i < agent_count(); ++i) {
    robots_[i]->teleport(slot_pose(i, shadow_.cell(i), 0.0));
    if (recording_) trace_.push_back({i, 0, arena_.time(), robots_[i]->pose()});
  }
  for (std::size_t j = 0; j < model_->mover_starts.size(); ++j)
    arena_.place_mover(static_cast<int>(j), model_->grid.cell(model_->mover_starts[j]));
}

void PhysicsEnv::place_robot(int agent, int cell, double heading) {
  robots_[agent]->teleport(slot_pose(agent, cell, heading));
  std::vector<int> cells(agent_count());
  std::vector<std::uint8_t> arrived(agent_count(), 0);
  for (int i = 0; i < agent_count(); ++i) {
    cells[i] = i == agent ? cell : shadow_.cell(i);
    arrived[i] = !shadow_.searching(i);
  }
  shadow_.place_agents(cells, arrived);
}

void PhysicsEnv::reset() {
  shadow_.reset();
  place_robots_at_start();
}

void PhysicsEnv::reset_frozen(int goal_cell) {
  shadow_.reset_frozen(goal_cell);
  place_robots_at_start();
}

void PhysicsEnv::step(std::span<const Action> actions, std::span<AgentStep> out) {
  throw_if_stopped(stop_);
  check_robots();  // a robot placed from outside (calibration, a client) is checked too
  const int n = agent_count();
  std::vector<std::uint8_t> active(n, 0), hit(n, 0), done(n, 1);
  std::vector<int> from(n), predicted(n);
  // every searching robot starts its primitive towards its slot in the cell its action names
  // (outside the grid or in an obstacle too: the contact, not the cell model, decides)
  for (int i = 0; i < n; ++i) {
    if (!searching(i)) continue;
    active[i] = 1;
    done[i] = 0;
    from[i] = cell(i);
    predicted[i] = shadow_.predict(i, actions[i]);
    const Cell c = model_->grid.cell(from[i]);
    const Cell to = moved(c, actions[i]);
    const double heading = heading_of(actions[i]);
    const Slot s = slot_of(i, n, arena_.cell_size());
    primitives_[i].start({arena_.centre_x(to.x) + s.dx, arena_.centre_y(to.y) + s.dy, heading}, arena_.time());
    ++stats_.primitives;
  }
  // all primitives run at once, one fixed step at a time, until every one has ended
  while (std::find(done.begin(), done.end(), 0) != done.end()) {
    advance();
    arena_.collect_contacts(contacts_);
    for (int i = 0; i < n; ++i) {
      if (done[i]) continue;
      stats_.robot_contacts += contacts_.touched[i];
      if (contacts_.hit[i] && !hit[i]) {
        // a collision: back to the slot of the cell it left, still facing the same way
        hit[i] = 1;
        ++stats_.collisions;
        primitives_[i].start(slot_pose(i, from[i], primitives_[i].target().heading), arena_.time(), true);
      }
      const PrimitiveStatus status = primitives_[i].update(*robots_[i], arena_.time());
      if (status == PrimitiveStatus::running) continue;
      done[i] = 1;
      stats_.timeouts += status == PrimitiveStatus::timeout;
      // how close the robot ended to the slot it was driving to
      const Pose p = robots_[i]->pose(), t = primitives_[i].target();
      const double dp = std::hypot(p.x - t.x, p.y - t.y), dh = std::abs(wrap_angle(p.heading - t.heading));
      stats_.position_error_sum += dp;
      stats_.heading_error_sum += dh;
      stats_.position_error_max = std::max(stats_.position_error_max, dp);
      stats_.heading_error_max = std::max(stats_.heading_error_max, dh);
    }
  }
  // the learner's state is the discretizer's reading of the real pose
  std::vector<int> cells(n);
  std::vector<std::uint8_t> arrived(n, 0);
  for (int i = 0; i < n; ++i) {
    cells[i] = active[i] ? discretize(robots_[i]->pose()) : cell(i);
    if (!active[i]) continue;
    stats_.agreements += cells[i] == predicted[i];
    AgentStep& o = out[i];
    o.cell = cells[i];
    arrived[i] = !hit[i] && cells[i] == shadow_.goal_of(i);
    o.arrived = arrived[i] != 0;
    o.collided = hit[i] != 0;
    o.reward = o.collided ? model_->rewards.collision : o.arrived ? model_->rewards.goal : model_->rewards.step;
  }
  shadow_.place_agents(cells, arrived);
  shadow_.advance_world();
  glide_obstacles();
  if (recording_)
    for (int i = 0; i < n; ++i) trace_.push_back({i, shadow_.steps(), arena_.time(), robots_[i]->pose()});
}

void PhysicsEnv::advance() {
  throw_if_stopped(stop_);  // one physics step is the longest a signal waits
  arena_.step();
  ++stats_.physics_steps;
  check_robots();
  for (auto& r : robots_) r->integrate_odometry(kStep);
}

void PhysicsEnv::check_robots() const {
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    std::string bad = robots_[i]->non_finite_state();
    // a robot outside the walls by more than a cell, or far faster than its motors drive it,
    // is a numerical failure too: the integration has left physics behind. Twice the top
    // speed, since today's controller overshoots a lowered motor limit by half again
    // (PhysicsEnv.MotorLimitsBoundTheRobotAndSlipIsSeeded: 0.168 m/s under a 0.11 m/s limit);
    // a gliding obstacle may push a robot along at up to twice its own speed
    const double cell = arena_.cell_size(), side = model_->grid.n * cell;
    const double pushed = model_->mover_starts.empty() ? 0.0 : 2.0 * cell / kGlideSeconds;
    if (bad.empty()) bad = robots_[i]->implausible_state(-cell, side + cell, 2.0 * robots_[i]->noisy_top_speed() + pushed);
    if (bad.empty()) continue;
    // the engine's state is garbage from here on: stop, saying which robot and when
    std::string m = "robot ";
    m += std::to_string(i);
    m += ", step ";
    m += std::to_string(shadow_.steps());
    m += " of the attempt (physics step ";
    m += std::to_string(stats_.physics_steps);
    m += "): ";
    m += bad;
    throw NumericalError(m);
  }
}

void PhysicsEnv::glide_obstacles() {
  if (model_->mover_starts.empty()) return;
  const std::vector<int>& now = shadow_.obstacle_cells();
  for (std::size_t j = 0; j < now.size(); ++j) arena_.glide_mover(static_cast<int>(j), model_->grid.cell(now[j]), kGlideSeconds);
  // the robots hold still while the obstacles glide (never onto a robot's cell)
  for (int k = 0; k < static_cast<int>(kGlideSeconds * kStepHz) + 1; ++k) {
    for (auto& r : robots_) r->drive(0, 0);
    advance();
  }
}

}  // namespace swarmnav::physics
