// swarmnav run: train the chosen algorithms on a world and write curves and summary
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/figures_output.hpp"
#include "cli/inputs.hpp"
#include "cli/interrupt.hpp"
#include "cli/lane_option.hpp"
#include "experiment/experiment.hpp"
#include "io/input_error.hpp"
#include "io/output_dir.hpp"
#include "io/spec_json.hpp"
#include "io/world_json.hpp"

namespace swarmnav::cli {

namespace {

struct RunOptions {
  InputOptions inputs;
  std::string out, simd;
  int pheromone_every = 0;
  bool quiet = false;
  bool help_params = false;
  bool render = false;
};

void print_table(const ResultsDoc& doc, const std::string& dir) {
  const RunPlan& plan = doc.params->plan;
  std::printf("%s: %d agent%s, %d runs × %d attempts (cap %d), optimal length %.2f\n", doc.world->name.c_str(),
              plan.agents, plan.agents == 1 ? "" : "s", plan.runs, plan.attempts, plan.max_steps,
              mean_length(doc.optima));
  // greedy: the mean length of the greedy walks that arrive (success: the share that do);
  // converges: the mean attempt from which the evaluation curve stays near the reference optimum
  std::printf("%-16s %8s %8s %9s %10s %10s %11s %9s\n", "algorithm", "success", "greedy", "optimal", "converged",
              "converges", "first try", "seconds");
  for (const AlgorithmResult& a : doc.algorithms) {
    const AlgorithmSummary& s = a.summary;
    char settles[32] = "-";  // without a yardstick (a goal moving every step, or no evaluation curve)
    if (s.attempts_to_converge) std::snprintf(settles, sizeof settles, "%.0f", *s.attempts_to_converge);
    char greedy[32] = "-";  // no walk arrived
    if (s.greedy_length) std::snprintf(greedy, sizeof greedy, "%.2f", *s.greedy_length);
    std::printf("%-16s %7.1f%% %8s %8.1f%% %10.2f %10s %11.1f %9.2f\n", s.name.c_str(), 100.0 * s.greedy_success,
                greedy, 100.0 * s.optimal_fraction, s.converged_length, settles, s.first_attempt_mean, s.seconds);
  }
  std::string files = dir + "/curves.csv";
  if (plan.agents > 1) files += ", " + dir + "/agent_curves.csv";
  if (plan.evaluate_every > 0) files += ", " + dir + "/evaluation.csv";
  std::printf("results: %s, %s/summary.json, %s/timing.json\n", files.c_str(), dir.c_str(), dir.c_str());
}

int run(const RunOptions& o, const SignalStop& stop) {
  if (o.help_params) {
    std::cout << "parameters (--set name=value, or keys of a --spec JSON object):\n" << params_help();
    return kOk;
  }
  // inputs first, all of them, before anything is written
  const Inputs in = read_inputs(o.inputs);
  const WorldDef& world = in.world;
  const std::string& source = in.source;
  const ParamSet& set = in.set;
  const LaneOptions lanes = lane_options(o.simd);
  check_experiment(world, source, set.params, in.files, o.inputs.threads,
                   RecordOptions{o.pheromone_every, nullptr, lanes});
  const std::string dir = output_path(o.out, "results/" + world.name);
  OutputDir out(dir, "--out", OutputKind::run, kResultFiles, "summary.json");
  refuse_another_run(dir, "--out", world, source, set.params);
  std::optional<OutputDir> renders;
  if (o.render) renders.emplace(dir + "/renders", "--out", OutputKind::renders);

  // SIGINT or SIGTERM: the runs unwind between attempts (and between the statistics' stages),
  // nothing is written and the folders the claims made go again
  ResultsDoc doc;
  try {
    doc = run_experiment(world, source, set.params, in.files, o.inputs.threads,
                         RecordOptions{o.pheromone_every, stop.flag(), lanes});
    stop.check();
  } catch (const Interrupted&) {
    return stop.report("nothing was written to " + dir + "; run the same command again to start over");
  }
  write_results(dir, doc);
  out.keep();
  if (!o.quiet) print_table(doc, dir);
  if (renders) {
    // the figures from the files just written, so that `swarmnav render` makes the same ones
    const std::vector<Figure> figures = run_figures(world, dir);
    write_figures(*renders, figures);
    if (!o.quiet) print_figures(renders->path(), figures);
  }
  return kOk;
}

}  // namespace

void add_run(CLI::App& app, Command& command) {
  auto* cmd = app.add_subcommand("run", "train learners on a world; write curves.csv, summary.json, timing.json");
  auto o = std::make_shared<RunOptions>();
  add_input_options(cmd, o->inputs);
  cmd->add_option("--out", o->out, "output directory (default results/<world name>)")->check(kPath);
  cmd->add_option("--pheromone-every", o->pheromone_every,
                  "Phe-*: write run 0's pheromone field after every k-th attempt to pheromone.csv")
      ->check(CLI::Range(0, 10'000'000));
  add_simd_option(cmd, o->simd);
  cmd->add_flag("--quiet", o->quiet, "print nothing on success");
  cmd->add_flag("--render", o->render, "also draw the path snapshots, curves and pheromone maps into <out>/renders");
  cmd->add_flag("--help-params", o->help_params, "list every parameter with its default and exit");
  cmd->callback([&command, o] { command = [o](const SignalStop& stop) { return run(*o, stop); }; });
}

}  // namespace swarmnav::cli
