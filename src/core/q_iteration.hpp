// model-based Q-iteration for the deterministic cell world (thesis Algorithm 3.2)
#pragma once

#include <vector>

#include "core/grid_model.hpp"

namespace swarmnav {

struct QIterationResult {
  std::vector<double> q;  // [cell * 4 + action], the goal cell is terminal (all zero)
  int iterations = 0;     // sweeps until no entry changed by more than the tolerance
  bool converged = false;
};

// Q_{k+1}(s,a) = rho(s,a) + gamma * max_a' Q_k(f(s,a), a'), with the moving obstacles
// frozen at their start cells and the goal at `goal_cell`; gamma in [0, 1)
QIterationResult q_iteration(const GridModel& model, int goal_cell, double gamma, double tolerance = 1e-12,
                             int max_iterations = 1'000'000);

}  // namespace swarmnav
