// CohesionMeter: cohesion (DESIGN §3), the mean pairwise Manhattan distance of the agents
// still searching, summed over the steps on which two or more of them search
#pragma once

#include <cstdint>
#include <cstdlib>
#include <vector>

#include "core/cell.hpp"

namespace swarmnav {

class CohesionMeter {
 public:
  CohesionMeter(const Grid& grid, int agents) : x_(agents), y_(agents) {
    // every cell's coordinates, once: no division in the step loop
    for (int c = 0; c < grid.cell_count(); ++c) {
      cell_x_.push_back(grid.cell(c).x);
      cell_y_.push_back(grid.cell(c).y);
    }
  }

  // one step of an env with GridEnv's agent_count(), cell(i) and searching(i)
  template <class Env>
  void add(const Env& env) {
    int m = 0;
    for (int i = 0; i < env.agent_count(); ++i) {
      x_[m] = cell_x_[env.cell(i)];  // written always, kept only for a searching agent
      y_[m] = cell_y_[env.cell(i)];
      m += env.searching(i);
    }
    if (m < 2) return;
    long long distance = 0;
    for (int i = 0; i < m; ++i)
      for (int j = i + 1; j < m; ++j) distance += std::abs(x_[i] - x_[j]) + std::abs(y_[i] - y_[j]);
    sum_ += static_cast<double>(distance) / (m * (m - 1) / 2);
    ++steps_;
  }

  double sum() const { return sum_; }
  std::int64_t steps() const { return steps_; }

 private:
  std::vector<int> cell_x_, cell_y_;  // of every cell
  std::vector<int> x_, y_;            // of the agents searching, this step
  double sum_ = 0.0;
  std::int64_t steps_ = 0;
};

}  // namespace swarmnav
