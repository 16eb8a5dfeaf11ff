#include "experiment/experiment.hpp"

#include <gtest/gtest.h>

#include "../core/test_worlds.hpp"
#include "experiment/parallel.hpp"
#include "io/input_error.hpp"
#include "io/results.hpp"
#include "learn/lane_trainer.hpp"

using namespace swarmnav;

namespace {
ExperimentParams small(int runs = 6, int attempts = 300) {
  ExperimentParams p;
  p.plan.runs = runs;
  p.plan.attempts = attempts;
  return p;
}
}  // namespace

TEST(Experiment, ResultsDoNotDependOnTheThreadCount) {
  // 20 runs: in lanes one unit of 20 on one thread, 16 + 4 on two, 8 + 8 + 4 on five
  const WorldDef w = fixtures::thesis_world("case-2b");
  const ExperimentParams p = small(20, 200);
  const ResultsDoc one = run_experiment(w, "case-2b", p, {}, 1);
  const ResultsDoc two = run_experiment(w, "case-2b", p, {}, 2);
  const ResultsDoc five = run_experiment(w, "case-2b", p, {}, 5);
  EXPECT_EQ(curves_csv(one), curves_csv(two));
  EXPECT_EQ(summary_json(one), summary_json(two));
  EXPECT_EQ(curves_csv(one), curves_csv(five));
}

TEST(Experiment, RunsInLanesGiveTheBytesOfRunsOneByOne) {
  // 21 runs: a unit of 16 in lanes and one of 5 (with lanes idle at its end); every
  // algorithm of the case, those LaneTrainer takes and those it leaves to Trainer; the
  // greedy evaluations, paths and curves of every run the same as with lanes off
  for (const char* world : {"case-3b", "case-4a"}) {
    const WorldDef w = fixtures::thesis_world(world);
    ExperimentParams p = small(21, 150);
    p.plan.agents = 2;
    p.plan.max_steps = 600;
    RecordOptions on, off;
    on.pheromone_every = off.pheromone_every = 50;
    off.lanes.on = false;
    const ResultsDoc lanes = run_experiment(w, world, p, {}, 2, on), single = run_experiment(w, world, p, {}, 2, off);
    EXPECT_EQ(curves_csv(lanes), curves_csv(single)) << world;
    EXPECT_EQ(summary_json(lanes), summary_json(single)) << world;
    EXPECT_EQ(agent_curves_csv(lanes), agent_curves_csv(single)) << world;
    EXPECT_EQ(paths_csv(lanes), paths_csv(single)) << world;
    EXPECT_EQ(pheromone_csv(lanes), pheromone_csv(single)) << world;
  }
}

TEST(Experiment, TheMemoryEstimateCountsWhatALaneUnitHolds) {
  // by hand, SARSA, one agent on 10 x 10, 100 runs of 2500 attempts, two threads: a run holds
  // 100 (4 (8 + 4 + 16) + 4) + 100 * 20 = 13 600 B; the logs 100 * 2500 * 2 * 4 = 2 000 000,
  // the curves' text 2500 * 64 = 160 000. One run per thread: 2 * 13 600 + 2 160 000. In lanes
  // a thread holds eight runs and the Q tables (3 200 B) of its unit's 56 runs: 2 * 288 000 + 2 160 000
  const WorldDef w = fixtures::thesis_world("case-1a");
  ExperimentParams p = small(100, 2500);
  p.plan.algo = "sarsa";
  RecordOptions off;
  off.lanes.on = false;
  EXPECT_EQ(estimated_bytes(w, p, 2, off), 2u * 13600 + 2160000);
  RecordOptions in_lanes;
  in_lanes.lanes.target = SimdTarget::portable;  // a named target: in lanes on any CPU
  EXPECT_EQ(estimated_bytes(w, p, 2, in_lanes), 2u * (8 * 13600 + 56 * 3200) + 2160000);
}

TEST(Experiment, FoeQResultsDoNotDependOnTheThreadCount) {
  // Foe-Q solves an LP with GLPK in every worker thread: the same bytes on 1 and 3 threads
  // (and, under scripts/test --sanitize, no data race reported by TSan)
  const WorldDef w = fixtures::thesis_world("case-1a");
  ExperimentParams p = small(4, 30);
  p.plan.agents = 2;
  p.plan.algo = "foe-q";
  const ResultsDoc one = run_experiment(w, "case-1a", p, {}, 1), three = run_experiment(w, "case-1a", p, {}, 3);
  EXPECT_EQ(curves_csv(one), curves_csv(three));
  EXPECT_EQ(summary_json(one), summary_json(three));
}

TEST(Experiment, NashQAndWolfPhcResultsDoNotDependOnTheThreadCount) {
  // Nash-Q with two agents, WoLF-PHC with one, two and four: the same bytes on 1 and 2 threads
  const WorldDef w = fixtures::thesis_world("case-1a");
  for (const auto& [algo, agents] : {std::pair{"nash-q", 2}, {"wolf-phc", 1}, {"wolf-phc", 2}, {"wolf-phc", 4}}) {
    ExperimentParams p = small(4, 40);
    p.plan.agents = agents;
    p.plan.algo = algo;
    const ResultsDoc one = run_experiment(w, "case-1a", p, {}, 1), two = run_experiment(w, "case-1a", p, {}, 2);
    EXPECT_EQ(curves_csv(one), curves_csv(two)) << algo << ", " << agents << " agents";
    EXPECT_EQ(summary_json(one), summary_json(two)) << algo << ", " << agents << " agents";
  }
}

TEST(Experiment, MinimaxQIsFoeQByItsName) {
  // one implementation: the same curves but for the name
  const WorldDef w = fixtures::thesis_world("case-1a");
  ExperimentParams p = small(3, 30);
  p.plan.agents = 2;
  p.plan.algo = "foe-q";
  std::string foe = curves_csv(run_experiment(w, "case-1a", p, {}, 1));
  p.plan.algo = "minimax-q";
  const std::string minimax = curves_csv(run_experiment(w, "case-1a", p, {}, 1));
  for (std::size_t at = foe.find("foe-q"); at != std::string::npos; at = foe.find("foe-q", at))
    foe.replace(at, 5, "minimax-q");
  EXPECT_EQ(foe, minimax);
  EXPECT_NE(minimax.find("minimax-q"), std::string::npos);
}

TEST(Experiment, TheNewLearnersRefuseAgentCountsTheyDoNotFit) {
  const WorldDef w = fixtures::thesis_world("case-1a");
  ExperimentParams p = small(2, 10);
  for (const char* algo : {"nash-q", "minimax-q"}) {
    p.plan.algo = algo;
    p.plan.agents = 1;
    EXPECT_THROW(check_experiment(w, "w", p, {}, 1, {}), InputError) << algo;
    p.plan.agents = 4;
    EXPECT_THROW(check_experiment(w, "w", p, {}, 1, {}), InputError) << algo;
  }
  p.plan.algo = "wolf-phc";
  p.plan.agents = 1;
  p.learn.exploration = Exploration::boltzmann;
  EXPECT_THROW(check_experiment(w, "w", p, {}, 1, {}), InputError);
}

TEST(Experiment, DifferentSeedsGiveDifferentCurves) {
  const WorldDef w = fixtures::thesis_world("case-1a");
  ExperimentParams p = small();
  const std::string a = curves_csv(run_experiment(w, "w", p, {}, 2));
  p.plan.seed = 2;
  EXPECT_NE(a, curves_csv(run_experiment(w, "w", p, {}, 2)));
}

TEST(Experiment, AgentStepsAreSummedOverRuns) {
  const WorldDef w = fixtures::thesis_world("case-1a");
  const ExperimentParams p = small(3, 50);
  const ResultsDoc doc = run_experiment(w, "w", p, {}, 2);
  const GridModel m = GridModel::build(w);
  std::int64_t expected = 0;
  for (int run = 0; run < 3; ++run) expected += run_on_grid(m, *find_algorithm("q"), p, run).agent_steps;
  EXPECT_EQ(doc.algorithms[0].summary.name, "q");
  EXPECT_EQ(doc.algorithms[0].summary.agent_steps, expected);
}

TEST(Experiment, UnknownAlgorithmIsBadInput) {
  ExperimentParams p = small();
  p.plan.algo = "q,nosuch";
  EXPECT_THROW(run_experiment(fixtures::thesis_world("case-1a"), "w", p, {}, 1), InputError);
}

TEST(Parallel, EveryJobRunsOnceAndErrorsSurface) {
  std::vector<int> hits(1000, 0);
  parallel_for(hits.size(), 2, [&](std::size_t i) { ++hits[i]; });
  EXPECT_EQ(std::count(hits.begin(), hits.end(), 1), 1000);
  EXPECT_THROW(parallel_for(10, 2,
                            [](std::size_t i) {
                              if (i == 7) throw std::runtime_error("boom");
                            }),
               std::runtime_error);
}
