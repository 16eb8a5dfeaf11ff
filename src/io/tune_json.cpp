#include "io/tune_json.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <filesystem>
#include <optional>
#include <type_traits>

#include "core/file_name.hpp"
#include "io/atomic_file.hpp"
#include "io/json_reader.hpp"
#include "io/results.hpp"
#include "io/world_json.hpp"
#include "learn/algorithm.hpp"

namespace swarmnav {

namespace {
using namespace json_read;
using ordered = nlohmann::ordered_json;
constexpr int kMaxWorlds = 100, kMaxBudget = 100'000, kMaxPopulation = 10'000, kMaxSearched = 64;
constexpr std::uint64_t kRescoreOffset = 1'000'003;

// what a searched name must be: a learning parameter held as a number (a run's plan — its runs,
// attempts, seed — is the spec's to fix, and a choice among names is no range); nothing when it
// is not one, else whether it is an integer
std::optional<bool> searchable_integer(std::string_view name) {
  ExperimentParams p;
  std::optional<bool> integer;
  const char* const begin = reinterpret_cast<const char*>(&p.learn);
  visit_params(p, [&](std::string_view n, auto& field, std::string_view) {
    using T = std::remove_cvref_t<decltype(field)>;
    constexpr bool numeric = std::is_arithmetic_v<T> && !std::is_same_v<T, bool>;
    const char* at = reinterpret_cast<const char*>(&field);
    const bool learning = at >= begin && at < begin + sizeof p.learn;
    if (n == name && numeric && learning) integer = std::is_integral_v<T>;
  });
  return integer;
}

// the worlds ⇒ spec.worlds, and each file's text (the canonical record hashes it)
std::vector<std::string> read_worlds(Object& o, TuneSpec& spec, const std::string& base_dir) {
  std::vector<std::string> texts;
  const Field worlds = o.required("worlds");
  if (array(worlds).empty() || worlds.value.size() > kMaxWorlds) worlds.fail("must list 1 to 100 world files");
  for (std::size_t i = 0; i < worlds.value.size(); ++i) {
    const std::string file = string(worlds.at(i));
    const std::string path = (std::filesystem::path(base_dir) / file).lexically_normal().string();
    spec.world_files.push_back(file);
    texts.push_back(json_read::read_text(path));
    spec.worlds.push_back(parse_world(texts.back(), path));
  }
  return texts;
}

// one searched parameter: its range, each end a value the parameter takes
tune::ParamRange read_range(const Field& f, const std::string& name, const ParamSet& base) {
  const std::optional<bool> integer = searchable_integer(name);
  if (!integer)
    f.fail(
        "not a numeric learning parameter (see swarmnav run --help-params; the run's plan is fixed in "
        "\"parameters\")");
  Object o(f);
  tune::ParamRange range{name, number(o.required("min")), number(o.required("max"))};
  range.integer = *integer;
  if (o.has("scale")) {
    const Field scale = o.field("scale");
    const std::string s = string(scale);
    if (s == "log")
      range.scale = tune::Scale::log;
    else if (s != "linear")
      scale.fail("expected linear or log, got '" + s + "'");
  }
  o.finish();
  if (range.min > range.max) f.fail("min " + format_number(range.min) + " > max " + format_number(range.max));
  if (range.scale == tune::Scale::log && range.min <= 0.0) f.fail("a log scale needs min > 0");
  for (const auto& [end, value] : {std::pair{"min", range.min}, std::pair{"max", range.max}}) {
    ParamSet at = base;
    const Field bound{f.value.at(end), f.path + "." + end, f.source};
    try {
      at.apply_setting(name + "=" + format_number(value), bound.source);
    } catch (const InputError& e) {
      // the setting's own reason, without the file it names (the bound's path says where)
      const std::string why = e.what(), prefix = bound.source + ": ";
      bound.fail(why.starts_with(prefix) ? why.substr(prefix.size()) : why);
    }
    if (auto e = validate_fields(at.params)) bound.fail(e->field + ": " + e->message);
  }
  return range;
}

void read_search(Object& o, TuneSpec& spec) {
  const Field search = o.required("search");
  Object s(search);
  if (!search.value.is_object() || search.value.empty() || search.value.size() > kMaxSearched)
    search.fail("must name 1 to 64 parameters");
  for (const auto& item : search.value.items())
    spec.tuning.space.push_back(read_range(s.required(item.key()), item.key(), spec.parameters));
  s.finish();
}

void read_optimizers(Object& o, TuneSpec& spec) {
  spec.tuning.methods = {tune::Method::genetic, tune::Method::firefly, tune::Method::random};
  if (!o.has("optimizers")) return;
  const Field list = o.field("optimizers");
  if (array(list).empty()) list.fail("must name at least one of ga, firefly, random");
  spec.tuning.methods.clear();
  for (std::size_t i = 0; i < list.value.size(); ++i) {
    tune::Method m;
    const std::string name = string(list.at(i));
    if (!tune::method_from(name, m)) list.at(i).fail("unknown optimiser '" + name + "' (known: ga, firefly, random)");
    for (tune::Method seen : spec.tuning.methods)
      if (seen == m) list.at(i).fail("listed twice");
    spec.tuning.methods.push_back(m);
  }
}

void read_objective(Object& o, TuneSpec& spec) {
  if (o.has("objective")) {
    const Field f = o.field("objective");
    const std::string name = string(f);
    if (name == "attempts_to_converge")
      spec.objective = TuneObjective::attempts_to_converge;
    else if (name != "evaluation_area")
      f.fail("expected evaluation_area or attempts_to_converge, got '" + name + "'");
  }
  if (o.has("failure_penalty")) {
    const Field f = o.field("failure_penalty");
    spec.failure_penalty = number(f);
    if (spec.failure_penalty < 0.0) f.fail("must be 0 or more");
  }
}

void read_rescore(Object& o, TuneSpec& spec) {
  const RunPlan& plan = spec.parameters.params.plan;
  spec.rescore_seed = plan.seed + kRescoreOffset;
  spec.rescore_runs = plan.runs;
  if (!o.has("rescore")) return;
  const Field f = o.field("rescore");
  Object r(f);
  if (r.has("seed")) {
    const Field seed = r.field("seed");
    spec.rescore_seed = unsigned_integer(seed);
    if (spec.rescore_seed == plan.seed)
      seed.fail("the tuning's own seed (parameters.seed): re-scoring needs new seeds");
  }
  if (r.has("runs")) spec.rescore_runs = static_cast<int>(integer(r.field("runs"), 1, kMaxRuns));
  r.finish();
}

// what the evaluations need of the parameters: the cell model, a curve for the area, a goal
// that holds still long enough to converge to
void check_parameters(const Field& root, TuneSpec& spec) {
  const ExperimentParams& p = spec.parameters.params;
  if (p.plan.env != EnvKind::grid) root.fail("parameters.env: a tuning runs on the cell model (grid)");
  if (spec.objective == TuneObjective::evaluation_area && p.plan.evaluate_every <= 0)
    root.fail("parameters.evaluate_every: the evaluation_area objective needs the evaluation curve (> 0)");
  if (spec.objective == TuneObjective::attempts_to_converge)
    for (std::size_t w = 0; w < spec.worlds.size(); ++w)
      if (spec.worlds[w].goal.motion == GoalMotion::per_step)
        root.fail("worlds[" + std::to_string(w) +
                  "]: its goal moves every step, so attempts_to_converge has no optimum to converge to");
}

void read_learner(Object& o, TuneSpec& spec) {
  if (o.has("parameters")) {
    const Field p = o.field("parameters");
    Object keys(p);
    if (keys.has("algo")) keys.field("algo").fail("set by the spec's \"algorithm\", not here");
    if (keys.has("agents")) keys.field("agents").fail("set by the spec's \"agents\", not here");
    spec.parameters.apply_spec_object(p.value, p.path, spec.source);
  }
  const Field algo = o.required("algorithm");
  spec.parameters.apply_setting("algo=" + string(algo), spec.source + ": algorithm");
  if (spec.parameters.params.plan.algo.find(',') != std::string::npos || spec.parameters.params.plan.algo == "all")
    algo.fail("names one learner");
  if (o.has("agents")) spec.parameters.params.plan.agents = static_cast<int>(integer(o.field("agents"), 1, kMaxAgents));
  spec.parameters.check();
}

std::string number_list(const std::vector<double>& values) {
  std::string s;
  for (double v : values) {
    if (!s.empty()) s += ',';
    s += format_number(v);
  }
  return s;
}

std::string canonical_record(const TuneSpec& spec, const std::vector<std::string>& world_texts) {
  ordered c;
  c["name"] = spec.name;
  c["worlds"] = spec.world_files;
  c["parameters"] = params_to_json(spec.parameters.params);
  for (const tune::ParamRange& r : spec.tuning.space)
    c["search"][r.name] = {{"min", r.min}, {"max", r.max}, {"scale", r.scale == tune::Scale::log ? "log" : "linear"}};
  c["objective"] = objective_name(spec.objective);
  c["failure_penalty"] = spec.failure_penalty;
  c["budget"] = spec.tuning.budget;
  for (tune::Method m : spec.tuning.methods) c["optimizers"].push_back(tune::method_name(m));
  c["population"] = spec.tuning.population;
  c["seed"] = spec.tuning.seed;
  c["rescore"] = {{"seed", spec.rescore_seed}, {"runs", spec.rescore_runs}};
  for (const std::string& text : world_texts) {
    std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a: an edited world is another tuning
    for (unsigned char ch : text) h = (h ^ ch) * 0x100000001b3ULL;
    c["world_hashes"].push_back(h);
  }
  return c.dump(2) + "\n";
}
}  // namespace

TuneJournal::TuneJournal(const std::string& dir, bool write) : dir_(dir + "/evaluations"), write_(write) {
  if (!write_) return;
  std::filesystem::create_directories(dir_);
  remove_temporaries(dir_);
}

std::string TuneJournal::path(const tune::Evaluation& e) const {
  return dir_ + "/" + std::string(tune::method_name(e.method)) + "-" + std::to_string(e.index) + ".json";
}

std::optional<double> TuneJournal::recorded(const tune::Evaluation& e) const {
  const std::string file = path(e);
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return std::nullopt;
  const json root = parse(read_text(file), file);
  Object o(Field{root, "", file});
  const Field point = o.required("values");
  if (number_list(point.value.get<std::vector<double>>()) != number_list(e.values))
    point.fail("records another point than this tuning asks for: remove the folder to start over");
  const double objective = number(o.required("objective"));
  o.finish();
  return objective;
}

void TuneJournal::record_if_missing(const tune::Evaluation& e, double objective) const {
  std::error_code ec;
  if (write_ && !std::filesystem::exists(path(e), ec)) record(e, objective);
}

void TuneJournal::record(const tune::Evaluation& e, double objective) const {
  if (!write_) return;
  write_file_atomic(path(e), ordered{{"values", e.values}, {"objective", objective}}.dump() + "\n");
}

std::vector<double> default_values(const TuneSpec& spec) {
  std::vector<double> values;
  ExperimentParams p = spec.parameters.params;
  for (const tune::ParamRange& r : spec.tuning.space)
    visit_params(p, [&](std::string_view name, auto& field, std::string_view) {
      using T = std::remove_cvref_t<decltype(field)>;
      if constexpr (std::is_arithmetic_v<T>)
        if (name == r.name) values.push_back(static_cast<double>(field));
    });
  return values;
}

namespace {
ordered interval(const TuneRescore& r) {
  const std::array<double, 2> i = rescored_interval(r);
  return ordered::array({i[0], i[1]});
}

ordered point_json(const TuneSpec& spec, const std::vector<double>& values) {
  ordered point = ordered::object();
  for (std::size_t k = 0; k < values.size(); ++k) point[spec.tuning.space[k].name] = values[k];
  return point;
}
}  // namespace

std::string tune_json(const TuneSpec& spec, const TuneResults& results) {
  ordered doc;
  doc["name"] = spec.name;
  doc["spec"] = ordered::parse(spec.canonical);
  for (const tune::Evaluation& e : results.trace.evaluations)
    doc["evaluations"].push_back({{"optimizer", tune::method_name(e.method)},
                                  {"index", e.index},
                                  {"point", point_json(spec, e.values)},
                                  {"objective", e.objective}});
  for (std::size_t k = 0; k < spec.tuning.methods.size(); ++k) {
    const tune::Method m = spec.tuning.methods[k];
    const tune::Evaluation* best = tune::best_of(results.trace, m);
    doc["optimizers"][tune::method_name(m)] = {{"best_point", point_json(spec, best->values)},
                                               {"best_evaluation", best->index},
                                               {"objective", results.best[k].tuned},
                                               {"rescored", results.best[k].rescored},
                                               {"rescored_interval", interval(results.best[k])},
                                               {"best_by_evaluation", tune::best_so_far(results.trace, m)}};
  }
  doc["defaults"] = {{"point", point_json(spec, default_values(spec))},
                     {"objective", results.defaults.tuned},
                     {"rescored", results.defaults.rescored},
                     {"rescored_interval", interval(results.defaults)}};
  return doc.dump(1) + "\n";
}

std::array<double, 2> rescored_interval(const TuneRescore& r) {
  return {r.rescored - 1.96 * r.rescored_se, r.rescored + 1.96 * r.rescored_se};
}

std::string_view objective_name(TuneObjective objective) {
  return objective == TuneObjective::attempts_to_converge ? "attempts_to_converge" : "evaluation_area";
}

ExperimentParams params_at(const TuneSpec& spec, const std::vector<double>& values) {
  ParamSet set = spec.parameters;
  for (std::size_t k = 0; k < spec.tuning.space.size(); ++k)
    set.apply_setting(spec.tuning.space[k].name + "=" + format_number(values[k]), spec.source);
  return set.params;
}

TuneSpec parse_tune(std::string_view text, const std::string& source, const std::string& base_dir) {
  const json root = json_read::parse(text, source);
  const Field top{root, "", source};
  Object o(top);
  TuneSpec spec;
  spec.source = source;
  spec.name = string(o.required("name"));
  if (auto why = file_name_problem(spec.name)) o.field("name").fail(*why);
  if (o.has("description")) string(o.field("description"));
  const std::vector<std::string> texts = read_worlds(o, spec, base_dir);
  read_learner(o, spec);
  read_search(o, spec);
  read_objective(o, spec);
  if (o.has("budget")) spec.tuning.budget = static_cast<int>(integer(o.field("budget"), 1, kMaxBudget));
  if (o.has("population")) spec.tuning.population = static_cast<int>(integer(o.field("population"), 1, kMaxPopulation));
  if (o.has("seed")) spec.tuning.seed = unsigned_integer(o.field("seed"));
  read_optimizers(o, spec);
  read_rescore(o, spec);
  o.finish();
  check_parameters(top, spec);
  spec.canonical = canonical_record(spec, texts);
  return spec;
}

TuneSpec load_tune(const std::string& path) {
  return parse_tune(json_read::read_text(path), path, std::filesystem::path(path).parent_path().string());
}

}  // namespace swarmnav
