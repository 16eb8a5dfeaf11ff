// swarmnav export: the arena, the robots and their trajectories of one validate rollout as a
// binary glTF file (.glb) for Blender
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>

#include "cli/commands.hpp"
#include "cli/figures_output.hpp"
#include "cli/robot_drawing.hpp"
#include "experiment/figures.hpp"
#include "io/input_error.hpp"
#include "io/output_dir.hpp"
#include "io/pose_trace_csv.hpp"
#include "io/robot_json.hpp"
#include "io/world_json.hpp"
#include "render/arena_scene.hpp"
#include "render/gltf_export.hpp"
#include "render/mesh.hpp"

namespace swarmnav::cli {

namespace {
struct ExportOptions {
  std::string world, trace, robot, out;
  std::optional<int> rollout;
};

// the rollout to draw: --rollout if given (it must be in the trace), else the trace's first
int pick_rollout(const ExportOptions& o, const PoseTrace& trace) {
  std::set<int> rollouts;
  for (const PoseSample& p : trace) rollouts.insert(p.rollout);
  if (!o.rollout) return rollouts.empty() ? 0 : *rollouts.begin();
  if (o.trace.empty()) throw InputError("--rollout", "", "needs --trace");
  if (!rollouts.contains(*o.rollout))
    throw InputError("--rollout", "",
                     "rollout " + std::to_string(*o.rollout) + " is not in " + o.trace +
                         (rollouts.empty() ? " (it has no rows)"
                                           : " (it has rollouts " + std::to_string(*rollouts.begin()) + ".." +
                                                 std::to_string(*rollouts.rbegin()) + ")"));
  return *o.rollout;
}

// an existing --out may be replaced only if it is a glTF binary (its magic, "glTF"), never a
// file of another kind: not the world it was made from, not a trace
bool is_glb(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[4] = {};
  return in.read(magic, 4) && std::string_view(magic, 4) == "glTF";
}

int export_command(const ExportOptions& o, const SignalStop& stop) {
  // every input read and checked before anything is written
  const WorldDef world = load_world(o.world);
  const PoseTrace trace = o.trace.empty() ? PoseTrace{} : read_pose_trace(o.trace);
  if (!o.trace.empty()) refuse_trace_of_another_world(world, trace, o.trace);
  const int rollout = pick_rollout(o, trace);
  const RobotDrawing robot = robot_drawing(o.robot);
  const OutputFile out(o.out, "--out", "glTF binary", is_glb);

  const render::ArenaScene scene = render::arena_scene(world, trace, rollout);
  const std::vector<std::uint8_t> glb = render::export_glb(scene, robot.mesh ? &*robot.mesh : nullptr, robot.def);
  const render::GltfSummary summary = render::gltf_summary(scene);
  stop.check();
  out.write(std::string_view(reinterpret_cast<const char*>(glb.data()), glb.size()));
  const std::size_t n = scene.robots.size();
  const std::string robots = o.trace.empty() ? "the arena alone (no --trace)"
                                             : std::to_string(n) + (n == 1 ? " robot" : " robots") + " of rollout " +
                                                   std::to_string(rollout) + ", " + robot.note;
  std::printf("%s: %d nodes, %d meshes, %zu bytes; %s\n", o.out.c_str(), summary.nodes, summary.meshes, glb.size(),
              robots.c_str());
  return kOk;
}
}  // namespace

void add_export(CLI::App& app, Command& command) {
  auto* cmd =
      app.add_subcommand("export", "write the arena, robots and trajectories as a glTF binary (.glb) for Blender");
  auto o = std::make_shared<ExportOptions>();
  cmd->add_option("--world", o->world, "world file")->check(kPath)->required();
  cmd->add_option("--trace", o->trace, "poses.csv written by swarmnav validate (default: the arena alone)")
      ->check(kPath);
  cmd->add_option("--rollout", o->rollout, "the rollout of the trace to draw (default: its first)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--robot", o->robot,
                  "robot model file whose mesh draws the robots (default: the built-in TurtleBot3 Burger)")
      ->check(kPath);
  cmd->add_option("--out", o->out, "the .glb file to write")->check(kPath)->required();
  cmd->callback([&command, o] { command = [o](const SignalStop& stop) { return export_command(*o, stop); }; });
}

}  // namespace swarmnav::cli
