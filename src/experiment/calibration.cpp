#include "experiment/calibration.hpp"

#include <algorithm>

#include "core/rng.hpp"
#include "experiment/experiment.hpp"
#include "experiment/parallel.hpp"
#include "io/input_error.hpp"
#include "physics/physics_env.hpp"

namespace swarmnav {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kHeadings[4] = {0.0, kPi / 2, kPi, -kPi / 2};

// the samples of one pair, gathered as (cell, count, reward sum)
struct Tally {
  std::vector<int> cells, counts;
  std::vector<double> rewards;
  void add(int cell, double reward) { add_many(cell, 1, reward); }
  // `count` samples that ended in `cell`, their rewards summing to `reward_sum`
  void add_many(int cell, int count, double reward_sum) {
    const auto it = std::find(cells.begin(), cells.end(), cell);
    if (it == cells.end()) {
      cells.push_back(cell);
      counts.push_back(count);
      rewards.push_back(reward_sum);
    } else {
      const auto i = static_cast<std::size_t>(it - cells.begin());
      counts[i] += count;
      rewards[i] += reward_sum;
    }
  }
};
}  // namespace

void check_calibration(const WorldDef& world, const std::string& world_source, int samples) {
  if (!world.moving_obstacles.empty())
    throw InputError(world_source, "moving_obstacles",
                     "calibration needs a static world: the cell-only state cannot carry moving obstacles");
  if (world.goal_moves())
    throw InputError(world_source, "goal",
                     "calibration needs a fixed goal: the cell-only state cannot carry a moving one");
  if (world.own_goals())
    throw InputError(world_source, "agents", "calibration needs one start and goal, not agents with their own");
  check_arena_size(world, world_source, 1);
  if (samples < 1 || samples > kMaxCalibrationSamples)
    throw InputError(
        "--samples", "",
        "must be between 1 and " + std::to_string(kMaxCalibrationSamples) + " (got " + std::to_string(samples) + ")");
}

namespace {
// the samples of every pair one walk gathered: [cell * 4 + action]
using PairTallies = std::vector<Tally>;

PairTallies walk_samples(const WorldDef& world, const GridModel& model, const RobotDef& robot, const RobotNoise& noise,
                         std::uint64_t seed, std::uint64_t run, int length, const StopFlag* stop) {
  PairTallies tallies(static_cast<std::size_t>(model.state_count()) * kActionCount);
  physics::PhysicsEnv env(world, model, robot, 1, seed, run, {}, noise);
  env.set_stop(stop);
  Rng actions = stream_rng(seed, run, stream::calibration);
  env.reset();
  for (int k = 0; k < length; ++k) {
    const int from = env.cell(0);
    const Action a = kActions[actions.below(kActionCount)];
    AgentStep step;
    env.step(std::span<const Action>(&a, 1), std::span<AgentStep>(&step, 1));
    tallies[static_cast<std::size_t>(from) * kActionCount + static_cast<int>(a)].add(step.cell, step.reward);
    if (step.arrived) break;
  }
  return tallies;
}
}  // namespace

TransitionModel calibrate(const WorldDef& world, const std::string& world_source, const RobotDef& robot,
                          const RobotNoise& noise, int samples, std::uint64_t seed, int threads, const StopFlag* stop,
                          const CalibrationWalks& walks) {
  check_calibration(world, world_source, samples);
  const GridModel model = GridModel::build(world);
  const int goal = model.goal_cells.front();
  TransitionModel out = empty_model(model.grid, goal, samples);
  std::vector<int> cells;
  for (int c = 0; c < model.state_count(); ++c)
    if (c != goal && !model.fixed_blocked[c]) cells.push_back(c);

  // one job per cell; each writes only its own four pairs' tallies
  PairTallies tallies(static_cast<std::size_t>(model.state_count()) * kActionCount);
  parallel_for(cells.size(), threads, [&](std::size_t job) {
    const int c = cells[job];
    const auto run = static_cast<std::uint64_t>(c);
    physics::PhysicsEnv env(world, model, robot, 1, seed, run, {}, noise);
    env.set_stop(stop);  // polled inside every primitive: a stop unwinds as Interrupted
    Rng headings = stream_rng(seed, run, stream::calibration);
    for (Action a : kActions) {
      Tally& tally = tallies[static_cast<std::size_t>(c) * kActionCount + static_cast<int>(a)];
      for (int k = 0; k < samples; ++k) {
        // a fresh attempt (an earlier sample may have arrived), then the robot on the cell
        env.reset();
        env.place_robot(0, c, kHeadings[headings.below(4)]);
        AgentStep step;
        env.step(std::span<const Action>(&a, 1), std::span<AgentStep>(&step, 1));
        tally.add(step.cell, step.reward);
      }
    }
  });
  // the walks, each on its own; merged in walk order, so the counts are the same whatever the
  // thread count
  std::vector<PairTallies> walked(static_cast<std::size_t>(walks.count));
  parallel_for(walked.size(), threads, [&](std::size_t w) {
    walked[w] = walk_samples(world, model, robot, noise, seed, static_cast<std::uint64_t>(model.state_count()) + w,
                             walks.length, stop);
  });
  for (const PairTallies& walk : walked)
    for (std::size_t pair = 0; pair < walk.size(); ++pair)
      for (std::size_t i = 0; i < walk[pair].cells.size(); ++i)
        tallies[pair].add_many(walk[pair].cells[i], walk[pair].counts[i], walk[pair].rewards[i]);
  for (int c : cells)
    for (Action a : kActions) {
      const Tally& t = tallies[static_cast<std::size_t>(c) * kActionCount + static_cast<int>(a)];
      if (!t.cells.empty()) out.at(c, a) = pair_from_samples(t.cells, t.counts, t.rewards);
    }
  return out;
}

}  // namespace swarmnav
