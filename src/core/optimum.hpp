// the optimal makespan a greedy policy is compared with (DESIGN §3 "Measures"): BFS with the
// moving obstacles frozen at their start cells, one entry per goal cell
#pragma once

#include <cstdint>
#include <vector>

#include "core/grid_model.hpp"

namespace swarmnav {

struct GoalOptimum {
  int goal = 0;             // cell index
  int length = 0;           // optimal makespan (a lower bound with agents_block or moving obstacles)
  std::uint64_t paths = 0;  // shortest paths from the start cell (saturating)
};

std::vector<GoalOptimum> optimal_makespans(const GridModel& model, int agents);

// the mean over goal cells: the `optimal_length` of summaries
double mean_length(const std::vector<GoalOptimum>& optima);

}  // namespace swarmnav
