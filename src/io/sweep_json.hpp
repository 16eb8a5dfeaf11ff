// sweep specs (docs/formats.md "Sweep specs"): the thesis's matrix as data. A JSON object:
//   "name":       the sweep's name
//   "worlds":     world files, relative to the spec file
//   "agents":     agent counts, e.g. [1, 2, 4]
//   "algorithms": per agent count, the algorithm names run with it, e.g. {"1": ["q", ...]}
//   "parameters": parameters shared by every job (the names of a run's --spec)
//   "vary":       optional, {"name": [values...], ...}: a parameter study, one parameter at a
//                 time: every job once per value of each (the others at their base values)
//   "variants":   optional, {"name": {"parameters": {...}, "worlds": [names]}, ...}: every job
//                 again under each named set of parameters over the base ones (on the worlds
//                 named, or all), its id <job>+<name>; the report gives each its own verdicts
// Errors name the file and the field; worlds, and the robots and transition models the jobs'
// parameters name, are read and checked when the spec is (the sweep runs on definitions only).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "core/run_inputs.hpp"
#include "core/world_def.hpp"
#include "io/spec_json.hpp"

namespace swarmnav {

struct SweepSpec {
  std::string source;  // the spec file, for errors found after parsing
  std::string name;
  std::vector<std::string> world_files;  // as the spec names them
  std::vector<std::string> world_paths;  // resolved against the spec's folder
  std::vector<WorldDef> worlds;
  std::vector<std::string> world_texts;  // each world file as read: recorded beside the results
  std::vector<int> agents;
  std::map<int, std::vector<std::string>> algorithms;  // agent count -> names
  ParamSet parameters;
  struct Study {
    std::string parameter;
    std::vector<std::string> values;  // as text for ParamSet::apply_setting
  };
  std::vector<Study> vary;  // empty: no parameter study
  struct Variant {
    std::string name;                 // letters, digits, '-', '_', '.'; the job ids' suffix after '+'
    ParamSet parameters;              // the base parameters with the variant's over them
    std::vector<std::string> worlds;  // the world names it runs on; empty: every world
  };
  std::vector<Variant> variants;
  // the physical twin: every job on a static world (fixed obstacles and goal) at the base
  // parameters also drives the final policies of its first `twin_rollouts` runs with robots
  int twin_rollouts = 0;
  std::string canonical;  // the spec as the sweep records it: a changed spec differs
  // the jobs' robots and transition models (job_inputs), by world and the files a job's plan reads
  // (no robot file: a job on the cell model without the twin; no model file: not on a model)
  using InputsKey = std::tuple<int, std::optional<std::string>, std::optional<std::string>>;
  std::map<InputsKey, RunInputs> inputs;
};

// one job of a sweep: a world, an agent count and an algorithm entry, at the base parameters,
// at one value of a study, or under a variant
struct SweepJob {
  std::string id;  // <world>-<agents>a-<algo>[-<parameter>=<value> | +<variant>]: its folder under DIR/jobs
  int world = 0;   // index into the spec's worlds
  int agents = 1;
  std::string algo;
  int study = -1;    // index into the spec's studies (vary), -1 at the base parameters
  int value = -1;    // index into that study's values
  int variant = -1;  // index into the spec's variants, -1 at the base parameters
};

std::vector<SweepJob> sweep_jobs(const SweepSpec& spec);
// whether a job also drives its policies with robots (SweepSpec::twin_rollouts)
bool has_twin(const SweepSpec& spec, const SweepJob& job);
// the parameters of one job: the spec's, its agent count and algorithm, its value
ExperimentParams job_params(const SweepSpec& spec, const SweepJob& job);
// the robot and transition model a job runs on, loaded with the spec
const RunInputs& job_inputs(const SweepSpec& spec, const SweepJob& job);
// the longest job id (the staging prefix and the report's "snapshot-" and ".png" fit beside it)
inline constexpr std::size_t kMaxJobIdBytes = 200;

// the spec, every world it names read and checked; its jobs' ids are distinct and pass the
// file-name rule (core/file_name.hpp), or the spec is refused
SweepSpec parse_sweep(std::string_view text, const std::string& source, const std::string& base_dir);
// the parameter studies of a sweep directory's record (DIR/sweep.json): what the report plots
std::vector<SweepSpec::Study> recorded_studies(const std::string& dir);
SweepSpec load_sweep(const std::string& path);

// DIR/jobs.json: the ids of the jobs of the sweep in DIR, as the sweep wrote them
std::string jobs_json(const std::vector<std::string>& ids);
// the ids recorded in DIR/jobs.json, or nothing when DIR has none (a sweep of an earlier
// version); InputError naming the file when it is malformed
std::optional<std::vector<std::string>> recorded_jobs(const std::string& dir);

}  // namespace swarmnav
