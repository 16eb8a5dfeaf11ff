#include "core/optimum.hpp"

#include <algorithm>

#include "core/shortest_path.hpp"

namespace swarmnav {

int joint_makespan(const GridModel& model, const int starts[2], const int goals[2]) {
  // states (p0, p1); an arrived agent is at index S ("gone"); moving obstacles are frozen
  const int S = model.state_count(), gone = S;
  std::vector<std::uint8_t> blocked = model.fixed_blocked;
  for (int c : model.mover_starts) blocked[c] = 1;
  auto index = [&](int p0, int p1) { return static_cast<std::size_t>(p0) * (S + 1) + p1; };
  std::vector<int> dist(static_cast<std::size_t>(S + 1) * (S + 1), kUnreachable);
  std::vector<std::pair<int, int>> queue{{starts[0], starts[1]}};
  dist[index(starts[0], starts[1])] = 0;
  // one agent's move: a wall, an obstacle or a cell the other holds refuses it
  auto move = [&](int p, Action a, int other, int goal) {
    if (p == gone) return gone;
    const int t = model.next[p * kActionCount + static_cast<int>(a)];
    if (t == kNoCell || blocked[t] || t == other) return p;
    return t == goal ? gone : t;
  };
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const auto [p0, p1] = queue[head];
    const int d = dist[index(p0, p1)];
    if (p0 == gone && p1 == gone) return d;
    for (Action a0 : kActions) {
      const int n0 = move(p0, a0, p1, goals[0]);  // agent 0 first, against agent 1's cell
      for (Action a1 : kActions) {
        const int n1 = move(p1, a1, n0, goals[1]);  // then agent 1, against agent 0's new cell
        int& seen = dist[index(n0, n1)];
        if (seen != kUnreachable) continue;
        seen = d + 1;
        queue.push_back({n0, n1});
      }
    }
  }
  return kUnreachable;
}

std::vector<GoalOptimum> optimal_makespans(const GridModel& model, int agents, bool movers_free) {
  BlockMask blocked = model.fixed_blocked;
  if (!movers_free)
    for (int c : model.mover_starts) blocked[c] = 1;
  // the joint BFS blocks the obstacles' start cells: not for the free figure
  const bool joint = !movers_free && model.agents_block && agents == 2 && model.state_count() <= kJointBfsCells;
  if (model.own_goals()) {
    // every agent to its own goal: the makespan is at least the longest of their own paths
    GoalOptimum o{model.goal_cells.front(), 0, !model.agents_block || agents == 1, 0};
    for (std::size_t i = 0; i < model.agent_starts.size(); ++i) {
      const ShortestPaths p = shortest_paths(model.grid, blocked, model.grid.cell(model.agent_starts[i]),
                                             model.grid.cell(model.agent_goals[i]));
      o.length = std::max(o.length, p.length);
      if (i == 0) o.paths = p.count;
    }
    if (joint) {
      o.length = joint_makespan(model, model.agent_starts.data(), model.agent_goals.data());
      o.exact = true;
    }
    return {o};
  }
  std::vector<int> starts = model.start_cells(agents);
  std::sort(starts.begin(), starts.end());
  starts.erase(std::unique(starts.begin(), starts.end()), starts.end());
  std::vector<GoalOptimum> optima;
  for (int goal : model.goal_cells) optima.push_back({goal, 0, !model.agents_block || agents == 1, 0});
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
  if (joint) {
    const std::vector<int> cells = model.start_cells(2);
    for (GoalOptimum& o : optima) {
      const int goals[2] = {o.goal, o.goal};
      o.length = joint_makespan(model, cells.data(), goals);
      o.exact = true;
    }
  }
  if (movers_free && model.has_movers())
    for (GoalOptimum& o : optima) o.exact = false;  // a bound of walks among moving obstacles
  return optima;
}

double mean_length(const std::vector<GoalOptimum>& optima) {
  if (optima.empty()) return 0.0;
  double sum = 0.0;
  for (const auto& o : optima) sum += o.length;
  return sum / static_cast<double>(optima.size());
}

}  // namespace swarmnav
