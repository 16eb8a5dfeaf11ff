// metrics over the runs of one algorithm (docs/semantics.md §4)
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "learn/bootstrap.hpp"
#include "learn/run_log.hpp"

namespace swarmnav {

// steps to reach the goal at one attempt, over runs (std is the sample deviation, n - 1; se
// the standard error of the mean, std / sqrt(n))
struct CurvePoint {
  double mean = 0.0;
  double std = 0.0;
  int min = 0;
  int max = 0;
  double se = 0.0;
};

// one point of the evaluation curve over runs: the greedy evaluation after `attempt` attempts
struct EvaluationPoint {
  int attempt = 0;  // 1-based: a multiple of evaluate_every
  double mean = 0.0, std = 0.0, se = 0.0;
};

// what attempts_to_converge measures against (docs/semantics.md §7)
struct Yardstick {
  std::optional<double> length;  // the reference optimum; none: nothing to converge to
  int every = 0;                 // attempts between the evaluation curve's points (0: no curve)
  int attempts = 0;              // a run that never converges counts as attempts + 1
};

inline constexpr int kConvergedWindow = 100;  // converged length: mean of the last 100 attempts
inline constexpr int kSettleWindow = 50;      // attempts_to_plateau: 50-attempt moving average

// the greedy evaluation towards one goal cell, over runs
struct GoalGreedy {
  double length_mean = 0.0;       // a policy that never arrives counts as the cap
  double optimal_fraction = 0.0;  // runs whose greedy makespan there is optimal
};

// 95 % bootstrap intervals over runs of a summary's figures (none with fewer than two runs)
struct SummaryIntervals {
  std::optional<Interval> converged_length, greedy_success, greedy_length, optimal_fraction, greedy_length_mean,
      attempts_to_converge;
};

struct AlgorithmSummary {
  std::string name;
  double greedy_length_mean = 0.0;      // over runs and goal cells; a policy that never arrives counts as the cap
  double optimal_fraction = 0.0;        // (run, goal cell) pairs whose greedy makespan is optimal
  double greedy_success = 0.0;          // (run, goal cell) pairs whose greedy walk arrives within max_steps
  std::optional<double> greedy_length;  // the mean greedy makespan over the pairs that arrive (none if none does)
  // one agent on its cell: the loops of the walks that never arrive (how many, the share lying
  // wholly in the goal cells, their mean length)
  std::int64_t loops = 0;
  double loops_in_band = 0.0;
  double loop_length = 0.0;
  std::vector<GoalGreedy> per_goal;  // one per goal cell, in the order of RunLog::greedy
  double converged_length = 0.0;
  // against the yardstick: the mean over runs of the attempt each converged at (attempts + 1 for
  // a run that never did), and the share of those; none without a yardstick
  std::optional<double> attempts_to_converge;
  double converge_censored = 0.0;
  std::optional<double> reference_length;  // the yardstick's length
  std::optional<int> attempts_to_plateau;  // 1-based, against the curve's own tail; none if it never settles
  double first_attempt_mean = 0.0;
  std::int64_t agent_steps = 0;
  std::vector<double> agent_converged_lengths;  // multi-agent: each agent's converged length
  double q_abs_max = 0.0;          // largest |Q| of any table at the end of any run (divergence shows here)
  std::optional<double> cohesion;  // multi-agent: mean pairwise distance of searching agents per step
  double seconds = 0.0;            // sum of the runs' compute times (timing.json)
  std::optional<TwinCounts> twin;  // runs on the robots: the twin's counts summed over the runs
  SummaryIntervals intervals;
};

// the makespan curve: one point per attempt
std::vector<CurvePoint> makespan_curve(std::span<const RunLog> runs);
// steps of one agent at each attempt (the cap where it did not arrive)
std::vector<CurvePoint> agent_curve(std::span<const RunLog> runs, int agent);

// the evaluation curve: one point per evaluation, `every` attempts apart
std::vector<EvaluationPoint> evaluation_curve(std::span<const RunLog> runs, int every);

double converged_length(std::span<const CurvePoint> curve);

// the first attempt from which every 50-attempt forward moving average of the mean curve
// stays within max(10 %, 2 steps) of the converged length
std::optional<int> attempts_to_plateau(std::span<const CurvePoint> curve, double converged);

// within max(10 %, 2 steps) of a reference length, or below it
bool near_reference(double value, double reference);

// the first attempt of a run from which every point of its evaluation curve is near the
// reference; none if its last point is not (or it has no curve)
std::optional<int> run_converged_at(const RunLog& run, double reference, int every);

// whether greedy walk g of a run arrived (a log without arrival flags: every walk did)
inline bool greedy_walk_arrived(const RunLog& run, std::size_t g) {
  return g >= run.greedy_arrived.size() || run.greedy_arrived[g] != 0;
}

// optimal[g]: the optimal makespan for goal cell g, in the order of RunLog::greedy
// the intervals are drawn from the stream of `bootstrap_seed` (the experiment's seed): the same
// bytes for the same runs, whatever the thread count; `stop` polled while they are drawn
AlgorithmSummary summarize(std::string name, std::span<const RunLog> runs, std::span<const int> optimal,
                           std::uint64_t bootstrap_seed = 1, const Yardstick& yardstick = {},
                           const StopFlag* stop = nullptr);

}  // namespace swarmnav
