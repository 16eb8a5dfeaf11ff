// the report's tables (experiment/report.cpp assembles them into REPORT.md): plain markdown
// from job summaries, one function per section, and the few helpers they share
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "io/job_summary.hpp"

namespace swarmnav::report {

// a number with `digits` decimals; "never" for +infinity
std::string fixed(double v, int digits = 2);
const JobSummary* find_job(const std::vector<JobSummary>& jobs, const std::string& world, int agents,
                           const std::string& algo);
// the cases and agent counts of the jobs, by agent count, then case
std::vector<std::pair<std::string, int>> groups_of(const std::vector<JobSummary>& jobs);
// the algorithms of the jobs with `agents` agents, in the order first met
std::vector<std::string> algorithms_of(const std::vector<JobSummary>& jobs, int agents);

// mean pairwise distance of the multi-agent jobs
std::string cohesion_section(const std::vector<JobSummary>& jobs);
// seconds per run laid out like thesis tables 6.1-6.3: a table per agent count
std::string compute_time_section(const std::vector<JobSummary>& jobs);
// goal bands: per goal cell the optimum and each algorithm's greedy length (the thesis's
// "9-25 steps" for one agent in case III)
std::string goal_band_section(const std::vector<JobSummary>& jobs);
// the final policies of the static cases driven by the Bullet robots
std::string twin_section(const std::vector<JobSummary>& jobs);

}  // namespace swarmnav::report
