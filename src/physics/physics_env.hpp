// PhysicsEnv: the cell world executed by differential-drive robots, with GridEnv's step
// contract (README, "Physics"). All robots run their primitives at once; the state each learner gets
// is the discretizer's reading of its robot's real pose; a contact with a wall or an obstacle
// during a primitive is the collision (-100) and the robot drives back to its slot in the cell
// it left. Obstacles and a moving goal follow the cell model (a GridEnv kept in sync).
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "core/stop.hpp"
#include "core/grid_env.hpp"
#include "core/shadowed_env.hpp"
#include "core/robot_def.hpp"
#include "physics/arena.hpp"
#include "physics/diff_drive.hpp"
#include "physics/primitive.hpp"

namespace swarmnav::physics {

struct PhysicsStats {
  std::int64_t primitives = 0;
  std::int64_t collisions = 0;      // robot against wall or obstacle
  std::int64_t robot_contacts = 0;  // physics steps with a robot touching another (not penalised)
  std::int64_t timeouts = 0;
  std::int64_t physics_steps = 0;
  std::int64_t agreements = 0;      // primitives whose discretized outcome is the cell model's
  double position_error_sum = 0.0, position_error_max = 0.0;  // m, at the end of each primitive
  double heading_error_sum = 0.0, heading_error_max = 0.0;    // rad
};

// one robot's pose at the end of a primitive (the trace of a run, when recorded)
struct TracePoint {
  int agent = 0;
  int step = 0;       // env step, from 1
  double time = 0.0;  // simulated seconds
  Pose pose;
};

// the slot of robot i of n in a cell: a ceil(sqrt(n))^2 lattice, its centre for a lone robot
struct Slot {
  double dx, dy;  // offset from the cell centre, metres
};
Slot slot_of(int robot, int robots, double cell_size);
// the side of a slot square, for the size check of README's "Physics"
double slot_side(int robots, double cell_size);

class PhysicsEnv : public ShadowedEnv {
 public:
  PhysicsEnv(const WorldDef& world, const GridModel& model, const RobotDef& robot, int agents, std::uint64_t seed,
             std::uint64_t run, const PrimitiveParams& primitive = {}, const RobotNoise& noise = {});

  void reset();
  void reset_frozen(int goal_cell);
  void step(std::span<const Action> actions, std::span<AgentStep> out);

  // (the cell-model view, exactly as GridEnv's: ShadowedEnv's)

  // the physical view
  Pose pose(int agent) const { return robots_[agent]->pose(); }
  Pose odometry(int agent) const { return robots_[agent]->odometry(); }
  const PhysicsStats& stats() const { return stats_; }
  double sim_time() const { return arena_.time(); }
  Arena& arena() { return arena_; }
  // puts robot `agent` at rest on its slot in `cell`, facing `heading` (calibration: every
  // (cell, action) pair is executed from a chosen start; the cell model follows)
  void place_robot(int agent, int cell, double heading);
  // the cell a pose is in (clamped into the grid)
  int discretize(Pose p) const;
  // record every robot's pose after every step
  void record_trace(bool on) { recording_ = on; }
  const std::vector<TracePoint>& trace() const { return trace_; }
  // set: step() throws Interrupted before its primitive (a physical attempt can take minutes)
  void set_stop(const StopFlag* stop) { stop_ = stop; }

 private:
  Pose slot_pose(int agent, int cell, double heading) const;
  // NumericalError naming the robot and the step if a pose or a velocity is not finite
  void check_robots() const;
  void place_robots_at_start();
  void glide_obstacles();
  // one physics step, and every robot's odometry with it
  void advance();

  const GridModel* model_;
  Arena arena_;
  std::vector<std::unique_ptr<DiffDriveRobot>> robots_;
  std::vector<MotionPrimitive> primitives_;
  Arena::Contacts contacts_;
  PhysicsStats stats_;
  bool recording_ = false;
  std::vector<TracePoint> trace_;
  const StopFlag* stop_ = nullptr;
};

}  // namespace swarmnav::physics
