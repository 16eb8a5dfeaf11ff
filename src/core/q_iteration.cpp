#include "core/q_iteration.hpp"

#include <algorithm>
#include <cmath>

namespace swarmnav {

QIterationResult q_iteration(const GridModel& model, int goal_cell, double gamma, double tolerance,
                             int max_iterations) {
  const int n = model.state_count();
  std::vector<std::uint8_t> blocked = model.fixed_blocked;
  for (int c : model.mover_starts) blocked[c] = 1;

  // the deterministic dynamics f and reward rho, tabulated once
  std::vector<int> to(static_cast<std::size_t>(n) * kActionCount);
  std::vector<double> reward(to.size());
  for (int s = 0; s < n; ++s) {
    for (int a = 0; a < kActionCount; ++a) {
      const int k = s * kActionCount + a;
      const int t = model.next[k];
      if (t == kNoCell || blocked[t]) {
        to[k] = s;
        reward[k] = model.rewards.collision;
      } else {
        to[k] = t;
        reward[k] = t == goal_cell ? model.rewards.goal : model.rewards.step;
      }
    }
  }

  QIterationResult result;
  std::vector<double> q(to.size(), 0.0), next_q(to.size(), 0.0);
  std::vector<double> value(n, 0.0);  // max_a Q_k(s, a); zero at the terminal goal
  while (result.iterations < max_iterations) {
    for (int s = 0; s < n; ++s) {
      const double* row = &q[s * kActionCount];
      value[s] = s == goal_cell ? 0.0 : *std::max_element(row, row + kActionCount);
    }
    double change = 0.0;
    for (int s = 0; s < n; ++s) {
      if (s == goal_cell || blocked[s]) continue;
      for (int a = 0; a < kActionCount; ++a) {
        const int k = s * kActionCount + a;
        const double bootstrap = to[k] == goal_cell ? 0.0 : value[to[k]];
        next_q[k] = reward[k] + gamma * bootstrap;
        change = std::max(change, std::abs(next_q[k] - q[k]));
      }
    }
    q.swap(next_q);
    ++result.iterations;
    if (change <= tolerance) {
      result.converged = true;
      break;
    }
  }
  result.q = std::move(q);
  return result;
}

}  // namespace swarmnav
