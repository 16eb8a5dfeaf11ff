// swarmnav render: the figures of a finished run (and of a validation's pose trace) as PNG;
// also the --render of run and validate
#include <cstdio>
#include <memory>

#include "cli/commands.hpp"
#include "cli/figures_output.hpp"
#include "cli/robot_drawing.hpp"
#include "io/input_error.hpp"
#include "io/output_dir.hpp"
#include "io/pose_trace_csv.hpp"
#include "io/robot_json.hpp"
#include "io/scan_trace_csv.hpp"
#include "io/world_json.hpp"

namespace swarmnav::cli {

namespace {
struct RenderOptions {
  std::string world, results, trace, scans, robot, out;
  int size = 1024;
  bool quiet = false;
};

int render(const RenderOptions& o, const SignalStop& stop) {
  // every input read and checked against the world before anything is drawn or written
  const WorldDef world = load_world(o.world);
  const std::string dir = output_path(o.out, "renders/" + world.name);
  if (!o.scans.empty() && o.trace.empty())
    throw InputError("--scans", "", "needs the poses.csv of the same validation (--trace)");
  if (o.results.empty() && o.trace.empty())
    throw InputError("--results", "", "give a run directory (--results DIR) or a pose trace (--trace poses.csv)");
  std::vector<Figure> figures;
  const FigureOptions options{o.size};
  if (!o.results.empty()) figures = run_figures(world, o.results, options);
  stop.check();
  if (!o.trace.empty()) {
    const PoseTrace trace = read_pose_trace(o.trace);
    if (trace.empty()) throw InputError(o.trace, "", "the trace has no poses");
    refuse_trace_of_another_world(world, trace, o.trace);
    const ScanTrace scans = o.scans.empty() ? ScanTrace{} : read_scan_trace(o.scans);
    // a scan was taken where a robot was: on the same arena as the poses
    PoseTrace scan_poses;
    for (const ScanSample& s : scans) scan_poses.push_back({s.rollout, s.agent, 0, s.time, s.x, s.y, s.heading});
    if (!o.scans.empty()) refuse_trace_of_another_world(world, scan_poses, o.scans);
    const RobotDrawing robot = robot_drawing(o.robot);
    for (Figure& f :
         validation_figures(world, trace, robot, world.name + " · robots' trajectories, rollout 0", options, scans))
      figures.push_back(std::move(f));
  }
  stop.check();
  OutputDir out(dir, "--out", OutputKind::renders);
  write_figures(out, figures);
  if (!o.quiet) print_figures(dir, figures);
  return kOk;
}
}  // namespace

void add_render(CLI::App& app, Command& command) {
  auto* cmd =
      app.add_subcommand("render", "draw a run's path snapshots, learning curves, pheromone maps and 3-D view as PNG");
  auto o = std::make_shared<RenderOptions>();
  cmd->add_option("--world", o->world, "the world the run was made on")->check(kPath)->required();
  cmd->add_option("--results", o->results, "a run's output directory (paths.csv, curves.csv, pheromone.csv)")
      ->check(kPath);
  cmd->add_option("--trace", o->trace, "a validation's poses.csv: trajectories.png and view3d.png")->check(kPath);
  cmd->add_option("--scans", o->scans, "a validation's scans.csv (validate --record-scans): scans.png, with --trace")
      ->check(kPath);
  cmd->add_option("--robot", o->robot, "robot model file for the 3-D view (default: the built-in TurtleBot3 Burger)")
      ->check(kPath);
  cmd->add_option("--out", o->out, "output directory (default renders/<world name>)")->check(kPath);
  cmd->add_option("--size", o->size, "image side in pixels (default 1024)")->check(CLI::Range(kMinFigureSize, 4096));
  cmd->add_flag("--quiet", o->quiet, "print nothing on success");
  cmd->callback([&command, o] { command = [o](const SignalStop& stop) { return render(*o, stop); }; });
}

}  // namespace swarmnav::cli
