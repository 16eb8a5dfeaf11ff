#include "io/job_summary.hpp"

#include <algorithm>
#include <filesystem>
#include <limits>

#include "core/file_name.hpp"
#include "io/input_error.hpp"
#include "io/json_reader.hpp"

namespace swarmnav {

namespace {
using namespace json_read;
namespace fs = std::filesystem;

// the one algorithm's entry of an object keyed by algorithm name
const json& only_algorithm(const Field& f, std::string& name) {
  if (!f.value.is_object() || f.value.size() != 1) f.fail("expected one algorithm (a sweep job runs one)");
  name = f.value.begin().key();
  return f.value.begin().value();
}

// summary.json's top level ⇒ the job's world, variant, agent count, start spread and optima
void read_run(Object& top, JobSummary& j) {
  j.world = string(Object(top.required("world")).required("name"));
  if (const std::size_t plus = j.id.rfind('+'); plus != std::string::npos) j.variant = j.id.substr(plus + 1);
  Object parameters(top.required("parameters"));
  j.agents = static_cast<int>(integer(parameters.required("agents"), 1, 1 << 20));
  if (parameters.has("start_spread")) j.start_spread = boolean(parameters.field("start_spread"));
  j.optimal_length = number(top.required("optimal_length"));
  if (top.has("search_optimum") && top.field("search_optimum").value.contains("expected"))
    j.search_optimum = number(Object(top.field("search_optimum")).required("expected"));
}

// the algorithm's "intervals" ⇒ its [lo, hi] per figure (a null figure has none)
void read_intervals(Object& a, const std::string& source, JobSummary& j) {
  const Field intervals = a.field("intervals");
  if (!intervals.value.is_object()) intervals.fail("expected an object");
  for (const auto& item : intervals.value.items()) {
    if (item.value().is_null()) continue;
    const Field pair{item.value(), intervals.path + "." + item.key(), source};
    if (array(pair).size() != 2) pair.fail("expected [lo, hi]");
    j.intervals[item.key()] = {number(pair.at(0)), number(pair.at(1))};
  }
}

// the one algorithm's entry ⇒ its figures: greedy and converged lengths, intervals, settling, cohesion
void read_algorithm(Object& a, const std::string& source, JobSummary& j) {
  j.greedy_length_mean = number(a.required("greedy_length_mean"));
  j.optimal_fraction = number(a.required("optimal_fraction"));
  j.converged_length = number(a.required("converged_length"));
  if (a.has("greedy_success")) j.greedy_success = number(a.field("greedy_success"));
  if (a.has("intervals")) read_intervals(a, source, j);
  if (a.has("greedy_length") && !a.field("greedy_length").value.is_null())
    j.greedy_length = number(a.field("greedy_length"));
  // against the reference optimum; a summary from before it (no attempts_to_plateau) measured
  // a curve's own plateau under this name, which is not the same figure: left out
  const Field settles = a.required("attempts_to_converge");
  if (a.has("attempts_to_plateau") && !settles.value.is_null()) {
    j.attempts_to_converge = number(settles);
    j.converge_censored = number(a.required("converge_censored"));
    const Field reference = a.required("reference_length");
    if (!reference.value.is_null()) j.reference_length = number(reference);
  }
  const Field cohesion = a.required("cohesion");
  if (!cohesion.value.is_null()) j.cohesion = number(cohesion);
}

// optimal_lengths and the algorithm's greedy_by_goal ⇒ one result per goal cell, in their order
void read_goal_band(Object& top, Object& a, JobSummary& j) {
  const Field optima = top.required("optimal_lengths");
  if (!a.has("greedy_by_goal")) return;
  const Field by_goal = a.field("greedy_by_goal");
  if (array(by_goal).size() != array(optima).size()) by_goal.fail("expected one entry per optimal_lengths entry");
  for (std::size_t g = 0; g < by_goal.value.size(); ++g) {
    Object o(optima.at(g)), e(by_goal.at(g));
    GoalResult r;
    const Field cell = o.required("goal");
    if (array(cell).size() != 2) cell.fail("expected [x, y]");
    r.x = static_cast<int>(integer(cell.at(0), 0, 1 << 20));
    r.y = static_cast<int>(integer(cell.at(1), 0, 1 << 20));
    r.optimal = static_cast<int>(integer(o.required("length"), 0, 1 << 30));
    r.greedy_length_mean = number(e.required("greedy_length_mean"));
    r.optimal_fraction = number(e.required("optimal_fraction"));
    j.goals.push_back(r);
  }
}

// validation.json, when the job drove robots ⇒ the twin's rates and counts
std::optional<TwinResult> read_twin(const std::string& twin_path) {
  if (!fs::exists(twin_path)) return std::nullopt;
  const json twin = parse(read_text(twin_path), twin_path);
  Object t(Field{twin, "", twin_path});
  TwinResult r;
  r.rollouts = static_cast<int>(integer(t.required("rollouts"), 1, 1 << 30));
  r.success_rate = number(t.required("success_rate"));
  r.steps_mean = number(t.required("steps_mean"));
  r.grid_steps_mean = number(t.required("grid_steps_mean"));
  r.collisions_per_rollout = number(t.required("collisions")) / r.rollouts;
  r.transition_agreement = number(t.required("transition_agreement"));
  if (t.has("robot_contacts")) r.robot_contacts = integer(t.field("robot_contacts"), 0, std::int64_t{1} << 62);
  r.timeouts = integer(t.required("timeouts"), 0, std::int64_t{1} << 62);
  return r;
}

// timing.json ⇒ the one algorithm's seconds per run
double read_seconds_per_run(const std::string& timing_path) {
  const json timing = parse(read_text(timing_path), timing_path);
  std::string timed;
  const Field timed_algos = Object(Field{timing, "", timing_path}).required("algorithms");
  return number(Object(Field{only_algorithm(timed_algos, timed), "algorithms." + timed, timing_path})
                    .required("seconds_per_run"));
}
}  // namespace

JobSummary read_job_summary(const std::string& dir) {
  JobSummary j;
  j.id = fs::path(dir).filename().string();
  const std::string summary_path = dir + "/summary.json";
  // json_read's Object names a missing key by its path (the files hold more keys than read here)
  const json summary = parse(read_text(summary_path), summary_path);
  Object top(Field{summary, "", summary_path});
  read_run(top, j);
  const Field algos = top.required("algorithms");
  Object a(Field{only_algorithm(algos, j.algorithm), "algorithms." + j.algorithm, summary_path});
  read_algorithm(a, summary_path, j);
  read_goal_band(top, a, j);
  j.twin = read_twin(dir + "/validation.json");
  j.seconds_per_run = read_seconds_per_run(dir + "/timing.json");
  return j;
}

std::vector<JobSummary> read_job_summaries(const std::string& jobs_dir, const std::vector<std::string>* listed,
                                           std::vector<std::string>* left_out) {
  std::vector<std::string> dirs;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(jobs_dir, ec)) {
    const std::string name = e.path().filename().string();
    if (!e.is_directory() || name.starts_with(".")) continue;  // staging, or not a job
    if (listed && std::find(listed->begin(), listed->end(), name) == listed->end()) {
      if (left_out) left_out->push_back(name);
      continue;
    }
    // a job's id names the report's files drawn of it
    if (auto why = file_name_problem(name, 200)) throw InputError(e.path().string(), "", "a job folder's name " + *why);
    dirs.push_back(e.path().string());
  }
  if (ec) throw InputError(jobs_dir, "", "cannot list the jobs: " + ec.message());
  std::sort(dirs.begin(), dirs.end());
  if (left_out) std::sort(left_out->begin(), left_out->end());
  std::vector<JobSummary> out;
  for (const std::string& d : dirs) out.push_back(read_job_summary(d));
  return out;
}

std::optional<std::pair<double, double>> interval_of(const JobSummary& j, const std::string& metric) {
  const auto it = j.intervals.find(metric);
  if (it == j.intervals.end()) return std::nullopt;
  return it->second;
}

bool is_metric(const std::string& m) {
  return m == "greedy_length_mean" || m == "optimal_fraction" || m == "converged_length" ||
         m == "attempts_to_converge" || m == "converge_censored" || m == "cohesion" || m == "seconds_per_run" ||
         m == "twin_success_rate" || m == "twin_collisions" || m == "twin_agreement" || m == "greedy_success" ||
         m == "greedy_length";
}

std::optional<double> metric_of(const JobSummary& j, const std::string& m) {
  if (m == "greedy_length_mean") return j.greedy_length_mean;
  if (m == "optimal_fraction") return j.optimal_fraction;
  if (m == "converged_length") return j.converged_length;
  if (m == "attempts_to_converge") return j.attempts_to_converge;
  if (m == "converge_censored")
    return j.attempts_to_converge ? std::optional<double>(j.converge_censored) : std::nullopt;
  if (m == "cohesion") return j.cohesion;
  if (m == "seconds_per_run") return j.seconds_per_run;
  if (m == "greedy_success") return j.greedy_success;
  if (m == "greedy_length") return j.greedy_length;
  if (!j.twin) return std::nullopt;
  if (m == "twin_success_rate") return j.twin->success_rate;
  if (m == "twin_collisions") return j.twin->collisions_per_rollout;
  if (m == "twin_agreement") return j.twin->transition_agreement;
  return std::nullopt;
}

}  // namespace swarmnav
