// the shipped sweep specs and claims parse, with the jobs the thesis's matrix has
#include "experiment/sweep.hpp"

#include <gtest/gtest.h>

#include <set>

#include "io/claims_json.hpp"

using namespace swarmnav;

namespace {
const std::string kExperiments = std::string(SWARMNAV_WORLDS_DIR) + "/../experiments/";
}

TEST(SweepSpec, TheThesisMatrixHasItsHundredAndSixtyJobs) {
  const SweepSpec spec = load_sweep(kExperiments + "thesis.json");
  const std::vector<SweepJob> jobs = sweep_jobs(spec);
  // ten cases x (4 algorithms for one agent + 6 for two + 6 for four)
  EXPECT_EQ(jobs.size(), 10u * (4 + 6 + 6));
  std::set<std::string> ids;
  for (const SweepJob& j : jobs) ids.insert(j.id);
  EXPECT_EQ(ids.size(), jobs.size());  // one folder each
  EXPECT_TRUE(ids.count("case-4b-4a-sarsa-swarm"));
  const ExperimentParams p = job_params(spec, jobs.back());
  EXPECT_EQ(p.plan.runs, 100);
  EXPECT_EQ(p.plan.attempts, 2500);
  EXPECT_EQ(p.plan.max_steps, 5000);
  EXPECT_EQ(p.plan.agents, 4);
}

TEST(SweepSpec, TheSensitivityStudyVariesOneParameterAtATime) {
  const SweepSpec spec = load_sweep(kExperiments + "sensitivity.json");
  const std::vector<SweepJob> jobs = sweep_jobs(spec);
  std::size_t values = 0;
  for (const auto& s : spec.vary) values += s.values.size();
  EXPECT_EQ(jobs.size(), spec.worlds.size() * 4 * values);
  // each job moves its one parameter and leaves the others at the base
  for (const SweepJob& j : jobs) {
    const ExperimentParams p = job_params(spec, j);
    if (spec.vary[j.study].parameter != "phe_evaporation") {
      EXPECT_EQ(p.learn.pheromone.evaporation, spec.parameters.params.learn.pheromone.evaporation);
    }
  }
}

TEST(SweepSpec, TheThesisMatrixDrivesItsStaticCasesWithRobots) {
  const SweepSpec spec = load_sweep(kExperiments + "thesis.json");
  EXPECT_GT(spec.twin_rollouts, 0);
  // the static cases are I(a)-I(c): 3 x 16 jobs; no job of a moving case
  int twins = 0;
  for (const SweepJob& j : sweep_jobs(spec)) {
    twins += has_twin(spec, j);
    if (has_twin(spec, j)) {
      EXPECT_TRUE(j.id.starts_with("case-1")) << j.id;
    }
  }
  EXPECT_EQ(twins, 3 * 16);
}

TEST(SweepSpec, TheShippedClaimsSpeakOfJobsTheThesisMatrixHas) {
  const std::vector<Claim> claims = load_claims(kExperiments + "claims.json");
  EXPECT_GE(claims.size(), 30u);
  const SweepSpec spec = load_sweep(kExperiments + "thesis.json");
  std::set<std::string> ids;
  for (const SweepJob& j : sweep_jobs(spec)) ids.insert(j.id);
  // a claim naming a job the sweep never runs would read "not comparable" for ever
  for (const Claim& c : claims)
    for (const std::string& w : c.worlds)
      for (int n : c.agents)
        for (const std::string& a : c.algorithms)
          EXPECT_TRUE(ids.count(w + "-" + std::to_string(n) + "a-" + a)) << c.id << ": " << w << " " << n << " " << a;
}
