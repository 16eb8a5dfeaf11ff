// swarmnav run: train the chosen algorithms on a world and write curves and summary
#include <cstdio>
#include <string>
#include <vector>
#include <iostream>
#include <memory>
#include <optional>

#include "cli/commands.hpp"
#include "experiment/experiment.hpp"
#include "io/atomic_file.hpp"
#include "io/input_error.hpp"
#include "io/spec_json.hpp"
#include "io/world_json.hpp"

namespace swarmnav::cli {

namespace {

struct RunOptions {
  std::string world;
  std::string spec;
  std::vector<std::string> settings;
  // flags are shorthands for --set name=value, applied last; kept as text so that one
  // parser (and one error message) serves the flag, the --set and the spec file
  std::vector<std::pair<std::string, std::optional<std::string>>> flags{
      {"algo", {}}, {"agents", {}}, {"runs", {}}, {"attempts", {}}, {"max_steps", {}}, {"seed", {}}, {"env", {}}, {"robot", {}}};
  int threads = 0;
  std::string out;
  std::string swarm_preset;
  int pheromone_every = 0;
  bool quiet = false;
  bool help_params = false;
};

void print_table(const ResultsDoc& doc, const std::string& dir) {
  const RunPlan& plan = doc.params->plan;
  std::printf("%s: %d agent%s, %d runs × %d attempts (cap %d), optimal length %.2f\n", doc.world->name.c_str(),
              plan.agents, plan.agents == 1 ? "" : "s", plan.runs, plan.attempts, plan.max_steps,
              mean_length(doc.optima));
  std::printf("%-16s %10s %9s %10s %9s %11s %9s\n", "algorithm", "greedy", "optimal", "converged", "settles",
              "first try", "seconds");
  for (const AlgorithmResult& a : doc.algorithms) {
    const AlgorithmSummary& s = a.summary;
    const std::string settles = s.attempts_to_converge ? std::to_string(*s.attempts_to_converge) : "never";
    std::printf("%-16s %10.2f %8.1f%% %10.2f %9s %11.1f %9.2f\n", s.name.c_str(), s.greedy_length_mean,
                100.0 * s.optimal_fraction, s.converged_length, settles.c_str(), s.first_attempt_mean, s.seconds);
  }
  std::printf("results: %s/curves.csv%s, %s/summary.json, %s/timing.json\n", dir.c_str(),
              plan.agents > 1 ? (", " + dir + "/agent_curves.csv").c_str() : "", dir.c_str(), dir.c_str());
}

int run(const RunOptions& o) {
  if (o.help_params) {
    std::cout << "parameters (--set name=value, or keys of a --spec JSON object):\n" << params_help();
    return kOk;
  }
  // inputs first, all of them, before anything is written
  const bool embedded = o.world.empty();
  const std::string source = embedded ? kEmbeddedWorldSource : o.world;
  const WorldDef world = embedded ? parse_world(embedded_default_world(), source) : load_world(o.world);
  ParamSet set;
  if (!o.swarm_preset.empty()) set.apply_swarm_preset(o.swarm_preset, "--swarm-preset");
  if (!o.spec.empty()) set.apply_spec_file(o.spec);
  for (const std::string& s : o.settings) set.apply_setting(s, "--set");
  for (const auto& [name, value] : o.flags)
    if (value) set.apply_setting(name + "=" + *value, "--" + (name == "max_steps" ? std::string("max-steps") : name));
  set.check();
  check_experiment(world, source, set.params, o.threads, RecordOptions{o.pheromone_every});
  const std::string dir = o.out.empty() ? "results/" + world.name : o.out;
  prepare_output_dir(dir, "--out", kResultFiles);

  const ResultsDoc doc = run_experiment(world, source, set.params, o.threads, RecordOptions{o.pheromone_every});
  write_results(dir, doc);
  if (!o.quiet) print_table(doc, dir);
  return kOk;
}

}  // namespace

void add_run(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("run", "train learners on a world; write curves.csv, summary.json, timing.json");
  auto o = std::make_shared<RunOptions>();
  cmd->add_option("--world", o->world, "world file (default: thesis case I(a), built in)");
  cmd->add_option("--spec", o->spec, "experiment spec: a JSON object of parameters");
  cmd->add_option("--set", o->settings, "parameter override name=value (repeatable; see --help-params)");
  auto& f = o->flags;
  cmd->add_option("--algo", f[0].second, "algorithm: q, sarsa, a comma-separated list, or all (default all)");
  cmd->add_option("--agents", f[1].second, "agents learning at once (default 1)");
  cmd->add_option("--runs", f[2].second, "independent runs averaged (default 100)");
  cmd->add_option("--attempts", f[3].second, "attempts per run (default 2500)");
  cmd->add_option("--max-steps", f[4].second, "step cap per attempt (default 5000)");
  cmd->add_option("--seed", f[5].second, "base seed (default 1)");
  cmd->add_option("--env", f[6].second, "grid (the exact cell model, default) or physics (robots in Bullet)");
  cmd->add_option("--robot", f[7].second, "physics: robot model file (default: the built-in TurtleBot3 Burger)");
  cmd->add_option("--threads", o->threads, "worker threads, 0 for every core (default 0)")->check(CLI::Range(0, 1024));
  cmd->add_option("--out", o->out, "output directory (default results/<world name>)");
  cmd->add_option("--swarm-preset", o->swarm_preset, "swarm settings: default | literature (applied first)");
  cmd->add_option("--pheromone-every", o->pheromone_every,
                  "Phe-*: write run 0's pheromone field after every k-th attempt to pheromone.csv")
      ->check(CLI::Range(0, 10'000'000));
  cmd->add_flag("--quiet", o->quiet, "print nothing on success");
  cmd->add_flag("--help-params", o->help_params, "list every parameter with its default and exit");
  cmd->callback([&action, o] { action = [o] { return run(*o); }; });
}

}  // namespace swarmnav::cli
