#include "learn/lane_trainer.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <numeric>

#include "../core/test_worlds.hpp"
#include "learn/trainer.hpp"

using namespace swarmnav;

namespace {

// Trainer<GridEnv>'s log and tables of one run: what a lane must reproduce byte for byte
LaneRun scalar_run(const GridModel& m, const AlgorithmDef& algo, const LearnParams& p, int agents, int run,
                   int attempts, int max_steps) {
  GridEnv env(m, agents, 7, static_cast<std::uint64_t>(run));
  Trainer<GridEnv> t(algo, p, agents, m.state_count(), 7, static_cast<std::uint64_t>(run));
  LaneRun out;
  t.train(env, attempts, max_steps, out.log);
  out.tables.assign(t.tables().begin(), t.tables().end());
  return out;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_same(const LaneRun& lane, const LaneRun& scalar, const std::string& what) {
  EXPECT_EQ(lane.log.makespan, scalar.log.makespan) << what;
  EXPECT_EQ(lane.log.agent_length, scalar.log.agent_length) << what;
  EXPECT_EQ(lane.log.agent_steps, scalar.log.agent_steps) << what;
  EXPECT_TRUE(same_bits(lane.log.q_abs_max, scalar.log.q_abs_max)) << what;
  EXPECT_TRUE(same_bits(lane.log.cohesion_sum, scalar.log.cohesion_sum)) << what;
  EXPECT_EQ(lane.log.cohesion_steps, scalar.log.cohesion_steps) << what;
  ASSERT_EQ(lane.tables.size(), scalar.tables.size()) << what;
  for (std::size_t i = 0; i < lane.tables.size(); ++i)
    EXPECT_EQ(std::memcmp(lane.tables[i].q.data(), scalar.tables[i].q.data(), lane.tables[i].q.size() * sizeof(double)), 0)
        << what << ", agent " << i;
}

bool cpu_has_lanes() {
  const GridModel m = GridModel::build(fixtures::thesis_world("case-1a"));
  return lane_trainer_supports(m, *find_algorithm("q"), {}, 1, true);
}

}  // namespace

TEST(LaneTrainer, TakesTheConfigurationsItImplementsOnly) {
  const GridModel fixed = GridModel::build(fixtures::thesis_world("case-1a"));
  const GridModel movers = GridModel::build(fixtures::thesis_world("case-4b"));
  LearnParams p;
  EXPECT_TRUE(lane_trainer_supports(fixed, *find_algorithm("q"), p, 1, false));
  EXPECT_TRUE(lane_trainer_supports(movers, *find_algorithm("sarsa"), p, 4, false));
  EXPECT_FALSE(lane_trainer_supports(fixed, *find_algorithm("phe-sarsa"), p, 1, false));
  EXPECT_FALSE(lane_trainer_supports(fixed, *find_algorithm("q-swarm"), p, 2, false));
  EXPECT_FALSE(lane_trainer_supports(fixed, *find_algorithm("q"), p, 9, false));
  p.alpha_schedule = AlphaSchedule::visits;
  EXPECT_FALSE(lane_trainer_supports(fixed, *find_algorithm("q"), p, 1, false));
  p = {};
  p.exploration = Exploration::boltzmann;
  EXPECT_FALSE(lane_trainer_supports(fixed, *find_algorithm("sarsa"), p, 1, false));
}

TEST(LaneTrainer, EveryRunIsTrainersRunByteForByte) {
  if (!cpu_has_lanes()) GTEST_SKIP() << "this CPU has no AVX-512: the lane trainer does not run here";
  // every kind of case (fixed goal, goal per attempt, moving obstacles), both targets, 1, 2
  // and 4 agents; 11 runs, so that lanes take a second run and some lanes idle at the end;
  // a short cap so that attempts both arrive and hit it
  const std::vector<int> runs = [] {
    std::vector<int> r(11);
    std::iota(r.begin(), r.end(), 3);
    return r;
  }();
  for (const char* world : {"case-1b", "case-3a", "case-4b"}) {
    const GridModel m = GridModel::build(fixtures::thesis_world(world));
    for (const char* name : {"q", "sarsa"})
      for (int agents : {1, 2, 4}) {
        const AlgorithmDef& algo = *find_algorithm(name);
        const LearnParams p;
        const int attempts = 120, max_steps = 400;
        const std::vector<LaneRun> lanes = train_in_lanes(m, algo, p, agents, 7, runs, attempts, max_steps);
        ASSERT_EQ(lanes.size(), runs.size());
        for (std::size_t r = 0; r < runs.size(); ++r)
          expect_same(lanes[r], scalar_run(m, algo, p, agents, runs[r], attempts, max_steps),
                      std::string(world) + " " + name + " " + std::to_string(agents) + " agents, run " +
                          std::to_string(runs[r]));
      }
  }
}
