// LaneTrainer: the runs of one experiment trained eight at a time, one per SIMD lane, each lane
// a GridEnv and a Trainer of its own stepped in lockstep with the others (a lane that ends an
// attempt starts its next one; a lane that ends its run takes the next run). Each run's log and
// tables are byte for byte those of Trainer<GridEnv> with the same seed and run index, which
// tests check on every case it takes and every SIMD target; it takes the configurations the
// thesis matrix spends its time on, and `supports` says which (the rest runs Trainer).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "core/grid_model.hpp"
#include "core/stop.hpp"
#include "learn/algorithm.hpp"
#include "learn/params.hpp"
#include "learn/q_table.hpp"
#include "learn/run_log.hpp"

namespace swarmnav {

// the runs a LaneTrainer steps at once (one AVX-512 register of 64-bit lanes; two AVX2 ones)
inline constexpr int kLaneWidth = 8;

// the instruction set the lanes' kernel runs on (docs/algorithms.md "Eight runs in SIMD lanes"):
// the best this CPU has, or one named (tests, benchmarks); every one gives the same bytes.
// `portable` is Highway's EMU128, plain C++ on any CPU
enum class SimdTarget { best, avx512, avx2, sse4, portable };
std::string_view simd_target_name(SimdTarget t);
std::optional<SimdTarget> parse_simd_target(std::string_view name);
// the targets this CPU runs, best first (`best` resolved: never in the list)
std::vector<SimdTarget> simd_targets_here();
// the target `t` runs on here: `best` resolved, a target this CPU lacks replaced by the best it has
SimdTarget resolve_simd_target(SimdTarget t);
// Highway's bit for `t` (0 for best): what the kernels and PheromoneField take
std::int64_t highway_bit(SimdTarget t);

// whether lanes on `target` beat one run at a time for `algo` with `agents` agents
// (bench/RESULTS.md "Lanes on every target"): AVX-512 always; AVX2 with one or two agents, and
// with four without a pheromone field; SSE4's two lanes and the portable target never
bool lanes_pay_off(SimdTarget target, const AlgorithmDef& algo, int agents);

// the runs of one algorithm in lanes go in as few units as keep `threads` busy, each a whole
// number of lane loads: a lane that ends its run takes the next of its unit, and only the
// unit's end leaves lanes idle, so the fewer ends the better
std::size_t lane_unit_runs(int runs, int threads);

// one run's training: its log (no greedy evaluation yet) and its agents' final tables
struct LaneRun {
  RunLog log;
  std::vector<QTable> tables;
};

// whether LaneTrainer takes (and is faster for) a configuration: Q-learning, SARSA or
// Phe-SARSA (Phe-Q with one or two agents), with or without the swarm exchange, epsilon-greedy
// with a constant alpha, on a world with shared cells and a goal fixed or drawn per attempt, at
// most 8 agents and 8 moving obstacles
bool lane_trainer_supports(const GridModel& model, const AlgorithmDef& algo, const LearnParams& params, int agents);

// trains runs[0..] of the experiment seeded `seed` (a configuration `supports` takes, or Phe-Q
// with more agents, which it implements but leaves to Trainer as slower); the result is in the order of `runs`;
// with `field_every` > 0, run 0's pheromone field is recorded as Trainer::train records it; with
// `evaluate_every` > 0, each run's evaluation curve: the evaluation_point of greedy_evaluation
// after every evaluate_every-th attempt (one walk per goal cell, the obstacles frozen).
// Throws NumericalError as Trainer does, and Interrupted between attempts once `stop` is set.
std::vector<LaneRun> train_in_lanes(const GridModel& model, const AlgorithmDef& algo, const LearnParams& params,
                                    int agents, std::uint64_t seed, std::span<const int> runs, int attempts,
                                    int max_steps, const StopFlag* stop = nullptr, int field_every = 0,
                                    int evaluate_every = 0, SimdTarget target = SimdTarget::best);

}  // namespace swarmnav
