// agent-steps per second per core of the tabular learners on thesis case I(a), of eight runs
// on case IV(b) one at a time (Trainer) against eight side by side in lanes (LaneTrainer) on
// each SIMD target, and
// of a run on case III(a)'s moving goal as the thesis learns it and as it learns the search
//   build/bench/learn_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include "core/grid_env.hpp"
#include "core/grid_model.hpp"
#include "io/world_json.hpp"
#include "learn/algorithm.hpp"
#include "learn/lane_trainer.hpp"
#include "learn/trainer.hpp"

namespace {

using namespace swarmnav;

// one whole run of `attempts` attempts per iteration; the rate counts every agent-step
void train_run(benchmark::State& state, const char* algo_name, const char* world_file) {
  const WorldDef world = load_world(std::string(SWARMNAV_WORLDS_DIR) + "/" + world_file);
  const GridModel model = GridModel::build(world);
  const AlgorithmDef& algo = *find_algorithm(algo_name);
  const int agents = static_cast<int>(state.range(0));
  const int attempts = static_cast<int>(state.range(1));
  const LearnParams params;
  std::int64_t steps = 0;
  std::uint64_t run = 0;
  for (auto _ : state) {
    GridEnv env(model, agents, 1, run);
    Trainer<GridEnv> trainer(algo, params, agents, model, 1, run++);
    RunLog log;
    trainer.train(env, attempts, 5000, log);
    steps += log.agent_steps;
    benchmark::DoNotOptimize(log.makespan.data());
  }
  state.counters["agent_steps_per_s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["steps_per_run"] =
      benchmark::Counter(static_cast<double>(steps) / static_cast<double>(state.iterations()));
}

// eight runs of `attempts` attempts on IV(b) (moving obstacles, attempts to the cap) per
// iteration, one at a time (Trainer) or in lanes on one SIMD target: the same agent-steps, so
// the rates compare directly. Arg 2 is the path: 0 one at a time, 1 + the index in kPaths lanes
constexpr SimdTarget kPaths[] = {SimdTarget::avx512, SimdTarget::avx2, SimdTarget::sse4, SimdTarget::portable};
void eight_runs(benchmark::State& state, const char* algo_name) {
  const WorldDef world = load_world(std::string(SWARMNAV_WORLDS_DIR) + "/case-4b.json");
  const GridModel model = GridModel::build(world);
  const AlgorithmDef& algo = *find_algorithm(algo_name);
  const int agents = static_cast<int>(state.range(0));
  const int attempts = static_cast<int>(state.range(1));
  const bool lanes = state.range(2) > 0;
  const SimdTarget target = lanes ? kPaths[state.range(2) - 1] : SimdTarget::best;
  const LearnParams params;
  if (lanes && !lane_trainer_supports(model, algo, params, agents)) return state.SkipWithError("not in lanes");
  if (lanes && resolve_simd_target(target) != target) return state.SkipWithError("not on this CPU");
  state.SetLabel(lanes ? std::string(simd_target_name(target)) : "Trainer");
  const std::vector<int> runs = {0, 1, 2, 3, 4, 5, 6, 7};
  std::int64_t steps = 0;
  for (auto _ : state) {
    if (lanes) {
      for (const LaneRun& r :
           train_in_lanes(model, algo, params, agents, 1, runs, attempts, 5000, nullptr, 0, 0, target))
        steps += r.log.agent_steps;
      continue;
    }
    for (int run : runs) {
      GridEnv env(model, agents, 1, static_cast<std::uint64_t>(run));
      Trainer<GridEnv> trainer(algo, params, agents, model, 1, static_cast<std::uint64_t>(run));
      RunLog log;
      trainer.train(env, attempts, 5000, log);
      steps += log.agent_steps;
    }
  }
  state.counters["agent_steps_per_s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}

// one whole run of Q-learning on case III(a) (a goal moving per attempt), with the state and the
// update of args 0 and 1: the thesis's (the cell, one step; observation 0, lambda 0) or the
// setting that learns the band's search best (docs/reproduction.md: the previous action
// remembered and traces, observation 2, lambda 0.9). A run that has learnt the search ends its
// attempts in tens of steps; one that has not runs them long
void BM_MovingGoalRun(benchmark::State& state) {
  const WorldDef world = load_world(std::string(SWARMNAV_WORLDS_DIR) + "/case-3a.json");
  const GridModel model = GridModel::build(world);
  LearnParams params;
  params.observation = static_cast<Observation>(state.range(0));
  params.trace_decay = static_cast<double>(state.range(1)) / 10.0;
  std::int64_t steps = 0;
  std::uint64_t run = 0;
  for (auto _ : state) {
    GridEnv env(model, 1, 1, run);
    Trainer<GridEnv> trainer(*find_algorithm("q"), params, 1, model, 1, run++);
    RunLog log;
    trainer.train(env, 2500, 5000, log);
    steps += log.agent_steps;
    benchmark::DoNotOptimize(log.makespan.data());
  }
  state.counters["agent_steps_per_s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["steps_per_run"] =
      benchmark::Counter(static_cast<double>(steps) / static_cast<double>(state.iterations()));
}
BENCHMARK(BM_MovingGoalRun)->Args({0, 0})->Args({2, 9})->Unit(benchmark::kMillisecond);

// one evaporation-and-diffusion step of a pheromone field on the 10x10 grid of case IV(b)
// (its five fixed obstacles), after enough deposits that no cell is empty
void BM_PheromoneStep(benchmark::State& state) {
  const WorldDef world = load_world(std::string(SWARMNAV_WORLDS_DIR) + "/case-4b.json");
  const GridModel model = GridModel::build(world);
  PheromoneField field(model.grid, model.fixed_blocked, PheromoneParams{});
  for (int c = 0; c < model.state_count(); c += 7) field.deposit(c, 50.0);
  for (int k = 0; k < 100; ++k) field.step();
  for (auto _ : state) {
    field.step();
    benchmark::ClobberMemory();
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PheromoneStep);

}  // namespace

// every algorithm, with args: agents, attempts per run (the thesis's 2500)
#define SWARMNAV_BENCH(fn, algo, min_agents)                                                                          \
  void fn(benchmark::State& s) { train_run(s, algo, "case-1a.json"); }                                                \
  BENCHMARK(fn)                                                                                                       \
      ->ArgsProduct({min_agents == 1 ? std::vector<std::int64_t>{1, 2, 4} : std::vector<std::int64_t>{2, 4}, {2500}}) \
      ->Unit(benchmark::kMillisecond)
SWARMNAV_BENCH(BM_Q, "q", 1);
SWARMNAV_BENCH(BM_Sarsa, "sarsa", 1);
SWARMNAV_BENCH(BM_PheQ, "phe-q", 1);
SWARMNAV_BENCH(BM_PheSarsa, "phe-sarsa", 1);
SWARMNAV_BENCH(BM_QSwarm, "q-swarm", 2);
SWARMNAV_BENCH(BM_SarsaSwarm, "sarsa-swarm", 2);
SWARMNAV_BENCH(BM_PheQSwarm, "phe-q-swarm", 2);
SWARMNAV_BENCH(BM_PheSarsaSwarm, "phe-sarsa-swarm", 2);

// eight runs one at a time and in lanes on each target, with args: agents, attempts, path
#define SWARMNAV_LANE_BENCH(fn, algo, min_agents)                                                            \
  void fn(benchmark::State& s) { eight_runs(s, algo); }                                                      \
  BENCHMARK(fn)                                                                                              \
      ->ArgsProduct({min_agents == 1 ? std::vector<std::int64_t>{1, 2, 4} : std::vector<std::int64_t>{2, 4}, \
                     {300},                                                                                  \
                     {0, 1, 2, 3, 4}})                                                                       \
      ->Unit(benchmark::kMillisecond)
SWARMNAV_LANE_BENCH(BM_EightQ, "q", 1);
SWARMNAV_LANE_BENCH(BM_EightSarsa, "sarsa", 1);
SWARMNAV_LANE_BENCH(BM_EightPheSarsa, "phe-sarsa", 1);
SWARMNAV_LANE_BENCH(BM_EightSarsaSwarm, "sarsa-swarm", 2);

BENCHMARK_MAIN();
