// the physical twin's speed: primitives and simulated seconds per wall second, one core
//   build/bench/physics_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include "core/grid_model.hpp"
#include "io/robot_json.hpp"
#include "physics/physics_env.hpp"

namespace {

using namespace swarmnav;

// robots shuttle right and left between two cells of an empty 10×10 world with 1 m cells (so
// that 16 TurtleBots fit their 4 × 4 slots); one iteration = one env step = one primitive each
void BM_Primitives(benchmark::State& state) {
  const int robots = static_cast<int>(state.range(0));
  WorldDef w = default_world(10);
  w.cell_size = 1.0;
  const GridModel m = GridModel::build(w);
  physics::PhysicsEnv env(w, m, robot_for(""), robots, 1, 0);
  env.reset();
  std::vector<Action> actions(robots);
  std::vector<AgentStep> out(robots);
  std::int64_t k = 0;
  for (auto _ : state) {
    std::fill(actions.begin(), actions.end(), k++ % 2 == 0 ? Action::right : Action::left);
    env.step(actions, out);
  }
  const double primitives = static_cast<double>(env.stats().primitives);
  state.counters["primitives_per_s"] = benchmark::Counter(primitives, benchmark::Counter::kIsRate);
  state.counters["sim_s_per_s"] = benchmark::Counter(env.sim_time(), benchmark::Counter::kIsRate);
  state.counters["physics_steps_per_primitive"] =
      static_cast<double>(env.stats().physics_steps) / static_cast<double>(k);
  state.counters["timeouts"] = static_cast<double>(env.stats().timeouts);
}

}  // namespace

BENCHMARK(BM_Primitives)->Arg(1)->Arg(4)->Arg(16)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
