#include "io/job_summary.hpp"

#include <algorithm>
#include <filesystem>
#include <limits>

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
}  // namespace

JobSummary read_job_summary(const std::string& dir) {
  JobSummary j;
  j.id = fs::path(dir).filename().string();
  const std::string summary_path = dir + "/summary.json", timing_path = dir + "/timing.json";
  const json summary = parse(read_text(summary_path), summary_path);
  const Field root{summary, "", summary_path};
  if (!summary.is_object()) root.fail("expected an object");
  const auto field = [&](const json& obj, const std::string& key, const std::string& path) -> Field {
    if (!obj.is_object() || !obj.contains(key)) throw InputError(summary_path, path, "missing");
    return {obj.at(key), path, summary_path};
  };
  j.world = string(field(field(summary, "world", "world").value, "name", "world.name"));
  j.agents = static_cast<int>(integer(field(field(summary, "parameters", "parameters").value, "agents", "parameters.agents"), 1, 1 << 20));
  j.optimal_length = number(field(summary, "optimal_length", "optimal_length"));
  const json& a = only_algorithm(field(summary, "algorithms", "algorithms"), j.algorithm);
  const std::string p = "algorithms." + j.algorithm;
  j.greedy_length_mean = number(field(a, "greedy_length_mean", p + ".greedy_length_mean"));
  j.optimal_fraction = number(field(a, "optimal_fraction", p + ".optimal_fraction"));
  j.converged_length = number(field(a, "converged_length", p + ".converged_length"));
  const Field settles = field(a, "attempts_to_converge", p + ".attempts_to_converge");
  if (!settles.value.is_null()) j.attempts_to_converge = static_cast<int>(integer(settles, 0, 1 << 30));
  const Field cohesion = field(a, "cohesion", p + ".cohesion");
  if (!cohesion.value.is_null()) j.cohesion = number(cohesion);
  const json timing = parse(read_text(timing_path), timing_path);
  std::string timed;
  const json& t = only_algorithm(Field{timing.contains("algorithms") ? timing.at("algorithms") : timing, "algorithms", timing_path}, timed);
  j.seconds_per_run = number(Field{t.contains("seconds_per_run") ? t.at("seconds_per_run") : t, "algorithms." + timed + ".seconds_per_run", timing_path});
  return j;
}

std::vector<JobSummary> read_job_summaries(const std::string& jobs_dir) {
  std::vector<std::string> dirs;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(jobs_dir, ec))
    if (e.is_directory() && !e.path().filename().string().starts_with(".")) dirs.push_back(e.path().string());
  if (ec) throw InputError(jobs_dir, "", "cannot list the jobs: " + ec.message());
  std::sort(dirs.begin(), dirs.end());
  std::vector<JobSummary> out;
  for (const std::string& d : dirs) out.push_back(read_job_summary(d));
  return out;
}

bool is_metric(const std::string& m) {
  return m == "greedy_length_mean" || m == "optimal_fraction" || m == "converged_length" || m == "attempts_to_converge" ||
         m == "cohesion" || m == "seconds_per_run";
}

std::optional<double> metric_of(const JobSummary& j, const std::string& m) {
  if (m == "greedy_length_mean") return j.greedy_length_mean;
  if (m == "optimal_fraction") return j.optimal_fraction;
  if (m == "converged_length") return j.converged_length;
  if (m == "attempts_to_converge")
    return j.attempts_to_converge ? std::optional<double>(*j.attempts_to_converge) : std::numeric_limits<double>::infinity();
  if (m == "cohesion") return j.cohesion;
  if (m == "seconds_per_run") return j.seconds_per_run;
  return std::nullopt;
}

}  // namespace swarmnav
