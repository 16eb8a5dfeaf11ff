// model-based Q-iteration for the deterministic cell world (thesis Algorithm 3.2); the
// stochastic form (Algorithm 3.3) is in core/transition_model.hpp
#pragma once

#include <vector>

#include "core/bellman_sweep.hpp"
#include "core/grid_model.hpp"

namespace swarmnav {

// Q_{k+1}(s,a) = rho(s,a) + gamma * max_a' Q_k(f(s,a), a'), with the moving obstacles
// frozen at their start cells and the goal at `goal_cell`; gamma in [0, 1)
QIterationResult q_iteration(const GridModel& model, int goal_cell, double gamma, double tolerance = 1e-12,
                             int max_iterations = 1'000'000);

}  // namespace swarmnav
