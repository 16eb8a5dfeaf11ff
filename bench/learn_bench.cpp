// agent-steps per second per core of the tabular learners on thesis case I(a)
//   build/bench/learn_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include "core/grid_env.hpp"
#include "core/grid_model.hpp"
#include "io/world_json.hpp"
#include "learn/algorithm.hpp"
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
    Trainer<GridEnv> trainer(algo, params, agents, model.state_count(), 1, run++);
    RunLog log;
    trainer.train(env, attempts, 5000, log);
    steps += log.agent_steps;
    benchmark::DoNotOptimize(log.makespan.data());
  }
  state.counters["agent_steps_per_s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["steps_per_run"] = benchmark::Counter(static_cast<double>(steps) / static_cast<double>(state.iterations()));
}

void BM_Q(benchmark::State& s) { train_run(s, "q", "case-1a.json"); }
void BM_Sarsa(benchmark::State& s) { train_run(s, "sarsa", "case-1a.json"); }

}  // namespace

// args: agents, attempts per run (the thesis's 2500)
BENCHMARK(BM_Q)->Args({1, 2500})->Args({2, 2500})->Args({4, 2500})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Sarsa)->Args({1, 2500})->Args({2, 2500})->Args({4, 2500})->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
