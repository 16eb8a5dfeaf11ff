// metrics over the runs of one algorithm (DESIGN §3 "Measures")
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "learn/bootstrap.hpp"
#include "learn/run_log.hpp"

namespace swarmnav {

// steps to reach the goal at one attempt, over runs (std is the sample deviation, n - 1)
struct CurvePoint {
  double mean = 0.0;
  double std = 0.0;
  int min = 0;
  int max = 0;
};

inline constexpr int kConvergedWindow = 100;  // converged length: mean of the last 100 attempts
inline constexpr int kSettleWindow = 50;      // attempts_to_converge: 50-attempt moving average

// the greedy evaluation towards one goal cell, over runs
struct GoalGreedy {
  double length_mean = 0.0;       // a policy that never arrives counts as the cap
  double optimal_fraction = 0.0;  // runs whose greedy makespan there is optimal
};

// 95 % bootstrap intervals over runs of a summary's figures (none with fewer than two runs)
struct SummaryIntervals {
  std::optional<Interval> converged_length, greedy_success, greedy_length, optimal_fraction, greedy_length_mean;
};

struct AlgorithmSummary {
  std::string name;
  double greedy_length_mean = 0.0;  // over runs and goal cells; a policy that never arrives counts as the cap
  double optimal_fraction = 0.0;    // (run, goal cell) pairs whose greedy makespan is optimal
  double greedy_success = 0.0;      // (run, goal cell) pairs whose greedy walk arrives within max_steps
  std::optional<double> greedy_length;  // the mean greedy makespan over the pairs that arrive (none if none does)
  // one agent on its cell: the loops of the walks that never arrive (how many, the share lying
  // wholly in the goal cells, their mean length)
  std::int64_t loops = 0;
  double loops_in_band = 0.0;
  double loop_length = 0.0;
  std::vector<GoalGreedy> per_goal; // one per goal cell, in the order of RunLog::greedy
  double converged_length = 0.0;
  std::optional<int> attempts_to_converge;  // 1-based; none if the tail never settles
  double first_attempt_mean = 0.0;
  std::int64_t agent_steps = 0;
  std::vector<double> agent_converged_lengths;  // multi-agent: each agent's converged length
  double q_abs_max = 0.0;          // largest |Q| of any table at the end of any run (divergence shows here)
  std::optional<double> cohesion;  // multi-agent: mean pairwise distance of searching agents per step
  double seconds = 0.0;  // sum of the runs' compute times (timing.json)
  SummaryIntervals intervals;
};

// the makespan curve: one point per attempt
std::vector<CurvePoint> makespan_curve(std::span<const RunLog> runs);
// steps of one agent at each attempt (the cap where it did not arrive)
std::vector<CurvePoint> agent_curve(std::span<const RunLog> runs, int agent);

double converged_length(std::span<const CurvePoint> curve);

// the first attempt from which every 50-attempt forward moving average of the mean curve
// stays within max(10 %, 2 steps) of the converged length
std::optional<int> attempts_to_converge(std::span<const CurvePoint> curve, double converged);

// optimal[g]: the optimal makespan for goal cell g, in the order of RunLog::greedy
// the intervals are drawn from the stream of `bootstrap_seed` (the experiment's seed): the same
// bytes for the same runs, whatever the thread count
AlgorithmSummary summarize(std::string name, std::span<const RunLog> runs, std::span<const int> optimal,
                           std::uint64_t bootstrap_seed = 1);

}  // namespace swarmnav
