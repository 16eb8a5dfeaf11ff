#include "io/sweep_json.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "core/field_error.hpp"
#include "core/file_name.hpp"
#include "io/input_error.hpp"
#include "io/json_reader.hpp"
#include "io/run_inputs.hpp"
#include "io/world_json.hpp"
#include "learn/algorithm.hpp"

namespace swarmnav {

namespace {
using namespace json_read;
using ordered = nlohmann::ordered_json;
constexpr int kMaxWorlds = 10'000, kMaxValues = 10'000, kMaxTwinRollouts = 10'000;

// a parameter value as --set would give it (strings bare, numbers as JSON writes them)
std::string as_setting(const Field& f) {
  if (f.value.is_string()) return f.value.get<std::string>();
  if (f.value.is_number() || f.value.is_boolean()) return f.value.dump();
  f.fail("expected a number or a string");
}

// entry i of `list` against the ones before it: the same entry twice would be one job run
// twice into one folder (refused, naming both)
template <class T, class Same>
void refuse_repeat(const Field& list, const std::vector<T>& items, std::size_t i, Same same) {
  for (std::size_t j = 0; j < i; ++j)
    if (same(items[j], items[i]))
      list.at(i).fail("the same as " + list.at(j).path + " (" + list.at(j).value.dump() + "): a job is listed once");
}

// the agent count and the algorithm of a job are the sweep's lists, not parameters
void refuse_job_keys(const Field& parameters) {
  Object o(parameters);
  if (o.has("agents")) o.field("agents").fail("set by the sweep's \"agents\" list, not here");
  if (o.has("algo")) o.field("algo").fail("set by the sweep's \"algorithms\" lists, not here");
}

// a variant's name becomes the end of job folder names (<job>+<name>): a plain word
bool is_variant_name(const std::string& name) {
  if (name.empty() || name.size() > 64) return false;
  return std::all_of(name.begin(), name.end(),
                     [](unsigned char c) { return std::isalnum(c) || c == '-' || c == '_' || c == '.'; });
}

void parse_variants(const Field& v, SweepSpec& spec, const std::string& source) {
  Object variants(v);
  if (v.value.empty()) v.fail("must name at least one variant");
  for (const auto& item : v.value.items()) {
    const Field body = variants.required(item.key());
    if (!is_variant_name(item.key())) body.fail("a variant's name is 1 to 64 letters, digits, '-', '_' or '.'");
    Object o(body);
    SweepSpec::Variant variant{item.key(), spec.parameters, {}};
    const Field p = o.required("parameters");
    refuse_job_keys(p);
    variant.parameters.apply_spec_object(p.value, p.path, source);
    if (o.has("worlds")) {
      const Field worlds = o.field("worlds");
      if (array(worlds).empty()) worlds.fail("must name at least one world (or be left out: every world)");
      for (std::size_t i = 0; i < worlds.value.size(); ++i) {
        variant.worlds.push_back(string(worlds.at(i)));
        const auto named = [&](const WorldDef& w) { return w.name == variant.worlds.back(); };
        if (std::none_of(spec.worlds.begin(), spec.worlds.end(), named))
          worlds.at(i).fail("no world of the sweep is named " + variant.worlds.back());
      }
    }
    o.finish();
    variant.parameters.check();
    spec.variants.push_back(std::move(variant));
  }
  variants.finish();
}
}  // namespace

std::vector<SweepJob> sweep_jobs(const SweepSpec& spec) {
  std::vector<SweepJob> jobs;
  for (int w = 0; w < static_cast<int>(spec.worlds.size()); ++w)
    for (int n : spec.agents)
      for (const std::string& algo : spec.algorithms.at(n)) {
        const std::string id = spec.worlds[w].name + "-" + std::to_string(n) + "a-" + algo;
        // without a study, the job at the base parameters; with one, a job per value of each
        if (spec.vary.empty()) jobs.push_back({id, w, n, algo, -1, -1});
        for (int s = 0; s < static_cast<int>(spec.vary.size()); ++s)
          for (int v = 0; v < static_cast<int>(spec.vary[s].values.size()); ++v)
            jobs.push_back({id + "-" + spec.vary[s].parameter + "=" + spec.vary[s].values[v], w, n, algo, s, v});
        for (int v = 0; v < static_cast<int>(spec.variants.size()); ++v) {
          const std::vector<std::string>& on = spec.variants[v].worlds;
          if (on.empty() || std::find(on.begin(), on.end(), spec.worlds[w].name) != on.end())
            jobs.push_back({id + "+" + spec.variants[v].name, w, n, algo, -1, -1, v});
        }
      }
  return jobs;
}

namespace {
// a job's id is its folder: one plain name, its own. Repeated entries are refused where they
// are listed; this holds it for names that would spell another job's id ("a-1a-q" beside "a")
void refuse_bad_job_ids(const SweepSpec& spec, const std::string& source) {
  std::set<std::string> ids;
  for (const SweepJob& job : sweep_jobs(spec)) {
    if (auto why = file_name_problem(job.id, kMaxJobIdBytes))
      throw InputError(source, "", "the id of job " + printable(job.id) + ", its folder's name, " + *why);
    if (!ids.insert(job.id).second)
      throw InputError(source, "", "two jobs would share the folder jobs/" + printable(job.id));
  }
}
}  // namespace

namespace {
// "worlds" ⇒ each file read and validated now (a bad one is named before any job runs)
void read_worlds(Object& o, SweepSpec& spec, const std::string& base_dir) {
  const Field worlds = o.required("worlds");
  std::vector<std::string>& world_paths = spec.world_paths;
  if (array(worlds).empty() || worlds.value.size() > kMaxWorlds) worlds.fail("must list 1 to 10000 world files");
  for (std::size_t i = 0; i < worlds.value.size(); ++i) {
    const std::string file = string(worlds.at(i));
    const std::string path = (std::filesystem::path(base_dir) / file).lexically_normal().string();
    spec.world_files.push_back(file);
    world_paths.push_back(path);
    spec.world_texts.push_back(json_read::read_text(path));
    spec.worlds.push_back(parse_world(spec.world_texts.back(), path));
    for (std::size_t j = 0; j < i; ++j)
      if (spec.worlds[j].name == spec.worlds[i].name) worlds.at(i).fail("a second world named " + spec.worlds[i].name);
  }
}

// "agents" and "algorithms" ⇒ the agent counts, and per count its learners (each fit for it)
void read_agents_and_algorithms(Object& o, SweepSpec& spec) {
  const Field agents = o.required("agents");
  if (array(agents).empty()) agents.fail("must list at least one agent count");
  for (std::size_t i = 0; i < agents.value.size(); ++i) {
    spec.agents.push_back(static_cast<int>(integer(agents.at(i), 1, kMaxAgents)));
    refuse_repeat(agents, spec.agents, i, [](int a, int b) { return a == b; });
  }
  // per agent count its algorithms; every count listed needs them
  Object algos(o.required("algorithms"));
  for (int n : spec.agents) {
    const Field list = algos.required(std::to_string(n));
    if (array(list).empty()) list.fail("must name at least one algorithm");
    std::vector<std::vector<const AlgorithmDef*>> resolved;
    for (std::size_t i = 0; i < list.value.size(); ++i) {
      // a name unknown, or unfit for this agent count, is refused here, where the file names it
      spec.algorithms[n].push_back(string(list.at(i)));
      resolved.emplace_back();
      if (auto e = resolve_algorithms(spec.algorithms[n].back(), n, resolved.back())) list.at(i).fail(e->message);
      // two entries that run the same learners ("q" twice, "all" beside "q,sarsa,...") are one job
      std::sort(resolved.back().begin(), resolved.back().end());  // the same learners in another order
      refuse_repeat(list, resolved, i, [](const auto& a, const auto& b) { return a == b; });
    }
  }
  algos.finish();
}

// "vary" ⇒ the parameter studies, each value a valid setting, no two values alike
void read_vary(Object& o, SweepSpec& spec, const std::string& source) {
  const Field v = o.field("vary");
  Object vary(v);
  if (v.value.empty()) v.fail("must name at least one parameter");
  for (const auto& item : v.value.items()) {
    SweepSpec::Study study{item.key(), {}};
    const Field values = vary.required(study.parameter);
    if (array(values).empty() || values.value.size() > kMaxValues) values.fail("must list 1 to 10000 values");
    std::vector<std::string> effects;  // each value's parameters, as summary.json would record them
    for (std::size_t i = 0; i < values.value.size(); ++i) {
      study.values.push_back(as_setting(values.at(i)));
      if (auto why = file_name_problem(study.values.back()))
        values.at(i).fail("a varied value names job folders: it " + *why);
      // each value must be a valid setting of its parameter
      ParamSet probe = spec.parameters;
      probe.apply_setting(study.parameter + "=" + study.values.back(), source + ": " + values.at(i).path);
      probe.check();
      // 0.1 and 0.10000000000000001 are one double: one job, not two
      effects.push_back(params_to_json(probe.params).dump());
      refuse_repeat(values, effects, i, [](const std::string& a, const std::string& b) { return a == b; });
    }
    spec.vary.push_back(std::move(study));
  }
  vary.finish();
}

// a job's key in SweepSpec::inputs: its world, the robot file when it drives robots (training on
// them, or the twin), the model file when it trains on one
SweepSpec::InputsKey inputs_key(const SweepSpec& spec, const SweepJob& job) {
  const RunPlan plan = job_params(spec, job).plan;
  SweepSpec::InputsKey key{job.world, std::nullopt, std::nullopt};
  if (plan.env == EnvKind::physics || has_twin(spec, job)) std::get<1>(key) = plan.robot;
  if (plan.env == EnvKind::model) std::get<2>(key) = plan.model;
  return key;
}

// every job ⇒ SweepSpec::inputs, each robot and model read and checked once per world
void load_job_inputs(SweepSpec& spec) {
  for (const SweepJob& job : sweep_jobs(spec)) {
    const SweepSpec::InputsKey key = inputs_key(spec, job);
    if (spec.inputs.contains(key)) continue;
    const std::size_t w = static_cast<std::size_t>(job.world);
    spec.inputs.emplace(key, load_run_inputs(job_params(spec, job).plan, spec.worlds[w], spec.world_files[w],
                                             std::get<1>(key).has_value()));
  }
}

// the spec as parsed ⇒ its canonical record: every parameter of the base set and each world's
// text hashed, so that an edited world file is a different sweep too
std::string canonical_record(const SweepSpec& spec) {
  ordered canonical;
  canonical["name"] = spec.name;
  canonical["worlds"] = spec.world_files;
  canonical["agents"] = spec.agents;
  for (const auto& [n, names] : spec.algorithms) canonical["algorithms"][std::to_string(n)] = names;
  canonical["parameters"] = params_to_json(spec.parameters.params);
  for (const SweepSpec::Study& study : spec.vary) canonical["vary"][study.parameter] = study.values;
  for (const SweepSpec::Variant& v : spec.variants) {
    canonical["variants"][v.name]["parameters"] = params_to_json(v.parameters.params);
    canonical["variants"][v.name]["worlds"] = v.worlds;
  }
  if (spec.twin_rollouts > 0) canonical["physical_twin"]["rollouts"] = spec.twin_rollouts;
  // and each world's text, so that an edited world file is a different sweep too
  for (std::size_t i = 0; i < spec.worlds.size(); ++i) {
    std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a
    for (unsigned char c : spec.world_texts[i]) h = (h ^ c) * 0x100000001b3ULL;
    canonical["world_hashes"].push_back(h);
  }
  return canonical.dump(2) + "\n";
}
}  // namespace

SweepSpec parse_sweep(std::string_view text, const std::string& source, const std::string& base_dir) {
  const json root = json_read::parse(text, source);
  Object o(Field{root, "", source});
  SweepSpec spec;
  spec.source = source;
  spec.name = string(o.required("name"));
  // the name is the default output folder (results/<name>), as a world's name is
  if (auto why = file_name_problem(spec.name)) o.field("name").fail(*why);
  if (o.has("description")) string(o.field("description"));
  read_worlds(o, spec, base_dir);
  read_agents_and_algorithms(o, spec);
  if (o.has("parameters")) {
    const Field p = o.field("parameters");
    refuse_job_keys(p);
    spec.parameters.apply_spec_object(p.value, p.path, source);
  }
  if (o.has("vary")) read_vary(o, spec, source);
  if (o.has("variants")) parse_variants(o.field("variants"), spec, source);
  if (o.has("physical_twin")) {
    Object twin(o.field("physical_twin"));
    spec.twin_rollouts = static_cast<int>(integer(twin.required("rollouts"), 1, kMaxTwinRollouts));
    twin.finish();
  }
  o.finish();
  spec.parameters.check();
  refuse_bad_job_ids(spec, source);
  load_job_inputs(spec);
  spec.canonical = canonical_record(spec);
  return spec;
}

std::vector<SweepSpec::Study> recorded_studies(const std::string& dir) {
  const std::string path = dir + "/sweep.json";
  const json root = json_read::parse(json_read::read_text(path), path);
  std::vector<SweepSpec::Study> out;
  if (!root.is_object() || !root.contains("vary")) return out;
  const Field vary{root.at("vary"), "vary", path};
  if (!vary.value.is_object()) vary.fail("expected an object");
  for (const auto& item : vary.value.items()) {
    SweepSpec::Study s{item.key(), {}};
    const Field values{item.value(), "vary." + item.key(), path};
    for (std::size_t i = 0; i < array(values).size(); ++i) s.values.push_back(string(values.at(i)));
    out.push_back(std::move(s));
  }
  return out;
}

bool has_twin(const SweepSpec& spec, const SweepJob& job) {
  const WorldDef& w = spec.worlds[job.world];
  return spec.twin_rollouts > 0 && job.study < 0 && job.variant < 0 && w.moving_obstacles.empty() && !w.goal_moves();
}

ExperimentParams job_params(const SweepSpec& spec, const SweepJob& job) {
  ParamSet set = job.variant >= 0 ? spec.variants[job.variant].parameters : spec.parameters;
  set.params.plan.agents = job.agents;
  set.params.plan.algo = job.algo;
  if (job.study >= 0)
    set.apply_setting(spec.vary[job.study].parameter + "=" + spec.vary[job.study].values[job.value], "vary");
  return set.params;
}

const RunInputs& job_inputs(const SweepSpec& spec, const SweepJob& job) {
  const auto at = spec.inputs.find(inputs_key(spec, job));
  if (at == spec.inputs.end())
    throw std::logic_error("job " + job.id + " of a sweep spec whose inputs were not loaded");
  return at->second;
}

SweepSpec load_sweep(const std::string& path) {
  return parse_sweep(json_read::read_text(path), path, std::filesystem::path(path).parent_path().string());
}

std::string jobs_json(const std::vector<std::string>& ids) { return ordered{{"jobs", ids}}.dump(1) + "\n"; }

std::optional<std::vector<std::string>> recorded_jobs(const std::string& dir) {
  const std::string path = dir + "/jobs.json";
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  const json root = json_read::parse(json_read::read_text(path), path);
  Object o(Field{root, "", path});
  const Field list = o.required("jobs");
  std::vector<std::string> ids;
  for (std::size_t i = 0; i < array(list).size(); ++i) ids.push_back(string(list.at(i)));
  o.finish();
  return ids;
}

}  // namespace swarmnav
