#include "core/optimum.hpp"

#include <algorithm>

#include "core/shortest_path.hpp"

namespace swarmnav {

std::vector<GoalOptimum> optimal_makespans(const GridModel& model, int agents) {
  BlockMask blocked = model.fixed_blocked;
  for (int c : model.mover_starts) blocked[c] = 1;
  if (model.own_goals()) {
    // every agent to its own goal: the makespan is at least the longest of their own paths
    GoalOptimum o{model.goal_cells.front(), 0, 0};
    for (std::size_t i = 0; i < model.agent_starts.size(); ++i) {
      const ShortestPaths p = shortest_paths(model.grid, blocked, model.grid.cell(model.agent_starts[i]),
                                             model.grid.cell(model.agent_goals[i]));
      o.length = std::max(o.length, p.length);
      if (i == 0) o.paths = p.count;
    }
    return {o};
  }
  std::vector<int> starts = model.start_cells(agents);
  std::sort(starts.begin(), starts.end());
  starts.erase(std::unique(starts.begin(), starts.end()), starts.end());
  std::vector<GoalOptimum> optima;
  for (int goal : model.goal_cells) optima.push_back({goal, 0, 0});
  // one sweep per distinct start cell; the makespan is at least the longest of the agents'
  // own shortest paths
  for (int s : starts) {
    const ShortestPathTree tree = shortest_path_tree(model.grid, blocked, model.grid.cell(s));
    for (GoalOptimum& o : optima) {
      const ShortestPaths p = tree.to(o.goal);
      o.length = std::max(o.length, p.length);
      if (s == model.start) o.paths = p.count;
    }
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
