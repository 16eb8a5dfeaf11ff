// swarmnav export: the arena, the robots and their trajectories of one validate rollout as a
// binary glTF file (.glb) for Blender
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>

#include "cli/commands.hpp"
#include "experiment/figures.hpp"
#include "io/atomic_file.hpp"
#include "io/input_error.hpp"
#include "io/pose_trace_csv.hpp"
#include "io/robot_json.hpp"
#include "io/world_json.hpp"
#include "render/arena_scene.hpp"
#include "render/gltf_export.hpp"
#include "render/mesh.hpp"

namespace swarmnav::cli {

namespace {
namespace fs = std::filesystem;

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
    throw InputError("--rollout", "", "rollout " + std::to_string(*o.rollout) + " is not in " + o.trace +
                                          (rollouts.empty() ? " (it has no rows)"
                                                            : " (it has rollouts " + std::to_string(*rollouts.begin()) +
                                                                  ".." + std::to_string(*rollouts.rbegin()) + ")"));
  return *o.rollout;
}

// --out must be a file we can create: not a directory, and its nearest existing ancestor a
// writable directory (the missing ones are made only when the file is written)
void check_out(const std::string& out) {
  std::error_code ec;
  if (fs::exists(out, ec) && !fs::is_regular_file(out, ec))
    throw InputError("--out", "", "'" + out + "' exists and is not a regular file");
  fs::path dir = fs::path(out).parent_path();
  if (dir.empty()) dir = ".";
  while (!fs::exists(dir, ec) && dir.has_parent_path() && dir.parent_path() != dir) dir = dir.parent_path();
  if (!fs::is_directory(dir, ec)) throw InputError("--out", "", "'" + dir.string() + "' is not a directory");
  if (::access(dir.c_str(), W_OK) != 0) throw InputError("--out", "", "'" + dir.string() + "' is not writable");
}

int export_command(const ExportOptions& o) {
  // every input read and checked before anything is written
  const WorldDef world = load_world(o.world);
  const PoseTrace trace = o.trace.empty() ? PoseTrace{} : read_pose_trace(o.trace);
  const int rollout = pick_rollout(o, trace);
  const RobotDrawing robot = robot_drawing(o.robot);
  check_out(o.out);

  const render::ArenaScene scene = render::arena_scene(world, trace, rollout);
  const std::vector<std::uint8_t> glb = render::export_glb(scene, robot.mesh ? &*robot.mesh : nullptr, robot.def);
  const render::GltfSummary summary = render::gltf_summary(scene);
  const fs::path parent = fs::path(o.out).parent_path();
  if (!parent.empty()) fs::create_directories(parent);
  write_file_atomic(o.out, std::string_view(reinterpret_cast<const char*>(glb.data()), glb.size()));
  const std::size_t n = scene.robots.size();
  const std::string robots = o.trace.empty() ? "the arena alone (no --trace)"
                                             : std::to_string(n) + (n == 1 ? " robot" : " robots") + " of rollout " +
                                                   std::to_string(rollout) + ", " + robot.note;
  std::printf("%s: %d nodes, %d meshes, %zu bytes; %s\n", o.out.c_str(), summary.nodes, summary.meshes, glb.size(),
              robots.c_str());
  return kOk;
}
}  // namespace

void add_export(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("export", "write the arena, robots and trajectories as a glTF binary (.glb) for Blender");
  auto o = std::make_shared<ExportOptions>();
  cmd->add_option("--world", o->world, "world file")->required();
  cmd->add_option("--trace", o->trace, "poses.csv written by swarmnav validate (default: the arena alone)");
  cmd->add_option("--rollout", o->rollout, "the rollout of the trace to draw (default: its first)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--robot", o->robot, "robot model file whose mesh draws the robots (default: the built-in TurtleBot3 Burger)");
  cmd->add_option("--out", o->out, "the .glb file to write")->required();
  cmd->callback([&action, o] { action = [o] { return export_command(*o); }; });
}

}  // namespace swarmnav::cli
