#include "learn/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace swarmnav {

namespace {
// one point per attempt of the values value(run, attempt), over runs; two passes in run
// order, so the bytes do not depend on which thread ran which run
template <class Value>
std::vector<CurvePoint> curve_of(std::span<const RunLog> runs, std::size_t attempts, Value value) {
  std::vector<CurvePoint> curve(runs.empty() ? 0 : attempts);
  const double n = static_cast<double>(runs.size());
  for (std::size_t k = 0; k < curve.size(); ++k) {
    CurvePoint& p = curve[k];
    double sum = 0.0;
    p.min = p.max = value(runs.front(), k);
    for (const RunLog& r : runs) {
      const int v = value(r, k);
      sum += v;
      p.min = std::min(p.min, v);
      p.max = std::max(p.max, v);
    }
    p.mean = sum / n;
    double squares = 0.0;
    for (const RunLog& r : runs) squares += (value(r, k) - p.mean) * (value(r, k) - p.mean);
    p.std = runs.size() > 1 ? std::sqrt(squares / (n - 1.0)) : 0.0;
    p.se = p.std / std::sqrt(n);
  }
  return curve;
}
}  // namespace

std::vector<CurvePoint> makespan_curve(std::span<const RunLog> runs) {
  if (runs.empty()) return {};
  return curve_of(runs, runs.front().makespan.size(), [](const RunLog& r, std::size_t k) { return r.makespan[k]; });
}

std::vector<CurvePoint> agent_curve(std::span<const RunLog> runs, int agent) {
  if (runs.empty()) return {};
  const auto n = static_cast<std::size_t>(runs.front().agents);
  return curve_of(runs, runs.front().makespan.size(), [&](const RunLog& r, std::size_t k) {
    return r.agent_length[k * n + static_cast<std::size_t>(agent)];
  });
}

std::vector<EvaluationPoint> evaluation_curve(std::span<const RunLog> runs, int every) {
  if (runs.empty() || every <= 0) return {};
  std::vector<EvaluationPoint> curve(runs.front().evaluation.size());
  const double n = static_cast<double>(runs.size());
  for (std::size_t k = 0; k < curve.size(); ++k) {
    EvaluationPoint& p = curve[k];
    p.attempt = static_cast<int>(k + 1) * every;
    double sum = 0.0, squares = 0.0;
    for (const RunLog& r : runs) sum += r.evaluation[k];
    p.mean = sum / n;
    for (const RunLog& r : runs) squares += (r.evaluation[k] - p.mean) * (r.evaluation[k] - p.mean);
    p.std = runs.size() > 1 ? std::sqrt(squares / (n - 1.0)) : 0.0;
    p.se = p.std / std::sqrt(n);
  }
  return curve;
}

double converged_length(std::span<const CurvePoint> curve) {
  if (curve.empty()) return 0.0;
  const std::size_t window = std::min<std::size_t>(kConvergedWindow, curve.size());
  double sum = 0.0;
  for (std::size_t k = curve.size() - window; k < curve.size(); ++k) sum += curve[k].mean;
  return sum / static_cast<double>(window);
}

std::optional<int> attempts_to_plateau(std::span<const CurvePoint> curve, double converged) {
  if (curve.empty()) return std::nullopt;
  const std::size_t window = std::min<std::size_t>(kSettleWindow, curve.size());
  const double tolerance = std::max(0.1 * converged, 2.0);
  // the moving averages of the windows that start at 0 .. size - window, walked backwards
  const std::size_t last = curve.size() - window;
  double sum = 0.0;
  for (std::size_t k = last; k < curve.size(); ++k) sum += curve[k].mean;
  std::optional<int> settled;
  for (std::size_t start = last + 1; start-- > 0;) {
    if (start < last) sum += curve[start].mean - curve[start + window].mean;
    if (std::abs(sum / static_cast<double>(window) - converged) > tolerance) break;
    settled = static_cast<int>(start) + 1;
  }
  return settled;
}

bool near_reference(double value, double reference) { return value <= reference + std::max(0.1 * reference, 2.0); }

std::optional<int> run_converged_at(const RunLog& run, double reference, int every) {
  std::optional<int> from;
  for (std::size_t k = run.evaluation.size(); k-- > 0 && near_reference(run.evaluation[k], reference);)
    from = static_cast<int>(k + 1) * every;
  return from;
}

namespace {
// the attempt each run converged at against the yardstick, attempts + 1 where it never did
std::vector<double> converged_at(std::span<const RunLog> runs, const Yardstick& y) {
  std::vector<double> at;
  for (const RunLog& r : runs) at.push_back(run_converged_at(r, *y.length, y.every).value_or(y.attempts + 1));
  return at;
}

// each run's part of the summary's figures, for the bootstrap: converged length, greedy success,
// greedy length, optimal share, greedy length with failures at the cap, attempts to converge
SummaryIntervals intervals_of(std::span<const RunLog> runs, std::span<const int> optimal, std::uint64_t seed,
                              std::span<const double> converged, const StopFlag* stop) {
  std::vector<RunFigure> f(converged.empty() ? 5 : 6);
  for (double at : converged) f[5].num.push_back(at), f[5].den.push_back(1.0);
  for (const RunLog& r : runs) {
    const std::size_t window = std::min<std::size_t>(kConvergedWindow, r.makespan.size());
    double tail = 0.0;
    for (std::size_t k = r.makespan.size() - window; k < r.makespan.size(); ++k) tail += r.makespan[k];
    f[0].num.push_back(window > 0 ? tail / static_cast<double>(window) : 0.0);
    f[0].den.push_back(1.0);
    double arrived = 0.0, arrived_length = 0.0, optimal_pairs = 0.0, length = 0.0;
    for (std::size_t g = 0; g < r.greedy.size(); ++g) {
      const bool in = greedy_walk_arrived(r, g);
      const std::size_t cell = g / static_cast<std::size_t>(r.rollouts);
      arrived += in;
      arrived_length += in ? r.greedy[g] : 0.0;
      optimal_pairs += in && cell < optimal.size() && r.greedy[g] == optimal[cell];
      length += r.greedy[g];
    }
    const auto goals = static_cast<double>(r.greedy.size());
    f[1].num.push_back(arrived), f[1].den.push_back(goals);
    f[2].num.push_back(arrived_length), f[2].den.push_back(arrived);
    f[3].num.push_back(optimal_pairs), f[3].den.push_back(goals);
    f[4].num.push_back(length), f[4].den.push_back(goals);
  }
  const std::vector<std::optional<Interval>> i = bootstrap_intervals(f, seed, kBootstrapReplicates, stop);
  return {i[0], i[1], i[2], i[3], i[4], converged.empty() ? std::nullopt : i[5]};
}
}  // namespace

AlgorithmSummary summarize(std::string name, std::span<const RunLog> runs, std::span<const int> optimal,
                           std::uint64_t bootstrap_seed, const Yardstick& yardstick, const StopFlag* stop) {
  AlgorithmSummary s;
  s.name = std::move(name);
  const std::vector<CurvePoint> curve = makespan_curve(runs);
  s.converged_length = converged_length(curve);
  s.attempts_to_plateau = attempts_to_plateau(curve, s.converged_length);
  std::vector<double> converged;
  if (yardstick.length && yardstick.every > 0 && !runs.empty()) {
    converged = converged_at(runs, yardstick);
    double sum = 0.0, censored = 0.0;
    for (double at : converged) sum += at, censored += at > yardstick.attempts;
    s.attempts_to_converge = sum / static_cast<double>(runs.size());
    s.converge_censored = censored / static_cast<double>(runs.size());
    s.reference_length = yardstick.length;
  }
  s.first_attempt_mean = curve.empty() ? 0.0 : curve.front().mean;
  double greedy_sum = 0.0, cohesion_sum = 0.0;
  std::int64_t cohesion_steps = 0;
  std::int64_t pairs = 0, optimal_pairs = 0, arrived_pairs = 0;
  double arrived_sum = 0.0;
  for (const RunLog& r : runs) {
    s.agent_steps += r.agent_steps;
    s.seconds += r.seconds;
    s.q_abs_max = std::max(s.q_abs_max, r.q_abs_max);
    if (r.twin) {
      if (!s.twin) s.twin.emplace();
      s.twin->add(*r.twin);
    }
    cohesion_sum += r.cohesion_sum;
    cohesion_steps += r.cohesion_steps;
    // a pair is one walk: a (run, goal cell) pair, or one of its rollouts
    const auto rollouts = static_cast<std::size_t>(r.rollouts);
    if (s.per_goal.size() < r.greedy.size() / rollouts) s.per_goal.resize(r.greedy.size() / rollouts);
    for (std::size_t g = 0; g < r.greedy.size(); ++g) {
      greedy_sum += r.greedy[g];
      ++pairs;
      const std::size_t cell = g / rollouts;
      const bool arrived = greedy_walk_arrived(r, g);
      const bool is_optimal = arrived && cell < optimal.size() && r.greedy[g] == optimal[cell];
      optimal_pairs += is_optimal;
      if (arrived) ++arrived_pairs, arrived_sum += r.greedy[g];
      if (g < r.greedy_loops.size() && r.greedy_loops[g].length > 0) {
        ++s.loops;
        s.loops_in_band += r.greedy_loops[g].in_band;
        s.loop_length += r.greedy_loops[g].length;
      }
      s.per_goal[cell].length_mean += r.greedy[g] / static_cast<double>(rollouts);
      s.per_goal[cell].optimal_fraction += is_optimal / static_cast<double>(rollouts);
    }
  }
  if (!runs.empty())
    for (int i = 0; i < runs.front().agents && runs.front().agents > 1; ++i)
      s.agent_converged_lengths.push_back(converged_length(agent_curve(runs, i)));
  if (cohesion_steps > 0) s.cohesion = cohesion_sum / static_cast<double>(cohesion_steps);
  // sums so far; every run evaluates every goal cell
  for (GoalGreedy& g : s.per_goal) {
    g.length_mean /= static_cast<double>(runs.size());
    g.optimal_fraction /= static_cast<double>(runs.size());
  }
  if (s.loops > 0) {
    s.loops_in_band /= static_cast<double>(s.loops);
    s.loop_length /= static_cast<double>(s.loops);
  }
  s.intervals = intervals_of(runs, optimal, bootstrap_seed, converged, stop);
  if (pairs > 0) {
    s.greedy_length_mean = greedy_sum / static_cast<double>(pairs);
    s.optimal_fraction = static_cast<double>(optimal_pairs) / static_cast<double>(pairs);
    s.greedy_success = static_cast<double>(arrived_pairs) / static_cast<double>(pairs);
    if (arrived_pairs > 0) s.greedy_length = arrived_sum / static_cast<double>(arrived_pairs);
  }
  return s;
}

}  // namespace swarmnav
