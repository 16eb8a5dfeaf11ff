// the sweep's report (the sweep issue, first slice): REPORT.md with per case and agent count
// the summary table and a learning-curve plot, the compute-time tables, and every claim of
// experiments/claims.json evaluated against the jobs found
#pragma once

#include <set>
#include <string>
#include <vector>

#include "io/claims_json.hpp"
#include "io/job_summary.hpp"

namespace swarmnav {

enum class Verdict { reproduced, not_reproduced, not_comparable };

struct ClaimResult {
  Verdict verdict = Verdict::not_comparable;
  std::string measured;  // the jobs' values, e.g. "case-1a q 18.00, sarsa 18.00"
};

// not comparable when a job the claim speaks of is missing or lacks the metric
ClaimResult evaluate_claim(const Claim& claim, const std::vector<JobSummary>& jobs);
std::string verdict_name(Verdict v);

// the report's text; it links the plots write_report draws, curves-<world>-<agents>a.png
// `snapshots`: the jobs (by id) whose path snapshot snapshot-<id>.png was drawn
std::string report_markdown(const std::string& name, const std::vector<JobSummary>& jobs, const std::vector<Claim>& claims,
                            const std::set<std::string>& snapshots = {});

// reads DIR/jobs/*, draws DIR/curves-<world>-<agents>a.png for every case and agent count
// and DIR/snapshot-<job>.png for every job whose world is in DIR/worlds/, and writes
// DIR/REPORT.md (all atomically), with the claims of `claims_path` (empty: the thesis's,
// built in); returns the files written
std::vector<std::string> write_report(const std::string& dir, const std::string& claims_path = {});

}  // namespace swarmnav
