// the report's claims and sections, on synthetic job summaries whose verdicts are known
#include "experiment/report.hpp"

#include <gtest/gtest.h>

#include <algorithm>

using namespace swarmnav;

namespace {
JobSummary job(const std::string& world, int agents, const std::string& algo, double greedy, std::optional<int> settles) {
  JobSummary j;
  j.id = world + "-" + std::to_string(agents) + "a-" + algo;
  j.world = world, j.agents = agents, j.algorithm = algo;
  j.optimal_length = 18, j.greedy_length_mean = greedy, j.converged_length = greedy + 0.2, j.optimal_fraction = greedy <= 18 ? 1 : 0.5;
  j.attempts_to_converge = settles;
  j.seconds_per_run = 0.01;
  return j;
}

Claim optimal_claim() {
  Claim c;
  c.id = "c1", c.text = "every method reaches 18 steps", c.source = "ch. 6";
  c.worlds = {"case-1a"}, c.agents = {1}, c.algorithms = {"q", "sarsa"};
  c.metric = "greedy_length_mean", c.test = ClaimTest::at_most, c.threshold = 18.0, c.if_not = "loops";
  return c;
}

Claim fewest_claim() {
  Claim c = optimal_claim();
  c.id = "c2", c.text = "sarsa in the fewest attempts", c.metric = "attempts_to_converge", c.test = ClaimTest::fewest, c.best = "sarsa";
  return c;
}
}  // namespace

TEST(Report, SyntheticResultsFlipEachVerdict) {
  std::vector<JobSummary> jobs = {job("case-1a", 1, "q", 18.0, 900), job("case-1a", 1, "sarsa", 18.0, 700)};
  EXPECT_EQ(evaluate_claim(optimal_claim(), jobs).verdict, Verdict::reproduced);
  EXPECT_EQ(evaluate_claim(fewest_claim(), jobs).verdict, Verdict::reproduced);
  EXPECT_EQ(evaluate_claim(optimal_claim(), jobs).measured, "case-1a 1a: q 18.00 sarsa 18.00");
  // one detour: not reproduced; q settling first: not reproduced; a curve never settling counts as infinitely late
  jobs[1].greedy_length_mean = 18.5;
  EXPECT_EQ(evaluate_claim(optimal_claim(), jobs).verdict, Verdict::not_reproduced);
  jobs[0].attempts_to_converge = 600;
  EXPECT_EQ(evaluate_claim(fewest_claim(), jobs).verdict, Verdict::not_reproduced);
  jobs[0].attempts_to_converge.reset();
  EXPECT_EQ(evaluate_claim(fewest_claim(), jobs).verdict, Verdict::reproduced);
  // a job missing: not comparable
  jobs.pop_back();
  EXPECT_EQ(evaluate_claim(optimal_claim(), jobs).verdict, Verdict::not_comparable);
  // at_least, e.g. "hits the cap"
  Claim cap = optimal_claim();
  cap.algorithms = {"q"}, cap.metric = "converged_length", cap.test = ClaimTest::at_least, cap.threshold = 4500;
  EXPECT_EQ(evaluate_claim(cap, jobs).verdict, Verdict::not_reproduced);
  jobs[0].converged_length = 5000;
  EXPECT_EQ(evaluate_claim(cap, jobs).verdict, Verdict::reproduced);
}

TEST(Report, HasEverySectionAndOneRowPerClaim) {
  const std::vector<JobSummary> jobs = {job("case-1a", 1, "q", 18.0, 900), job("case-1a", 1, "sarsa", 18.5, 700),
                                        job("case-2a", 2, "q", 18.0, 1000)};
  const std::vector<Claim> claims = {optimal_claim(), fewest_claim()};
  const std::string md = report_markdown("t", jobs, claims);
  for (const char* section : {"## Claims", "## Results per case and agent count", "### case-1a, 1 agent", "### case-2a, 2 agents",
                              "## Cohesion (multi-agent jobs)", "## Compute time (seconds per run, one core)",
                              "curves-case-1a-1a.png"})
    EXPECT_NE(md.find(section), std::string::npos) << section;
  // one row per claim, each with its verdict; the reason only where it did not reproduce
  EXPECT_NE(md.find("| every method reaches 18 steps | ch. 6 | case-1a 1a: q 18.00 sarsa 18.50 | **not reproduced** | loops |"), std::string::npos) << md;
  EXPECT_NE(md.find("| sarsa in the fewest attempts | ch. 6 | case-1a 1a: q 900.00 sarsa 700.00 | **reproduced** |  |"), std::string::npos) << md;
}

TEST(Report, GoalBandAndPhysicalTwinSectionsAndTheirMetrics) {
  std::vector<JobSummary> jobs = {job("case-3a", 1, "q", 30.0, 900), job("case-1a", 1, "q", 18.0, 700)};
  jobs[0].goals = {{0, 8, 8, 8.0, 1.0}, {9, 9, 18, 5000.0, 0.0}};
  jobs[0].search_optimum = 17.5;
  jobs[1].twin = TwinResult{10, 0.9, 18.5, 18.0, 0.2, 0.995};
  const std::string md = report_markdown("t", jobs, {});
  EXPECT_NE(md.find("Optimal makespan over the band, the goal known: 8 to 18 steps; not observed, the least expected makespan of any search is 17.5"), std::string::npos) << md;
  EXPECT_NE(md.find("| (0, 8) | 8 | 8.0 (100 %) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| (9, 9) | 18 | 5000.0 (0 %) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| case-1a | 1 | q | 10 | 90 % | 18.0 | 18.5 | 0.20 | 99.5 % |"), std::string::npos) << md;
  // the twin's numbers are claim metrics; a job without a twin cannot be compared
  Claim twin = optimal_claim();
  twin.algorithms = {"q"}, twin.metric = "twin_success_rate", twin.test = ClaimTest::at_least, twin.threshold = 1.0;
  jobs[0].world = "case-3b";  // only the case-1a job is left for the claim
  EXPECT_EQ(evaluate_claim(twin, jobs).verdict, Verdict::not_reproduced);
  jobs[1].twin->success_rate = 1.0;
  EXPECT_EQ(evaluate_claim(twin, jobs).verdict, Verdict::reproduced);
  jobs[1].twin.reset();
  EXPECT_EQ(evaluate_claim(twin, jobs).verdict, Verdict::not_comparable);
  // without bands or twins, neither section
  const std::string plain = report_markdown("t", jobs, {});
  EXPECT_EQ(plain.find("## Physical twin"), std::string::npos);
}
