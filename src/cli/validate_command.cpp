// swarmnav validate: train (on the cell model, a calibrated model or the robots), drive the
// greedy policy with the robots
#include <cstdio>
#include <memory>
#include <optional>

#include "cli/commands.hpp"
#include "cli/figures_output.hpp"
#include "cli/inputs.hpp"
#include "cli/interrupt.hpp"
#include "cli/robot_drawing.hpp"
#include "experiment/validation.hpp"
#include "io/output_dir.hpp"
#include "io/results.hpp"

namespace swarmnav::cli {

namespace {
struct ValidateOptions {
  InputOptions inputs;
  int rollouts = 10;
  std::string out;
  bool quiet = false;
  bool render = false;
  bool record_scans = false;
};

int validate(const ValidateOptions& o, const SignalStop& stop) {
  const Inputs in = read_inputs(o.inputs, true);
  const std::string dir = output_path(o.out, "results/" + in.world.name + "-validation");
  const ExperimentParams& params = in.set.params;
  check_validation(in.world, in.source, params, in.files, o.rollouts, o.inputs.threads);
  // the drawing's meshes too are read before anything is written
  const std::optional<RobotDrawing> drawing =
      o.render ? std::optional<RobotDrawing>(robot_drawing(params.plan.robot)) : std::nullopt;
  OutputDir out(dir, "--out", OutputKind::run, kValidationFiles, "validation.json");
  refuse_another_run(dir, "--out", in.world, in.source, params);
  std::optional<OutputDir> renders;
  if (o.render) renders.emplace(dir + "/renders", "--out", OutputKind::renders);
  ValidationReport r;
  try {
    r = validate_on_robots(in.world, in.source, params, in.files, o.rollouts, o.inputs.threads, stop.flag(), true,
                           nullptr, o.record_scans);
    stop.check();
  } catch (const Interrupted&) {
    return stop.report("nothing was written to " + dir + "; run the same command again to start over");
  }
  write_validation(dir, in.world, params, r);
  out.keep();
  std::vector<Figure> figures;
  if (renders) {
    const std::string title = in.world.name + " · " + r.algorithm + " driven by the robots (rollout 0)";
    figures = validation_figures(in.world, r.poses, *drawing, title, {}, r.scan_trace);
    write_figures(*renders, figures);
  }
  if (o.quiet) return kOk;
  std::printf("%s: %s trained on %s, driven by %d robot%s, %d rollouts\n", in.world.name.c_str(), r.algorithm.c_str(),
              trained_on(params.plan.env).c_str(), params.plan.agents, params.plan.agents == 1 ? "" : "s", r.rollouts);
  std::printf("success %.0f%%, steps %.2f (cell model %.2f), collisions %lld, timeouts %lld, agreement %.2f%%\n",
              100.0 * r.successes / r.rollouts, r.steps_mean, r.grid_steps_mean, static_cast<long long>(r.collisions),
              static_cast<long long>(r.timeouts),
              r.primitives ? 100.0 * static_cast<double>(r.agreements) / static_cast<double>(r.primitives) : 0.0);
  std::printf(
      "robot contacts %lld (%.2f s), glide contacts %lld, held moves %lld; a joint step %.2f s mean, %.2f s max\n",
      static_cast<long long>(r.robot_contact_events), r.robot_contact_seconds, static_cast<long long>(r.glide_contacts),
      static_cast<long long>(r.held), r.joint_step_seconds_mean, r.joint_step_seconds_max);
  if (params.plan.noise.localization != Localization::truth)
    std::printf("localization %s: %lld cells misread, %lld false arrivals (not counted as successes)\n",
                std::string(enum_name(params.plan.noise.localization)).c_str(), static_cast<long long>(r.misread_cells),
                static_cast<long long>(r.false_arrivals));
  if (params.plan.noise.localization != Localization::truth)
    std::printf("localization error %.1f mm mean, %.1f mm max\n", 1000 * r.belief_error_mean,
                1000 * r.belief_error_max);
  if (r.scans > 0)
    std::printf("lidar: %lld scans, %lld matched to the map\n", static_cast<long long>(r.scans),
                static_cast<long long>(r.scan_fixes));
  std::printf("pose error: %.1f mm mean, %.1f mm max, %.2f deg mean, %.2f deg max; %.0f s simulated\n",
              1000 * r.position_error_mean, 1000 * r.position_error_max, r.heading_error_mean, r.heading_error_max,
              r.sim_seconds);
  std::printf("results: %s/validation.json, %s/poses.csv%s%s\n", dir.c_str(), dir.c_str(),
              r.scan_trace.empty() ? "" : ", ", r.scan_trace.empty() ? "" : (dir + "/scans.csv").c_str());
  if (o.render) print_figures(dir + "/renders", figures);
  return kOk;
}
}  // namespace

void add_validate(CLI::App& app, Command& command) {
  auto* cmd = app.add_subcommand("validate",
                                 "train (on the cell model, a calibrated model or the robots: --env), then drive the "
                                 "greedy policy with the robots");
  auto o = std::make_shared<ValidateOptions>();
  add_input_options(cmd, o->inputs);
  cmd->add_option("--rollouts", o->rollouts, "policies trained (runs 0..K-1) and driven once each (default 10)")
      ->check(CLI::Range(1, 10000));
  cmd->add_option("--out", o->out, "output directory (default results/<world name>-validation)")->check(kPath);
  cmd->add_flag("--quiet", o->quiet, "print nothing on success");
  cmd->add_flag("--render", o->render, "also draw the trajectories and the 3-D view into <out>/renders");
  cmd->add_flag(
      "--record-scans", o->record_scans,
      "physics: keep every lidar scan with the true and believed poses in <out>/scans.csv (with --render: scans.png)");
  cmd->callback([&command, o] { command = [o](const SignalStop& stop) { return validate(*o, stop); }; });
}

}  // namespace swarmnav::cli
