#include "learn/trainer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "../core/test_worlds.hpp"
#include "core/optimum.hpp"
#include "core/q_iteration.hpp"
#include "learn/evaluate.hpp"

using namespace swarmnav;

namespace {

struct Trained {
  RunLog log;
  std::vector<QTable> tables;
};

Trained train(const GridModel& m, const char* algo, int run, int agents = 1, LearnParams params = {}) {
  const ExperimentParams defaults;
  GridEnv env(m, agents, 1, static_cast<std::uint64_t>(run));
  Trainer<GridEnv> t(*find_algorithm(algo), params, agents, m, 1, static_cast<std::uint64_t>(run));
  Trained out;
  t.train(env, defaults.plan.attempts, defaults.plan.max_steps, out.log);
  greedy_evaluation(env, t.tables(), defaults.plan.max_steps, out.log);
  out.tables.assign(t.tables().begin(), t.tables().end());
  return out;
}

}  // namespace

TEST(Trainer, FirstAttemptsAreRandomWalksAndTrainingReachesTheOptimum) {
  // the thesis's training: 2500 attempts, cap 5000, 100 runs; greedy 18 in >= 95 % of runs
  for (const char* world : {"case-1a", "case-1b", "case-1c"}) {
    const GridModel m = GridModel::build(fixtures::thesis_world(world));
    for (const char* algo : {"q", "sarsa"}) {
      int optimal = 0;
      double first = 0.0;
      for (int run = 0; run < 100; ++run) {
        const Trained t = train(m, algo, run);
        first += t.log.makespan[0];
        optimal += t.log.greedy[0] == 18;
      }
      // an untrained agent wanders: hundreds of steps, not the 18 of a trained one
      EXPECT_GT(first / 100.0, 150.0) << world << " " << algo;
      EXPECT_GE(optimal, 95) << world << " " << algo;
    }
  }
}

TEST(Trainer, QLearningGreedyActionsAreOptimalByQIteration) {
  // along Q-learning's greedy path every action is one of Q-iteration's optimal actions
  const GridModel m = GridModel::build(fixtures::thesis_world("case-1b"));
  const int goal = m.goal_cells[0];
  const auto star = q_iteration(m, goal, LearnParams{}.gamma);
  ASSERT_TRUE(star.converged);
  for (int run = 0; run < 10; ++run) {
    const Trained t = train(m, "q", run);
    ASSERT_EQ(t.log.greedy[0], 18);
    int s = m.start;
    while (s != goal) {
      const Action a = greedy_action(t.tables[0].row(s));
      const double* best = &star.q[s * kActionCount];
      EXPECT_NEAR(best[static_cast<int>(a)], *std::max_element(best, best + kActionCount), 1e-9);
      s = m.next[s * kActionCount + static_cast<int>(a)];
    }
  }
}

TEST(Trainer, SameSeedSameTablesOtherRunOtherTables) {
  const GridModel m = GridModel::build(fixtures::thesis_world("case-2a"));
  const Trained a = train(m, "sarsa", 3, 2), b = train(m, "sarsa", 3, 2), c = train(m, "sarsa", 4, 2);
  EXPECT_EQ(a.tables[1].q, b.tables[1].q);
  EXPECT_EQ(a.log.makespan, b.log.makespan);
  EXPECT_NE(a.tables[1].q, c.tables[1].q);
}

TEST(Trainer, MultiAgentMakespanIsTheLastArrival) {
  const GridModel m = GridModel::build(fixtures::thesis_world("case-1a"));
  const Trained t = train(m, "q", 0, 4);
  for (std::size_t k = 0; k < t.log.makespan.size(); ++k) {
    const auto first = t.log.agent_length.begin() + static_cast<std::ptrdiff_t>(k * 4);
    ASSERT_EQ(t.log.makespan[k], *std::max_element(first, first + 4));
  }
  EXPECT_EQ(t.log.greedy[0], 18);
}

TEST(Trainer, VisitsScheduleCountsEveryUpdate) {
  const GridModel m = GridModel::build(fixtures::thesis_world("case-1a"));
  LearnParams p;
  p.alpha_schedule = AlphaSchedule::visits;
  const Trained t = train(m, "q", 0, 1, p);
  std::int64_t visits = 0;
  for (auto v : t.tables[0].visits) visits += v;
  EXPECT_EQ(visits, t.log.agent_steps);
}

TEST(Trainer, CohesionOnlyWithTwoAgentsOrMore) {
  const GridModel m = GridModel::build(fixtures::thesis_world("case-1a"));
  EXPECT_EQ(train(m, "q", 0, 1).log.cohesion_steps, 0);
  const Trained two = train(m, "q", 0, 2);
  ASSERT_GT(two.log.cohesion_steps, 0);
  // a mean pairwise distance on a 10×10 grid lies in [0, 18]
  const double mean = two.log.cohesion_sum / static_cast<double>(two.log.cohesion_steps);
  EXPECT_GE(mean, 0.0);
  EXPECT_LE(mean, 18.0);
  // both agents start together and explore apart: the mean is clearly above zero
  EXPECT_GT(mean, 0.5);
}

TEST(Trainer, TheTripHomeMarksExactlyTheLoopFreePath) {
  // a corridor of 5 cells along the bottom row of a 5×5 world (everything else blocked):
  // however the agent wanders, its loop-free path is the corridor, and with no search deposit,
  // evaporation or diffusion each corridor cell holds phi_n once after one attempt
  WorldDef w = default_world(5);
  w.goal.cell = {4, 0};
  for (int y = 1; y < 5; ++y)
    for (int x = 0; x < 5; ++x) w.obstacles.push_back({x, y});
  const GridModel m = GridModel::build(w);
  LearnParams p;
  p.pheromone.search = 0.0;
  p.pheromone.evaporation = 0.0;
  p.pheromone.diffusion = 0.0;
  p.epsilon = {ScheduleKind::constant, 0.5, 0.0, 0.999, 1};  // wander back and forth
  GridEnv env(m, 1, 3, 0);
  Trainer<GridEnv> t(*find_algorithm("phe-q"), p, 1, m, 3, 0);
  std::int64_t steps = 0;
  int length = 0;
  t.attempt(env, 0, 5000, std::span<int>(&length, 1), steps);
  ASSERT_GT(steps, 4);  // it did wander
  for (int x = 0; x < 5; ++x) EXPECT_DOUBLE_EQ(t.field()->level(m.grid.index({x, 0})), p.pheromone.nest) << x;
  for (Cell c : w.obstacles) EXPECT_EQ(t.field()->level(m.grid.index(c)), 0.0);
}

namespace {
// the cell model with one reward poisoned: what a broken environment (or a client's own) could
// hand the learner
struct PoisonedEnv : GridEnv {
  using GridEnv::GridEnv;
  int poison_at = 3;
  double poison = std::numeric_limits<double>::quiet_NaN();
  void step(std::span<const Action> actions, std::span<AgentStep> out) {
    GridEnv::step(actions, out);
    if (steps() == poison_at) out[0].reward = poison;
  }
};
}  // namespace

TEST(Trainer, ANonFiniteRewardStopsTheRunNamingAgentAttemptAndStep) {
  const GridModel m = GridModel::build(fixtures::thesis_world("case-1a"));
  for (const char* algo : {"q", "sarsa", "phe-q"}) {
    for (double poison : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
      PoisonedEnv env(m, 1, 1, 0);
      env.poison = poison;
      Trainer<PoisonedEnv> t(*find_algorithm(algo), LearnParams{}, 1, m, 1, 0);
      RunLog log;
      try {
        t.train(env, 5, 500, log);
        ADD_FAILURE() << algo << ": no NumericalError";
      } catch (const NumericalError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("agent 0, attempt 0, step 3: Q((0, "), std::string::npos) << what;
        EXPECT_NE(what.find(std::isnan(poison) ? "became nan" : "became inf"), std::string::npos) << what;
      }
      // the table holds no non-finite value: the guard stopped the update before the store
      for (const QTable& q : t.tables())
        for (double v : q.q) EXPECT_TRUE(std::isfinite(v)) << algo;
    }
  }
}

// the swarm's greedy score over a goal band (docs/semantics.md §8), by hand: case III(a), a
// table of zeros goes up (ties to the lowest action) from (0, 0): it enters (0, 8) after 8
// steps, (0, 9) after 9, and for the other 18 band cells bumps the top wall until the cap, twice
// the band's longest optimum (to (9, 9): 18), 36 steps
TEST(Trainer, SwarmScoresOverABandAreTheMeanOverItsCellsCappedAtTwiceTheLongestOptimum) {
  const GridModel m = GridModel::build(fixtures::thesis_world("case-3a"));
  const ScoreWalks walks = score_walks(m, 1, 5000);
  EXPECT_EQ(walks.band.size(), 20u);
  EXPECT_EQ(walks.cap, 36);
  const double d = 0.999;
  const auto score = [&](std::vector<double> rewards) {
    double e = 0.0;
    for (double r : rewards) e = e * d + r;
    return e;
  };
  std::vector<double> to_08(7, -1.0), to_09(8, -1.0), elsewhere(9, -1.0);
  to_08.push_back(100.0), to_09.push_back(100.0), elsewhere.resize(36, -100.0);
  const double expected = (score(to_08) + score(to_09) + 18 * score(elsewhere)) / 20;
  GridEnv env(m, 1, 1, 0);
  const std::vector<QTable> tables{QTable(m.state_count(), 0.0, false)};
  std::vector<Score> scores(1);
  greedy_scores(env, tables, Observer{}, walks, m.goal_cells[5], d, scores);
  EXPECT_NEAR(scores[0].value, expected, 1e-9 * std::abs(expected));
  // a fixed goal: the attempt's goal alone, up to the step cap
  const GridModel fixed = GridModel::build(fixtures::thesis_world("case-1a"));
  const ScoreWalks one = score_walks(fixed, 1, 5000);
  EXPECT_TRUE(one.band.empty());
  EXPECT_EQ(one.cap, 5000);
}
