#include "io/results.hpp"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "io/atomic_file.hpp"
#include "io/input_error.hpp"
#include "io/json_reader.hpp"
#include "io/optimum_json.hpp"
#include "io/spec_json.hpp"

namespace swarmnav {

namespace {
using ordered = nlohmann::ordered_json;

ordered cell_json(const Grid& grid, int index) {
  const Cell c = grid.cell(index);
  return ordered::array({c.x, c.y});
}

// numbers are rounded to 12 significant digits in summaries so that they read well
ordered rounded(double v) {
  if (!std::isfinite(v)) return nullptr;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return std::strtod(buf, nullptr);
}
// 95 % bootstrap intervals over runs, [lo, hi] per figure (null where there is none)
ordered intervals_json(const SummaryIntervals& i) {
  const auto pair = [](const std::optional<Interval>& v) {
    return v ? ordered::array({rounded(v->lo), rounded(v->hi)}) : ordered(nullptr);
  };
  return {{"converged_length", pair(i.converged_length)},     {"greedy_success", pair(i.greedy_success)},
          {"greedy_length", pair(i.greedy_length)},           {"optimal_fraction", pair(i.optimal_fraction)},
          {"greedy_length_mean", pair(i.greedy_length_mean)}, {"attempts_to_converge", pair(i.attempts_to_converge)}};
}
}  // namespace

std::string format_number(double value) {
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value);
  return ec == std::errc() ? std::string(buf, end) : std::string("nan");
}

namespace {
// a curve point's figures after its leading columns: mean, std, se, min, max
std::string point_row(const CurvePoint& p) {
  return format_number(p.mean) + ',' + format_number(p.std) + ',' + format_number(p.se) + ',' + std::to_string(p.min) +
         ',' + std::to_string(p.max) + '\n';
}
}  // namespace

std::string curves_csv(const ResultsDoc& doc) {
  std::string out = "attempt,algorithm,mean,std,se,min,max\n";
  for (const AlgorithmResult& a : doc.algorithms)
    for (std::size_t k = 0; k < a.curve.size(); ++k)
      out += std::to_string(k + 1) + ',' + a.summary.name + ',' + point_row(a.curve[k]);
  return out;
}

std::string agent_curves_csv(const ResultsDoc& doc) {
  std::string out = "attempt,algorithm,agent,mean,std,se,min,max\n";
  for (const AlgorithmResult& a : doc.algorithms)
    for (std::size_t i = 0; i < a.agent_curves.size(); ++i)
      for (std::size_t k = 0; k < a.agent_curves[i].size(); ++k)
        out += std::to_string(k + 1) + ',' + a.summary.name + ',' + std::to_string(i + 1) + ',' +
               point_row(a.agent_curves[i][k]);
  return out;
}

std::string evaluation_csv(const ResultsDoc& doc) {
  std::string out = "attempt,algorithm,mean,std,se\n";
  for (const AlgorithmResult& a : doc.algorithms)
    for (const EvaluationPoint& p : a.evaluation)
      out += std::to_string(p.attempt) + ',' + a.summary.name + ',' + format_number(p.mean) + ',' +
             format_number(p.std) + ',' + format_number(p.se) + '\n';
  return out;
}

std::string pheromone_csv(const ResultsDoc& doc) {
  const Grid grid = doc.world->grid();
  std::string out = "algorithm,attempt,x,y,level\n";
  for (const AlgorithmResult& a : doc.algorithms)
    for (const FieldSnapshot& f : a.pheromone)
      for (int i = 0; i < static_cast<int>(f.level.size()); ++i) {
        const Cell c = grid.cell(i);
        out += a.summary.name + ',' + std::to_string(f.attempt) + ',' + std::to_string(c.x) + ',' +
               std::to_string(c.y) + ',' + format_number(static_cast<double>(f.level[i])) + '\n';
      }
  return out;
}

std::string paths_csv(const ResultsDoc& doc) {
  const Grid grid = doc.world->grid();
  std::string out = "algorithm,agent,step,x,y\n";
  for (const AlgorithmResult& a : doc.algorithms)
    for (std::size_t i = 0; i < a.greedy_paths.size(); ++i)
      for (std::size_t k = 0; k < a.greedy_paths[i].size(); ++k) {
        const Cell c = grid.cell(a.greedy_paths[i][k]);
        out += a.summary.name + ',' + std::to_string(i + 1) + ',' + std::to_string(k) + ',' + std::to_string(c.x) +
               ',' + std::to_string(c.y) + '\n';
      }
  return out;
}

namespace {
// the world ⇒ its record: name, file, size, obstacles and how its goal moves
ordered world_json(const WorldDef& w, const std::string& source) {
  return {{"name", w.name},
          {"source", source},
          {"size", w.size},
          {"fixed_obstacles", w.obstacles.size()},
          {"moving_obstacles", w.moving_obstacles.size()},
          {"goal_moves", w.goal.motion == GoalMotion::fixed         ? "fixed"
                         : w.goal.motion == GoalMotion::per_attempt ? "per_attempt"
                                                                    : "per_step"},
          {"agents_block", w.agents_block}};
}

// the optima per goal ⇒ optimal_length, optimal_lengths, and the bound among moving obstacles
void add_optima(ordered& j, const ResultsDoc& doc, const Grid& grid) {
  j["optimal_length"] = rounded(mean_length(doc.optima));
  ordered per_goal = ordered::array();
  for (const GoalOptimum& o : doc.optima)
    per_goal.push_back(
        {{"goal", cell_json(grid, o.goal)}, {"length", o.length}, {"exact", o.exact}, {"shortest_paths", o.paths}});
  j["optimal_lengths"] = per_goal;
  // moving obstacles: the lower bound of walks among them (their cells free; docs/semantics.md §4)
  if (!doc.free_optima.empty()) j["optimal_length_movers_free"] = rounded(mean_length(doc.free_optima));
}

// a moving goal, a transition model ⇒ search_optimum and model, each only where the run has it
void add_goal_search_and_model(ordered& j, const ResultsDoc& doc) {
  const WorldDef& w = *doc.world;
  // a goal that moves: what a searcher that does not observe it can do (fixed goals keep their bytes)
  if (w.goal_moves() && !w.own_goals()) j["search_optimum"] = search_optimum_json(GridModel::build(w), doc.search);
  // only runs on a transition model have it: other summaries keep their bytes
  if (doc.model_start_value)
    j["model"] = {{"file", doc.params->plan.model},
                  {"start_value", rounded(*doc.model_start_value)},
                  {"gamma", rounded(doc.params->learn.gamma)}};
}

// one algorithm's summary ⇒ its figures, each rounded, null where there is none
ordered algorithm_figures(const AlgorithmSummary& s) {
  ordered per_agent = ordered::array();
  for (double v : s.agent_converged_lengths) per_agent.push_back(rounded(v));
  return {{"greedy_length_mean", rounded(s.greedy_length_mean)},
          {"optimal_fraction", rounded(s.optimal_fraction)},
          {"greedy_success", rounded(s.greedy_success)},
          {"greedy_length", s.greedy_length ? rounded(*s.greedy_length) : ordered(nullptr)},
          {"converged_length", rounded(s.converged_length)},
          {"attempts_to_converge", s.attempts_to_converge ? rounded(*s.attempts_to_converge) : ordered(nullptr)},
          {"converge_censored", rounded(s.converge_censored)},
          {"reference_length", s.reference_length ? rounded(*s.reference_length) : ordered(nullptr)},
          {"attempts_to_plateau", s.attempts_to_plateau ? ordered(*s.attempts_to_plateau) : ordered(nullptr)},
          {"first_attempt_mean", rounded(s.first_attempt_mean)},
          {"agent_steps", s.agent_steps},
          {"q_abs_max", rounded(s.q_abs_max)},
          {"cohesion", s.cohesion ? rounded(*s.cohesion) : ordered(nullptr)},
          {"agent_converged_lengths", per_agent},
          {"intervals", intervals_json(s.intervals)}};
}

// what the twin counted, and whether the robots drove on the engine's pose ⇒ the twin's record
ordered twin_json(const TwinCounts& t, bool oracle) {
  return {{"primitives", t.primitives},
          {"collisions", t.collisions},
          {"robot_contacts", t.robot_contacts},
          {"robot_contact_seconds", rounded(t.robot_contact_seconds)},
          {"glide_contacts", t.glide_contacts},
          {"timeouts", t.timeouts},
          {"held_moves", t.held},
          {"transition_agreement", t.primitives > 0
                                       ? rounded(static_cast<double>(t.agreements) / static_cast<double>(t.primitives))
                                       : ordered(nullptr)},
          // the robots drove on the engine's own pose, which no real robot has
          {"oracle", oracle}};
}

// a goal band's evaluation ⇒ greedy_by_goal, in the order of optimal_lengths, and greedy_loops
void add_goal_band(ordered& entry, const AlgorithmSummary& s, const ResultsDoc& doc, const Grid& grid) {
  ordered by_goal = ordered::array();
  for (std::size_t g = 0; g < s.per_goal.size() && g < doc.optima.size(); ++g)
    by_goal.push_back({{"goal", cell_json(grid, doc.optima[g].goal)},
                       {"greedy_length_mean", rounded(s.per_goal[g].length_mean)},
                       {"optimal_fraction", rounded(s.per_goal[g].optimal_fraction)}});
  entry["greedy_by_goal"] = by_goal;
  if (s.loops > 0)
    entry["greedy_loops"] = {
        {"walks", s.loops}, {"in_band", rounded(s.loops_in_band)}, {"mean_length", rounded(s.loop_length)}};
}

// the algorithms' results ⇒ one entry per algorithm name, with the twin and the goal band where
// the run has them
ordered algorithms_json(const ResultsDoc& doc, const Grid& grid) {
  ordered algos = ordered::object();
  for (const AlgorithmResult& a : doc.algorithms) {
    const AlgorithmSummary& s = a.summary;
    algos[s.name] = algorithm_figures(s);
    // runs on the robots: what the twin counted (the grid's summaries keep their bytes)
    if (s.twin) algos[s.name]["twin"] = twin_json(*s.twin, doc.params->plan.noise.localization == Localization::truth);
    // a goal band: the evaluation per goal cell (a fixed goal's summary keeps its bytes)
    if (s.per_goal.size() > 1) add_goal_band(algos[s.name], s, doc, grid);
  }
  return algos;
}
}  // namespace

std::string summary_json(const ResultsDoc& doc) {
  const Grid grid = doc.world->grid();
  ordered j;
  j["swarmnav_version"] = SWARMNAV_VERSION;
  j["world"] = world_json(*doc.world, doc.world_source);
  add_optima(j, doc, grid);
  add_goal_search_and_model(j, doc);
  j["parameters"] = params_to_json(*doc.params);
  j["algorithms"] = algorithms_json(doc, grid);
  return j.dump(2) + "\n";
}

std::string timing_json(const ResultsDoc& doc) {
  ordered j;
  j["wall_seconds"] = rounded(doc.wall_seconds);
  j["threads"] = doc.threads;
  ordered algos = ordered::object();
  const int runs = doc.params->plan.runs;
  for (const AlgorithmResult& a : doc.algorithms) {
    const AlgorithmSummary& s = a.summary;
    algos[s.name] = {
        {"seconds", rounded(s.seconds)},
        {"seconds_per_run", rounded(s.seconds / runs)},
        {"agent_steps_per_second", rounded(s.seconds > 0 ? static_cast<double>(s.agent_steps) / s.seconds : 0.0)},
        {"lanes", a.in_lanes}};
  }
  j["algorithms"] = algos;
  return j.dump(2) + "\n";
}

void write_results(const std::string& dir, const ResultsDoc& doc) {
  std::vector<FileContent> files{{dir + "/curves.csv", curves_csv(doc)}};
  if (doc.params->plan.agents > 1) files.push_back({dir + "/agent_curves.csv", agent_curves_csv(doc)});
  const bool evaluated = doc.params->plan.evaluate_every > 0;
  if (evaluated) files.push_back({dir + "/evaluation.csv", evaluation_csv(doc)});
  bool fields = false;
  for (const AlgorithmResult& a : doc.algorithms) fields = fields || !a.pheromone.empty();
  if (fields) files.push_back({dir + "/pheromone.csv", pheromone_csv(doc)});
  files.push_back({dir + "/paths.csv", paths_csv(doc)});
  files.push_back({dir + "/timing.json", timing_json(doc)});
  files.push_back({dir + "/summary.json", summary_json(doc)});
  write_files_atomic(files);
  // one run's files only: a single-agent run into the directory of an earlier multi-agent
  // one must not leave that run's agent curves beside its own
  if (doc.params->plan.agents == 1) std::remove((dir + "/agent_curves.csv").c_str());
  if (!fields) std::remove((dir + "/pheromone.csv").c_str());
  if (!evaluated) std::remove((dir + "/evaluation.csv").c_str());
}

namespace {

// the world a record names: a summary's is an object with its name, a validation's the name
nlohmann::json recorded_world_name(const nlohmann::json& world) {
  return world.is_object() ? world.value("name", nlohmann::json()) : world;
}

// InputError when the record `name` in `dir` (summary.json of run, validation.json of
// validate) is not one of ours or is of another world or other parameters
void refuse_another_record(const std::string& dir, const std::string& name, const std::string& what,
                           const std::string& flag, const WorldDef& world, const std::string& world_source,
                           const ExperimentParams& params) {
  const std::string path = dir + "/" + name;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return;
  const std::string hint = "; remove it or choose another " + flag;
  const InputError alien(flag, "", "'" + path + "' is not a swarmnav " + what + hint);
  nlohmann::json old;
  try {
    old = json_read::parse(json_read::read_text(path), path);
  } catch (const InputError&) {
    throw alien;
  }
  if (!old.is_object() || !old.contains("world") || !old.contains("parameters")) throw alien;
  // a summary's world is its name and file; a validation names the world only
  const nlohmann::json& w = old["world"];
  if (!(w.is_object() || w.is_string())) throw alien;
  // the first difference names what makes it another run
  const auto differs = [&](const std::string& key, const nlohmann::json& there, const nlohmann::json& here) {
    throw InputError(
        flag, "",
        "'" + dir + "' holds another run (" + key + " " + there.dump() + " there, " + here.dump() + " here)" + hint);
  };
  const nlohmann::json name_there = recorded_world_name(w);
  if (name_there != nlohmann::json(world.name)) differs("world", name_there, world.name);
  if (w.is_object() && w.value("source", nlohmann::json()) != nlohmann::json(world_source))
    differs("world file", w.value("source", nlohmann::json()), world_source);
  const nlohmann::json now = nlohmann::json::parse(params_to_json(params).dump());
  const nlohmann::json& then = old["parameters"];
  for (auto it = now.begin(); it != now.end(); ++it)
    if (!then.is_object() || !then.contains(it.key()) || then[it.key()] != it.value())
      differs(it.key(), then.is_object() ? then.value(it.key(), nlohmann::json()) : nlohmann::json(), it.value());
}

}  // namespace

void refuse_another_run(const std::string& dir, const std::string& flag, const WorldDef& world,
                        const std::string& world_source, const ExperimentParams& params) {
  refuse_another_record(dir, "summary.json", "summary", flag, world, world_source, params);
  refuse_another_record(dir, "validation.json", "validation", flag, world, world_source, params);
}

void refuse_foreign_results(const std::string& record, const WorldDef& world) {
  nlohmann::json doc = json_read::parse(json_read::read_text(record), record);
  const auto alien = [&](const std::string& why) { throw InputError(record, "world", why); };
  if (!doc.is_object() || !doc.contains("world")) alien("missing: not a swarmnav summary or validation");
  const nlohmann::json& w = doc["world"];
  const nlohmann::json name = recorded_world_name(w);
  if (!name.is_string()) alien("expected the world's name");
  const std::string there = name.get<std::string>();
  if (there != world.name)
    alien("the results are of world '" + there + "', not of '" + world.name +
          "' (--world): give the world they were made on");
  if (w.is_object() && w.contains("size") && w["size"] != nlohmann::json(world.size))
    alien("the results are of a " + w["size"].dump() + "-cell grid, the world is " + std::to_string(world.size));
}

}  // namespace swarmnav
