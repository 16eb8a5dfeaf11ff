#include "core/optimum.hpp"

#include <algorithm>

#include "core/shortest_path.hpp"

namespace swarmnav {

std::vector<GoalOptimum> optimal_makespans(const GridModel& model, int agents) {
  BlockMask blocked = model.fixed_blocked;
  for (int c : model.mover_starts) blocked[c] = 1;
  const std::vector<int> starts = model.start_cells(agents);
  std::vector<GoalOptimum> optima;
  for (int goal : model.goal_cells) {
    GoalOptimum o{goal, 0, 0};
    // the makespan is at least the longest of the agents' own shortest paths
    for (int s : starts) {
      const ShortestPaths p = shortest_paths(model.grid, blocked, model.grid.cell(s), model.grid.cell(goal));
      o.length = std::max(o.length, p.length);
      if (s == model.start) o.paths = p.count;
    }
    optima.push_back(o);
  }
  return optima;
}

double mean_length(const std::vector<GoalOptimum>& optima) {
  if (optima.empty()) return 0.0;
  double sum = 0.0;
  for (const auto& o : optima) sum += o.length;
  return sum / static_cast<double>(optima.size());
}

}  // namespace swarmnav
