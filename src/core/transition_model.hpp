// TransitionModel: an empirical P(s'|s,a) of the cell world, as measured by executing every
// (cell, action) pair with the robots (`swarmnav calibrate`), and the stochastic Q-iteration
// that solves it (thesis Algorithm 3.3). Plain data: io reads and writes it, ModelEnv steps it.
#pragma once

#include <cstdint>
#include <vector>

#include "core/bellman_sweep.hpp"
#include "core/cell.hpp"
#include "core/grid_model.hpp"

namespace swarmnav {

// one possible result of an action
struct Outcome {
  int cell = 0;              // the next state s'
  double probability = 0.0;  // P(s'|s,a)
  double reward = 0.0;       // the mean reward r(s,a,s') of the samples that ended in s'
};

// the most executions a pair's outcomes may come from (what a model file holds readably)
inline constexpr int kMaxCalibrationSamples = 100'000;

// the measured outcomes of one (cell, action) pair
struct PairModel {
  int samples = 0;                // how many executions the outcomes come from
  std::vector<Outcome> outcomes;  // sorted by cell; empty: not a state (an obstacle or the goal)
};

struct TransitionModel {
  Grid grid;
  int goal = 0;                  // the terminal cell
  int samples = 0;               // executions per pair asked for (M)
  std::vector<PairModel> pairs;  // [cell * 4 + action]

  const PairModel& at(int cell, Action a) const {
    return pairs[static_cast<std::size_t>(cell) * kActionCount + static_cast<int>(a)];
  }
  PairModel& at(int cell, Action a) {
    return pairs[static_cast<std::size_t>(cell) * kActionCount + static_cast<int>(a)];
  }
  // a state of the model: a cell whose pairs have outcomes
  bool modelled(int cell) const { return !at(cell, Action::up).outcomes.empty(); }
};

// an empty model of the grid (no pair measured yet)
TransitionModel empty_model(Grid grid, int goal_cell, int samples);

// the exact cell model as a transition model: every free non-goal cell's pairs have one
// outcome of probability 1 (moving obstacles frozen at their start cells)
TransitionModel deterministic_model(const GridModel& model, int goal_cell);

// samples gathered for one pair -> its outcomes: counts[c] samples ended in cell c with
// rewards summing to reward_sums[c] (both indexed like `cells`, which may repeat no cell)
PairModel pair_from_samples(const std::vector<int>& cells, const std::vector<int>& counts,
                            const std::vector<double>& reward_sums);

// the most likely outcome (ties to the lowest cell); the pair must have outcomes
const Outcome& most_likely(const PairModel& pair);

// the probability a pair gives the cell `cell` (0 if never seen)
double probability_of(const PairModel& pair, int cell);

// how the model compares with the cell model: over the modelled pairs, the share that are
// deterministic (the cell model's prediction with probability 1) and the mean probability of
// the prediction (a collision's prediction is the cell itself)
struct Agreement {
  int pairs = 0;
  double deterministic_fraction = 0.0;
  double mean_agreement = 0.0;
};
Agreement agreement(const TransitionModel& measured, const GridModel& model);

// thesis Algorithm 3.3: Q_{k+1}(s,a) = sum_s' P(s'|s,a) [r(s,a,s') + gamma max_a' Q_k(s',a')],
// the goal terminal (V = 0), cells without outcomes not states (Q = 0); gamma in [0, 1)
QIterationResult stochastic_q_iteration(const TransitionModel& model, double gamma, double tolerance = 1e-12,
                                        int max_iterations = 1'000'000);

// max_a Q(cell, a) of a solved model
double state_value(const QIterationResult& solved, int cell);

}  // namespace swarmnav
