// the sweep loop shared by the deterministic (thesis Algorithm 3.2) and the stochastic
// (Algorithm 3.3) Q-iteration: only the backup of one (state, action) entry differs
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/cell.hpp"

namespace swarmnav {

struct QIterationResult {
  std::vector<double> q;  // [cell * 4 + action], the goal cell is terminal (all zero)
  int iterations = 0;     // sweeps until no entry changed by more than the tolerance
  bool converged = false;
};

// Q_{k+1}(s,a) = backup(s * 4 + a, V_k) for every state with skip[s] == 0, where
// V_k(s) = max_a Q_k(s,a) and V_k(goal) = 0; skipped states keep Q = 0
template <class Backup>
QIterationResult bellman_sweeps(int states, int goal_cell, const std::vector<std::uint8_t>& skip, double tolerance,
                                int max_iterations, Backup&& backup) {
  QIterationResult result;
  const std::size_t entries = static_cast<std::size_t>(states) * kActionCount;
  std::vector<double> q(entries, 0.0), next_q(entries, 0.0);
  std::vector<double> value(states, 0.0);  // max_a Q_k(s, a); zero at the terminal goal
  while (result.iterations < max_iterations) {
    for (int s = 0; s < states; ++s) {
      const double* row = &q[static_cast<std::size_t>(s) * kActionCount];
      value[s] = s == goal_cell ? 0.0 : *std::max_element(row, row + kActionCount);
    }
    double change = 0.0;
    for (int s = 0; s < states; ++s) {
      if (s == goal_cell || skip[s]) continue;
      for (int a = 0; a < kActionCount; ++a) {
        const std::size_t k = static_cast<std::size_t>(s) * kActionCount + a;
        next_q[k] = backup(k, value);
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
