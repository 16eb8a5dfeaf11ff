// the cell-model view of an env that moves its agents by other means and keeps a GridEnv in
// sync with them (ModelEnv draws their cells, PhysicsEnv reads them off the robots): the
// shadow holds the obstacles, the goal and who has arrived, and answers GridEnv's accessors
#pragma once

#include <cstdint>
#include <vector>

#include "core/grid_env.hpp"

namespace swarmnav {

class ShadowedEnv {
 public:
  int agent_count() const { return shadow_.agent_count(); }
  int state_count() const { return shadow_.state_count(); }
  int cell(int agent) const { return shadow_.cell(agent); }
  bool searching(int agent) const { return shadow_.searching(agent); }
  int searching_count() const { return shadow_.searching_count(); }
  int goal() const { return shadow_.goal(); }
  int goal_of(int agent) const { return shadow_.goal_of(agent); }
  int steps() const { return shadow_.steps(); }
  const std::vector<int>& obstacle_cells() const { return shadow_.obstacle_cells(); }
  const GridModel& model() const { return shadow_.model(); }

 protected:
  // the shadow is GridEnv's env of run `run` of an experiment seeded with `seed`
  ShadowedEnv(const GridModel& model, int agents, std::uint64_t seed, std::uint64_t run)
      : shadow_(model, agents, seed, run) {}

  GridEnv shadow_;
};

}  // namespace swarmnav
