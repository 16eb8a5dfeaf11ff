// the hybrid learners end to end on thesis case I(a), at the thesis's training sizes
#include <gtest/gtest.h>

#include "../core/test_worlds.hpp"
#include "experiment/experiment.hpp"
#include "io/input_error.hpp"
#include "learn/trainer.hpp"

using namespace swarmnav;

TEST(Hybrid, EveryAlgorithmReachesTheOptimumOnCaseOneA) {
  // at least 90 % of 100 runs end with an 18-step greedy path, for 1, 2 and 4 agents
  const WorldDef w = fixtures::thesis_world("case-1a");
  for (int agents : {1, 2, 4}) {
    ExperimentParams p;
    p.plan.agents = agents;
    const ResultsDoc doc = run_experiment(w, "case-1a", p, {}, 0);
    EXPECT_EQ(doc.algorithms.size(), agents == 1 ? 4u : 8u);
    for (const AlgorithmResult& a : doc.algorithms)
      EXPECT_GE(a.summary.optimal_fraction, 0.9) << a.summary.name << " with " << agents << " agents";
  }
}

TEST(Hybrid, SwarmNeedsTwoAgents) {
  ExperimentParams p;
  p.plan.algo = "q-swarm";
  EXPECT_THROW(check_experiment(fixtures::thesis_world("case-1a"), "w", p, {}, 1, {}), InputError);
  p.plan.algo = "all";
  std::vector<const AlgorithmDef*> algos;
  ASSERT_FALSE(resolve_algorithms("all", 1, algos).has_value());
  for (const AlgorithmDef* a : algos) EXPECT_FALSE(a->swarm) << a->name;
}

namespace {
struct Trained {
  RunLog log;
  std::vector<QTable> tables;
};
Trained train(const char* algo, int agents, const LearnParams& params = {}, int attempts = 300) {
  const GridModel m = GridModel::build(fixtures::thesis_world("case-1a"));
  GridEnv env(m, agents, 1, 0);
  Trainer<GridEnv> t(*find_algorithm(algo), params, agents, m, 1, 0);
  Trained out;
  t.train(env, attempts, 5000, out.log);
  out.tables.assign(t.tables().begin(), t.tables().end());
  return out;
}
}  // namespace

TEST(Hybrid, TheMechanismsChangeTablesAndCurvesOnTheSameSeed) {
  const Trained q = train("q", 2), phe = train("phe-q", 2), swarm = train("q-swarm", 2);
  EXPECT_NE(q.tables[0].q, phe.tables[0].q);
  EXPECT_NE(q.log.makespan, phe.log.makespan);
  EXPECT_NE(q.tables[0].q, swarm.tables[0].q);
  EXPECT_NE(q.log.makespan, swarm.log.makespan);
  // and the exchange pulls the tables together: after it they are closer than independent ones
  double apart_q = 0.0, apart_swarm = 0.0;
  for (std::size_t k = 0; k < q.tables[0].q.size(); ++k) {
    apart_q += std::abs(q.tables[0].q[k] - q.tables[1].q[k]);
    apart_swarm += std::abs(swarm.tables[0].q[k] - swarm.tables[1].q[k]);
  }
  EXPECT_LT(apart_swarm, apart_q);
}

TEST(Hybrid, TheLiteratureSwarmSettingDiverges) {
  // docs/algorithms.md "Parameters and why the defaults", measured: W = 0, C1 = C2 = 2.2, R per entry, E of the
  // exploring attempt
  LearnParams p;
  p.swarm = literature_swarm();
  const Trained lit = train("q-swarm", 2, p, 500);
  EXPECT_GT(lit.log.q_abs_max, 1000.0);
  const Trained ours = train("q-swarm", 2, LearnParams{}, 500);
  EXPECT_LT(ours.log.q_abs_max, 101.0);  // bounded by the +100 reward
}

TEST(Hybrid, ResultsDoNotDependOnTheThreadCount) {
  const WorldDef w = fixtures::thesis_world("case-2a");
  ExperimentParams p;
  p.plan.agents = 2;
  p.plan.runs = 4;
  p.plan.attempts = 200;
  const ResultsDoc one = run_experiment(w, "w", p, {}, 1), two = run_experiment(w, "w", p, {}, 2);
  EXPECT_EQ(curves_csv(one), curves_csv(two));
  EXPECT_EQ(agent_curves_csv(one), agent_curves_csv(two));
  EXPECT_EQ(summary_json(one), summary_json(two));
}

TEST(Hybrid, EveryThesisCaseRunsEveryAlgorithmForOneTwoAndFourAgents) {
  // the whole thesis matrix at small sizes: every case, every agent count, --algo all
  for (const char* name :
       {"case-1a", "case-1b", "case-1c", "case-2a", "case-2b", "case-3a", "case-3b", "case-3c", "case-4a", "case-4b"}) {
    const WorldDef w = fixtures::thesis_world(name);
    for (int agents : {1, 2, 4}) {
      ExperimentParams p;
      p.plan.agents = agents;
      p.plan.runs = 2;
      p.plan.attempts = 30;
      p.plan.max_steps = 400;
      const ResultsDoc doc = run_experiment(w, name, p, {}, 0);
      ASSERT_EQ(doc.algorithms.size(), agents == 1 ? 4u : 8u) << name;
      for (const AlgorithmResult& a : doc.algorithms) {
        EXPECT_EQ(a.curve.size(), 30u) << name << " " << a.summary.name;
        EXPECT_EQ(a.agent_curves.size(), agents > 1 ? static_cast<std::size_t>(agents) : 0u);
        EXPECT_GT(a.summary.agent_steps, 0);
        EXPECT_EQ(a.summary.agent_converged_lengths.size(), agents > 1 ? static_cast<std::size_t>(agents) : 0u);
      }
    }
  }
}

TEST(Hybrid, PheromoneFieldsAreRecordedOnRequestWithoutChangingResults) {
  const WorldDef w = fixtures::thesis_world("case-1b");
  ExperimentParams p;
  p.plan.runs = 2;
  p.plan.attempts = 300;
  const ResultsDoc plain = run_experiment(w, "w", p, {}, 2);
  const ResultsDoc recorded = run_experiment(w, "w", p, {}, 2, RecordOptions{100});
  EXPECT_EQ(curves_csv(plain), curves_csv(recorded));
  const Grid g = w.grid();
  for (const AlgorithmResult& a : recorded.algorithms) {
    const bool phe = find_algorithm(a.summary.name)->pheromone;
    ASSERT_EQ(a.pheromone.size(), phe ? 3u : 0u) << a.summary.name;
    for (const FieldSnapshot& f : a.pheromone) {
      ASSERT_EQ(f.level.size(), 100u);
      for (float v : f.level) ASSERT_TRUE(v >= 0.0f && v <= 100.0f);
      for (Cell c : w.obstacles) EXPECT_EQ(f.level[g.index(c)], 0.0f);  // obstacles hold none
      EXPECT_GT(f.level[g.index(w.start)], 0.0f);                       // every trail starts at the nest
    }
  }
  EXPECT_NE(pheromone_csv(recorded).find("phe-q,300,"), std::string::npos);
}
